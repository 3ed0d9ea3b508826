#!/usr/bin/env bash
# The test suite built with AddressSanitizer and UndefinedBehaviorSanitizer
# (a separate build folder, build-asan/); any report fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/fetch-data.sh
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRENKA_SANITIZE=ON -DRENKA_BUILD_TESTS=ON > /dev/null
cmake --build build-asan -j"$(nproc)"
# CGAL switches the FPU rounding mode on purpose; ASan's leak checker stays on
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build-asan --output-on-failure -j"$(nproc)"
