// A one-function client of Renka::smooth_mesh (benchmarks/compile_time.sh).
#include <Renka/smooth_mesh.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;
int run(Mesh& m) { return Renka::smooth_mesh(m).iterations; }
