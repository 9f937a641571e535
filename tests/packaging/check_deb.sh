#!/usr/bin/env bash
# Builds the .deb with CPack into a scratch folder and checks its control fields and contents.
set -euo pipefail
build="$1"
scratch="$(mktemp -d)"; trap 'rm -rf "$scratch"' EXIT
(cd "$build" && cpack -G DEB -B "$scratch" > "$scratch/cpack.log") || { cat "$scratch/cpack.log"; exit 1; }
deb="$(ls "$scratch"/*.deb | head -1)"
info="$(dpkg-deb -I "$deb")"; contents="$(dpkg-deb -c "$deb")"
echo "$info" | grep -q "Package: sparsedg" || { echo "no Package field"; exit 1; }
echo "$info" | grep -q "Depends:.*libhdf5" || { echo "no shlibdeps dependency on HDF5:"; echo "$info"; exit 1; }
for f in ./usr/bin/sparsedg ./usr/include/sparsedg/decompose/decomposition.h ./usr/lib/cmake/SparseDG/SparseDGConfig.cmake; do
  echo "$contents" | grep -q " $f\$" || { echo "not in the package: $f"; exit 1; }
done
if [ -e "$build/python/sparsedg/__init__.py" ]; then  # the Python module was built
  for f in ./usr/lib/python3/dist-packages/sparsedg/__init__.py ./usr/share/sparsedg/blender/sparsedg_blender.zip; do
    echo "$contents" | grep -q " $f\$" || { echo "not in the package: $f"; exit 1; }
  done
  echo "$contents" | grep -q " ./usr/lib/python3/dist-packages/sparsedg/_sparsedg\.cpython-.*\.so\$" ||
    { echo "not in the package: the compiled module _sparsedg"; exit 1; }
fi
if [ "${2:-}" = studio ]; then
  for f in ./usr/bin/sparsedg-studio ./usr/share/applications/io.github.sparsedg.Studio.desktop \
           ./usr/share/metainfo/io.github.sparsedg.Studio.metainfo.xml \
           ./usr/share/icons/hicolor/scalable/apps/io.github.sparsedg.Studio.svg \
           ./usr/share/icons/hicolor/48x48/apps/io.github.sparsedg.Studio.png ./usr/share/sparsedg/example/frame_000.obj; do
    echo "$contents" | grep -q " $f\$" || { echo "not in the package: $f"; exit 1; }
  done
fi
echo "$info" | grep -E "Package|Version|Depends|Architecture"
echo ".deb: ok ($(basename "$deb"))"
