// The basic call: read a triangle mesh, smooth it with the defaults, write it.
//   basic_smoothing IN.off OUT.off
#include <Renka/quality.h>
#include <Renka/smooth_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: basic_smoothing IN OUT\n";
    return 1;
  }
  Mesh mesh;
  if (!CGAL::Polygon_mesh_processing::IO::read_polygon_mesh(argv[1], mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "cannot read a triangle mesh from " << argv[1] << "\n";
    return 2;
  }
  const Renka::Mesh_quality before = Renka::mesh_quality(mesh);
  const Renka::Smoothing_report report = Renka::smooth_mesh(mesh);  // hybrid, features at 60 degrees
  const Renka::Mesh_quality after = Renka::mesh_quality(mesh);
  std::cout << "smallest angle " << before.alpha_min << " -> " << after.alpha_min << " degrees, "
            << report.iterations << " iterations, " << report.corners << " corners, " << report.creases
            << " creases\n";
  if (!CGAL::IO::write_polygon_mesh(argv[2], mesh, CGAL::parameters::stream_precision(17))) {
    std::cerr << "cannot write " << argv[2] << "\n";
    return 3;
  }
  return after.alpha_min >= before.alpha_min ? 0 : 4;  // never worse than the input
}
