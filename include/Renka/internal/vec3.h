// Small fixed-size vector algebra used by the hot loops (no allocation).
#ifndef RENKA_INTERNAL_VEC3_H
#define RENKA_INTERNAL_VEC3_H

#include <cmath>
#include <cstdint>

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

}  // namespace internal
}  // namespace Renka

#endif
