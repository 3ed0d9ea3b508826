// Feature-size density on a large random sphere: seconds and peak memory,
// beside the construction of the same Delaunay triangulation alone, in the
// same process; and the curvature density for comparison.
//
//   density_benchmark [vertices=1000000]
#include "support/generators.h"

#include <Renka/density.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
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
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 1000000;
  auto t0 = std::chrono::steady_clock::now();
  const Mesh sphere = Renka_test::random_sphere(n, 7);
  std::printf("random sphere: %zu vertices (%.1f s to make), peak %.0f MiB\n", sphere.number_of_vertices(),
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
#ifdef CGAL_LINKED_WITH_TBB
  std::printf("(triangulation built in parallel with TBB)\n");
#endif
  return 0;
}
