#!/usr/bin/env bash
# The Blender page's screenshots (docs/blender.md) into docs/blender/: Blender with its window
# under xvfb-run, the add-on installed from the build's zip into scratch user folders, the
# active mesh decomposed from the UI (the modal operator, as a user runs it: a screenshot while it
# runs), then posed with the sliders of the sidebar's SparseDG tab. Two scenes: Blender's own
# skinned tube (tests/blender/make_animations.py, exported as FBX and imported again) and
# data/ict-facehead played as shape keys.
#   scripts/blender-screenshots.sh [BUILD_DIR]      (default: build; needs blender/sparsedg_blender.zip)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
out="$here/docs/blender"
mkdir -p "$out"
export BLENDER_USER_SCRIPTS="$work/scripts" BLENDER_USER_CONFIG="$work/config"  # not the user's Blender
display=()
[ -n "${DISPLAY:-}" ] || display=(xvfb-run -a -s "-screen 0 1600x1000x24")
scene() {  # INPUT SCENE.blend
  blender -b --factory-startup --python-exit-code 1 --python "$here/scripts/blender_screenshot_scene.py" -- \
    "$build/blender/sparsedg_blender.zip" "$1" "$2" > "$work/scene.log"
}
shoot() {  # SCENE.blend PREFIX K WEIGHTS [VIEW [ITERATION]] (blender_screenshot.py)
  "${display[@]}" blender "$1" --enable-event-simulate --python "$here/scripts/blender_screenshot.py" -- "${@:2}" |
    grep SPARSEDG_SCREENSHOT
}
blender -b --factory-startup --python-exit-code 1 --python "$here/tests/blender/make_animations.py" -- "$work/animations" > "$work/make.log"
scene "$work/animations/skin.fbx" "$work/tube.blend"
shoot "$work/tube.blend" "$out/tube" 4 "1=1.0,3=0.6"
scene "$here/data/ict-facehead/ict-facehead.h5" "$work/face.blend"
shoot "$work/face.blend" "$out/face" 10 auto:2 front 3
