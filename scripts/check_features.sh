#!/usr/bin/env bash
# Checks that `maturin develop` (which builds only swarmslam_py) resolves every dependency it shares
# with the Rust test build to the same features, so it reuses that build's artifacts instead of
# compiling rapier2d, nalgebra and the rest a second time. Fails naming each package that differs;
# the fix is an entry in workspace-hack/Cargo.toml (see TESTING.md).
set -euo pipefail
cd "$(dirname "$0")/.."

tree() { cargo tree --locked "$@" -f '{p} [{f}]' --prefix none | grep -v '(\*)' | sed 's/ (proc-macro)//' | sort -u; }
py=$(mktemp) ws=$(mktemp)
trap 'rm -f "$py" "$ws"' EXIT
tree -p swarmslam_py -e normal,build >"$py"
# The default members with their dev-dependencies: what `cargo nextest run` builds.
tree -e normal,build,dev >"$ws"

# A package built for both the host (build scripts, proc macros) and the target shows up once per
# feature set, so a Python-side line must be one of the workspace's lines for that package; a
# package the workspace does not build at all (pyo3, numpy) is the extension's own.
status=0
while read -r line; do
  pkg=${line%% \[*}
  if grep -qF "$pkg [" "$ws" && ! grep -qxF "$line" "$ws"; then
    echo "feature drift: the Python extension builds  $line" >&2
    grep -F "$pkg [" "$ws" | sed 's/^/                 while the Rust tests build  /' >&2
    status=1
  fi
done <"$py"
if [ "$status" -ne 0 ]; then
  echo "add the missing features to workspace-hack/Cargo.toml (TESTING.md)" >&2
  exit 1
fi
echo "feature sets agree: maturin develop reuses the test build's dependencies"
