#!/usr/bin/env bash
# Soak of `swarmslam run` (issue 14 §3): a long run of a short scenario (default 10 000 trials of
# tests/data/tiny_field.toml), recording its peak resident memory (GNU time's maximum RSS), and the
# same for a tenth of the trials: no record is held in memory (each goes to records/ as its trial
# ends and the outputs are written from there), so the growth is the summary's per-trial numbers.
#
#   scripts/soak_run.sh [TRIALS] [BIN]      (BIN default: the release CLI, built if missing)
set -euo pipefail
cd "$(dirname "$0")/.."
trials=${1:-10000}
bin=${2:-${CARGO_TARGET_DIR:-target}/release/swarmslam}
[ -x "$bin" ] || cargo build --locked --release -p swarmslam --bin swarmslam
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for n in $((trials / 10)) "$trials"; do
  /usr/bin/time -f "%M KB max RSS, %e s" "$bin" run tests/data/tiny_field.toml --trials "$n" \
    --quiet --out "$out/run-$n" >/dev/null 2>"$out/time-$n"
  echo "$n trials: $(tail -1 "$out/time-$n"); $(ls "$out/run-$n/records" | wc -l) records stored"
done
