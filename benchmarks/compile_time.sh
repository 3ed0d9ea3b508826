#!/usr/bin/env bash
# Compile time of a one-function client of Renka::smooth_mesh against the same
# client of CGAL's tangential_relaxation, alternated, at -O2: the medians and
# their ratios (timings on a shared machine are noisy; the ratios less so).
# The client of smooth_mesh is compiled twice: header-only (the whole run is
# instantiated in it) and as a program linking Renka::compiled compiles it
# (RENKA_COMPILED_INSTANCES: the run for Surface_mesh<Epick::Point_3> is in the
# library, and the client instantiates only the reading of its parameters).
#   benchmarks/compile_time.sh [RUNS] [CXX]   (RENKA_INCLUDE=DIR: the headers of another checkout)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
runs=${1:-5}
cxx=${2:-g++}
declare -a header_only compiled theirs
for ((k = 0; k < runs; k++)); do
  for who in header_only compiled theirs; do
    case $who in
      header_only) src=smooth_mesh_client.cpp; defs="" ;;
      compiled) src=smooth_mesh_client.cpp; defs="-DRENKA_COMPILED_INSTANCES" ;;
      theirs) src=tangential_relaxation_client.cpp; defs="" ;;
    esac
    start=$(date +%s.%N)
    "$cxx" -std=c++17 -O2 -DNDEBUG $defs -I"${RENKA_INCLUDE:-$here/../include}" -c "$here/compile/$src" -o /dev/null
    t=$(echo "$(date +%s.%N) - $start" | bc)
    case $who in
      header_only) header_only+=("$t") ;;
      compiled) compiled+=("$t") ;;
      theirs) theirs+=("$t") ;;
    esac
  done
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
mh=$(median "${header_only[@]}"); mc=$(median "${compiled[@]}"); mt=$(median "${theirs[@]}")
printf "tangential_relaxation.h client: %.2f s (median of %d)\n" "$mt" "$runs"
printf "smooth_mesh.h client, header-only: %.2f s, ratio %.2f\n" "$mh" "$(echo "$mh / $mt" | bc -l)"
printf "smooth_mesh.h client linking Renka::compiled: %.2f s, ratio %.2f\n" "$mc" "$(echo "$mc / $mt" | bc -l)"
