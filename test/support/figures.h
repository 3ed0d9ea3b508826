// Figures the tests and the benchmarks share, beside Renka::mesh_quality.
#ifndef RENKA_TEST_FIGURES_H
#define RENKA_TEST_FIGURES_H

#include <CGAL/Kernel/global_functions.h>

#include <algorithm>
#include <cstddef>

namespace Renka_test {

/// The fraction of the triangles of `m` whose smallest angle is under 30 degrees.
template <typename Mesh>
double fraction_under_30(const Mesh& m) {
  std::size_t n = 0, under = 0;
  for (auto f : m.faces()) {
    const auto h = m.halfedge(f);
    const auto &a = m.point(m.source(h)), &b = m.point(m.target(h)), &c = m.point(m.target(m.next(h)));
    under += std::min({CGAL::approximate_angle(b, a, c), CGAL::approximate_angle(a, b, c),
                       CGAL::approximate_angle(a, c, b)}) < 30.0;
    ++n;
  }
  return n ? double(under) / double(n) : 0.0;
}

}  // namespace Renka_test

#endif
