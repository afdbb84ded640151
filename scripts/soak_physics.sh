#!/usr/bin/env bash
# Physics soak (issue 14 §3): every robot under random commands in every world for STEPS control
# steps (default 100 000 each), checked geometrically on the truth after every step: no body
# deeper than 3 cm inside a static obstacle, no wall crossed, none outside the world. Prints one
# line of figures per (world, robot) pair. The suite runs the same test with 400 steps.
#
#   scripts/soak_physics.sh [STEPS]
set -euo pipefail
cd "$(dirname "$0")/.."
steps=${1:-100000}
start=$(date +%s)
# The dev profile with optimised dependencies (Rapier is optimised): the artifacts scripts/test.sh
# builds, so no second build; the workspace-wide feature set (no -p, which would change it).
SWARMSLAM_SOAK_STEPS="$steps" cargo test --locked --test physics_soak -- --nocapture
echo "soak of $steps control steps per pair: $(( $(date +%s) - start )) s (build included)"
