#!/usr/bin/env bash
# The README's test command: installs what the tests need and runs every test, Rust and Python.
# CI (.ci/run) calls exactly this script on a clean clone.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
export CARGO_TERM_COLOR=${CARGO_TERM_COLOR:-never}

step() { printf '\n== %s  [%s, %ss since the start]\n' "$*" "$(date +%H:%M:%S)" "$SECONDS"; }

step "checks: fmt, clippy, doc"
scripts/check.sh

step "Rust tests (workspace, dev profile with optimised dependencies)"
if command -v cargo-nextest >/dev/null 2>&1; then
  # default-members: every crate but the pyo3 extension, which only links inside Python
  cargo nextest run --locked --no-fail-fast
  cargo test --doc --locked
else
  cargo test --locked --no-fail-fast
fi

# Benchmarks are type-checked by clippy --all-targets above; run them with `cargo bench`.

step "Inspector: swarmslam view --screenshot under Xvfb (the PNG must not be blank)"
# The window needs an X server and OpenGL: Xvfb and Mesa's software GL, installed if missing.
if ! command -v xvfb-run >/dev/null 2>&1 || ! command -v Xvfb >/dev/null 2>&1; then
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq >/dev/null
    apt-get install -y -qq xvfb xauth libgl1-mesa-dri libegl1 libgl1 libx11-6 libxcursor1 \
      libxrandr2 libxi6 libxkbcommon-x11-0 >/dev/null
  else
    echo "xvfb-run is missing and cannot be installed (not root / no apt-get)" >&2
    exit 1
  fi
fi
# The debug CLI the integration tests above were built with (cargo builds it for them).
view_bin="${CARGO_TARGET_DIR:-$root/target}/debug/swarmslam"
if [ ! -x "$view_bin" ]; then
  cargo build --locked --quiet -p swarmslam --bin swarmslam
fi
shot_dir=$(mktemp -d)
LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a -s "-screen 0 1600x1000x24" \
  "$view_bin" view inspector/tests/fixtures/small.toml --screenshot "$shot_dir/view.png" \
  --frames 40 --speed 20 --size 1280x800
python3 scripts/check_png.py "$shot_dir/view.png"
rm -rf "$shot_dir"

if [ -f python/pyproject.toml ] && grep -q maturin python/pyproject.toml 2>/dev/null; then
  step "Python: venv, package, pytest"
  python3 -m venv "$root/.venv"
  # shellcheck disable=SC1091
  . "$root/.venv/bin/activate"
  python -m pip install --quiet --upgrade pip
  python -m pip install --quiet -r python/requirements-test.txt
  # The CLI, for the test comparing swarmslam.run_scenario with `swarmslam run`: the debug build the
  # integration tests and the inspector step used (same results bit for bit; a release build of the CLI
  # would cost minutes).
  export SWARMSLAM_BIN="$view_bin"
  # The dev profile, on the dependency artifacts the Rust tests above built: only pyo3, numpy and the
  # extension itself compile here (workspace-hack/Cargo.toml keeps the features equal).
  (cd python && maturin develop --locked --quiet)
  python -m pytest -q python/tests
  deactivate

  # The lowest Gymnasium python/pyproject.toml allows, in a second venv: the Gym-facing test files
  # only (the rest of the suite does not touch Gymnasium's API and needs Ray, GTSAM and MCAP). The
  # extension `maturin develop` built above sits in python/python/swarmslam, so PYTHONPATH is enough.
  floor=$(sed -n 's/^dependencies = \["gymnasium>=\([0-9.]*\),.*/\1/p' python/pyproject.toml)
  step "Python: the Gym-facing tests against gymnasium==$floor (the floor of pyproject.toml)"
  python3 -m venv "$root/.venv-gym-floor"
  "$root/.venv-gym-floor/bin/python" -m pip install --quiet "gymnasium==$floor" "numpy>=1.24" "pytest>=8"
  PYTHONPATH="$root/python/python" "$root/.venv-gym-floor/bin/python" -m pytest -q -p no:cacheprovider \
    python/tests/test_env_checker.py python/tests/test_vector.py python/tests/test_seeding.py \
    python/tests/test_spaces.py python/tests/test_smoke.py python/tests/test_conventions.py \
    python/tests/test_vector_modes.py python/tests/test_reset_options.py python/tests/test_bad_input.py \
    python/tests/test_learnability.py python/tests/test_active_slam.py
fi

step "all tests passed"
