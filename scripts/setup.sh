#!/usr/bin/env bash
# One command on a fresh machine: install what is missing, build, and smooth
# a default example (CGAL's fandisk.off), printing the quality before and after.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/fetch-data.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
data=${RENKA_DATA_DIR:-$HOME/.cache/renka/meshes}
mkdir -p results
./build/renka-smooth "$data/fandisk.off" results/fandisk-smoothed.off --report results/fandisk-report.json
echo "setup: smoothed mesh in results/fandisk-smoothed.off, report in results/fandisk-report.json"
