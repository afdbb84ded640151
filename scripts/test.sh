#!/usr/bin/env bash
# The README's test command: installs what the tests need and runs every test, Rust and Python.
# CI (.ci/run) calls exactly this script on a clean clone.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
export CARGO_TERM_COLOR=${CARGO_TERM_COLOR:-never}

step() { printf '\n== %s\n' "$*"; }

step "checks: fmt, clippy, doc"
scripts/check.sh

step "Rust tests (workspace, release-optimised dependencies)"
if command -v cargo-nextest >/dev/null 2>&1; then
  # default-members: every crate but the pyo3 extension, which only links inside Python
  cargo nextest run --locked --no-fail-fast
  cargo test --doc --locked
else
  cargo test --locked --no-fail-fast
fi

# Benchmarks are type-checked by clippy --all-targets above; run them with `cargo bench`.

if [ -f python/pyproject.toml ] && grep -q maturin python/pyproject.toml 2>/dev/null; then
  step "Python: venv, package, pytest"
  python3 -m venv "$root/.venv"
  # shellcheck disable=SC1091
  . "$root/.venv/bin/activate"
  python -m pip install --quiet --upgrade pip
  python -m pip install --quiet -r python/requirements-test.txt
  # The release CLI, for the test comparing swarmslam.run_scenario with `swarmslam run`.
  cargo build --release --locked --quiet -p swarmslam --bin swarmslam
  export SWARMSLAM_BIN="${CARGO_TARGET_DIR:-$root/target}/release/swarmslam"
  (cd python && maturin develop --release --locked --quiet)
  python -m pytest -q python/tests
fi

step "all tests passed"
