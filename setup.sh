#!/usr/bin/env bash
# SparseDG developer set-up: installs the Debian 12 packages that are missing, configures and
# builds (Release, ccache), then runs what was asked.
#
#   ./setup.sh run    build, then start SparseDG Studio on the bundled example
#                     (without a display: decompose the example with the CLI and print a summary)
#   ./setup.sh test   build, then run every test (GUI tests under Xvfb); then build the core and
#                     CLI with AddressSanitizer + UndefinedBehaviorSanitizer (build-sanitize/) and
#                     run their fast tests (ctest -L fast), and run the libFuzzer targets (frame
#                     parser, scene import, result file, handles file, session file) for 60 s in
#                     all, then the damaged scenes (what CI runs: .ci/run; README "Continuous
#                     integration")
#   ./setup.sh build  build only
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${SPARSEDG_BUILD_DIR:-$here/build}"
sanitize_build="${SPARSEDG_SANITIZE_BUILD_DIR:-$build-sanitize}"
fuzz_seconds="${SPARSEDG_FUZZ_SECONDS:-60}"
action="${1:-build}"
jobs="${SPARSEDG_JOBS:-2}"

packages=(
  build-essential cmake git pkg-config ccache
  libeigen3-dev libopenmesh-dev libhdf5-dev catch2 libassimp-dev
  qt6-base-dev qt6-charts-dev libqt6opengl6-dev libgl-dev libvtk9-dev mpi-default-dev
  xvfb xauth libgl1-mesa-dri
  desktop-file-utils appstream dpkg-dev file
  libtinygltf-dev blender python3-numpy
  pybind11-dev python3-dev python3-pytest
  clang libclang-rt-14-dev libomp-dev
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
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$here}"  # clones in other folders share the cache
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSPARSEDG_WERROR=ON &&
  cmake --build "$build" -j"$jobs"
}

# The core library, the CLI and their tests (no studio) with ASan + UBSan; any report fails the run.
# -O1 -g1 without NDEBUG: assertions (Eigen's index checks too) stay on, stacks have lines (-g1: line tables, a faster compile than -g). GCC 12 warns of a
# maybe-uninitialized std::function inside std::regex at -O1 with the sanitizers (a false
# positive of its analysis); that one warning stays a warning there.
# -fdebug-prefix-map: with debug info ccache keys each object by the folder it was compiled in,
# so a clone elsewhere (every CI run) missed the cache on every file; with the checkout's path
# mapped to "." (and CCACHE_BASEDIR) the key and the object no longer name the folder.
configure_and_build_sanitized() {
  export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$here}"
  local debug="-O1 -g1 -fdebug-prefix-map=$here=."
  cmake -S "$here" -B "$sanitize_build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$debug -Wno-error=maybe-uninitialized" \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="$debug" -DSPARSEDG_WERROR=ON -DSPARSEDG_SANITIZE=ON -DSPARSEDG_BUILD_STUDIO=OFF &&
  cmake --build "$sanitize_build" -j"$jobs"
}

# Runs the named step, prints and records how long it took; a failing step fails the run at the
# end, after the others have run. set -e does not hold inside a step (it runs as a condition), so
# the steps chain their commands with &&.
step_times=()
failed_steps=()
timed_step() {
  local name="$1" start=$SECONDS
  shift
  echo "setup: == $name"
  if "$@"; then step_times+=("$name: $((SECONDS - start)) s"); return 0; fi
  step_times+=("$name: $((SECONDS - start)) s, FAILED"); failed_steps+=("$name"); return 1
}
report_steps() {
  printf 'setup: %s\n' "${step_times[@]}"
  if [ ${#failed_steps[@]} -gt 0 ]; then echo "setup: FAILED: ${failed_steps[*]}" >&2; exit 1; fi
}

# Warns when the disk under the build folders has less room than a run needs (a full disk shows
# up much later, as a linker's "No space left on device" in the middle of the build).
warn_if_disk_short() {
  local need_gib="$1" dir="$build"
  while [ ! -d "$dir" ]; do dir="$(dirname "$dir")"; done
  local free_kib
  free_kib="$(df -Pk "$dir" | awk 'NR == 2 { print $4 }')"
  if [ -n "$free_kib" ] && [ "$free_kib" -lt $((need_gib * 1024 * 1024)) ]; then
    echo "setup: warning: $((free_kib / 1024)) MiB free under $dir; this needs about $need_gib GiB" \
         "(build/ about 0.4 GiB, build-sanitize/ about 4.2 GiB)" >&2
  fi
}

run_tests() { (cd "$build" && with_display ctest --output-on-failure -j"$jobs"); }
run_sanitized_tests() {
  (cd "$sanitize_build" &&
   ASAN_OPTIONS="detect_leaks=1:strict_init_order=1:check_initialization_order=1" \
   UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" ctest --output-on-failure -j"$jobs" -L fast)
}
run_fuzzer() { FUZZ_OUT="$sanitize_build/fuzz" "$here/tests/fuzz/run_fuzz.sh" "$fuzz_seconds"; }

# Runs a command with an X display: the current one, or a private Xvfb.
with_display() {
  if [ -n "${DISPLAY:-}" ]; then "$@"; else xvfb-run -a -s "-screen 0 1280x1024x24" "$@"; fi
}

case "$action" in
  build)
    install_missing; configure_and_build ;;
  test)
    install_missing; install_gltf_validator
    warn_if_disk_short 5
    # A failed build stops the run; failed tests do not stop the other steps.
    timed_step "build (Release, studio)" configure_and_build || report_steps
    timed_step "tests (ctest -j$jobs)" run_tests || true
    timed_step "build (ASan + UBSan, no studio)" configure_and_build_sanitized || report_steps
    timed_step "sanitized fast tests (ctest -L fast)" run_sanitized_tests || true
    timed_step "fuzz the parsers (${fuzz_seconds} s in all) and the damaged scenes" run_fuzzer || true
    report_steps ;;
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
