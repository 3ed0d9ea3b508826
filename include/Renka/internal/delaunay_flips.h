// Lawson's edge-flip queue restoring the Delaunay angle criterion (seed 2.5).
#ifndef RENKA_INTERNAL_DELAUNAY_FLIPS_H
#define RENKA_INTERNAL_DELAUNAY_FLIPS_H

#include <Renka/internal/measures.h>
#include <Renka/internal/predicates.h>
#include <Renka/internal/vec3.h>
#include <Renka/types.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace Renka {

namespace internal {

struct Flip_options {
  Flip_guard guard = Flip_guard::dihedral;
  double fold_bound = std::sin(14.0 * 3.14159265358979323846 / 180.0) / std::sqrt(2.0);  // 28 degrees
  double cos_bend_bound = std::cos(28.0 * 3.14159265358979323846 / 180.0);  // the new pair's normals
  Sharp_side sharp;  // the quad's four sides keep their side of the sharp angle (inactive: no rule)
};

/// Fold of the quad a c b d: distance between the lines ab and cd over the
/// mean of the four sides. A planar quad gives 0; a square folded along its
/// diagonal by the angle phi between its normals gives sin(phi / 2) / sqrt(2).
inline double fold_height(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 x = cross(b - a, d - c);
  const double lx = norm(x);
  const double side = 0.25 * (norm(c - a) + norm(b - c) + norm(d - b) + norm(a - d));
  if (!(lx > 0) || !(side > 0)) return std::numeric_limits<double>::infinity();
  return std::abs(dot(x, c - a)) / lx / side;
}

/// The fold_height() of a square folded along its diagonal by `degrees`.
inline double fold_bound_from_degrees(double degrees) {
  return std::sin(0.5 * std::min(degrees, 180.0) * 3.14159265358979323846 / 180.0) / std::sqrt(2.0);
}

/// Runs Lawson's loop on `tmesh`: every edge tested with the exact
/// predicate and flipped with CGAL::Euler::flip_edge when not locally Delaunay,
/// the four edges of the new pair requeued. `pos(v)` gives a vertex position,
/// `movable(v)` whether a vertex is free (not corner, crease or fixed),
/// `edge_constrained(e)` whether the user froze an edge. Appends each flipped
/// halfedge to `log` when given (flipping them again in reverse order undoes
/// the phase); `new_edge_allowed(c, d)` may refuse the new edge cd (one that
/// leaves the input surface). Returns the number of flips.
/// Accepts every new edge (no input surface to stay close to).
struct Any_new_edge {
  template <typename Vertex>
  bool operator()(Vertex, Vertex) const { return true; }
};
template <typename TriangleMesh, typename Position, typename Movable, typename EdgeConstrained,
          typename EdgeFlag, typename NewEdgeAllowed = Any_new_edge>
std::size_t lawson_flips(TriangleMesh& tmesh, const Position& pos, const Movable& movable,
                         const EdgeConstrained& edge_constrained, EdgeFlag& queued,
                         const Flip_options& opt,
                         std::vector<typename boost::graph_traits<TriangleMesh>::halfedge_descriptor>* log = nullptr,
                         const NewEdgeAllowed& new_edge_allowed = NewEdgeAllowed()) {
  using GT = boost::graph_traits<TriangleMesh>;
  using edge_descriptor = typename GT::edge_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;

  // Every edge is tested once in storage order; a flip queues the four edges
  // of its new pair, and that queue is drained before the scan goes on.
  std::vector<edge_descriptor> stack;
  const std::size_t cap = 100 * num_edges(tmesh);
  std::size_t flips = 0;
  auto test_and_flip = [&](edge_descriptor e) {
    if (is_border(e, tmesh) || edge_constrained(e)) return;
    const halfedge_descriptor h = halfedge(e, tmesh), o = opposite(h, tmesh);
    const auto va = source(h, tmesh), vb = target(h, tmesh);
    const auto vc = target(next(h, tmesh), tmesh), vd = target(next(o, tmesh), tmesh);
    if (opt.guard == Flip_guard::seed && !movable(va) && !movable(vb)) return;
    const Vec3 &a = pos(va), &b = pos(vb), &c = pos(vc), &d = pos(vd);
    if (!should_flip(a, b, c, d)) return;
    if (opt.guard == Flip_guard::dihedral) {
      if (fold_height(a, b, c, d) > opt.fold_bound) return;
      // the new pair must face the way the old pair faced (no fold-over on a
      // quad that is not convex)
      const Vec3 old_n = cross(b - a, c - a) + cross(a - b, d - b);
      const Vec3 n1 = cross(d - c, b - c), n2 = cross(c - d, a - d);
      if (!(dot(n1, old_n) > 0) || !(dot(n2, old_n) > 0)) return;
      // nor bend more than the bound where the old pair bent less: a quad of
      // long thin triangles across a cylinder folds without a height to show it
      const double cos_new = dot(n1, n2) / (norm(n1) * norm(n2));
      const Vec3 m1 = cross(b - a, c - a), m2 = cross(a - b, d - b);
      const double cos_old = dot(m1, m2) / (norm(m1) * norm(m2));
      if (cos_new < std::min(cos_old, opt.cos_bend_bound)) return;
      const double before = std::max(cos_smallest_angle(a, b, c), cos_smallest_angle(b, a, d));
      const double after = std::max(cos_smallest_angle(c, d, b), cos_smallest_angle(d, c, a));
      if (after > before) return;  // the pair's smallest angle would shrink
      // nor carry one of the quad's four sides across the sharp angle with the
      // triangle beyond (a side of a flat triangle has no bend to keep)
      if (opt.sharp.active()) {
        const double l1 = norm(n1), l2 = norm(n2), k1 = norm(m1), k2 = norm(m2);
        const std::pair<halfedge_descriptor, int> sides[] = {{next(h, tmesh), 0}, {prev(h, tmesh), 1},
                                                             {next(o, tmesh), 2}, {prev(o, tmesh), 3}};
        for (const auto& [g, k] : sides) {
          const halfedge_descriptor out = opposite(g, tmesh);
          if (is_border(out, tmesh)) continue;
          const Vec3 &p = pos(source(out, tmesh)), &q = pos(target(out, tmesh)), &x = pos(target(next(out, tmesh), tmesh));
          const Vec3 beyond = cross(q - p, x - p);
          const double lb = norm(beyond);
          const Vec3& y = pos(target(next(g, tmesh), tmesh));  // the quad's apex beside this side
          if (!Sharp_side::has_normal(lb, norm2(q - p) + norm2(x - p) + norm2(x - q)) ||
              !Sharp_side::has_normal(k < 2 ? k1 : k2, norm2(q - p) + norm2(y - p) + norm2(y - q)))
            continue;
          const double was = dot(k < 2 ? m1 : m2, beyond) / ((k < 2 ? k1 : k2) * lb);
          const double will = dot(k == 0 || k == 3 ? n1 : n2, beyond) / ((k == 0 || k == 3 ? l1 : l2) * lb);
          if (!opt.sharp.keeps(was, will)) return;
        }
      }
    }
    if (vc == vd || halfedge(vc, vd, tmesh).second) return;  // unflippable
    if (!new_edge_allowed(vc, vd)) return;
    CGAL::Euler::flip_edge(h, tmesh);
    if (log) log->push_back(h);
    ++flips;
    for (halfedge_descriptor g : {next(h, tmesh), prev(h, tmesh), next(o, tmesh), prev(o, tmesh)}) {
      const edge_descriptor f = edge(g, tmesh);
      if (!get(queued, f)) {
        put(queued, f, true);
        stack.push_back(f);
      }
    }
  };
  for (edge_descriptor e : edges(tmesh)) {  // flips keep the set of edges
    if (flips >= cap) break;
    test_and_flip(e);
    while (!stack.empty() && flips < cap) {
      const edge_descriptor f = stack.back();
      stack.pop_back();
      put(queued, f, false);
      test_and_flip(f);
    }
  }
  for (const edge_descriptor& e : stack) put(queued, e, false);
  return flips;
}

}  // namespace internal
}  // namespace Renka

#endif
