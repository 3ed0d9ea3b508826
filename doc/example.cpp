// The README's example, compiled and run by the test suite (test_units.cpp).
#include <Renka/quality.h>
#include <Renka/smooth_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <iostream>
#include <string>

namespace renka_doc {

// [example]
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int smooth_file(const std::string& in, const std::string& out) {
  Mesh mesh;
  if (!CGAL::IO::read_polygon_mesh(in, mesh)) return 2;
  // vertices the caller wants frozen, besides the border
  auto frozen = mesh.add_property_map<Mesh::Vertex_index, bool>("v:frozen", false).first;
  Renka::Smoothing_report report = Renka::smooth_mesh(
      mesh, Renka::parameters::method(Renka::Method::hybrid)
                .number_of_iterations(20)
                .vertex_is_constrained_map(frozen));
  Renka::Mesh_quality q = Renka::mesh_quality(mesh);
  std::cout << report.iterations << " iterations, " << report.flips << " flips, smallest angle "
            << q.alpha_min << " degrees\n";
  return CGAL::IO::write_polygon_mesh(out, mesh, CGAL::parameters::stream_precision(17)) ? 0 : 2;
}
// [example]

}  // namespace renka_doc
