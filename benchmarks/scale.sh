#!/usr/bin/env bash
# Speed and memory at scale (not a test): random spheres of 100K and 1M vertices
# (SIZES="100000 1000000 10000000" for more), each configuration in its own
# process (build/benchmarks/scale_benchmark): ours with uniform area and with
# the defaults, on 1 and 2 threads, beside CGAL's tangential_relaxation and
# angle_and_area_smoothing (angle only) on the same sphere, uniform area with
# the seed's settings and the floor of an iteration (what none can do
# without: the bare area step, its projection, the Delaunay test); the vertex order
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
    for cfg in "area 3 1" "area 3 2" "defaults 3 1" "defaults 3 2" "cgal-relax 1 1" "cgal-angle 1 1" \
      "area-seed 3 1" "floor 3 1"; do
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
/usr/bin/python3 - "$out" "${SCALE_DOC:-}" <<'EOF'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
table = []
def get(n, what, threads, order):
    for r in rows:
        if r.get('vertices') == n and r.get('what') == what and r.get('threads') == threads and r.get('order') == order:
            return r
table.append("| vertices | order | area s/it (1 thread) | area s/it (2) | speed-up | CGAL relax s/it | area / relax | defaults: total s (setup), alpha | 2 threads: total s, alpha | peak MB | bytes/vertex |")
table.append("|---|---|---|---|---|---|---|---|---|---|---|")
for n in sorted({r['vertices'] for r in rows if 'what' in r}):
    for order in ("random", "hilbert"):
        a1, a2, d, d2, rx = (get(n, 'area', 1, order), get(n, 'area', 2, order), get(n, 'defaults', 1, order),
                             get(n, 'defaults', 2, order), get(n, 'cgal-relax', 1, order))
        if not (a1 and a2 and d and d2 and rx): continue
        table.append("| %d | %s | %.3f | %.3f | %.2f | %.3f | %.2f | %.1f (%.1f), %.1f | %.1f, %.1f | %.0f | %.0f |" % (
            n, order, a1['per_iteration'], a2['per_iteration'], a1['per_iteration'] / a2['per_iteration'],
            rx['per_iteration'], a1['per_iteration'] / rx['per_iteration'], d['seconds'], d['setup'], d['alpha_min'],
            d2['seconds'], d2['alpha_min'], d['peak_bytes'] / 2**20, d['bytes_per_vertex_beyond_mesh']))
# where a uniform-area iteration goes, beside its floor
floor = ["| vertices | order | area s/it | seed settings s/it | floor: bare step (2 sweeps) | with projection | Delaunay test | floor s/it | area / floor |",
         "|---|---|---|---|---|---|---|---|---|"]
for n in sorted({r['vertices'] for r in rows if 'what' in r}):
    for order in ("random", "hilbert"):
        a1, sd, fl = get(n, 'area', 1, order), get(n, 'area-seed', 1, order), get(n, 'floor', 1, order)
        if not (a1 and sd and fl): continue
        floor.append("| %d | %s | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.2f |" % (
            n, order, a1['per_iteration'], sd['per_iteration'], fl['sweeps_bare'], fl['sweeps_projected'],
            fl['delaunay_test'], fl['per_iteration'], a1['per_iteration'] / fl['per_iteration']))
table += ["", "Where a uniform-area iteration goes (one thread):", ""] + floor
print("\n" + "\n".join(table))
instructions = [r for r in rows if any(k.endswith('instructions_per_vertex_per_area_iteration') for k in r)]
if len(sys.argv) > 2 and sys.argv[2]:
    page = ["# Speed at scale", "",
            "Generated by `SCALE_DOC=doc/scale.md bash benchmarks/scale.sh` on this machine (2 cores; single runs,",
            "each configuration in its own process, so a row's ratios are more telling than its seconds). Random",
            "spheres (`build/benchmarks/scale_benchmark`), the vertex order random (as the points were drawn) or along",
            "a Hilbert curve. *area s/it*: uniform area with 3 outer iterations (two sweeps and Lawson's flips each),",
            "seconds per iteration, the set-up apart (the flips' corner table, built at the first flips, included);",
            "*CGAL relax*: one iteration of CGAL's `tangential_relaxation` on the same sphere; *defaults*: the whole",
            "call with the defaults but `number_of_iterations(3)` (its angle-based and worst-triangle phases follow),",
            "on one thread, its set-up and the result's smallest angle alpha (degrees); then the same call on two",
            "threads. Its sweeps move in colour order there, not in storage order, so that it is another run, whose",
            "worst-triangle stage may have more or less to do: compare the seconds with the angles. *peak MB* and",
            "*bytes/vertex*: the one-thread call's peak resident memory and that beyond the mesh, per vertex.", "",
            "The second table sets the uniform-area iteration beside the same call with the seed's settings",
            "(`do_project(false)`, `use_safety_constraints(false)`) and beside its floor: what no such iteration can",
            "do without, timed alone on flat arrays in the run's Morton order (`scale_benchmark N floor`): the",
            "seed's area step (eq. (1) normal, the minimiser of section 2.2, the move capped at 0.05 mean",
            "diameters) in two Gauss-Seidel sweeps, the same sweeps with each move projected onto the input as the",
            "defaults do, and the exact Delaunay test of every edge once; no categorisation, guard, flip, ring or",
            "figure. *floor s/it* is the projected sweeps and the test.", ""] + table + [""]
    for r in instructions:
        for k, v in r.items():
            if k.endswith('instructions_per_vertex_per_area_iteration'):
                page.append("%s per vertex per uniform-area iteration (%d-vertex %s sphere, one thread): %d." % (
                    "The library's instructions, from callgrind," if k.startswith('library') else
                    "Instructions, from `perf stat`,", r['vertices'], r['order'], v))
    with open(sys.argv[2], "w") as fh:
        fh.write("\n".join(page) + "\n")
EOF
