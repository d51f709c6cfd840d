#!/usr/bin/env bash
# Installs what rotviz needs from Debian 12's archive (only what is missing), then configures
# and builds it in build/ (Release). Run as root, or with sudo available. Idempotent.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libosmesa6-dev nlohmann-json3-dev libcli11-dev libpng-dev libdeflate-dev
  libimgui-dev libstb-dev libfreetype-dev fonts-dejavu-core fonts-dejavu-extra libsdl2-dev
  xvfb xauth
  libgtest-dev libgmock-dev libbenchmark-dev
  ffmpeg
  libcairo2-dev librsvg2-bin poppler-utils texlive-latex-base texlive-pictures
  python3 python3-matplotlib python3-scipy python3-numpy
  clang-14 libclang-rt-14-dev valgrind
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
