#!/usr/bin/env bash
# Installs the Debian 12 packages slidingarm needs, if any are missing.
# Needs root (or sudo) only when something is missing.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkgconf
  qt6-base-dev qt6-charts-dev qt6-svg-dev qt6-tools-dev libgl1-mesa-dev
  libbullet-dev libeigen3-dev rapidjson-dev
  fonts-dejavu-core  # offscreen rendering and exports need a font on a minimal system
)
if [[ "${1:-}" == "--test" ]]; then
  # for window tests under a virtual display, packaging checks and the fuzzer
  packages+=(xvfb xauth desktop-file-utils appstream dpkg-dev file clang libclang-rt-14-dev)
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
