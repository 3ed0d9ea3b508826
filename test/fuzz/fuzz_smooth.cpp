// libFuzzer target: an OFF file, read and checked as the tool does, then
// smoothed; any crash, sanitizer report or broken invariant is a finding.
//   bash scripts/fuzz.sh [seconds]
#include "../../src/mesh_io.h"

#include <Renka/smooth_mesh.h>


#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace renka_cli;
  renka_io::Soup soup;
  std::vector<std::uint32_t> twin;
  try {  // the tool's own OFF reader and check
    soup = renka_io::parse_off(std::string_view(reinterpret_cast<const char*>(data), size));
    if (soup.points.size() > 20000 || soup.triangles.size() > 40000) return 0;  // bounded work per input
    twin = check_soup(soup);
  } catch (const Bad_input&) {
    return 0;
  }
  Mesh mesh;
  build_mesh(soup, twin, mesh);  // as the tool builds it
  if (!CGAL::is_valid_polygon_mesh(mesh) && std::none_of(mesh.vertices().begin(), mesh.vertices().end(),
                                                         [&](Mesh::Vertex_index v) { return mesh.is_isolated(v); }))
    std::abort();  // check_soup accepted what is not a mesh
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
