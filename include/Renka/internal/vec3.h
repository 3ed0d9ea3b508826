// Small fixed-size vector algebra used by the hot loops (no allocation).
#ifndef RENKA_INTERNAL_VEC3_H
#define RENKA_INTERNAL_VEC3_H

#include <cmath>

namespace Renka {
namespace internal {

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
inline bool is_finite(const Vec3& a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

// Cosine of the smallest interior angle of triangle (a, b, c) (the largest of
// the three cosines); 1 for a degenerate side. atan2 is kept out of hot loops.
inline double max_angle_cosine(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, bc = c - b, ca = a - c;
  const double lab = norm2(ab), lbc = norm2(bc), lca = norm2(ca);
  if (lab == 0 || lbc == 0 || lca == 0) return 1.0;
  // the smallest angle is opposite the shortest side
  double d, l1, l2;
  if (lab <= lbc && lab <= lca) { d = -dot(bc, ca); l1 = lbc; l2 = lca; }
  else if (lbc <= lca) { d = -dot(ab, ca); l1 = lab; l2 = lca; }
  else { d = -dot(ab, bc); l1 = lab; l2 = lbc; }
  return d / std::sqrt(l1 * l2);
}

}  // namespace internal
}  // namespace Renka

#endif
