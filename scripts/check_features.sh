#!/usr/bin/env bash
# Checks that `maturin develop` (which builds only swarmslam_py) resolves every dependency it shares
# with the Rust test build to the same features, so it reuses that build's artifacts instead of
# compiling rapier2d, nalgebra and the rest a second time. Fails naming each package that differs;
# the fix is an entry in workspace-hack/Cargo.toml (see TESTING.md).
set -euo pipefail
cd "$(dirname "$0")/.."

tree() { cargo tree --locked "$@" -f '{p} [{f}]' --prefix none | grep -v '(\*)' | sed 's/ (proc-macro)//' | sort -u; }
py=$(mktemp) ws=$(mktemp) pyt=$(mktemp) wst=$(mktemp)
trap 'rm -f "$py" "$ws" "$pyt" "$wst"' EXIT
# The target graph alone (no build scripts, no proc macros): each package has one feature set on
# each side, and the two must be equal.
tree -p swarmslam_py -e normal,no-proc-macro >"$pyt"
tree -e normal,dev,no-proc-macro >"$wst"
# Everything, host side included (build scripts, proc macros and what they use).
tree -p swarmslam_py -e normal,build >"$py"
# The default members with their dev-dependencies: what `cargo nextest run` builds.
tree -e normal,build,dev >"$ws"

status=0
drift() {
  echo "feature drift: the Python extension builds  $1" >&2
  grep -F "$2 [" "$3" | sed 's/^/                 while the Rust tests build  /' >&2
  status=1
}
while read -r line; do
  pkg=${line%% \[*}
  if grep -qF "$pkg [" "$wst" && ! grep -qxF "$line" "$wst"; then
    drift "$line" "$pkg" "$wst"
  fi
done <"$pyt"
# On the host side a package can be built once per feature set (for a build script and for a proc
# macro, say), so a Python-side line must be one of the workspace's lines for that package. A
# package the workspace does not build at all (pyo3, numpy) is the extension's own.
while read -r line; do
  pkg=${line%% \[*}
  if grep -qF "$pkg [" "$ws" && ! grep -qxF "$line" "$ws"; then
    drift "$line" "$pkg" "$ws"
  fi
done <"$py"
if [ "$status" -ne 0 ]; then
  echo "add the missing features to workspace-hack/Cargo.toml (TESTING.md)" >&2
  exit 1
fi
echo "feature sets agree: maturin develop reuses the test build's dependencies"
