#!/bin/sh
# Builds a check without NDEBUG (CGAL's assertions on) and runs it on a mesh.
#   run.sh CXX SOURCE_DIR CHECK.cpp BINARY MESH [-I...]
set -e
cxx=$1 root=$2 src=$3 out=$4 mesh=$5
shift 5
"$cxx" -std=c++17 -O1 "-I$root/include" "$@" "$src" -o "$out" -lgmp -lmpfr
"$out" "$mesh"
