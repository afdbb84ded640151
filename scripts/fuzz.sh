#!/usr/bin/env bash
# The long fuzz campaign of envs/tests/fuzz_inputs.rs (the suite runs a short fixed-seed version):
# mutated shipped scenarios and override strings into the scenario loader (valid results run for a
# simulated second) and random options and actions into the Gym env, in chunks of CHUNK cases per
# test, each chunk from its own seed, so a stopped campaign still reports what it ran.
#
#   scripts/fuzz.sh [TOTAL_SCENARIO_CASES] [CHUNK] [FIRST_SEED]     (defaults: 200000 10000 1000)
#
# A failing case is printed by proptest (shrunk) and stops the campaign; a hang ends it with
# "a case ran over" and the case (SWARMSLAM_FUZZ_HANG_S, default 120 s).
# PROFILE=release (default) or test (the debug test build); SWARMSLAM_FUZZ_RUN=0 skips running the valid scenarios (the
# loader and the override parser only: a valid run costs ~0.2 s, a load ~1 ms).
set -euo pipefail
cd "$(dirname "$0")/.."
total=${1:-200000}
chunk=${2:-10000}
seed=${3:-1000}
profile=(--profile "${PROFILE:-release}")
cargo test --locked "${profile[@]}" -p swarmslam_envs --test fuzz_inputs --no-run
done_cases=0
start=$(date +%s)
while [ "$done_cases" -lt "$total" ]; do
  n=$((total - done_cases < chunk ? total - done_cases : chunk))
  t0=$(date +%s)
  SWARMSLAM_FUZZ_CASES=$n SWARMSLAM_FUZZ_SEED=$seed \
    cargo test --locked "${profile[@]}" -q -p swarmslam_envs --test fuzz_inputs -- --nocapture 2>&1 |
    grep -E "cases:|panicked|ran over|FAILED|error" || true
  status=${PIPESTATUS[0]}
  if [ "$status" -ne 0 ]; then
    echo "fuzz: chunk with seed $seed failed (exit $status) after $done_cases cases" >&2
    exit 1
  fi
  done_cases=$((done_cases + n))
  echo "fuzz: seed $seed: $n scenario cases and $n gym cases in $(($(date +%s) - t0)) s; $done_cases of $total done, $(($(date +%s) - start)) s so far"
  seed=$((seed + 1))
done
echo "fuzz: $done_cases scenario cases and $done_cases gym cases, no failure, in $(($(date +%s) - start)) s"
