// One outer iteration of ours (2 sweeps + flips, uniform area) beside one
// iteration of CGAL's tangential_relaxation and of angle_and_area_smoothing
// (angle only), on the same random sphere, in the same process. Prints
// medians of fresh-copy runs and the ratios between them.
//
//   sweep_benchmark [vertices=100000] [repetitions=5]
#include "support/generators.h"

#include <Renka/smooth_mesh.h>

#include <CGAL/Polygon_mesh_processing/angle_and_area_smoothing.h>
#include <CGAL/Polygon_mesh_processing/tangential_relaxation.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <vector>

namespace PMP = CGAL::Polygon_mesh_processing;
using Renka_test::Mesh;

static double median_seconds(const Mesh& input, int reps, const std::function<void(Mesh&)>& run) {
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    Mesh m = input;
    const auto t0 = std::chrono::steady_clock::now();
    run(m);
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 100000;
  const int reps = argc > 2 ? std::atoi(argv[2]) : 5;
  const Mesh sphere = Renka_test::random_sphere(n, 42);
  std::printf("random sphere: %zu vertices, %zu faces, median of %d runs\n", sphere.number_of_vertices(),
              sphere.number_of_faces(), reps);

  Renka::Smoothing_report last;
  const double ours = median_seconds(sphere, reps, [&](Mesh& m) {
    last = Renka::smooth_mesh(m, Renka::parameters::method(Renka::Method::uniform_area).number_of_iterations(1));
  });
  const double ours_seed = median_seconds(sphere, reps, [&](Mesh& m) {
    Renka::smooth_mesh(m, Renka::parameters::seed_settings().method(Renka::Method::uniform_area).number_of_iterations(1));
  });
  const double ours_mt = median_seconds(sphere, reps, [&](Mesh& m) {
    Renka::smooth_mesh(m, Renka::parameters::method(Renka::Method::uniform_area).number_of_iterations(1).number_of_threads(0));
  });
  const double relax = median_seconds(sphere, reps, [](Mesh& m) {
    PMP::tangential_relaxation(m, CGAL::parameters::number_of_iterations(1));
  });
  const double angle = median_seconds(sphere, reps, [](Mesh& m) {
    PMP::angle_and_area_smoothing(m, CGAL::parameters::number_of_iterations(1).use_area_smoothing(false));
  });
  // marginal cost of an iteration, set-up excluded: (T(6 iterations) - T(1)) / 5, for both
  Renka::Smoothing_report six;
  const double ours6 = median_seconds(sphere, reps, [&](Mesh& m) {
    six = Renka::smooth_mesh(m, Renka::parameters::method(Renka::Method::uniform_area)
                                    .number_of_iterations(6)
                                    .convergence_tolerance(0.0));
  });
  const double relax6 = median_seconds(sphere, reps, [](Mesh& m) {
    PMP::tangential_relaxation(m, CGAL::parameters::number_of_iterations(6));
  });
  std::printf("%-52s %9.4f s\n", "ours: 1 iteration (2 sweeps + flips), defaults", ours);
  std::printf("%-52s %9.4f s\n", "ours: 1 iteration, seed settings", ours_seed);
  std::printf("%-52s %9.4f s\n", "ours: 1 iteration, multicolour on all cores", ours_mt);
  std::printf("%-52s %9.4f s\n", "CGAL tangential_relaxation, 1 iteration", relax);
  std::printf("%-52s %9.4f s\n", "CGAL angle_and_area_smoothing (angle only), 1 it.", angle);
  std::printf("breakdown of the last run of ours: smoothing %.4f s, flips %.4f s (%zu flips), total %.4f s\n",
              last.seconds_smoothing, last.seconds_flips, last.flips, last.seconds_total);
  std::printf("ratio ours / tangential_relaxation:   %.2f\n", ours / relax);
  std::printf("ratio ours / angle_and_area_smoothing: %.2f\n", ours / angle);
  std::printf("ratio ours on all cores / tangential_relaxation: %.2f\n", ours_mt / relax);
  std::printf("marginal cost of one more iteration: ours %.4f s (%d iterations ran), tangential_relaxation %.4f s, "
              "ratio %.2f\n",
              (ours6 - ours) / 5, six.iterations, (relax6 - relax) / 5, (ours6 - ours) / (relax6 - relax));
  std::printf("speed-up over the seed's 34 s per iteration per 100K vertices: %.0fx\n",
              34.0 * (double(n) / 100000.0) / ours);
  return 0;
}
