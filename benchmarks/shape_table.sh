#!/usr/bin/env bash
# Shape and angles of renka-smooth on CAD parts, coarse polyhedra and scans of
# libcgal-demo (scripts/fetch-data.sh): smallest angle in and out, fraction of
# triangles under 30 degrees in and out, h (symmetric Hausdorff, % of the
# diagonal), the feature distance (sharp edges at 60 degrees of the output to
# those of the input and back, % of the diagonal), sharp edges in and out, and
# the corners and creases of the run, and the input's feature wedge (the
# smallest angle a face makes between two of its sharp edges: a run that holds
# the features keeps about that angle there).
#   benchmarks/shape_table.sh [build/renka-smooth] [renka-smooth options...]
#   MESHES="fandisk anchor" benchmarks/shape_table.sh
set -u
here=$(cd "$(dirname "$0")" && pwd)
tool=${1:-build/renka-smooth}
shift || true
d=${RENKA_DATA_DIR:-$HOME/.cache/renka/meshes}; t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
printf "%-18s %6s %6s %5s %5s %6s %7s %5s %5s %4s %5s %6s\n" mesh a_in a_out f30in f30out h% feat% Ein Eout cor cre wedge
for m in ${MESHES:-tetrahedron octahedron cube icosahedron cube-meshed fandisk anchor mech-holes-shark joint couplingdown rotor part elephant cow bones femur hand camel}; do
  [ -f $d/$m.off ] || continue
  if timeout 120 "$tool" "$d/$m.off" "$t/o.off" --quiet --report "$t/r.json" "$@" 2>"$t/err"; then
    printf "%-18s " "$m"; /usr/bin/python3 "$here/shape_measure.py" "$d/$m.off" "$t/o.off" "$t/r.json"
  else printf "%-18s failed: %s\n" "$m" "$(head -c 100 "$t/err")"; fi
done
