// Feature-size density on a large random sphere: seconds and peak memory,
// beside the construction of the same Delaunay triangulation alone, in the
// same process; and the curvature density for comparison.
//
//   density_benchmark [vertices=1000000 | FILE.off]   (a file: its vertices, for a sphere written once
//                                                     by scale_benchmark N write FILE.off)
#include "support/generators.h"

#include <Renka/density.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/resource.h>

using Renka_test::Mesh;

static double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
static double peak_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // each line as it comes, into a file too
  const std::string arg = argc > 1 ? argv[1] : "1000000";
  auto t0 = std::chrono::steady_clock::now();
  Mesh sphere;
  if (arg.find_first_not_of("0123456789") == std::string::npos) {
    sphere = Renka_test::random_sphere(std::strtoul(arg.c_str(), nullptr, 10), 7);
  } else if (!CGAL::IO::read_polygon_mesh(arg, sphere)) {
    std::fprintf(stderr, "density_benchmark: cannot read %s\n", arg.c_str());
    return 1;
  }
  std::printf("%s: %zu vertices (%.1f s to make or read), peak %.0f MiB\n", arg.c_str(), sphere.number_of_vertices(),
              seconds_since(t0), peak_mib());

  std::vector<Renka::internal::Vec3> pos;
  for (auto v : sphere.vertices()) {
    const auto& p = sphere.point(v);
    pos.emplace_back(p.x(), p.y(), p.z());
  }
  using PT = Renka::internal::Pole_triangulation;
  double t_dt;
  {
    const PT::Input pts = PT::input(pos);
    t0 = std::chrono::steady_clock::now();
    PT::DT dt;
    PT::build(dt, pts);
    t_dt = seconds_since(t0);
    std::printf("Delaunay_triangulation_3 alone: %.2f s, %zu cells, peak %.0f MiB\n", t_dt, dt.number_of_cells(),
                peak_mib());
  }
  Mesh m = sphere;
  auto density = m.add_property_map<Mesh::Vertex_index, double>("v:d", 0.0).first;
  t0 = std::chrono::steady_clock::now();
  Renka::feature_size_density(m, density);
  const double t_fs = seconds_since(t0);
  std::printf("feature_size_density: %.2f s (triangulation + poles + clamp), peak %.0f MiB\n", t_fs, peak_mib());
  std::printf("pole pass on top of the triangulation: %.0f%% (goal: at most 50%%)\n", 100.0 * (t_fs - t_dt) / t_dt);
  t0 = std::chrono::steady_clock::now();
  Renka::curvature_density(m, density);
  std::printf("curvature_density: %.2f s\n", seconds_since(t0));
  std::printf("(the triangulation built on one thread: CGAL's parallel insertion is not the same on every run)\n");
  return 0;
}
