#!/usr/bin/env bash
# Builds the frame-parser fuzzer with clang (libFuzzer + ASan + UBSan) into a temporary folder and
# runs it on a copy of the seed corpus, so the checked-in corpus never changes.
# Usage: tests/fuzz/run_fuzz.sh [seconds=600]   (FUZZ_OUT overrides the work folder)
set -euo pipefail

seconds="${1:-600}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out="${FUZZ_OUT:-/tmp/sparsedg-fuzz}"
mkdir -p "$out"

# The parser's sources, as the library lists them (its private layout stays in lib/).
sources=()
while read -r line; do
  case "$line" in ''|'#'*) continue ;; esac
  sources+=("$root/lib/$line")
done < "$root/lib/frame_parser_sources.txt"

# Each source on its own, so that ccache (when there is one) can reuse the objects.
flags=(-std=c++17 -g -O1 -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
       -I"$root/lib/include" -I/usr/include/eigen3)
launcher="$(command -v ccache || true)"
objects=()
for src in "$root/tests/fuzz/fuzz_frame_parser.cpp" "${sources[@]}"; do
  obj="$out/$(basename "$src" .cpp).o"
  $launcher clang++ "${flags[@]}" -c "$src" -o "$obj"
  objects+=("$obj")
done
clang++ -fsanitize=fuzzer,address,undefined "${objects[@]}" -o "$out/fuzz_frame_parser"

rm -rf "$out/corpus"
cp -r "$root/tests/fuzz/corpus" "$out/corpus"

# Crashing inputs are written to $out/crash-*; reproduce with: $out/fuzz_frame_parser <file>
cd "$out"
exec "$out/fuzz_frame_parser" -max_total_time="$seconds" -max_len=8192 -timeout=10 -rss_limit_mb=2048 \
  -dict="$root/tests/fuzz/frame_parser.dict" -print_final_stats=1 -artifact_prefix="$out/" "$out/corpus"
