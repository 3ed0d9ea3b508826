// Graded meshes on a CGAL::Polyhedron_3 (any MutableFaceGraph works): the
// curvature and the local-feature-size densities of the seed's section 2.4,
// computed once into a vertex map, then used for the density weights.
//   polyhedron_densities IN.off OUT.off [curvature|feature-size]
#include <Renka/density.h>
#include <Renka/quality.h>
#include <Renka/smooth_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>

#include <cstring>
#include <iostream>
#include <map>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Polyhedron = CGAL::Polyhedron_3<Kernel>;
using vertex_descriptor = boost::graph_traits<Polyhedron>::vertex_descriptor;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: polyhedron_densities IN OUT [curvature|feature-size]\n";
    return 1;
  }
  Polyhedron poly;
  if (!CGAL::Polygon_mesh_processing::IO::read_polygon_mesh(argv[1], poly) || !CGAL::is_triangle_mesh(poly)) {
    std::cerr << "cannot read a triangle mesh from " << argv[1] << "\n";
    return 2;
  }
  const bool feature_size = argc > 3 && std::strcmp(argv[3], "feature-size") == 0;
  std::map<vertex_descriptor, double> store;
  boost::associative_property_map<std::map<vertex_descriptor, double>> density(store);
  if (feature_size)
    Renka::feature_size_density(poly, density);
  else
    Renka::curvature_density(poly, density);

  const Renka::Mesh_quality before = Renka::mesh_quality(poly);
  const Renka::Smoothing_report report = Renka::smooth_mesh(
      poly, Renka::parameters::method(feature_size ? Renka::Method::feature_size_density
                                                   : Renka::Method::curvature_density)
                .vertex_density_map(density)
                .angle_iterations(5));  // the seed's "Var. density": angle-based iterations after
  const Renka::Mesh_quality after = Renka::mesh_quality(poly);
  std::cout << (feature_size ? "feature-size" : "curvature") << " density: smallest angle " << before.alpha_min
            << " -> " << after.alpha_min << " degrees, " << report.iterations << " iterations\n";
  if (!CGAL::IO::write_polygon_mesh(argv[2], poly, CGAL::parameters::stream_precision(17))) {
    std::cerr << "cannot write " << argv[2] << "\n";
    return 3;
  }
  return after.alpha_min >= before.alpha_min ? 0 : 4;
}
