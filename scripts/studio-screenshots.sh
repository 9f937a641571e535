#!/bin/sh
# Screenshots of SparseDG Studio, one per view mode, the Drag tool with handles, and the compare
# and evaluate windows, taken from the real application under Xvfb: it opens the bundled example
# (or FOLDER), decomposes it with a small K, renders every view mode, drags a handle with mouse
# events and grabs the window (sparsedg-studio --screenshot-dir).
# Builds nothing: pass the binary.
#
#   scripts/studio-screenshots.sh build/bin/sparsedg-studio [OUTPUT_DIR] [FOLDER]
#
# OUTPUT_DIR defaults to docs/screenshots in the repository.
set -eu
if [ $# -lt 1 ] || [ ! -x "$1" ]; then
  echo "usage: $0 path/to/sparsedg-studio [OUTPUT_DIR] [FOLDER]" >&2
  exit 2
fi
binary=$1
repo=$(cd "$(dirname "$0")/.." && pwd)
out=${2:-$repo/docs/screenshots}
folder=${3:-}
mkdir -p "$out"
export QT_QPA_PLATFORM=xcb
set -- "$binary" --screenshot-dir "$out" --components 8 --iterations 10
if [ -n "$folder" ]; then set -- "$@" "$folder"; fi
# A private X server (never nested): VTK needs OpenGL, which the offscreen platform lacks.
xvfb-run -a -s "-screen 0 1600x1200x24" "$@"
# Every image must hold more than a handful of colours (a blank or black grab is a failure).
status=0
for png in "$out"/*.png; do
  colours=$(convert "$png" -format '%k' info: 2>/dev/null || echo 0)
  echo "$png: $colours colours"
  if [ "$colours" -lt 16 ]; then status=1; fi
done
exit $status
