#!/usr/bin/env bash
# One command for docs/results.md's "VTK side by side": the whole-job runs (throughput.py, a few
# tens of minutes: VTK takes minutes on ch2), then the plot and the table from its CSV.
#   benchmarks/vtk/run.sh [throughput.py options...]   e.g. --tptd build/tptd --repeat 3
# TPTD_RESULTS_DIR: another folder than docs/results (e.g. for a trial run).
# Needs Debian's python3-paraview (its bundled VTK), python3-numpy, python3-matplotlib:
#   benchmarks/install-benchmark-deps.sh --paraview
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
out="${TPTD_RESULTS_DIR:-$here/../../docs/results}"  # where the CSV, plot and table go
mkdir -p "$out"
/usr/bin/python3 "$here/throughput.py" -o "$out/throughput.csv" "$@"
/usr/bin/python3 "$here/plot_throughput.py" "$out/throughput.csv" -o "$out/throughput.svg" \
  --markdown "$out/throughput.md"
cat "$out/throughput.md"
