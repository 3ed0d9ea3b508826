#!/usr/bin/env bash
# End-to-end checks of renka-smooth: exit codes, messages, no partial output,
# the report's fields. Usage: cli_test.sh path/to/renka-smooth path/to/test/data
set -u
tool=$1
data=$2
render=${3:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
check() {  # name, condition (as a command)
  if eval "$2"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAILED: $1"; fi
}

# an empty INPUT name is a usage error, named as such
"$tool" "" "$work/e.off" 2> "$work/err"
check "empty INPUT exits 1" "[ $? -eq 1 ] && [ ! -e '$work/e.off' ] && grep -q 'INPUT is an empty name' '$work/err'"
# a good run writes the output and a complete report
"$tool" "$data/sphere162.off" "$work/out.off" --report "$work/r.json" --quiet
check "good run exits 0" "[ $? -eq 0 ]"
check "output written" "[ -s '$work/out.off' ]"
for field in q_min alpha_min gamma_max sigma hausdorff_percent iterations converged flips corners creases \
             total smoothing density history max_displacement; do
  check "report has $field" "grep -q '\"$field\"' '$work/r.json'"
done
check "no temporary file left" "[ -z \"\$(ls -A '$work' | grep '^\.renka-')\" ]"
python3 - "$work/r.json" <<'PY' && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAILED: report figures"; }
import json, sys
r = json.load(open(sys.argv[1]))
assert r["output"]["alpha_min"] >= r["input"]["alpha_min"], r
assert len(r["history"]) == r["iterations"] > 0
# the same distance in percent of the input's diagonal: near the seed's h when the box is kept
h, hi = r["output"]["hausdorff_percent"], r["output"]["hausdorff_input_percent"]
assert 0 < h and abs(hi - h) <= 0.02 * h, r["output"]
PY

# --help prints the library's documented defaults (include/Renka/smooth_mesh.h)
"$tool" --help > "$work/help.txt"
python3 - "$work/help.txt" "$data/../../include/Renka/smooth_mesh.h" <<'PY' && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAILED: --help defaults"; }
import re, sys
help_text, header = open(sys.argv[1]).read(), open(sys.argv[2]).read()
doc = dict(re.findall(r"\\cgalParamNBegin\{(\w+)\}(?:(?!\\cgalParamNEnd)[\s\S])*?\\cgalParamDefault\{`([^`]*)`", header))
angle = re.search(r"cgalParamDefault\{`(\d+)` after hybrid, `(\d+)` after a density method", header)
want = {"--iterations": doc["number_of_iterations"], "--sweeps": doc["sweeps_per_iteration"],
        "--max-step": doc["max_step"], "--tolerance": doc["convergence_tolerance"],
        "--threads": doc["number_of_threads"], "--epsilon": doc["feature_epsilon"] + ", " + doc["feature_eta"],
        "--stall": doc["stall_iterations"]}
for flag, value in want.items():
    line = next(l for l in help_text.splitlines() if l.strip().startswith(flag))
    assert "(default " + value in line, (flag, value, line)
assert "of hybrid (default %s)" % angle.group(1) in help_text, help_text
assert "(default %s;" % angle.group(2) in help_text, help_text
PY

# the seed's "Var. density" is one run: density iterations, then the angle-based ones
"$tool" "$data/sphere162.off" "$work/vd.off" --method curvature --iterations 4 --angle-iterations 3 --report "$work/vd.json" --quiet
check "var. density run exits 0" "[ $? -eq 0 ]"
python3 - "$work/vd.json" <<'PY' && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAILED: var. density report"; }
import json, sys
r = json.load(open(sys.argv[1]))
assert 4 < r["iterations"] <= 7 and len(r["history"]) == r["iterations"], r["iterations"]
assert 0 <= r["returned_iteration"] <= r["iterations"], r
PY

# --iterations 0 runs nothing, whatever the later phases' counts, and says so
"$tool" "$data/sphere162.off" "$work/zero.off" --iterations 0 --report "$work/zero.json" 2> "$work/zero.txt"
check "--iterations 0 exits 0" "[ $? -eq 0 ]"
check "--iterations 0 says so" "grep -q 'no iterations asked for' '$work/zero.txt'"
python3 - "$work/zero.json" <<'PY' && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAILED: --iterations 0 report"; }
import json, sys
r = json.load(open(sys.argv[1]))
assert r["iterations"] == 0 and r["flips"] == 0 and r["returned_iteration"] == 0, r
assert r["output"]["alpha_min"] == r["input"]["alpha_min"], r
PY
# the report says why each phase ended
"$tool" "$data/sphere162.off" "$work/st.off" --report "$work/st.json" --quiet
python3 - "$work/st.json" <<'PY' && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAILED: stop reason"; }
import json, re, sys
r = json.load(open(sys.argv[1]))
parts = r["stop_reason"].split("; ")
assert parts[0].startswith("uniform area ") and len(parts) == 3, r["stop_reason"]
assert sum(int(re.search(r" (\d+) of ", p).group(1)) for p in parts) == r["iterations"], r
assert all(re.search(r"\((bound|converged|stalled)\)$", p) for p in parts), r["stop_reason"]
PY

# feature edges from a file: a pair per line; a bad file is bad input, nothing written
face=$(awk 'NR > 2 && NF == 4 && $1 == 3 {print $2, $3; exit}' "$data/sphere162.off")
printf '# an edge of the first face\n%s\n\n' "$face" > "$work/feat.txt"
"$tool" "$data/sphere162.off" "$work/feat.off" --features "$work/feat.txt" --quiet
check "--features FILE accepted" "[ $? -eq 0 ] && [ -s '$work/feat.off' ]"
for bad in "0 99999" "0 0" "1 two" "1 2 3"; do
  echo "$bad" > "$work/badfeat.txt"
  "$tool" "$data/sphere162.off" "$work/badfeat.off" --features "$work/badfeat.txt" --quiet 2> "$work/badfeat.err"
  check "--features '$bad' is bad input" "[ $? -eq 2 ] && [ ! -e '$work/badfeat.off' ] && grep -q 'line 1' '$work/badfeat.err'"
done
"$tool" "$data/sphere162.off" "$work/nf.off" --features "$work/missing.txt" --quiet 2> /dev/null
check "missing features file is bad input" "[ $? -eq 2 ] && [ ! -e '$work/nf.off' ]"
"$tool" "$data/sphere162.off" "$work/sa.off" --sharp-angle 200 --quiet 2> /dev/null
check "--sharp-angle out of range is a usage error" "[ $? -eq 1 ]"
for flags in "--sharp-angle 30" "--structure-tensor" "--no-project"; do
  "$tool" "$data/sphere162.off" "$work/fl.off" $flags --quiet
  check "$flags runs" "[ $? -eq 0 ] && [ -s '$work/fl.off' ]"
done

# every output format the tool claims
for ext in obj ply stl; do
  "$tool" "$data/sphere162.off" "$work/out.$ext" --quiet --iterations 2
  check "writes .$ext" "[ $? -eq 0 ] && [ -s '$work/out.$ext' ]"
done

# an isolated vertex is kept, unmoved
"$tool" "$data/isolated_vertex.off" "$work/iso.off" --quiet
check "isolated vertex accepted" "[ $? -eq 0 ] && grep -q '^5 5 5' '$work/iso.off' && [ \"\$(sed -n 2p '$work/iso.off' | cut -d' ' -f1)\" = 163 ]"

# multicolour sweeps: the same result on 2 and 4 threads
"$tool" "$data/sphere162.off" "$work/t2.off" --threads 2 --quiet && "$tool" "$data/sphere162.off" "$work/t4.off" --threads 4 --quiet
check "threads 2 and 4 agree" "cmp -s '$work/t2.off' '$work/t4.off'"

# densities: both methods, the Var. density combination, PLY properties
for m in curvature feature-size; do
  "$tool" "$data/sphere162.off" "$work/d.ply" --method $m --angle-iterations 2 --write-density --quiet --report "$work/d.json"
  check "--method $m runs" "[ $? -eq 0 ] && grep -q 'property double density' '$work/d.ply' && grep -q 'property uchar category' '$work/d.ply'"
done
# a density beyond the doubles (feature size 1e-300) is written as the largest double, never inf
"$tool" "$data/accepted/tiny_coordinates.off" "$work/tiny.ply" --method feature-size --write-density --quiet
check "--write-density writes finite densities" "[ $? -eq 0 ] && ! grep -qi 'inf\\|nan' '$work/tiny.ply'"
# two thin strips along skew lines (9600 vertices), whose feature-size
# triangulation grows with the square: refused as the input's fault, also
# with --iterations 0, where only the result's figures compute the densities
awk 'BEGIN { n = 2400; print "OFF"; print 4 * n, 4 * (n - 1), 0
  for (i = 0; i < n; ++i) { t = i / (n - 1); print t, 0, 0; print t, 0.001, 0 }
  for (i = 0; i < n; ++i) { t = i / (n - 1); print 0, t, 1; print 0, t, 1.001 }
  for (s = 0; s < 2; ++s) for (i = 0; i < n - 1; ++i) { a = 2 * n * s + 2 * i
    print 3, a, a + 2, a + 3; print 3, a, a + 3, a + 1 } }' > "$work/skew.off"
for its in 0 1; do
  rm -f "$work/skew_out.off"
  "$tool" "$work/skew.off" "$work/skew_out.off" --method feature-size --iterations $its 2> "$work/err"
  check "skew lines with feature-size, --iterations $its, exit 2 naming the input" \
    "[ $? -eq 2 ] && [ ! -e '$work/skew_out.off' ] && grep -q 'skew.off: ' '$work/err' && grep -q 'curvature density' '$work/err'"
done
"$tool" "$data/sphere162.off" "$work/d.off" --method curvature --density-bounds 0.5 2 --quiet
check "--density-bounds accepted" "[ $? -eq 0 ]"
"$tool" "$data/sphere162.off" "$work/d2.off" --method curvature --density-bounds 2 1 2>/dev/null
check "bad --density-bounds exits 1" "[ $? -eq 1 ] && [ ! -e '$work/d2.off' ]"
"$tool" "$data/sphere162.off" "$work/d2.off" --method curvature --density-bounds inf inf 2> "$work/err"
check "an infinite --density-bounds MIN exits 1" "[ $? -eq 1 ] && [ ! -e '$work/d2.off' ]"
# options that would be read over, or the last of two win, without a word
"$tool" "$data/sphere162.off" "$work/d2.off" --density-bounds 1 1 2> "$work/err"
check "--density-bounds without a density method exits 1" "[ $? -eq 1 ] && [ ! -e '$work/d2.off' ] && grep -q 'not of hybrid' '$work/err'"
"$tool" "$data/sphere162.off" "$work/d2.off" --structure-tensor --sharp-angle 30 2> "$work/err"
check "--structure-tensor with --sharp-angle exits 1" "[ $? -eq 1 ] && [ ! -e '$work/d2.off' ] && grep -q 'give one' '$work/err'"
"$tool" "$data/sphere162.off" "$work/d2.off" --features "$work/no-such-features.txt" 2> "$work/err"
check "a missing --features file: the reason named" "[ $? -eq 2 ] && grep -q 'No such file' '$work/err'"
"$tool" "$data/sphere162.off" "$work/d3.off" --write-density 2>/dev/null
check "--write-density without .ply exits 1" "[ $? -eq 1 ] && [ ! -e '$work/d3.off' ]"

# a file name that is not UTF-8: the report holds it (invalid bytes as U+FFFD)
cp "$data/sphere162.off" "$work/"$'t\xe9.off'
"$tool" "$work/"$'t\xe9.off' "$work/"$'o\xff.off' --iterations 2 --quiet --report "$work/latin.json"
check "a non-UTF-8 file name with --report exits 0" "[ $? -eq 0 ] && python3 -c 'import json,sys; r = json.load(open(sys.argv[1])); assert \"\\ufffd\" in r[\"input_file\"]' '$work/latin.json'"
"$tool" "$data/sphere162.off" "$work/e.off" --report '' 2>/dev/null
check "--report '' exits 1" "[ $? -eq 1 ] && [ ! -e '$work/e.off' ]"
# after --, names that start with '-' (and hold '=') are INPUT and OUTPUT
cp "$data/sphere162.off" "$work/-in.off"
(tool_path=$(realpath "$tool") && cd "$work" && "$tool_path" --quiet --iterations 2 -- -in.off --out=x.off)
check "-- ends the options" "[ $? -eq 0 ] && [ -s '$work/--out=x.off' ]"
# a closed standard error after OUTPUT is in place does not fail the run
rm -f "$work/p.off"
"$tool" "$data/sphere162.off" "$work/p.off" --iterations 2 2>&1 >/dev/null | true
rc=${PIPESTATUS[0]}
check "a closed standard error after the output is written exits 0" "[ $rc -eq 0 ] && [ -s '$work/p.off' ]"
# STL lists triangles only: a vertex on no face is left out, and the summary says so
"$tool" "$data/isolated_vertex.off" "$work/iso.stl" --iterations 1 2> "$work/err"
check "STL without the isolated vertex says so" "[ $? -eq 0 ] && grep -q 'no vertex without a face: 1 of' '$work/err'"
# STL joins vertices that share a point: refused where that makes no valid mesh
printf 'OFF\n6 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 3 4 5\n' > "$work/twin.off"
"$tool" "$work/twin.off" "$work/twin.stl" --iterations 0 2> "$work/err"
check "STL of a triangle on its double exits 3" "[ $? -eq 3 ] && [ ! -e '$work/twin.stl' ] && grep -q 'no valid mesh' '$work/err'"

# a target the run could not put in place is refused before the run, and no
# other file is replaced: a name longer than the folder takes, a write-protected
# file (checked as another user where this runs as root, whom no mode stops)
echo precious > "$work/kept.off"
"$tool" "$data/sphere162.off" "$work/kept.off" --report "$work/$(printf 'r%.0s' $(seq 300)).json" 2> "$work/err"
check "an over-long report name exits 3, OUTPUT untouched" "[ $? -eq 3 ] && grep -qx precious '$work/kept.off' && grep -q 'longer than' '$work/err'"
if [ "$(id -u)" -eq 0 ] && command -v setpriv > /dev/null; then
  shared=$(mktemp -d) && chmod 777 "$shared" && cp "$data/sphere162.off" "$shared/in.off" && chmod 644 "$shared/in.off"
  echo precious > "$shared/locked.off" && chmod 444 "$shared/locked.off"
  setpriv --reuid=65534 --regid=65534 --clear-groups "$tool" "$shared/in.off" "$shared/locked.off" --quiet 2> "$work/err"
  check "a write-protected OUTPUT exits 3 and is kept" "[ $? -eq 3 ] && grep -qx precious '$shared/locked.off' && grep -q 'write-protected' '$work/err'"
  rm -rf "$shared"
else
  echo precious > "$work/locked.off" && chmod 444 "$work/locked.off"
  "$tool" "$data/sphere162.off" "$work/locked.off" --quiet 2> "$work/err"
  check "a write-protected OUTPUT exits 3 and is kept" "[ $? -eq 3 ] && grep -qx precious '$work/locked.off'"
fi
"$tool" "$data/sphere162.off" "$work/f.off" --features '' 2> /dev/null
check "an empty --features exits 1" "[ $? -eq 1 ] && [ ! -e '$work/f.off' ]"
# before the run too: an OUTPUT that is a folder, a report whose extension
# leaves no room for the temporary's name
mkdir "$work/folder.off"
"$tool" "$data/sphere162.off" "$work/folder.off" --quiet 2> "$work/err"
check "an OUTPUT that is a folder exits 3 before the run" "[ $? -eq 3 ] && grep -q 'is a folder' '$work/err' && [ -d '$work/folder.off' ]"
"$tool" "$data/sphere162.off" "$work/kept.off" --report "$work/r.$(printf 'j%.0s' $(seq 245))" 2> "$work/err"
check "a report extension too long for the temporary exits 3, OUTPUT untouched" "[ $? -eq 3 ] && grep -qx precious '$work/kept.off' && grep -q 'extension is too long' '$work/err'"
# a closed standard output, a file size limit: exit 3 with the reason, not a signal
(sleep 1; "$tool" "$data/sphere162.off" "$work/sp.off" --report - 2> "$work/err") | true
check "--report - to a closed pipe exits 3, nothing written" "[ \${PIPESTATUS[0]} -eq 3 ] && [ ! -e '$work/sp.off' ] && grep -q 'standard output' '$work/err'"
(sleep 1; "$tool" --help 2> "$work/err") | true
check "--help to a closed pipe exits 3" "[ \${PIPESTATUS[0]} -eq 3 ]"
(ulimit -f 4; "$tool" "$data/sphere162.off" "$work/limited.off" --quiet 2> "$work/err")
check "an OUTPUT past ulimit -f exits 3, nothing left" "[ $? -eq 3 ] && [ ! -e '$work/limited.off' ] && grep -q 'too large' '$work/err' && [ -z \"\$(ls -A '$work' | grep '^\.renka-')\" ]"
if [ -w /dev/full ]; then
  "$tool" --help > /dev/full 2> /dev/null
  check "--help to a full disk exits 3" "[ $? -eq 3 ]"
fi
# no step, however large, takes a vertex beyond the doubles: a sphere near 1e300
# with the seed's settings (no safety, no projection) and no step cap
awk 'NR > 2 && NF == 3 { printf "%.17g %.17g %.17g\n", $1 * 1e300, $2 * 1e300, $3 * 1e300; next } { print }' \
  "$data/sphere162.off" > "$work/far.off"
"$tool" "$work/far.off" "$work/far_out.off" --seed-settings --method sodt --max-step 1e308 --iterations 5 --quiet
check "a step cap of 1e308 near 1e300 exits 0 with finite coordinates" "[ $? -eq 0 ] && ! grep -qiE 'inf|nan' '$work/far_out.off'"

# files made to defeat a reader's hash table or header check read in linear
# time (a bound of a minute on what takes a tenth of a second: a hang check):
# TS vertex ids all multiples of a hash table's size, a PLY header of 200 000 properties
python3 - "$work" <<'PY'
import sys
w, p, n = sys.argv[1], 85229, 224
lines = ["GOCAD TSurf 1", "TFACE"] + ["VRTX %d %d %d 0" % ((j * n + i) * p, i, j) for j in range(n) for i in range(n)]
for j in range(n - 1):
    for i in range(n - 1):
        a = j * n + i
        lines += ["TRGL %d %d %d" % (a * p, (a + 1) * p, (a + n + 1) * p), "TRGL %d %d %d" % (a * p, (a + n + 1) * p, (a + n) * p)]
open(w + "/ids.ts", "w").write("\n".join(lines + ["END"]) + "\n")
h = "ply\nformat ascii 1.0\nelement junk 0\n" + "".join("property char p%d\n" % i for i in range(200000))
h += "element vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
h += "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
open(w + "/props.ply", "w").write(h)
PY
timeout 60 "$tool" "$work/ids.ts" "$work/ids.off" --iterations 0 --quiet
check "TS ids that collide in a plain hash table read" "[ $? -eq 0 ] && [ -s '$work/ids.off' ]"
timeout 60 "$tool" "$work/props.ply" "$work/props.off" --iterations 0 --quiet
check "a PLY header of 200 000 properties reads" "[ $? -eq 0 ] && [ -s '$work/props.off' ]"

# a TS file's coordinate system comes back in a TS output (its z may count depth)
printf 'GOCAD TSurf 1\nHEADER {\nname: d\n}\nGOCAD_ORIGINAL_COORDINATE_SYSTEM\nNAME Default\nAXIS_NAME "X" "Y" "Z"\nAXIS_UNIT "ft" "ft" "ft"\nZPOSITIVE Depth\nEND_ORIGINAL_COORDINATE_SYSTEM\nTFACE\nVRTX 1 0 0 0\nVRTX 2 1 0 0\nVRTX 3 0 1 0\nVRTX 4 0 0 1\nTRGL 1 3 2\nTRGL 1 2 4\nTRGL 1 4 3\nTRGL 2 3 4\nEND\n' > "$work/depth.ts"
"$tool" "$work/depth.ts" "$work/depth_out.ts" --iterations 0 --quiet
check "a TS output keeps the input's coordinate system" "[ $? -eq 0 ] && grep -qx 'ZPOSITIVE Depth' '$work/depth_out.ts' && grep -qx 'AXIS_UNIT \"ft\" \"ft\" \"ft\"' '$work/depth_out.ts' && [ \$(grep -c '^TRGL' '$work/depth_out.ts') -eq 4 ]"
"$tool" "$work/depth_out.ts" "$work/depth_again.off" --iterations 0 --quiet
check "the TS written reads back" "[ $? -eq 0 ] && [ \"\$(sed -n 2p '$work/depth_again.off')\" = '4 4 0' ]"

# bad input: exit 2, one line naming the file, no output
for f in "$data"/bad/*; do
  rm -f "$work/bad.off"
  "$tool" "$f" "$work/bad.off" 2> "$work/err"
  rc=$?
  check "$(basename "$f") exits 2" "[ $rc -eq 2 ]"
  check "$(basename "$f") names the file" "grep -q '$(basename "$f")' '$work/err' && [ \$(wc -l < '$work/err') -eq 1 ]"
  check "$(basename "$f") writes nothing" "[ ! -e '$work/bad.off' ]"
done
"$tool" "$work/missing.off" "$work/bad.off" 2>/dev/null
check "missing file exits 2" "[ $? -eq 2 ] && [ ! -e '$work/bad.off' ]"
"$tool" - "$work/bad.off" 2> "$work/err"
check "INPUT '-' refused: files only, not standard input" "[ $? -eq 2 ] && grep -q 'not from standard input' '$work/err' && [ ! -e '$work/bad.off' ]"
"$tool" "$data/bad/obj_two_corner_face.obj" "$work/bad.off" 2> "$work/err"
check "an OBJ face of 2 corners: no word of a header" "[ $? -eq 2 ] && grep -q 'has 2 vertices' '$work/err' && ! grep -q header '$work/err'"
for f in off_cr_line_ends.off obj_cr_line_ends.obj ply_cr_line_ends.ply; do
  "$tool" "$data/bad/$f" "$work/bad.off" 2> "$work/err"
  check "$f: the CR line ends named" "[ $? -eq 2 ] && grep -q 'CR alone' '$work/err'"
done

# inputs that are odd but smoothable: exit 0, no NaN written
for f in "$data"/accepted/*; do
  rm -f "$work/acc.off"
  timeout 5 "$tool" "$f" "$work/acc.off" --quiet --report "$work/acc.json"
  rc=$?  # before the name's $(basename), which sets $? itself
  check "$(basename "$f") accepted within 5 s" "[ $rc -eq 0 ] && ! grep -qi nan '$work/acc.off' && ! grep -qi nan '$work/acc.json'"
  case "$f" in *.off)
    check "$(basename "$f") keeps its vertex count" "[ \"\$(awk 'NF && \$1 !~ /^#/ {n++; if (n == 2) {print \$1; exit}}' '$f')\" = \"\$(sed -n 2p '$work/acc.off' | cut -d' ' -f1)\" ]";;
  esac
  # the tetrahedra of OBJ and TSurf statements read over or continued: all 4 faces read
  case "$(basename "$f")" in obj_long_*|obj_line_continuation.obj|ts_trailing_comment.ts|ts_header_closed_after_a_value.ts)
    check "$(basename "$f") reads 4 vertices and 4 faces" "[ \"\$(sed -n 2p '$work/acc.off' | cut -d' ' -f1-2)\" = '4 4' ]";;
  esac
done

# meshes at the ends of the doubles: finite output with every method (a
# subnormal extent once gave NaN; the density methods' default bounds
# underflowed to 0 above 1e154 and aborted)
for m in hybrid curvature feature-size; do
  for f in subnormal_icosahedron huge_tetra_1e200; do
    rm -f "$work/x.off"
    "$tool" "$data/extreme/$f.off" "$work/x.off" --method $m --quiet 2> "$work/err"
    check "$f with $m exits 0, finite" "[ $? -eq 0 ] && [ -s '$work/x.off' ] && ! grep -qi 'nan\|inf' '$work/x.off'"
  done
done
# a tetrahedron 2^-1074 across (the smallest subnormal, whose half rounds
# to zero): measured in its unit frame as at any other scale, once all four
# faces degenerate and h infinite
"$tool" "$data/extreme/tetra_smallest_subnormal.off" "$work/x.off" --report "$work/x.json" --quiet
check "the smallest subnormal tetrahedron is measured as shaped" "[ $? -eq 0 ] && grep -q '\"degenerate\": 0' '$work/x.json' && ! grep -q 'null' '$work/x.json' && grep -q '\"alpha_min\": 45' '$work/x.json'"
# binary STL keeps floats: coordinates beyond them, or vertices that become
# one point there, fail the run (status 3) with nothing written
"$tool" "$data/extreme/huge_tetra_1e200.off" "$work/x.stl" --iterations 0 2> "$work/err"
check "STL beyond floats exits 3" "[ $? -eq 3 ] && [ ! -e '$work/x.stl' ] && grep -q 'single-precision' '$work/err'"
"$tool" "$data/extreme/icosa_offset_1e7.off" "$work/x.stl" --iterations 0 2> "$work/err"
check "STL collapsing vertices exits 3" "[ $? -eq 3 ] && [ ! -e '$work/x.stl' ] && grep -q 'become one point' '$work/err'"
"$tool" "$data/accepted/coincident_corners.off" "$work/x.stl" --iterations 0 --quiet
check "STL of vertices that share a point in doubles is written" "[ $? -eq 0 ] && [ -s '$work/x.stl' ]"
rm -f "$work/x.stl"
"$tool" "$data/extreme/icosa_offset_1e7.off" "$work/x.off" --iterations 0 --quiet
check "the same mesh as OFF exits 0" "[ $? -eq 0 ] && [ -s '$work/x.off' ]"

# the features file is read only when it is a file, and never overwritten
"$tool" "$data/sphere162.off" "$work/f.off" --features /dev/zero 2> "$work/err"
check "--features /dev/zero exits 2" "[ $? -eq 2 ] && [ ! -e '$work/f.off' ] && grep -q 'device' '$work/err'"
"$tool" "$data/sphere162.off" "$work/f.off" --features "$work" 2> "$work/err"
check "--features DIRECTORY exits 2" "[ $? -eq 2 ] && [ ! -e '$work/f.off' ] && grep -q 'directory' '$work/err'"
# a pipe with one endless line, or endless lines: refused within bounds
timeout 60 "$tool" "$data/sphere162.off" "$work/f.off" --features <(yes 1 | tr -d '\n') 2> "$work/err"
check "--features from an endless line exits 2" "[ $? -eq 2 ] && [ ! -e '$work/f.off' ] && grep -q 'longer than' '$work/err'"
timeout 60 "$tool" "$data/sphere162.off" "$work/f.off" --features <(yes '# a comment') 2> "$work/err"
check "--features from endless lines exits 2" "[ $? -eq 2 ] && [ ! -e '$work/f.off' ] && grep -q 'more than' '$work/err'"
printf '# no edges\n' > "$work/feat.txt"
"$tool" "$data/sphere162.off" "$work/f.off" --features "$work/feat.txt" --report "$work/feat.txt" 2>/dev/null
check "--report FEATURES exits 1" "[ $? -eq 1 ] && [ ! -e '$work/f.off' ] && grep -q 'no edges' '$work/feat.txt'"
cp "$data/sphere162.off" "$work/feat.off"
"$tool" "$data/sphere162.off" "$work/feat.off" --features "$work/feat.off" 2>/dev/null
check "OUTPUT = FEATURES exits 1" "[ $? -eq 1 ] && cmp -s '$data/sphere162.off' '$work/feat.off'"

# --report - onto a full standard output: status 3, OUTPUT not written
"$tool" "$data/sphere162.off" "$work/full.off" --quiet --report - > /dev/full 2> "$work/err"
check "--report - to a full disk exits 3" "[ $? -eq 3 ] && [ ! -e '$work/full.off' ] && grep -q 'standard output' '$work/err'"

# --in-place rewrites the input atomically
cp "$data/sphere162.off" "$work/inplace.off"
"$tool" "$work/inplace.off" "$work/inplace.off" --in-place --quiet --iterations 2
check "--in-place" "[ $? -eq 0 ] && ! cmp -s '$work/inplace.off' '$data/sphere162.off' && [ -z \"\$(ls -A '$work' | grep '^\.renka-')\" ]"

# an interrupted run leaves the input intact and no output
cp "$data/sphere162.off" "$work/long.off"
"$tool" "$work/long.off" "$work/long-out.off" --iterations 100000000 --tolerance 0 --stall 0 --quiet &
pid=$!
sleep 0.5
kill -INT $pid
wait $pid
rc=$?
check "SIGINT exits 130" "[ $rc -eq 130 ]"
check "SIGINT leaves no output" "[ ! -e '$work/long-out.off' ] && [ -z \"\$(ls -A '$work' | grep '^\.renka-')\" ] && cmp -s '$work/long.off' '$data/sphere162.off'"
for sig in HUP TERM QUIT PIPE; do
  "$tool" "$work/long.off" "$work/long-out.off" --iterations 100000000 --tolerance 0 --stall 0 --quiet --report "$work/long.json" &
  pid=$!
  sleep 0.3
  kill -$sig $pid
  wait $pid
  rc=$?
  check "SIG$sig ends the run by the signal and leaves nothing" "[ $rc -gt 128 ] && [ ! -e '$work/long-out.off' ] && [ ! -e '$work/long.json' ] && [ -z \"\$(ls -A '$work' | grep '^\.renka-')\" ]"
done

# files: the report never names the INPUT or the OUTPUT; a report that cannot
# be written leaves no OUTPUT (exit 3); links are written through
cp "$data/sphere162.off" "$work/in.off"
"$tool" "$work/in.off" "$work/o1.off" --report "$work/in.off" 2> "$work/err"
check "--report = INPUT refused in one line, input kept" "[ $? -eq 1 ] && [ \$(wc -l < '$work/err') -eq 1 ] && cmp -s '$work/in.off' '$data/sphere162.off' && [ ! -e '$work/o1.off' ]"
"$tool" "$work/in.off" "$work/o1.off" --report "$work/./o1.off" 2>/dev/null
check "--report = OUTPUT refused" "[ $? -eq 1 ] && [ ! -e '$work/o1.off' ]"
"$tool" "$work/in.off" "$work/o1.off" --report "$work/missing/r.json" 2> "$work/err"
check "unwritable report: exit 3, no OUTPUT, one line with the reason" "[ $? -eq 3 ] && [ ! -e '$work/o1.off' ] && [ \$(wc -l < '$work/err') -eq 1 ] && grep -q 'No such file' '$work/err'"
"$tool" "$work/in.off" "$work/missing/o.off" --quiet 2> "$work/err"
check "unwritable OUTPUT: exit 3 with the reason" "[ $? -eq 3 ] && [ \$(wc -l < '$work/err') -eq 1 ] && grep -q 'No such file' '$work/err'"
mkdir "$work/adir.off"
"$tool" "$work/in.off" "$work/adir.off" --quiet 2> /dev/null
check "OUTPUT a folder: exit 3" "[ $? -eq 3 ] && [ -d '$work/adir.off' ]"
"$tool" "$work/adir.off" "$work/o2.off" 2> "$work/err"
check "INPUT a folder: exit 2" "[ $? -eq 2 ] && grep -q 'directory' '$work/err' && [ ! -e '$work/o2.off' ]"
ln -s /dev/zero "$work/dev-zero.off"
timeout 5 "$tool" "$work/dev-zero.off" "$work/o2.off" 2> /dev/null
check "INPUT a device: exit 2" "[ $? -eq 2 ] && [ ! -e '$work/o2.off' ]"
ln -s in.off "$work/link.off"
"$tool" "$work/in.off" "$work/link.off" --quiet 2> /dev/null
check "OUTPUT a link to the INPUT refused" "[ $? -eq 1 ] && [ -L '$work/link.off' ] && cmp -s '$work/in.off' '$data/sphere162.off'"
ln "$work/in.off" "$work/hard.off"
"$tool" "$work/in.off" "$work/hard.off" --quiet 2> "$work/err"
check "OUTPUT a hard link of the INPUT refused" "[ $? -eq 1 ] && grep -q 'OUTPUT is the INPUT' '$work/err' && cmp -s '$work/hard.off' '$data/sphere162.off' && [ \$(stat -c %h '$work/in.off') -eq 2 ]"
"$tool" "$work/hard.off" "$work/o3.off" --quiet --report "$work/in.off" 2> /dev/null
check "--report a hard link of the INPUT refused" "[ $? -eq 1 ] && cmp -s '$work/in.off' '$data/sphere162.off' && [ ! -e '$work/o3.off' ]"
rm "$work/hard.off"
"$tool" "$data/sphere162.off" "$work/o5.off" --iterations 1 --report /dev/stdout 2> "$work/err" | cat > /dev/null
check "--report /dev/stdout on a pipe: exit 3, the way to standard output named" "[ \${PIPESTATUS[0]} -eq 3 ] && grep -q 'report -' '$work/err' && [ ! -e '$work/o5.off' ]"
"$tool" "$data/sphere162.off" "$work/o4.off" --iterations 2000000000 2> "$work/err"
check "an integer beyond 10^9 refused, the bound named" "[ $? -eq 1 ] && grep -q 'from 0 to 1000000000' '$work/err' && [ ! -e '$work/o4.off' ]"
"$tool" "$work/in.off" "$work/link.off" --quiet --in-place --iterations 2
check "--in-place through a link: the link stays, the input is replaced" "[ $? -eq 0 ] && [ -L '$work/link.off' ] && ! cmp -s '$work/in.off' '$data/sphere162.off'"
long=$(printf 'x%.0s' $(seq 1 250)).off
"$tool" "$data/sphere162.off" "$work/$long" --quiet --iterations 1
check "an OUTPUT name of 253 characters" "[ $? -eq 0 ] && [ -s '$work/$long' ]"
mkfifo "$work/fifo.off"
cat "$data/sphere162.off" > "$work/fifo.off" &
timeout 10 "$tool" "$work/fifo.off" "$work/fifo-out.off" --quiet --iterations 1
check "INPUT a FIFO with a writer" "[ $? -eq 0 ] && [ -s '$work/fifo-out.off' ]"
chmod 640 "$work/in.off"
cp "$work/in.off" "$work/mode.off" && chmod 640 "$work/mode.off"
"$tool" "$work/in.off" "$work/mode.off" --quiet --iterations 1
check "a replaced OUTPUT keeps its mode" "[ \"\$(stat -c %a '$work/mode.off')\" = 640 ]"
# every reader: a mesh written in each format reads back with its vertex count
"$tool" "$data/sphere162.off" "$work/f.off" --quiet --iterations 1
src="$work/f.off"
for ext in ply stl obj ts off; do
  "$tool" "$src" "$work/g.$ext" --quiet --iterations 0 && "$tool" "$work/g.$ext" "$work/h-$ext.off" --quiet --iterations 0
  check "reads back its own .$ext" "[ $? -eq 0 ] && [ \"\$(sed -n 2p '$work/h-$ext.off' | cut -d' ' -f1)\" = 162 ]"
  src="$work/g.$ext"
done

# usage errors: exit 1
cp "$data/sphere162.off" "$work/same.off"
"$tool" "$work/same.off" "$work/same.off" 2>/dev/null
check "output = input refused" "[ $? -eq 1 ] && cmp -s '$work/same.off' '$data/sphere162.off'"
"$tool" "$data/sphere162.off" "$work/x.off" --method nonsense 2>/dev/null
check "unknown method exits 1" "[ $? -eq 1 ]"
"$tool" "$data/sphere162.off" "$work/x.xyz" 2>/dev/null
check "unknown output format exits 1" "[ $? -eq 1 ] && [ ! -e '$work/x.xyz' ]"
"$tool" "$data/sphere162.off" 2>/dev/null
check "missing OUTPUT exits 1" "[ $? -eq 1 ]"

# the conventions of command-line tools: --version, --option=value, --report -
"$tool" --version > "$work/version.txt"
check "--version" "[ $? -eq 0 ] && grep -Eq '^renka-smooth [0-9]+\.[0-9]+\.[0-9]+$' '$work/version.txt'"
"$tool" "$data/sphere162.off" "$work/eq.off" --iterations=3 --max-step=0.05 --report="$work/eq.json" --quiet
check "--option=value" "[ $? -eq 0 ] && [ -s '$work/eq.off' ] && grep -q '\"iterations\"' '$work/eq.json'"
"$tool" "$data/sphere162.off" "$work/eq2.off" --quiet=1 2>"$work/err"
check "--quiet=1 refused in one line" "[ $? -eq 1 ] && [ \$(wc -l < '$work/err') -eq 1 ] && grep -q 'takes no value' '$work/err' && [ ! -e '$work/eq2.off' ]"
"$tool" "$data/sphere162.off" "$work/so.off" --report - > "$work/stdout.json" 2>"$work/summary.txt"
python3 - "$work/stdout.json" <<'PY' && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAILED: --report - gives JSON on stdout"; }
import json, sys
r = json.load(open(sys.argv[1]))
assert r["iterations"] > 0 and "hausdorff_percent" in r["output"], r
PY
check "--report - keeps the summary on stderr" "grep -q 'alpha_min' '$work/summary.txt' && [ ! -e '$work/-' ]"

# the renderer: SVG always, PNG through rsvg-convert
if [ -n "$render" ]; then
  for c in none category quality density; do
    "$render" "$data/sphere162.off" "$work/r-$c.svg" --color $c --title "$c"
    check "render --color $c" "[ $? -eq 0 ] && grep -q '<polygon' '$work/r-$c.svg'"
  done
  for c in category quality density; do
    check "render --color $c has a legend" "grep -q '<text' '$work/r-$c.svg' && [ \$(grep -c '<text' '$work/r-$c.svg') -ge 3 ]"
  done
  "$render" --help > "$work/rh.txt"
  check "render --help exits 0" "[ $? -eq 0 ] && grep -q 'usage: renka-render' '$work/rh.txt'"
  "$render" --version > "$work/rv.txt"
  check "render --version" "[ $? -eq 0 ] && grep -Eq '^renka-render [0-9.]+$' '$work/rv.txt'"
  "$render" "$data/sphere162.off" "$work/r-eq.svg" --size=300 --title "a <b> & c"
  check "render --size=300, title escaped" "[ $? -eq 0 ] && grep -q 'width=\"300\"' '$work/r-eq.svg' && grep -q '&lt;b&gt; &amp;' '$work/r-eq.svg'"
  "$render" "$data/sphere162.off" "$work/r.png" --up y
  check "render PNG" "[ $? -eq 0 ] && head -c 8 '$work/r.png' | grep -q PNG"
  "$render" "$data/bad/quad.off" "$work/bad.png" 2>/dev/null
  check "render refuses bad input" "[ $? -eq 2 ] && [ ! -e '$work/bad.png' ]"
  # a name is never read as a command (rsvg-convert runs without a shell),
  # and the temporaries beside OUTPUT are fresh files, gone after the run
  mkdir -p "$work/rq"
  (data_abs=$(cd "$data" && pwd) && render_abs=$(cd "$(dirname "$render")" && pwd)/$(basename "$render") && cd "$work/rq" && "$render_abs" "$data_abs/sphere162.off" "x';touch INJECTED;'.png")
  rc=$?
  quoted=$(ls -A "$work/rq")
  ok=0
  [ $rc -eq 0 ] && [ ! -e "$work/rq/INJECTED" ] && [ "$quoted" = "x';touch INJECTED;'.png" ] && ok=1
  check "render: a quote in OUTPUT runs nothing, and leaves only the picture" "[ $ok -eq 1 ]"
  for bad in "--view 30 nan" "--view x 20" "--size abc" "--size 99999999999" "--size 50" "--up q"; do
    rm -f "$work/rbad.png"
    "$render" "$data/sphere162.off" "$work/rbad.png" $bad 2> "$work/err"
    check "render refuses $bad" "[ $? -eq 1 ] && [ ! -e '$work/rbad.png' ] && grep -q -- '${bad%% *}' '$work/err'"
  done
  # at the ends of the doubles' range: a picture, without NaN or infinity
  for scale in 1e308 1e-308; do
    awk -v s=$scale 'NR <= 2 || NF != 3 { print; next } { print $1 * s, $2 * s, $3 * s }' "$data/sphere162.off" > "$work/sc.off"
    "$render" "$work/sc.off" "$work/sc.svg"
    check "render at scale $scale" "[ $? -eq 0 ] && grep -q '<polygon' '$work/sc.svg' && ! grep -qi 'nan\|inf\|-2147483648' '$work/sc.svg'"
  done
  "$render" "$data/sphere162.off" "$work/rbad.svg" --title "$(printf 'a\001b')" 2> "$work/err"
  check "render refuses a control character in the title" "[ $? -eq 1 ] && [ ! -e '$work/rbad.svg' ]"
  PATH=/nonexistent "$render" "$data/sphere162.off" "$work/rbad.png" 2> "$work/err"
  check "render names a missing rsvg-convert" "[ $? -eq 3 ] && grep -q 'rsvg-convert is not installed' '$work/err' && [ \$(ls -A '$work' | grep -c '^\.renka-') -eq 0 ]"
  # a renderer killed while rsvg-convert runs ends it too (a stand-in that
  # notes its pid and waits), whether the signal has a handler or not
  mkdir -p "$work/fakebin" "$work/rk"
  printf '#!/bin/sh\necho $$ > "$RENKA_TEST_CHILD"\nexec sleep 60\n' > "$work/fakebin/rsvg-convert"
  chmod +x "$work/fakebin/rsvg-convert"
  for sig in TERM KILL; do
    rm -f "$work/rk/child"
    RENKA_TEST_CHILD="$work/rk/child" PATH="$work/fakebin:$PATH" "$render" "$data/sphere162.off" "$work/rk/k.png" &
    pid=$!
    for _ in $(seq 100); do [ -s "$work/rk/child" ] && break; sleep 0.1; done
    kill -$sig $pid
    wait $pid 2> /dev/null
    child=$(cat "$work/rk/child" 2> /dev/null)
    gone=0
    for _ in $(seq 50); do
      if [ -n "$child" ] && ! kill -0 "$child" 2> /dev/null; then gone=1; break; fi
      sleep 0.1
    done
    [ $gone -eq 1 ] || { [ -n "$child" ] && kill "$child" 2> /dev/null; }
    left=$(ls -A "$work/rk" | grep -v '^child$')
    [ "$sig" = KILL ] && left=$(ls -A "$work/rk" | grep -v '^child$' | grep -v '^\.renka-')  # no handler removes a temporary
    check "render killed by SIG$sig ends rsvg-convert, leaves no picture" "[ -n '$child' ] && [ $gone -eq 1 ] && [ -z '$left' ]"
    rm -rf "$work/rk"/.renka-*
  done
fi

echo "cli: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
