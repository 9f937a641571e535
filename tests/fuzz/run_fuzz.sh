#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/CMakeLists.txt: clang, the core with ASan + UBSan) in
# $FUZZ_OUT/build, runs each on a copy of its seed corpus (tests/fuzz/corpus/<target>, so the
# checked-in corpora never change) for its share of SECONDS, then replays the damaged scenes of
# damage_scenes.py (truncated, bytes flipped, counts overwritten) through the scene-import target.
# A crash, leak, timeout, out-of-memory or sanitizer report fails the run.
#
# Usage: tests/fuzz/run_fuzz.sh [seconds=600] [target ...]
#   targets: frame_parser scene_import result_file handles_file session_file (default: all built;
#   session_file needs Qt 6). FUZZ_OUT overrides the work folder (default /tmp/sparsedg-fuzz).
# Reproduce a crash: $FUZZ_OUT/build/tests/fuzz/fuzz_<target> $FUZZ_OUT/<target>-crash-...
set -euo pipefail

seconds="${1:-600}"
shift || true
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out="${FUZZ_OUT:-/tmp/sparsedg-fuzz}"
jobs="${SPARSEDG_JOBS:-2}"
mkdir -p "$out"

export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"
# The checkout's path mapped to "." so that ccache hits from a clone elsewhere (setup.sh says why).
debug="-O1 -g1 -fdebug-prefix-map=$root=."
cmake -S "$root" -B "$out/build" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$debug" -DCMAKE_C_FLAGS_RELWITHDEBINFO="$debug" \
  -DSPARSEDG_FUZZ=ON >"$out/configure.log"
cmake --build "$out/build" -j"$jobs" >"$out/build.log"
bin="$out/build/tests/fuzz"
# Leaks inside Assimp, zlib and HDF5 (not ours: lsan.supp says which) are not reported.
export LSAN_OPTIONS="suppressions=$root/tests/fuzz/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"

# Each target's share of the time (percent), its largest input and dictionary.
declare -A share=([frame_parser]=25 [scene_import]=35 [result_file]=20 [handles_file]=10 [session_file]=10)
declare -A max_len=([frame_parser]=8192 [scene_import]=131072 [result_file]=65536 [handles_file]=4096 [session_file]=8192)
declare -A dict=([frame_parser]="$root/tests/fuzz/frame_parser.dict" [session_file]="$root/tests/fuzz/session_file.dict")

targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for t in frame_parser scene_import result_file handles_file session_file; do
    if [ -x "$bin/fuzz_$t" ]; then targets+=("$t"); else echo "fuzz: no fuzz_$t (not built: see $out/configure.log)"; fi
  done
fi

status=0
for t in "${targets[@]}"; do
  time_share=$(( seconds * ${share[$t]} / 100 ))
  [ "$time_share" -lt 1 ] && time_share=1
  rm -rf "$out/corpus-$t"
  cp -r "$root/tests/fuzz/corpus/$t" "$out/corpus-$t"
  # Collada seeds are for the damaged-scene replay only (fuzz_scene_import.cpp says why).
  [ "$t" = scene_import ] && rm -f "$out/corpus-$t"/*-dae.seed
  options=(-max_total_time="$time_share" -max_len="${max_len[$t]}" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
           -artifact_prefix="$out/$t-")
  [ -n "${dict[$t]:-}" ] && options+=(-dict="${dict[$t]}")
  echo "fuzz: $t for $time_share s"
  # libFuzzer's own log (one line per new coverage) goes to a file; its summary is printed.
  if (cd "$out" && "$bin/fuzz_$t" "${options[@]}" "$out/corpus-$t" >"$out/$t.log" 2>&1); then
    grep -E "^stat::number_of_executed_units|^Done " "$out/$t.log" | sed "s/^/fuzz: $t: /"
  else
    echo "fuzz: $t FAILED (log: $out/$t.log)"; tail -40 "$out/$t.log"; status=1
  fi
done

# The damaged scenes, each run once (under ASan + UBSan, as above).
if [ -x "$bin/fuzz_scene_import" ]; then
  rm -rf "$out/damaged-scenes"
  count=$(python3 "$root/tests/fuzz/damage_scenes.py" "$root/tests/fuzz/corpus/scene_import" "$out/damaged-scenes")
  if (cd "$out" && SPARSEDG_FUZZ_COLLADA=1 "$bin/fuzz_scene_import" -timeout=20 -rss_limit_mb=2048 -artifact_prefix="$out/damaged-" \
        "$out"/damaged-scenes/* >"$out/damaged-scenes.log" 2>&1) &&
     ! grep -qE "runtime error|ERROR: AddressSanitizer|ERROR: LeakSanitizer|ERROR: libFuzzer" "$out/damaged-scenes.log"; then
    echo "fuzz: damaged scenes: $count inputs, no sanitizer report"
  else
    echo "fuzz: damaged scenes FAILED (log: $out/damaged-scenes.log)"; tail -40 "$out/damaged-scenes.log"; status=1
  fi
fi
exit $status
