#!/usr/bin/env bash
# Optional, benchmark-only dependencies (never needed by core, the CLI or the tests).
#
#   install-benchmark-deps.sh --paraview   (the default when python3-paraview is installed)
#     What benchmarks/vtk/run.sh (throughput.py, plot_throughput.py) needs, next to ParaView:
#       python3-paraview   ParaView 5.11's Python, which bundles VTK 9.2 (vtkmodules)
#       python3-numpy, python3-matplotlib   the volumes' samples, the plot (and the audit's
#                          cell pictures, benchmarks/audit/draw_cell.py)
#       mricron-data, tachyon-doc   the real volumes (below)
#
#   install-benchmark-deps.sh --vtk9       (the default otherwise)
#     Debian's VTK 9.1 for C++ and Python; Debian 12's python3-vtk9 (which libvtk9-dev needs)
#     conflicts with python3-paraview, so this mode refuses when python3-paraview is installed:
#       libvtk9-dev   VTK, for the old in-process benchmarks/vtk/vtk_benchmark.cpp (tptd_bench_vtk,
#                     built only if found; re-run cmake or ./setup.sh build afterwards)
#       python3-vtk9, python3-skimage   the peer isosurfaces of the audit
#                     (benchmarks/audit/peer_meshes.py, run with Debian's /usr/bin/python3)
#       python3-matplotlib, mricron-data, tachyon-doc
#
# The real volumes: mricron-data has T1 MRI templates/ch2.nii.gz 181x217x181 and ch2better.nii.gz;
# tachyon-doc a raw 8-bit 256x256x109 MR head (brain.256x256x109 among the example scenes).
# Both modes: linux-perf and valgrind, the profilers of docs/results.md ("Profile").
set -euo pipefail
installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }
mode=""
case "${1:-}" in
  --paraview) mode=paraview ;;
  --vtk9) mode=vtk9 ;;
  "") if installed python3-paraview; then mode=paraview; else mode=vtk9; fi ;;
  *) echo "usage: $0 [--paraview | --vtk9]" >&2; exit 2 ;;
esac
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
if [ "$mode" = paraview ]; then
  packages="python3-paraview python3-numpy python3-matplotlib mricron-data tachyon-doc"
  packages+=" linux-perf valgrind"
else
  if installed python3-paraview; then
    echo "install-benchmark-deps: python3-paraview (the ParaView plugin's, paraview/) is" \
      "installed; Debian 12's python3-vtk9, which libvtk9-dev needs, conflicts with it and apt" \
      "would remove it. Use --paraview (what benchmarks/vtk/run.sh needs), or remove" \
      "python3-paraview first if you want the VTK 9.1 benchmarks on this machine." >&2
    exit 1
  fi
  packages="libvtk9-dev python3-vtk9 python3-skimage python3-matplotlib mricron-data tachyon-doc"
  packages+=" linux-perf valgrind"
fi
echo "install-benchmark-deps ($mode): $packages"
$sudo apt-get update -qq
# shellcheck disable=SC2086  # the list is split on purpose
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq $packages >/dev/null
for p in mricron-data tachyon-doc; do
  dpkg -L "$p" | grep -E 'ch2|brain\.256' || true
done
