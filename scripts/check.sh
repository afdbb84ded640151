#!/usr/bin/env bash
# The fast half of the checks: formatting, lints, docs. Called by scripts/test.sh; run it alone before a commit.
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== cargo fmt --check"
cargo fmt --all -- --check

echo "== cargo clippy (warnings are errors)"
cargo clippy --workspace --all-targets --locked -- -D warnings

echo "== cargo doc (warnings are errors)"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --locked --quiet

echo "== dependency features (maturin reuses the test build)"
scripts/check_features.sh
