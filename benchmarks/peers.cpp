// CGAL 5.5's four smoothers on one mesh, sharp edges (60 degrees) constrained,
// each run up to 30 iterations and the iterate of the best smallest angle
// kept, as benchmarks/harness.cpp chooses them. Prints one line per peer:
// label, smallest angle, fraction of triangles under 30 degrees, h and the
// feature distance (percent of the diagonal), and writes the kept meshes.
//
//   renka-peers INPUT.off [OUT_DIR]
#include "support/figures.h"

#include <Renka/quality.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/angle_and_area_smoothing.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/tangential_relaxation.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdio>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using E = Mesh::Edge_index;

using Renka_test::fraction_under_30;

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: renka-peers INPUT.off [OUT_DIR]\n";
    return 1;
  }
  Mesh input;
  if (!CGAL::IO::read_polygon_mesh(argv[1], input) || input.is_empty() || !CGAL::is_triangle_mesh(input)) {
    std::cerr << "renka-peers: cannot read a triangle mesh from " << argv[1] << "\n";
    return 2;
  }
  using Step = std::function<void(Mesh&, Mesh::Property_map<E, bool>)>;
  const std::vector<std::pair<std::string, Step>> peers = {
      {"angle", [](Mesh& m, auto ecm) {
         PMP::angle_and_area_smoothing(m, CGAL::parameters::number_of_iterations(1).use_area_smoothing(false).edge_is_constrained_map(ecm));
       }},
#ifdef CGAL_PMP_USE_CERES_SOLVER
      {"angle-area", [](Mesh& m, auto ecm) {
         PMP::angle_and_area_smoothing(m, CGAL::parameters::number_of_iterations(1).edge_is_constrained_map(ecm));
       }},
#endif
      {"tangential", [](Mesh& m, auto ecm) {
         PMP::tangential_relaxation(m, CGAL::parameters::number_of_iterations(1).edge_is_constrained_map(ecm));
       }},
      {"isotropic-L0", [](Mesh& m, auto ecm) {
         PMP::isotropic_remeshing(faces(m), 0.0, m,
                                  CGAL::parameters::number_of_iterations(1).edge_is_constrained_map(ecm).protect_constraints(true));
       }}};
  for (const auto& [label, step] : peers) {
    Mesh m = input;
    auto ecm = m.add_property_map<E, bool>("e:sharp", false).first;
    PMP::detect_sharp_edges(m, 60.0, ecm);
    Mesh best = m;
    double best_alpha = Renka::mesh_quality(m).alpha_min;
    for (int k = 1; k <= 30; ++k) {
      step(m, ecm);
      const double a = Renka::mesh_quality(m).alpha_min;
      if (a > best_alpha) {
        best_alpha = a;
        best = m;
      }
    }
    best.remove_property_map(ecm);
    std::printf("%-13s %6.1f %5.2f %6.2f %7.2f\n", label.c_str(), best_alpha, fraction_under_30(best),
                Renka::hausdorff_percent(input, best), Renka::feature_distance_percent(input, best));
    if (argc == 3)
      CGAL::IO::write_polygon_mesh(std::string(argv[2]) + "/" + label + ".off", best, CGAL::parameters::stream_precision(17));
  }
  return 0;
}
