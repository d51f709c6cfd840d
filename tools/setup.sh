#!/usr/bin/env bash
# Set-up for rotviz on Debian 12, in two sizes (run as root, or with sudo available; idempotent):
#   tools/setup.sh           installs what building and running rotviz needs (only what is missing),
#                            configures a Release build in build/ and builds the binary build/rotviz
#   tools/setup.sh --tests   also installs what the tests, benchmarks, fuzz targets, man page and
#                            Debian package need, and builds everything (`cmake --build build`)
set -euo pipefail
cd "$(dirname "$0")/.."

tests=0
case "${1-}" in
  "") ;;
  --tests) tests=1 ;;
  *) echo "setup.sh: unknown argument '$1'; use no argument (the binary) or --tests (everything)" >&2
     exit 2 ;;
esac

# The binary: compiler, build tools, libraries, the DejaVu fonts of its text, SDL2 for the
# viewer's window, cairo for PDF figures, ffmpeg for the videos `rotviz gallery` writes, ccache
# so that a second build of the same sources (the sanitizer build's unchanged files, a rebuild
# after `git pull`, another clone) compiles only what changed.
packages=(
  build-essential cmake ninja-build pkg-config git python3
  libeigen3-dev libosmesa6-dev nlohmann-json3-dev libcli11-dev libpng-dev libdeflate-dev
  libimgui-dev libstb-dev libfreetype-dev fonts-dejavu-core fonts-dejavu-extra libsdl2-dev
  libcairo2-dev
  ffmpeg ccache
)
# Everything else: GoogleTest and Google Benchmark, Xvfb for the viewer's window test, the
# comparison benchmarks' and reference data's Python (pandas: the log reader's benchmark), clang
# and valgrind for the fuzz targets and memcheck, help2man for the man page, dpkg-dev
# (dpkg-shlibdeps) and man-db for the package and its test, python3-pil, python3-jsonschema and
# chromium for rotviz test's report tests, librsvg2-bin, poppler-utils and TeX Live for the
# vector figures' tests, libxml2-utils (xmllint) for the hardening tests' XML checks; pybind11,
# Python's headers and pytest for the Python module (src/python) and its suites; nbclient,
# ipykernel, nbconvert, nbformat and ipywidgets for the notebook tests (examples/lecture.ipynb).
if ((tests)); then
  packages+=(
    xvfb xauth
    libgtest-dev libgmock-dev libbenchmark-dev
    python3-matplotlib python3-scipy python3-numpy python3-pandas
    clang-14 libclang-rt-14-dev valgrind
    help2man dpkg-dev man-db
    python3-pil python3-jsonschema chromium
    librsvg2-bin poppler-utils texlive-latex-base texlive-pictures libxml2-utils
    pybind11-dev python3-dev python3-pytest
    python3-nbclient python3-ipykernel python3-nbconvert python3-nbformat python3-ipywidgets
  )
fi

# ccache keys on paths relative to the checkout, so two clones of the same sources share hits.
export CCACHE_BASEDIR="$PWD"
launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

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

# A build/ keeps the generator it was made with. A new one: Ninja for the test command, CMake's
# default generator (Unix Makefiles, what packagers and IDEs use) for the binary alone, so that
# the first command of a fresh clone (docs.first_command_leaves_a_clean_clone, in CI) builds with
# the default generator every time.
generator=()
if ((tests)); then
  [[ -f build/CMakeCache.txt ]] || generator=(-G Ninja)
  cmake -S . -B build "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" \
    -DROTVIZ_BUILD_TESTS=ON -DROTVIZ_BUILD_BENCHMARKS=ON
  cmake --build build -j"$(nproc)"
else
  # Tests and benchmarks stay off in a new build/ (their packages may be missing); a build/
  # that the test command configured keeps them, and only the binary is rebuilt.
  options=()
  [[ -f build/CMakeCache.txt ]] || options=(-DROTVIZ_BUILD_TESTS=OFF -DROTVIZ_BUILD_BENCHMARKS=OFF)
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" "${options[@]}"
  cmake --build build -j"$(nproc)" --target rotviz
fi
