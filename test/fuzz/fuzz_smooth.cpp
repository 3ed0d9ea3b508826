// libFuzzer target: an OFF file, read and checked as the tool does, then
// smoothed; any crash, sanitizer report or broken invariant is a finding.
//   bash scripts/fuzz.sh [seconds]
#include "../../src/mesh_io.h"

#include <Renka/smooth_mesh.h>


#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace renka_cli;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polys;
  bool ok = true;
  try {  // the tool's own OFF reader
    read_off_soup(in, size, points, polys);
  } catch (const Bad_input&) {
    return 0;
  }
  if (!ok || points.size() > 20000 || polys.size() > 40000) return 0;  // bounded work per input
  try {
    check_soup(points, polys);
  } catch (const Bad_input&) {
    return 0;
  }
  Mesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polys, mesh);
  const std::size_t nv = mesh.number_of_vertices(), nf = mesh.number_of_faces();
  try {
    Renka::smooth_mesh(mesh, Renka::parameters::number_of_iterations(2).check_validity(true));
  } catch (const Renka::Invalid_input&) {
    return 0;
  }
  if (mesh.number_of_vertices() != nv || mesh.number_of_faces() != nf) std::abort();
  for (auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) std::abort();
  }
  return 0;
}
