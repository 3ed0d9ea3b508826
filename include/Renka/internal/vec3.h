// Small fixed-size vector algebra used by the hot loops (no allocation).
#ifndef RENKA_INTERNAL_VEC3_H
#define RENKA_INTERNAL_VEC3_H

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdint>
#include <vector>

// The star kernel's steps are separate functions for reading and testing, but
// one vertex's move in the hot loop: they are inlined into it, as one function.
#if defined(__GNUC__) || defined(__clang__)
#define RENKA_HOT_INLINE inline __attribute__((always_inline))
#elif defined(_MSC_VER)
#define RENKA_HOT_INLINE __forceinline
#else
#define RENKA_HOT_INLINE inline
#endif

namespace Renka {
namespace internal {

/// A vertex index into the flat arrays of a run.
using Index = std::uint32_t;
/// No vertex, triangle or segment.
constexpr Index no_index = Index(-1);

struct Vec3 {
  double x = 0, y = 0, z = 0;
  Vec3() = default;
  constexpr Vec3(double a, double b, double c) : x(a), y(b), z(c) {}
  Vec3& operator+=(const Vec3& o) { x += o.x; y += o.y; z += o.z; return *this; }
  Vec3& operator-=(const Vec3& o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
  Vec3& operator*=(double s) { x *= s; y *= s; z *= s; return *this; }
};

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline Vec3 operator*(const Vec3& a, double s) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm2(const Vec3& a) { return dot(a, a); }
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
/// seed eq. (1): twice the area vector (b - a) x (c - a) of the triangle (a, b, c);
/// A_k(v0) is that of (v0, v_k, v_{k+1}), and the vertex normal is their sum.
inline Vec3 area_vector(const Vec3& a, const Vec3& b, const Vec3& c) { return cross(b - a, c - a); }
inline bool is_finite(const Vec3& a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

/// An axis-aligned box, empty until a point is added.
struct Box3 {
  Vec3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  bool empty() const { return !(lo.x <= hi.x); }
  void add(const Vec3& p) {
    lo = Vec3(std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z));
    hi = Vec3(std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z));
  }
  void add(const Box3& b) {
    if (b.empty()) return;
    add(b.lo);
    add(b.hi);
  }
  double diagonal() const { return empty() ? 0 : norm(hi - lo); }
  /// The box's largest extent along an axis.
  double largest_side() const {
    const Vec3 d = hi - lo;
    return std::fmax(d.x, std::fmax(d.y, d.z));
  }
  /// The squared distance from p to the box (0 inside).
  double squared_distance(const Vec3& p) const {
    auto gap = [](double t, double a, double b) { return std::max({a - t, 0.0, t - b}); };
    const double x = gap(p.x, lo.x, hi.x), y = gap(p.y, lo.y, hi.y), z = gap(p.z, lo.z, hi.z);
    return x * x + y * y + z * z;
  }
};

/// The diagonal of the bounding box of `pos`.
inline double bbox_diagonal(const std::vector<Vec3>& pos) {
  Box3 box;
  for (const Vec3& p : pos) box.add(p);
  return box.diagonal();
}

/// The diagonal of the bounding box of the corners of the triangles `tri`
/// (indices into `pos`): isolated vertices, which a run keeps and never moves,
/// set no scale of its figures.
template <typename Triangles>
double bbox_diagonal(const std::vector<Vec3>& pos, const Triangles& tri) {
  Box3 box;
  for (const auto& t : tri)
    for (const auto v : t) box.add(pos[v]);
  return box.diagonal();
}

/// By vertex of `n`: whether it is a corner of one of the triangles `tri`.
template <typename Triangles>
std::vector<std::uint8_t> corner_flags(std::size_t n, const Triangles& tri) {
  std::vector<std::uint8_t> on(n, 0);
  for (const auto& t : tri)
    for (const auto v : t) on[v] = 1;
  return on;
}

/// The diagonal of the triangles' corners, or of all of `pos` when there is no triangle.
template <typename Triangles>
double surface_diagonal(const std::vector<Vec3>& pos, const Triangles& tri) {
  return tri.empty() ? bbox_diagonal(pos) : bbox_diagonal(pos, tri);
}

/// The frame a run computes in: user coordinates translated to the centre of
/// the bounding box of the surface's vertices (of_surface; a Smoother: those
/// on a face) and scaled by a power of two to an extent in [1, 2)
/// (below 1 only for an extent below 2^-1022), so
/// that the same mesh at any scale gives the same result to rounding and no
/// squared area overflows or underflows. Scaling by a power of two is exact.
struct Unit_frame {
  Vec3 centre;
  double scale = 1;  ///< unit = (user - centre) * scale
  /// The frame of the bounding box of `points` (any finite coordinates).
  template <typename Range>
  static Unit_frame of(const Range& points) {
    return of(points, [](std::size_t) { return true; });
  }
  /// The frame of the bounding box of the points i of `points` that
  /// `counts(i)` tells: the surface's, not that of isolated vertices, which
  /// nothing measures (one 1e16 widths off rounded a unit sphere's
  /// coordinates to 2 in the frame of all the points).
  template <typename Range, typename Counts>
  static Unit_frame of(const Range& points, const Counts& counts) {
    Vec3 lo(HUGE_VAL, HUGE_VAL, HUGE_VAL), hi(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
    std::size_t i = 0;
    for (const Vec3& p : points)
      if (counts(i++)) {
        lo = {std::fmin(lo.x, p.x), std::fmin(lo.y, p.y), std::fmin(lo.z, p.z)};
        hi = {std::fmax(hi.x, p.x), std::fmax(hi.y, p.y), std::fmax(hi.z, p.z)};
      }
    Unit_frame f;
    if (!(lo.x <= hi.x)) return f;  // no points
    // halves first: neither the centre nor the extent overflows
    f.centre = Vec3(lo.x / 2 + hi.x / 2, lo.y / 2 + hi.y / 2, lo.z / 2 + hi.z / 2);
    const double half = std::fmax(hi.x / 2 - lo.x / 2, std::fmax(hi.y / 2 - lo.y / 2, hi.z / 2 - lo.z / 2));
    // from the whole extent where it is finite (the same power of two as from
    // the half, which is that halved exactly, but where half the smallest
    // subnormal extent, 2^-1074, rounds to zero: a tetrahedron that small was
    // measured unscaled, all four faces degenerate); a subnormal extent (below
    // 2^-1022) would need a scale beyond the doubles: the largest power of
    // two, which leaves the extent below 1
    const double whole = std::fmax(hi.x - lo.x, std::fmax(hi.y - lo.y, hi.z - lo.z));
    if (whole > 0 && std::isfinite(whole)) f.scale = std::ldexp(1.0, std::min(-std::ilogb(whole), 1023));
    else if (half > 0 && std::isfinite(half)) f.scale = std::ldexp(1.0, std::min(-std::ilogb(half) - 1, 1023));
    return f;
  }
  /// The frame of the corners of the triangles `tri` of `pos`, or of all
  /// of `pos` when there is no triangle.
  template <typename Triangles>
  static Unit_frame of_surface(const std::vector<Vec3>& pos, const Triangles& tri) {
    if (tri.empty()) return of(pos);
    const std::vector<std::uint8_t> on = corner_flags(pos.size(), tri);
    return of(pos, [&](std::size_t i) { return on[i] != 0; });
  }
  /// By axis, the largest coordinate in the frame that a vertex may move to:
  /// 2^20 (a million times the surface's size), and less where a point
  /// beyond would not come back to user units as finite doubles (a surface
  /// near 1e308, say). Beyond 2^20 the squared lengths that the run measures
  /// overflow too.
  Vec3 coordinate_bound() const {
    auto along = [&](double c) {  // a margin of 1% for the rounding of to_user
      return std::fmin(std::ldexp(1.0, 20), (std::numeric_limits<double>::max() - std::fabs(c)) * 0.99 * scale);
    };
    return Vec3(along(centre.x), along(centre.y), along(centre.z));
  }
  Vec3 to_unit(const Vec3& p) const { return (p - centre) * scale; }
  Vec3 to_user(const Vec3& q) const { return Vec3(q.x / scale, q.y / scale, q.z / scale) + centre; }
  /// A length of the unit frame in user units.
  double user_length(double l) const { return l / scale; }
};

/// A unit direction in single precision (12 bytes a vertex where a Vec3
/// takes 24): what the guards compare a sign against.
struct Facing {
  float x = 0, y = 0, z = 0;
  Facing() = default;
  explicit Facing(const Vec3& v) : x(float(v.x)), y(float(v.y)), z(float(v.z)) {}
  Vec3 vec() const { return Vec3(x, y, z); }
};

}  // namespace internal
}  // namespace Renka

#endif
