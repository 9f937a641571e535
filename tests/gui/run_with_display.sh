#!/bin/sh
# Runs a GUI test on the current X display, or under a private Xvfb when there is none (never a
# nested xvfb-run). VTK needs OpenGL, so the xcb platform (the offscreen one has no GL).
export QT_QPA_PLATFORM="${QT_QPA_PLATFORM:-xcb}"
if [ -n "$DISPLAY" ]; then
  exec "$@"
fi
exec xvfb-run -a -s "-screen 0 1280x1024x24" "$@"
