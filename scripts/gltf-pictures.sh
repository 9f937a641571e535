#!/usr/bin/env bash
# The README's glTF pictures: decomposes data/ict-facehead and data/dembones-bone (K = 20,
# defaults), exports them as .glb and renders frames in Blender (Workbench, background mode, under
# xvfb-run without a display) into docs/gltf/. Prints the export's linearisation E_rms lines.
#   scripts/gltf-pictures.sh [BUILD_DIR]      (default: build)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${1:-$here/build}/bin/sparsedg"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
out="$here/docs/gltf"
mkdir -p "$out"
render() {  # FILE FRAME PNG
  local display=()
  [ -n "${DISPLAY:-}" ] || display=(xvfb-run -a -s "-screen 0 1280x1024x24")
  "${display[@]}" blender -b --factory-startup --python "$here/tests/gltf/blender_render.py" -- 24 "$2" "$3" "$1" 640 480 \
    | grep SPARSEDG_RENDER
}
for data in ict-facehead dembones-bone; do
  "$bin" decompose "$here/data/$data/$data.h5" -o "$work/$data.h5" -K 20 -q
  "$bin" export "$work/$data.h5" -o "$work/$data-components.glb" --components
  "$bin" export "$work/$data.h5" -o "$work/$data-animation.glb" --animation
done
render "$work/ict-facehead-components.glb" 30 "$out/ict-facehead-components-frame30.png"
render "$work/ict-facehead-animation.glb" 30 "$out/ict-facehead-animation-frame30.png"
render "$work/dembones-bone-components.glb" 216 "$out/dembones-bone-components-frame216.png"
render "$work/dembones-bone-animation.glb" 216 "$out/dembones-bone-animation-frame216.png"
