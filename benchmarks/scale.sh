#!/usr/bin/env bash
# Speed and memory at scale (not a test): random spheres of 100K and 1M vertices
# (SIZES="100000 1000000 10000000" for more), each configuration in its own
# process (build/benchmarks/scale_benchmark): ours with uniform area and with
# the defaults, on 1 and 2 threads, beside CGAL's tangential_relaxation and
# angle_and_area_smoothing (angle only) on the same sphere; the vertex order
# random (as the sphere's points were drawn) and along a Hilbert curve. Prints
# one JSON line per run, then a table of seconds per iteration and the ratios
# that "speed at scale" asks for. With perf installed, instructions per vertex
# per area iteration too (a figure that machine noise does not move); where
# perf cannot count, the library's own from callgrind on a 20K sphere.
#   bash benchmarks/scale.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DRENKA_BUILD_BENCHMARKS=ON > /dev/null
cmake --build build --target scale_benchmark -j"$(nproc)" > /dev/null
bin=build/benchmarks/scale_benchmark
out=$(mktemp)
trap 'rm -f "$out"' EXIT
for n in ${SIZES:-100000 1000000}; do
  for order in random hilbert; do
    for cfg in "area 3 1" "area 3 2" "defaults 3 1" "cgal-relax 1 1" "cgal-angle 1 1"; do
      $bin "$n" $cfg "$order" | tee -a "$out"
    done
    if command -v perf > /dev/null && perf stat -x, -e instructions true 2>&1 | grep -q '^[0-9]'; then
      # instructions of 3 area iterations less those of 1, per vertex and iteration
      count() { perf stat -x, -e instructions "$bin" "$n" area "$1" 1 "$order" 2>&1 >/dev/null | awk -F, '/instructions/ {print $1}'; }
      i3=$(count 3); i1=$(count 1)
      echo "{\"vertices\": $n, \"order\": \"$order\", \"instructions_per_vertex_per_area_iteration\": $(( (i3 - i1) / (2 * n) ))}" | tee -a "$out"
    fi
  done
done
# where perf cannot count (a virtual machine), the same figure from callgrind,
# the library's instructions alone, on a sphere small enough for it
if ! { command -v perf > /dev/null && perf stat -x, -e instructions true 2>&1 | grep -q '^[0-9]'; } &&
  command -v valgrind > /dev/null; then
  n=${CALLGRIND_SIZE:-20000}
  count() {
    valgrind --tool=callgrind --callgrind-out-file=/dev/null --collect-atstart=no '--toggle-collect=*run_smoother*' \
      "$bin" "$n" area "$1" 1 hilbert 2>&1 >/dev/null | awk '/Collected/ {print $4}'
  }
  i3=$(count 3); i1=$(count 1)
  echo "{\"vertices\": $n, \"order\": \"hilbert\", \"library_instructions_per_vertex_per_area_iteration\": $(( (i3 - i1) / (2 * n) ))}" | tee -a "$out"
fi
/usr/bin/python3 - "$out" <<'EOF'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
def get(n, what, threads, order):
    for r in rows:
        if r.get('vertices') == n and r.get('what') == what and r.get('threads') == threads and r.get('order') == order:
            return r
print("\n| vertices | order | area s/it (1 thread) | area s/it (2) | speed-up | CGAL relax s/it | area / relax | defaults: total s (setup) | peak MB | bytes/vertex |")
print("|---|---|---|---|---|---|---|---|---|---|")
for n in sorted({r['vertices'] for r in rows if 'what' in r}):
    for order in ("random", "hilbert"):
        a1, a2, d, rx = get(n, 'area', 1, order), get(n, 'area', 2, order), get(n, 'defaults', 1, order), get(n, 'cgal-relax', 1, order)
        if not (a1 and a2 and d and rx): continue
        print("| %d | %s | %.3f | %.3f | %.2f | %.3f | %.2f | %.1f (%.1f) | %.0f | %.0f |" % (
            n, order, a1['per_iteration'], a2['per_iteration'], a1['per_iteration'] / a2['per_iteration'],
            rx['per_iteration'], a1['per_iteration'] / rx['per_iteration'], d['seconds'], d['setup'],
            d['peak_bytes'] / 2**20, d['bytes_per_vertex_beyond_mesh']))
EOF
