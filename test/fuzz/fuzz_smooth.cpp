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
  renka_io::Soup soup;
  try {  // the tool's own OFF reader and check
    soup = renka_io::parse_off(std::string_view(reinterpret_cast<const char*>(data), size));
    if (soup.points.size() > 20000 || soup.triangles.size() > 40000) return 0;  // bounded work per input
    check_soup(soup);
  } catch (const Bad_input&) {
    return 0;
  }
  std::vector<Point> points;
  for (const auto& p : soup.points) points.emplace_back(p[0], p[1], p[2]);
  Mesh mesh;
  build_mesh(points, soup.triangles, mesh);  // as the tool builds it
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
