#!/usr/bin/env bash
# The library and the tool compile without a warning under -Wall -Wextra
# -Wshadow, with TBB (CGAL_LINKED_WITH_TBB: multicolour sweeps) and without.
#   test/warnings.sh CXX SOURCE_DIR
set -eu
cxx=$1
src=$2
status=0
for tbb in "" "-DCGAL_LINKED_WITH_TBB"; do
  for f in src/renka_smooth.cpp src/compiled_instances.cpp; do  # the first includes smooth_mesh.h, quality.h, density.h
    if ! out=$("$cxx" -std=c++17 -fsyntax-only -Wall -Wextra -Wshadow -Werror $tbb $([ $f = src/compiled_instances.cpp ] && echo -DRENKA_COMPILED_INSTANCES) -I"$src/include" "$src/$f" 2>&1); then
      echo "warnings in $f ${tbb:-without TBB}:"
      echo "$out" | head -20
      status=1
    fi
  done
done
[ $status -eq 0 ] && echo "no warnings, with and without TBB"
exit $status
