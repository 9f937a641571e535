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
# A private X server (never nested) of a small laptop's size: VTK needs OpenGL, which the
# offscreen platform lacks. The main window is 1280 x 800 in every shot.
# The application checks every image it writes: one with fewer than 16 colours (a blank or
# black grab) makes it exit non-zero, and so this script.
xvfb-run -a -s "-screen 0 1280x800x24" "$@"
