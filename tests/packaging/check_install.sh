#!/usr/bin/env bash
# cmake --install into a scratch prefix, then build and run a find_package(SparseDG) consumer.
set -euo pipefail
build="$1"; source="$2"
scratch="$(mktemp -d)"; trap 'rm -rf "$scratch"' EXIT
cmake --install "$build" --prefix "$scratch/prefix" > "$scratch/install.log"
for f in bin/sparsedg include/sparsedg/decompose/decomposition.h lib/cmake/SparseDG/SparseDGConfig.cmake; do
  [ -e "$scratch/prefix/$f" ] || { echo "missing after install: $f"; exit 1; }
done
cmake -S "$source/tests/packaging/consumer" -B "$scratch/consumer" -DCMAKE_PREFIX_PATH="$scratch/prefix" \
      -DCMAKE_BUILD_TYPE=Release > "$scratch/configure.log"
cmake --build "$scratch/consumer" -j2 > "$scratch/build.log" || { cat "$scratch/build.log"; exit 1; }
"$scratch/consumer/consumer"
"$scratch/prefix/bin/sparsedg" --help > /dev/null
if [ -e "$build/python/sparsedg/__init__.py" ]; then  # the Python module was built: it imports from the prefix
  python="$(sed -n 's/^SPARSEDG_PYTHON_EXECUTABLE:INTERNAL=//p' "$build/CMakeCache.txt")"
  PYTHONPATH="$scratch/prefix/lib/python3/dist-packages" "${python:-python3}" -c \
    "import sparsedg, sys; assert sparsedg.__file__.startswith(sys.argv[1]), sparsedg.__file__" "$scratch/prefix"
fi
echo "install + find_package consumer: ok"
