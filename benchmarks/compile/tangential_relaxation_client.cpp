// The same client of CGAL's tangential_relaxation, the peer of benchmarks/compile_time.sh.
#include <CGAL/Polygon_mesh_processing/tangential_relaxation.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;
int run(Mesh& m) { CGAL::Polygon_mesh_processing::tangential_relaxation(m); return 0; }
