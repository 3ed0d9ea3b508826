#!/usr/bin/env bash
# Builds the libFuzzer target (clang, with ASan and UBSan) and fuzzes reading
# plus smoothing for SECONDS (default 60), starting from the test meshes.
# Findings land in build-fuzz/findings/ and fail the run.
#   bash scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
command -v clang++ > /dev/null || { echo "fuzz: clang++ missing (apt-get install clang libclang-rt-dev)" >&2; exit 1; }
mkdir -p build-fuzz/corpus build-fuzz/findings
bin=build-fuzz/fuzz_smooth
if [ ! -x "$bin" ] || [ -n "$(find include src test/fuzz -newer "$bin" -name '*.h' -o -newer "$bin" -name '*.cpp' | head -1)" ]; then
  clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
    -DCGAL_DISABLE_ROUNDING_MATH_CHECK -Iinclude test/fuzz/fuzz_smooth.cpp -lgmp -lmpfr -o "$bin"
fi
cp test/data/*.off test/data/bad/*.off test/data/accepted/*.off build-fuzz/corpus/ 2>/dev/null || true
rm -f build-fuzz/findings/*
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
"$bin" build-fuzz/corpus -max_total_time="$seconds" -max_len=8192 -rss_limit_mb=4096 -timeout=20 \
  -artifact_prefix=build-fuzz/findings/ -print_final_stats=1 2>&1 | tail -25
if [ -n "$(ls -A build-fuzz/findings)" ]; then
  echo "fuzz: findings in build-fuzz/findings/" >&2
  exit 1
fi
echo "fuzz: $seconds s, no finding"
