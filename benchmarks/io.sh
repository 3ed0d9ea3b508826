#!/usr/bin/env bash
# Reading and writing speed of renka-smooth (not a test): a random sphere of
# VERTICES (default 1000000) in ASCII OFF, ASCII PLY and binary PLY, each run
# `renka-smooth IN OUT --iterations 0 --report R` RUNS times (default 3) with
# OUT in IN's format. Prints the medians of the report's tool_seconds: read
# (the file read, checked and built into a mesh) with the input's MB per
# second, and write.
#   bash benchmarks/io.sh [VERTICES] [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-1000000}
runs=${2:-3}
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DRENKA_BUILD_BENCHMARKS=ON > /dev/null
cmake --build build --target scale_benchmark renka-smooth -j"$(nproc)" > /dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
build/benchmarks/scale_benchmark "$n" write "$work/sphere.off" > /dev/null
build/renka-smooth "$work/sphere.off" "$work/sphere.ply" --iterations 0 --quiet
python3 - "$work/sphere.off" "$work/sphere-ascii.ply" <<'PY'
import sys
lines = open(sys.argv[1]).read().split("\n")
nv, nf = map(int, lines[1].split()[:2])
body = [l for l in lines[2:] if l.strip()]
with open(sys.argv[2], "w") as out:
    out.write("ply\nformat ascii 1.0\nelement vertex %d\nproperty double x\nproperty double y\nproperty double z\n"
              "element face %d\nproperty list uchar int vertex_indices\nend_header\n" % (nv, nf))
    out.write("\n".join(body[:nv]) + "\n")
    out.write("\n".join(" ".join(l.split()) for l in body[nv:nv + nf]) + "\n")
PY
printf "%-16s %10s %10s %8s %10s\n" format "MB" "read s" "MB/s" "write s"
for f in sphere.off sphere-ascii.ply sphere.ply; do
  in="$work/$f"
  for r in $(seq "$runs"); do
    build/renka-smooth "$in" "$work/out.${f##*.}" --iterations 0 --quiet --report "$work/r$r.json"
  done
  python3 - "$in" "$work" "$runs" <<'PY'
import json, os, statistics, sys
path, work, runs = sys.argv[1], sys.argv[2], int(sys.argv[3])
t = [json.load(open(os.path.join(work, "r%d.json" % r)))["tool_seconds"] for r in range(1, runs + 1)]
mb = os.path.getsize(path) / 1e6
read = statistics.median(x["read"] for x in t)
write = statistics.median(x["write"] for x in t)
print("%-16s %10.1f %10.3f %8.1f %10.3f" % (os.path.basename(path), mb, read, mb / read, write))
PY
done
