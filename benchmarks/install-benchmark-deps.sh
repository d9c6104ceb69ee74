#!/usr/bin/env bash
# Optional, benchmark-only dependencies (never needed by core, the CLI or the tests):
#   libvtk9-dev   VTK, for the side-by-side interval volume in benchmarks/vtk (built only if found)
#   mricron-data  real T1 MRI volumes (templates/ch2.nii.gz 181x217x181, ch2better.nii.gz)
#   tachyon-doc   a raw 8-bit 256x256x109 MR head (brain.256x256x109 among the example scenes)
#   python3-vtk9, python3-skimage
#                 VTK 9.1's Python and scikit-image, for the peer isosurfaces of the audit
#                 (benchmarks/audit/peer_meshes.py, run with Debian's /usr/bin/python3)
#   python3-matplotlib  the audit's cell pictures (benchmarks/audit/draw_cell.py)
#   linux-perf, valgrind  the profiles of docs/results.md ("Profile": perf record, callgrind)
# Then re-run cmake (or ./setup.sh build) so that the VTK benchmark is configured.
set -euo pipefail
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
if dpkg-query -W -f='${Status}' python3-paraview 2>/dev/null | grep -q "install ok installed"; then
  echo "install-benchmark-deps: python3-paraview (the ParaView plugin's, paraview/) is installed;" \
    "Debian 12's python3-vtk9, which libvtk9-dev needs, conflicts with it and apt would remove" \
    "it. Remove python3-paraview first if you want the VTK benchmarks on this machine." >&2
  exit 1
fi
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq libvtk9-dev mricron-data tachyon-doc \
  python3-vtk9 python3-skimage python3-matplotlib linux-perf valgrind >/dev/null
for p in mricron-data tachyon-doc; do
  dpkg -L "$p" | grep -E 'ch2|brain\.256' || true
done
