#!/usr/bin/env bash
# Installs the Debian 12 packages slidingarm needs, if any are missing.
# Needs root (or sudo) only when something is missing.
#   scripts/deps.sh [--test]          install what the build and run (and the tests) need
#   scripts/deps.sh --list [--test]   print those package names, one a line; install nothing
# Installs with --no-install-recommends, so this list is the whole truth; the
# deps test (tests/deps/) checks it against what a build really used.
set -euo pipefail

test=0
list=0
for arg in "$@"; do
  case "$arg" in
    --test) test=1 ;;
    --list) list=1 ;;
    *) echo "usage: $0 [--list] [--test]" >&2; exit 2 ;;
  esac
done

packages=(
  cmake ninja-build g++ pkgconf
  qt6-base-dev qt6-charts-dev qt6-svg-dev qt6-tools-dev libgl1-mesa-dev
  libqt6opengl6-dev  # Qt6Charts' CMake package needs Qt6OpenGL; qt6-base-dev only recommends it
  libbullet-dev libeigen3-dev
  rapidjson-dev  # the strict JSON reader of scenario files (io/StrictJson.cpp)
  libnlopt-cxx-dev  # the optimizer behind `slidingarm tune`
  libboost-dev  # Boost.Math: the beta quantiles of Clopper-Pearson intervals in sweeps
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev  # FFmpeg: recording clips of the window
  fonts-dejavu-core  # offscreen rendering and exports need a font on a minimal system
  pybind11-dev python3-dev python3-numpy  # `import slidingarm` (python/)
)
if ((test)); then
  # for window tests under a virtual display, packaging checks and the fuzzer
  packages+=(xvfb xauth desktop-file-utils appstream dpkg-dev file clang libclang-rt-14-dev)
  packages+=(clang-format)  # the style check of every C++ file (tests/architecture)
  packages+=(python3-scipy)  # the signed-rank test checked against scipy's (tests/core/math)
  packages+=(python3-pytest)  # the Python module's tests (tests/python)
  # the notebook docs/notebooks/slidingarm.ipynb, run end to end (tests/python)
  packages+=(python3-nbclient python3-ipykernel python3-matplotlib)
fi

if ((list)); then
  printf '%s\n' "${packages[@]}"
  exit 0
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "Installing: ${missing[*]}"
  sudo=""
  [[ $(id -u) -ne 0 ]] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
