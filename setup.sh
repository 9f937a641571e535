#!/usr/bin/env bash
# SparseDG developer set-up: installs the Debian 12 packages that are missing, configures and
# builds (Release, ccache), then runs what was asked.
#
#   ./setup.sh run    build, then start SparseDG Studio on the bundled example
#                     (without a display: decompose the example with the CLI and print a summary)
#   ./setup.sh test   build, then run every test (GUI tests under Xvfb)
#   ./setup.sh build  build only
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${SPARSEDG_BUILD_DIR:-$here/build}"
action="${1:-build}"
jobs="${SPARSEDG_JOBS:-2}"

packages=(
  build-essential cmake git pkg-config ccache
  libeigen3-dev libopenmesh-dev libhdf5-dev catch2 libassimp-dev
  qt6-base-dev qt6-charts-dev libqt6opengl6-dev libgl-dev libvtk9-dev mpi-default-dev
  xvfb xauth libgl1-mesa-dri
  desktop-file-utils appstream dpkg-dev file
  libtinygltf-dev blender python3-numpy
)
# The glTF tests' Khronos validator runs on Node.js (npm ci, tests/gltf/validator): Debian's nodejs
# and npm unless some Node.js with npm is already installed.
command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "setup: installing ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# The glTF validator at the version pinned in tests/gltf/validator/package-lock.json, installed
# there (never at test time); again only when the lock file changed.
install_gltf_validator() {
  local dir="$here/tests/gltf/validator"
  if ! cmp -s "$dir/package-lock.json" "$dir/node_modules/.sparsedg-installed-lock.json"; then
    (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error)
    cp "$dir/package-lock.json" "$dir/node_modules/.sparsedg-installed-lock.json"
  fi
}

configure_and_build() {
  export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSPARSEDG_WERROR=ON
  cmake --build "$build" -j"$jobs"
}

# Runs a command with an X display: the current one, or a private Xvfb.
with_display() {
  if [ -n "${DISPLAY:-}" ]; then "$@"; else xvfb-run -a -s "-screen 0 1280x1024x24" "$@"; fi
}

case "$action" in
  build)
    install_missing; configure_and_build ;;
  test)
    install_missing; install_gltf_validator; configure_and_build
    cd "$build"
    with_display ctest --output-on-failure -j"$jobs" ;;
  run)
    install_missing; configure_and_build
    if [ -x "$build/bin/sparsedg-studio" ] && { [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; }; then
      exec "$build/bin/sparsedg-studio" "$here/resources/example"
    fi
    echo "setup: no display (or no studio build): decomposing the bundled example with the CLI instead"
    out="$build/example-result.h5"
    "$build/bin/sparsedg" decompose "$here/resources/example" -o "$out" -K 10
    "$build/bin/sparsedg" info "$out" ;;
  *)
    echo "usage: ./setup.sh run|test|build" >&2; exit 2 ;;
esac
