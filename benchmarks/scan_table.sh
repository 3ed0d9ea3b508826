#!/usr/bin/env bash
# Smallest angle and Hausdorff distance of renka-smooth's defaults against the
# seed's exact settings on CGAL's test meshes (libcgal-demo).
#   benchmarks/scan_table.sh [build/renka-smooth] [mesh names...]
set -euo pipefail
tool=${1:-build/renka-smooth}
shift || true
data=${RENKA_DATA_DIR:-$HOME/.cache/renka/meshes}
meshes=${*:-cow elephant anchor bones femur fandisk dino elk hand head mech-holes-shark}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
printf "| mesh | vertices | input alpha | seed settings alpha / h%% | defaults alpha / h%% |\n|---|---|---|---|---|\n"
for m in $meshes; do
  "$tool" "$data/$m.off" "$out/seed.off" --seed-settings --quiet --report "$out/seed.json"
  "$tool" "$data/$m.off" "$out/ours.off" --quiet --report "$out/ours.json"
  python3 - "$m" "$data/$m.off" "$out/seed.json" "$out/ours.json" <<'PY'
import json, sys
name, path, seed, ours = sys.argv[1:5]
nv = open(path).read().split()[1]
s, o = json.load(open(seed)), json.load(open(ours))
print(f"| {name} | {nv} | {o['input']['alpha_min']:.1f} | {s['output']['alpha_min']:.1f} / {s['output']['hausdorff_percent']:.2f} "
      f"| {o['output']['alpha_min']:.1f} / {o['output']['hausdorff_percent']:.2f} |")
PY
done
