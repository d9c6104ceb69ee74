#!/usr/bin/env bash
# The CI stage of the ParaView plugin (.ci/run, after ./setup.sh test): install ParaView, turn
# TPTD_PARAVIEW on in the existing build, build the plugin and run its test (docs/paraview.md).
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${TPTD_BUILD_DIR:-build}
paraview/install-paraview-deps.sh
cmake "$dir" -DTPTD_PARAVIEW=ON >/dev/null
cmake --build "$dir" --target tptd tptd_paraview_plugin -j "$(nproc)"
ctest --test-dir "$dir" -R '^paraview\.' --output-on-failure
