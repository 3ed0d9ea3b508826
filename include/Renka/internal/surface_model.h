// The input surface, kept for the whole run: its triangles and its feature
// segments. A moved vertex is projected back onto it near where it was (a
// local walk from the triangle or segment it was last projected onto), never
// onto the globally closest point, which can jump across a thin part.
#ifndef RENKA_INTERNAL_SURFACE_MODEL_H
#define RENKA_INTERNAL_SURFACE_MODEL_H

#include <Renka/internal/threads.h>
#include <Renka/internal/vec3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace Renka {
namespace internal {

/// Closest point to p on the segment ab.
inline Vec3 closest_point_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double l = norm2(ab);
  if (!(l > 0)) return a;
  return a + std::clamp(dot(p - a, ab) / l, 0.0, 1.0) * ab;
}

/// Where on a triangle its point closest to a given point lies: at corner k
/// (0, 1, 2), on the side opposite corner k, inside, or, the triangle
/// degenerate, on one of its sides.
enum class Foot : std::uint8_t { corner0, corner1, corner2, side0, side1, side2, inside, degenerate };

/// Closest point to p on the triangle abc, by the regions of its corners,
/// edges and face (C. Ericson, Real-Time Collision Detection, 2005, 5.1.5);
/// a degenerate triangle falls back to its sides. `where` tells which region.
inline Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, Foot& where) {
  // a flat triangle, or one with two corners at one point (where the regions
  // below divide by zero): the nearest point of its sides
  auto sides = [&] {
    where = Foot::degenerate;
    const Vec3 q[3] = {closest_point_on_segment(p, a, b), closest_point_on_segment(p, b, c),
                       closest_point_on_segment(p, c, a)};
    return *std::min_element(q, q + 3, [&](const Vec3& x, const Vec3& y) { return norm2(x - p) < norm2(y - p); });
  };
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return where = Foot::corner0, a;
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return where = Foot::corner1, b;
  const double vc = d1 * d4 - d3 * d2;
  // d1 - d3 = |ab|^2, d2 - d6 = |ac|^2 and (d4 - d3) + (d5 - d6) = |bc|^2 in arithmetic
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return d1 - d3 > 0 ? (where = Foot::side2, a + (d1 / (d1 - d3)) * ab) : sides();
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return where = Foot::corner2, c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return d2 - d6 > 0 ? (where = Foot::side1, a + (d2 / (d2 - d6)) * ac) : sides();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double l = (d4 - d3) + (d5 - d6);
    return l > 0 ? (where = Foot::side0, b + ((d4 - d3) / l) * (c - b)) : sides();
  }
  const double sum = va + vb + vc;
  if (!(sum > 0)) return sides();
  where = Foot::inside;
  return a + (vb / sum) * ab + (vc / sum) * ac;
}

/// The same point; `interior` tells whether it lies inside the triangle, off its sides.
inline Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, bool& interior) {
  Foot where;
  const Vec3 q = closest_point_on_triangle(p, a, b, c, where);
  interior = where == Foot::inside;
  return q;
}

/// CSR lists of the elements (triangles, segments) at each of `nv` vertices:
/// element indices of vertex v are of[begin[v] .. begin[v + 1]).
template <typename Elements, typename Indices>
void incident_elements(const Elements& elems, std::size_t nv, Indices& begin, Indices& of) {
  begin.assign(nv + 1, 0);
  for (const auto& e : elems)
    for (Index v : e) ++begin[v + 1];
  for (std::size_t i = 0; i < nv; ++i) begin[i + 1] += begin[i];
  of.resize(begin.back());
  Indices fill(begin.begin(), begin.end() - 1);
  for (std::size_t k = 0; k < elems.size(); ++k)
    for (Index v : elems[k]) of[fill[v]++] = Index(k);
}

class Surface_model {
 public:
  /// The input: positions by vertex index, the triangles smoothed and the
  /// feature segments (vertex index pairs). With `by_vertex` the triangles are
  /// stored by their smallest vertex, so that a walk reads triangles near in
  /// space near in memory when the vertices are numbered so (the run numbers
  /// large meshes along a Morton curve), whatever the face order.
  Surface_model(const std::vector<Vec3>& pos, const std::vector<std::array<Index, 3>>& tri,
                const std::vector<std::array<Index, 2>>& segments, bool by_vertex = false)
      : Surface_model(Big_vector<Vec3>(pos.begin(), pos.end()), tri, segments, by_vertex) {}
  /// The same, keeping `pos` itself (the run's input positions: no second copy).
  Surface_model(Big_vector<Vec3>&& pos, const std::vector<std::array<Index, 3>>& tri,
                const std::vector<std::array<Index, 2>>& segments, bool by_vertex = false)
      : pos_(std::move(pos)), seg_(segments.begin(), segments.end()) {
    if (by_vertex) sort_by_smallest_vertex(tri);
    else tri_.assign(tri.begin(), tri.end());
    incident_elements(tri_, pos_.size(), tri_begin_, tri_of_);
    incident_elements(seg_, pos_.size(), seg_begin_, seg_of_);
    make_balls();
    mark_flat();
  }

  /// The input's positions, by vertex.
  const Big_vector<Vec3>& positions() const { return pos_; }

  /// A triangle, and a feature segment, at vertex i of the input (else no_index).
  Index face_at(Index i) const { return tri_begin_[i] < tri_begin_[i + 1] ? tri_of_[tri_begin_[i]] : no_index; }
  Index segment_at(Index i) const { return seg_begin_[i] < seg_begin_[i + 1] ? seg_of_[seg_begin_[i]] : no_index; }

  /// The point of the input surface nearest to p around triangle `face`,
  /// which becomes the triangle of that point: the foot of p on `face` when it
  /// falls inside it; else, when the surface is flat around `face`, the
  /// first foot inside a triangle that steps from the nearest point so far
  /// reach (across the side it lies on, or around the corner it is at), when
  /// it is flat around that triangle too; else the nearest point of the
  /// triangles around `face` (walk).
  Vec3 project_to_surface(const Vec3& p, Index& face) const {
    Foot where;
    const Vec3 q = closest_on(face, p, where);
    if (where == Foot::inside) return q;
    const Far_triangle far{ball_.data(), slack_};
    Vec3 foot = q;
    Index at = face;
    // steps from a bent place seldom end at a flat one: the walk at once
    if (flat_[face] && step_to_foot(p, foot, at, where, far) && flat_[at]) {
      face = at;
      return foot;
    }
    bool interior;
    return walk(p, q, face, tri_, tri_begin_, tri_of_, [&](Index t) { return closest_on(t, p, interior); }, far);
  }
  /// The distance from p to the input near triangle `face`: the walk's from
  /// there, whatever p's foot on it (project_to_surface stops at a foot
  /// inside `face`, right for a point that moved a little from there, not
  /// for one that may lie over another part of the input). When p lies
  /// within `enough` of `face` itself, that distance (the walk could only
  /// find less: the caller asks whether p is that near).
  double distance_around(const Vec3& p, Index face, double enough = -1) const {
    bool interior;
    const Vec3 at_face = closest_on(face, p, interior);
    const double d = norm(at_face - p);
    if (d <= enough) return d;
    const Far_triangle far{ball_.data(), slack_};
    return norm(walk(p, at_face, face, tri_, tri_begin_, tri_of_, [&](Index t) { return closest_on(t, p, interior); },
                     far) - p);
  }
  /// Whether the surface is flat around triangle t (mark_flat): where the
  /// projection takes the steps' foot without the walk.
  bool flat(Index t) const { return flat_[t] != 0; }
  /// A triangle of the input at an end of feature segment `segment`.
  Index face_at_segment(Index segment) const { return face_at(seg_[segment][0]); }
  /// An upper bound on the distance from p to the input: its distance to `face`.
  double distance_bound(const Vec3& p, Index face) const {
    bool interior;
    return norm(closest_on(face, p, interior) - p);
  }
  /// The point of the input's feature polylines nearest to p around `segment`.
  Vec3 project_to_feature(const Vec3& p, Index& segment) const {
    auto closest = [&](Index s) { return closest_point_on_segment(p, pos_[seg_[s][0]], pos_[seg_[s][1]]); };
    return walk(p, closest(segment), segment, seg_, seg_begin_, seg_of_, closest, Never_far{});
  }

 private:
  /// A ball around each triangle, in single precision: centre and a radius
  /// rounded up past the triangle's farthest corner and the centre's rounding.
  struct Ball {
    float x, y, z, r;
  };

  /// Whether no point that closest_on() computes on triangle t can lie at most
  /// `reach` from p: p is farther than `reach` plus the slack beyond t's ball.
  /// A walk need not measure such a triangle; it takes only a nearer one.
  struct Far_triangle {
    const Ball* ball;
    double slack;
    bool operator()(Index t, const Vec3& p, double reach) const {
      const Ball& b = ball[t];
      const double dx = p.x - b.x, dy = p.y - b.y, dz = p.z - b.z, l = double(b.r) + slack + reach;
      return dx * dx + dy * dy + dz * dz > l * l * (1 + 1e-9);
    }
  };
  /// A walk over segments measures every one.
  struct Never_far {
    bool operator()(Index, const Vec3&, double) const { return false; }
  };

  /// Sorts the triangles by (smallest vertex, first, second, third vertex):
  /// a counting sort by the smallest vertex, then each vertex's few
  /// triangles by the rest (the order of std::sort by that key, in linear time).
  void sort_by_smallest_vertex(const std::vector<std::array<Index, 3>>& tri) {
    auto low = [](const std::array<Index, 3>& t) { return std::min({t[0], t[1], t[2]}); };
    Big_vector<Index> start(pos_.size() + 1, 0);
    for (const auto& t : tri) ++start[low(t) + 1];
    for (std::size_t v = 0; v < pos_.size(); ++v) start[v + 1] += start[v];
    tri_.resize(tri.size());
    Big_vector<Index> fill(start.begin(), start.end() - 1);
    for (const auto& t : tri) tri_[fill[low(t)]++] = t;
    for (std::size_t v = 0; v < pos_.size(); ++v)
      std::sort(tri_.begin() + start[v], tri_.begin() + start[v + 1]);  // the smallest vertex is v in all
  }

  void make_balls() {
    double magnitude = 0;  // of the triangles' corners: an isolated vertex is never measured
    for (const auto& t : tri_)
      for (Index v : t) magnitude = std::max({magnitude, std::abs(pos_[v].x), std::abs(pos_[v].y), std::abs(pos_[v].z)});
    // a point that closest_on() computes lies within some units of 2^-53 of
    // the coordinates' magnitude from its triangle: 1e-9 of it is far more
    slack_ = 1e-9 * magnitude;
    ball_.resize(tri_.size());
    for (std::size_t t = 0; t < tri_.size(); ++t) {
      const Vec3 &a = pos_[tri_[t][0]], &b = pos_[tri_[t][1]], &c = pos_[tri_[t][2]];
      const Vec3 m = (1.0 / 3.0) * (a + b + c);
      Ball& ball = ball_[t];
      ball.x = float(m.x);
      ball.y = float(m.y);
      ball.z = float(m.z);
      const Vec3 centre(ball.x, ball.y, ball.z);
      const double r = std::max({norm(a - centre), norm(b - centre), norm(c - centre)});
      ball.r = std::nextafter(float(r * (1 + 1e-6)), std::numeric_limits<float>::infinity());
      if (!std::isfinite(ball.r) || !std::isfinite(ball.x) || !std::isfinite(ball.y) || !std::isfinite(ball.z))
        ball = {0, 0, 0, std::numeric_limits<float>::infinity()};  // past float's range: never far
    }
  }

  /// The largest angle between the normals of the triangles at a vertex and
  /// the first of them for which the surface counts as flat there (the
  /// triangles at the corners of a triangle flat at all three then lie within
  /// twice that of its normal). Where the surface bends so little, a foot
  /// inside a triangle is the nearest point of the triangles around, as the
  /// walk finds it, but for rounding (test
  /// SurfaceModel.StepsToTheFootEndWhereTheWalkEndsOnASmoothSurface), and
  /// the steps to it need no walk; at a bend, where a point can lie over two
  /// faces, the walk decides.
  static constexpr double flat_degrees = 2.0;

  /// By triangle: whether the surface is flat at its three corners (a
  /// triangle with no normal is flat at none of its corners).
  void mark_flat() {
    auto unit_normal = [&](Index t) {
      const Vec3 n = area_vector(pos_[tri_[t][0]], pos_[tri_[t][1]], pos_[tri_[t][2]]);
      const double l = norm(n);
      return l > 0 && std::isfinite(l) ? (1.0 / l) * n : Vec3();
    };
    const double bound = std::cos(flat_degrees * 3.14159265358979323846 / 180.0);
    std::vector<std::uint8_t> flat_at(pos_.size(), 0);
    for (std::size_t v = 0; v < pos_.size(); ++v) {
      if (tri_begin_[v] == tri_begin_[v + 1]) continue;
      const Vec3 first = unit_normal(tri_of_[tri_begin_[v]]);
      bool flat = true;
      for (Index j = tri_begin_[v] + 1; j < tri_begin_[v + 1] && flat; ++j)
        flat = dot(first, unit_normal(tri_of_[j])) >= bound;
      flat_at[v] = flat && norm2(first) > 0;
    }
    flat_.resize(tri_.size());
    for (std::size_t t = 0; t < tri_.size(); ++t) flat_[t] = flat_at[tri_[t][0]] && flat_at[tri_[t][1]] && flat_at[tri_[t][2]];
  }

  template <typename Where>
  Vec3 closest_on(Index t, const Vec3& p, Where& where) const {
    return closest_point_on_triangle(p, pos_[tri_[t][0]], pos_[tri_[t][1]], pos_[tri_[t][2]], where);
  }

  /// From triangle `face`, whose point q nearest to p lies `where` on it (not
  /// inside), steps to the strictly nearest triangle among those across that
  /// side, or around that corner, while the foot is not inside it: true when
  /// it comes to a foot inside a triangle (then `face` and q are that
  /// triangle and foot), false when no step gets nearer, after a few steps or
  /// on a degenerate triangle (then they are the nearest so far, for the
  /// walk). A point moved a little from a vertex reaches the triangle under
  /// it in a step or two, each measuring a triangle or a fan, where the walk
  /// would measure the fans of three corners and then of the next triangle's.
  template <typename Far>
  bool step_to_foot(const Vec3& p, Vec3& q, Index& face, Foot where, const Far& far) const {
    double best_d = norm2(q - p);
    for (int step = 0; step < 4 && where != Foot::degenerate; ++step) {
      const std::array<Index, 3>& t = tri_[face];
      const int k = int(where);  // corner k, or the side opposite corner k - 3
      const bool corner = k < 3;
      // the fan read: the corner's, or that of a side's first end, whose
      // triangles across the side hold its second end
      const Index v = corner ? t[std::size_t(k)] : t[std::size_t((k - 3 + 1) % 3)];
      const Index w = corner ? no_index : t[std::size_t((k - 3 + 2) % 3)];
      if (tri_begin_[v + 1] - tri_begin_[v] > max_fan) return false;
      const Index from = face;
      const double reach = std::sqrt(best_d);
      Foot best_where = where;
      for (Index j = tri_begin_[v]; j < tri_begin_[v + 1]; ++j) {
        const Index u = tri_of_[j];
        if (u == from) continue;
        if (!corner && tri_[u][0] != w && tri_[u][1] != w && tri_[u][2] != w) continue;
        if (far(u, p, reach)) continue;
        Foot at;
        const Vec3 x = closest_on(u, p, at);
        const double d = norm2(x - p);
        if (d < best_d) {
          best_d = d;
          q = x;
          face = u;
          best_where = at;
        }
      }
      if (face == from) return false;
      if (best_where == Foot::inside) return true;
      where = best_where;
    }
    return false;
  }

  /// A vertex with more elements than this is passed over by the walk (its
  /// neighbours across edges are still reached through the other corners), so
  /// that a projection near a vertex of high valence costs O(1), not O(valence).
  static constexpr Index max_fan = 64;

  /// From element `home`, moves to the nearest element among those sharing a
  /// vertex with it while that gets closer (a few steps: moves are small).
  /// Each element is measured once per vertex fan: after a step, only the fans
  /// of the vertices that the new element does not share with the old one are
  /// read, since the others held nothing nearer than the nearest so far.
  /// `far(e, p, reach)` tells that element e holds no point within `reach`
  /// of p, so that it need not be measured (the walk ends the same).
  /// `at_home` is closest(home).
  template <std::size_t N, typename Closest, typename Far>
  static Vec3 walk(const Vec3& p, const Vec3& at_home, Index& home, const Big_vector<std::array<Index, N>>& elems,
                   const Big_vector<Index>& begin, const Big_vector<Index>& of, const Closest& closest,
                   const Far& far) {
    Vec3 best = at_home;
    double best_d = norm2(best - p), reach = std::sqrt(best_d);
    std::array<Index, N> read{};  // the vertices whose fans were read
    std::size_t nread = 0;
    for (int step = 0; step < 8; ++step) {
      const Index from = home;
      std::array<Index, N> now{};
      std::size_t nnow = 0;
      for (Index v : elems[from]) {
        now[nnow++] = v;
        if (std::find(read.begin(), read.begin() + std::ptrdiff_t(nread), v) != read.begin() + std::ptrdiff_t(nread))
          continue;
        if (begin[v + 1] - begin[v] > max_fan) continue;
        for (Index k = begin[v]; k < begin[v + 1]; ++k) {
          if (of[k] == from || far(of[k], p, reach)) continue;
          const Vec3 q = closest(of[k]);
          const double d = norm2(q - p);
          if (d < best_d) {
            best_d = d;
            reach = std::sqrt(d);
            best = q;
            home = of[k];
          }
        }
      }
      if (home == from) break;
      read = now;
      nread = nnow;
    }
    return best;
  }

  Big_vector<Vec3> pos_;
  Big_vector<std::array<Index, 3>> tri_;
  Big_vector<std::array<Index, 2>> seg_;
  Big_vector<Index> tri_begin_, tri_of_, seg_begin_, seg_of_;
  Big_vector<Ball> ball_;  // by triangle
  Big_vector<std::uint8_t> flat_;  // by triangle: mark_flat()
  double slack_ = 0;        // how far a computed closest point may lie off its triangle
};

}  // namespace internal
}  // namespace Renka

#endif
