#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, with ASan and UBSan) and fuzzes, for
# SECONDS each (default 60 in all: a sixth for each target):
#   read-off, read-obj, read-ply, read-stl, read-ts: one reader of
#     src/mesh_readers.h and the soup check, from bytes;
#   smooth: the OFF reader, the check, then smoothing (test/fuzz/fuzz_smooth.cpp).
# Each starts from the files of test/data of its format and keeps its corpus
# in build-fuzz/corpus-TARGET. Findings land in build-fuzz/findings/ and fail the run.
#   bash scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
total=${1:-60}
shift || true
targets=${*:-read-off read-obj read-ply read-stl read-ts smooth}
n=$(echo $targets | wc -w)
seconds=$(( total / n > 5 ? total / n : 5 ))
command -v clang++ > /dev/null || { echo "fuzz: clang++ missing (apt-get install clang libclang-rt-dev)" >&2; exit 1; }
mkdir -p build-fuzz/findings
flags="-std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined"
stale() { [ ! -x "$1" ] || [ -n "$(find include src test/fuzz -newer "$1" \( -name '*.h' -o -name '*.cpp' \) | head -1)" ]; }
rm -f build-fuzz/findings/*
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
for t in $targets; do
  bin=build-fuzz/fuzz-$t
  case $t in
    smooth) ext=off
      stale "$bin" && clang++ $flags -DCGAL_DISABLE_ROUNDING_MATH_CHECK -Iinclude test/fuzz/fuzz_smooth.cpp -lgmp -lmpfr -o "$bin" ;;
    read-*) ext=${t#read-}
      stale "$bin" && clang++ $flags -DRENKA_FUZZ_FORMAT="\"$ext\"" test/fuzz/fuzz_read.cpp -o "$bin" ;;
    *) echo "fuzz: unknown target $t" >&2; exit 1 ;;
  esac
  corpus=build-fuzz/corpus-$t
  mkdir -p "$corpus"
  find test/data -name "*.$ext" -exec cp {} "$corpus/" \;
  echo "fuzz: $t for $seconds s"
  "$bin" "$corpus" -max_total_time="$seconds" -max_len=8192 -rss_limit_mb=2048 -timeout=20 \
    -artifact_prefix=build-fuzz/findings/$t- -print_final_stats=1 2>&1 | grep -E "stat::number_of_executed_units|Done|ERROR|SUMMARY" | head -5 || true
done
if [ -n "$(ls -A build-fuzz/findings)" ]; then
  echo "fuzz: findings in build-fuzz/findings/" >&2
  ls build-fuzz/findings >&2
  exit 1
fi
echo "fuzz: $targets, $seconds s each, no finding"
