// Built without NDEBUG, so that CGAL's assertions are on (test/CMakeLists.txt):
// Method::feature_size_density on a CAD part, whose flat Delaunay cells CGAL
// refuses to give a circumcentre with its assertions on, smooths it and throws
// nothing. Exit 0 when the run ends with a finite mesh of the same size.
#include <Renka/density.h>
#include <Renka/smooth_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <cmath>
#include <cstdio>
#include <exception>

#ifdef NDEBUG
#error "this check is built with CGAL's assertions on: without NDEBUG"
#endif

int main(int argc, char** argv) {
  using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
  Mesh m;
  if (argc < 2 || !CGAL::IO::read_OFF(argv[1], m)) {
    std::fprintf(stderr, "cannot read the mesh\n");
    return 2;
  }
  const std::size_t nv = m.number_of_vertices(), nf = m.number_of_faces();
  try {
    Renka::smooth_mesh(m, Renka::parameters::method(Renka::Method::feature_size_density).number_of_iterations(4));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "smooth_mesh threw: %s\n", e.what());
    return 1;
  }
  for (auto v : m.vertices())
    if (!std::isfinite(m.point(v).x()) || !std::isfinite(m.point(v).y()) || !std::isfinite(m.point(v).z())) return 1;
  return m.number_of_vertices() == nv && m.number_of_faces() == nf ? 0 : 1;
}
