// A CGAL pipeline: sharp edges detected, isotropic remeshing that keeps them,
// then smooth_mesh with the same constrained edges. The remeshed mesh keeps
// removed elements (no collect_garbage() is needed), and the constrained
// edges hold: a crease vertex slides along its feature line, a corner stays.
//   remeshing_pipeline IN.off OUT.off [TARGET_EDGE_LENGTH_FRACTION]
#include <Renka/quality.h>
#include <Renka/smooth_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: remeshing_pipeline IN OUT [TARGET_EDGE_LENGTH_FRACTION]\n";
    return 1;
  }
  Mesh mesh;
  if (!PMP::IO::read_polygon_mesh(argv[1], mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "cannot read a triangle mesh from " << argv[1] << "\n";
    return 2;
  }
  const CGAL::Bbox_3 box = PMP::bbox(mesh);
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  const double fraction = argc > 3 ? std::atof(argv[3]) : 0.02;

  auto constrained = get(CGAL::edge_is_feature, mesh);
  PMP::detect_sharp_edges(mesh, 60, constrained);
  PMP::isotropic_remeshing(faces(mesh), fraction * diagonal, mesh,
                           CGAL::parameters::edge_is_constrained_map(constrained).number_of_iterations(3));
  const bool garbage = mesh.has_garbage();

  const Renka::Mesh_quality before = Renka::mesh_quality(mesh);
  const Renka::Smoothing_report report =
      Renka::smooth_mesh(mesh, Renka::parameters::edge_is_constrained_map(constrained));
  const Renka::Mesh_quality after = Renka::mesh_quality(mesh);
  std::cout << "remeshed (" << (garbage ? "with" : "without") << " removed elements): smallest angle "
            << before.alpha_min << " -> " << after.alpha_min << " degrees, sigma " << before.sigma << "% -> "
            << after.sigma << "%, returned iterate " << report.returned_iteration << " of " << report.iterations
            << "\n";
  mesh.collect_garbage();
  if (!CGAL::IO::write_polygon_mesh(argv[2], mesh, CGAL::parameters::stream_precision(17))) {
    std::cerr << "cannot write " << argv[2] << "\n";
    return 3;
  }
  return after.alpha_min >= before.alpha_min ? 0 : 4;
}
