#!/usr/bin/env bash
# Debian packages for the ParaView plugin (docs/paraview.md): ParaView 5.11 and its development
# files, pvpython, Xvfb for the offscreen screenshot, and the -dev packages that
# find_package(ParaView COMPONENTS RemotingCore RemotingServerManager) looks for (the libraries
# ParaView's VTK links). No recommended packages: they would add systemd, udev, avahi, ...
# --no-remove: in Debian 12 python3-paraview conflicts with python3-vtk9, which libvtk9-dev (the
# benchmarks' VTK, benchmarks/install-benchmark-deps.sh) depends on; apt would remove both
# silently. This script stops with a message instead (TPTD_PARAVIEW_REPLACE_VTK=1: remove them):
# the plugin (its build needs python3-paraview's wrapping hierarchy files, its test pvpython) and
# the VTK benchmarks' build cannot share one machine.
set -euo pipefail
PACKAGES=(paraview paraview-dev python3-paraview xvfb xauth
          libavformat-dev libavcodec-dev libavutil-dev libswscale-dev libswresample-dev
          libopenmpi-dev libexpat1-dev liblzma-dev liblz4-dev libdouble-conversion-dev
          libutfcpp-dev libeigen3-dev python3-dev zlib1g-dev)
installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }
if installed python3-vtk9 && ! installed python3-paraview; then
  if [ "${TPTD_PARAVIEW_REPLACE_VTK:-0}" != 1 ]; then
    echo "install-paraview-deps: python3-vtk9 (VTK 9.1's Python, needed by libvtk9-dev, the" \
      "benchmarks' VTK) is installed, and Debian 12's python3-paraview conflicts with it." \
      "Remove them first (apt-get remove python3-vtk9 libvtk9-dev), or run with" \
      "TPTD_PARAVIEW_REPLACE_VTK=1 to let this script remove them." >&2
    exit 1
  fi
  echo "install-paraview-deps: removing python3-vtk9 libvtk9-dev (TPTD_PARAVIEW_REPLACE_VTK=1)" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  DEBIAN_FRONTEND=noninteractive $sudo apt-get remove -y -qq python3-vtk9 libvtk9-dev >/dev/null
fi
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "install-paraview-deps: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends --no-remove \
    "${missing[@]}" >/dev/null
fi
