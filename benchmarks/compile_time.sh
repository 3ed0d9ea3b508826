#!/usr/bin/env bash
# Compile time of a one-function client of Renka::smooth_mesh against the same
# client of CGAL's tangential_relaxation, alternated, at -O2: the median of each
# and their ratio (timings on a shared machine are noisy; the ratio less so).
#   benchmarks/compile_time.sh [RUNS] [CXX]   (RENKA_INCLUDE=DIR: the headers of another checkout)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
runs=${1:-5}
cxx=${2:-g++}
declare -a ours theirs
for ((k = 0; k < runs; k++)); do
  for who in smooth_mesh tangential_relaxation; do
    start=$(date +%s.%N)
    "$cxx" -std=c++17 -O2 -DNDEBUG -I"${RENKA_INCLUDE:-$here/../include}" -c "$here/compile/${who}_client.cpp" -o /dev/null
    t=$(echo "$(date +%s.%N) - $start" | bc)
    if [ $who = smooth_mesh ]; then ours+=("$t"); else theirs+=("$t"); fi
  done
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
mo=$(median "${ours[@]}"); mt=$(median "${theirs[@]}")
printf "smooth_mesh.h client: %.2f s, tangential_relaxation.h client: %.2f s (medians of %d), ratio %.2f\n" \
  "$mo" "$mt" "$runs" "$(echo "$mo / $mt" | bc -l)"
