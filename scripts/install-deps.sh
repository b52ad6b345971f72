#!/usr/bin/env bash
# Installs the Debian 12 packages riemlab needs that are not yet installed.
# Uses apt-get directly as root, through sudo otherwise. Does nothing when all are present.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config  # toolchain
  ccache time                          # compiler cache (used when installed), build-times.sh
  libeigen3-dev nlohmann-json3-dev     # engine (nlohmann-json: the JSON reader and writer)
  libglfw3-dev libgl-dev libimgui-dev libstb-dev libcgal-dev  # renderer, GUI
  libosmesa6-dev libegl-dev libegl-mesa0  # headless rendering: OSMesa, and EGL where Mesa has no OSMesa
  libpng-dev                           # PNG encoding (render/png_encoder.cpp)
  catch2 libbenchmark-dev              # tests, benchmarks
  xvfb xauth libgl1-mesa-dri           # GUI tests under a virtual display (GLX: Mesa llvmpipe)
  fonts-dejavu-core                    # the figures' font (Greek, sub- and superscripts, maths)
  pybind11-dev python3-dev python3-numpy python3-pytest  # the Python module and its tests
  python3-scipy  # the independent SPD(n) reference of python/tests/test_spd.py
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "riemlab: installing missing Debian packages: ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
