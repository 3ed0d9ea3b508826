// The exact, filtered "locally Delaunay on a surface" predicate (seed 2.5).
#ifndef RENKA_INTERNAL_PREDICATES_H
#define RENKA_INTERNAL_PREDICATES_H

#include <Renka/internal/vec3.h>

#include <CGAL/Interval_nt.h>
#include <CGAL/Uncertain.h>
#include <CGAL/enum.h>
#include <CGAL/number_type_config.h>

#include <array>
#include <cmath>
#include <CGAL/Exact_rational.h>
#include <CGAL/Mpzf.h>  // defines CGAL_HAS_MPZF where it is available

namespace Renka {
namespace internal {

/// Sign of cot(angle at c) + cot(angle at d) for the edge ab with opposite
/// vertices c and d, evaluated in the number type NT without square roots:
/// with u = a - c, v = b - c, w = a - d, z = b - d the sign of
/// (u.v)|w x z| + (w.z)|u x v| is decided from the signs of its two terms
/// and, when they differ, from (u.v)^2 |w x z|^2 - (w.z)^2 |u x v|^2.
/// For intervals every sign() may throw CGAL::Uncertain_conversion_exception.
template <typename NT>
CGAL::Sign cotangent_sum_sign(const Vec3& pa, const Vec3& pb, const Vec3& pc, const Vec3& pd) {
  const NT ax(pa.x), ay(pa.y), az(pa.z), bx(pb.x), by(pb.y), bz(pb.z);
  const NT ux = ax - NT(pc.x), uy = ay - NT(pc.y), uz = az - NT(pc.z);
  const NT vx = bx - NT(pc.x), vy = by - NT(pc.y), vz = bz - NT(pc.z);
  const NT wx = ax - NT(pd.x), wy = ay - NT(pd.y), wz = az - NT(pd.z);
  const NT zx = bx - NT(pd.x), zy = by - NT(pd.y), zz = bz - NT(pd.z);
  const NT s1 = ux * vx + uy * vy + uz * vz;  // u.v
  const NT s2 = wx * zx + wy * zy + wz * zz;  // w.z
  const NT c1x = uy * vz - uz * vy, c1y = uz * vx - ux * vz, c1z = ux * vy - uy * vx;
  const NT c2x = wy * zz - wz * zy, c2y = wz * zx - wx * zz, c2z = wx * zy - wy * zx;
  const NT x1 = c1x * c1x + c1y * c1y + c1z * c1z;  // |u x v|^2
  const NT x2 = c2x * c2x + c2y * c2y + c2z * c2z;  // |w x z|^2
  // term p = s1 sqrt(x2), term q = s2 sqrt(x1)
  const CGAL::Sign sp = CGAL::Sign(CGAL::sign(s1) * CGAL::sign(x2));
  const CGAL::Sign sq = CGAL::Sign(CGAL::sign(s2) * CGAL::sign(x1));
  if (sp != CGAL::NEGATIVE && sq != CGAL::NEGATIVE)
    return (sp == CGAL::ZERO && sq == CGAL::ZERO) ? CGAL::ZERO : CGAL::POSITIVE;
  if (sp != CGAL::POSITIVE && sq != CGAL::POSITIVE) return CGAL::NEGATIVE;
  // opposite signs: sign(p + q) = sign of the positive term times sign(p^2 - q^2)
  const CGAL::Sign diff = CGAL::sign(s1 * s1 * x2 - s2 * s2 * x1);
  return sp == CGAL::POSITIVE ? diff : CGAL::Sign(-diff);
}

#ifdef CGAL_HAS_MPZF
using Exact_predicate_nt = CGAL::Mpzf;
#else
using Exact_predicate_nt = CGAL::Exact_rational;
#endif

/// Whether the angle between the sides u and v of a triangle, at their
/// common corner, is certainly acute: the rounding error of u.v is below
/// 4 * 2^-53 (|u|^2 + |v|^2), far below the margin, in a range where nothing
/// underflows or overflows. An edge whose two opposite angles are certainly
/// acute is locally Delaunay (cotangent_sum_sign POSITIVE).
inline bool certainly_acute(double su, double uv) { return su > 1e-100 && su < 1e100 && uv > 1e-14 * su; }
inline bool certainly_acute(const Vec3& u, const Vec3& v) { return certainly_acute(norm2(u) + norm2(v), dot(u, v)); }

/// certainly_acute() of the corners at p0, p1 and p2 of a triangle, to the
/// same bits, each side's difference and squared length formed once: the
/// corner at p0 has the sides p1 - p0 = e0 and p2 - p0 = -e2, and a negation
/// is exact.
inline std::array<bool, 3> corners_certainly_acute(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  const Vec3 e0 = p1 - p0, e1 = p2 - p1, e2 = p0 - p2;
  const double l0 = norm2(e0), l1 = norm2(e1), l2 = norm2(e2);
  return {certainly_acute(l0 + l2, -dot(e0, e2)), certainly_acute(l1 + l0, -dot(e1, e0)),
          certainly_acute(l2 + l1, -dot(e2, e1))};
}

/// Filtered evaluation (CGAL's filtered-predicate pattern): a semi-static
/// double filter, then intervals, then the exact number type.
/// The double filter: with L = |u||v||w||z|, every rounding error of
/// (u.v)|w x z| + (w.z)|u x v| (differences, products, square roots) is at
/// most a small multiple (< 40) of 2^-53 L (a norm is 1-Lipschitz, so even
/// the norms of tiny cross products err by that much at most, absolutely); its sign is trusted only when the
/// value exceeds 1e-13 L (about 900 units of 2^-53 L).
inline CGAL::Sign cotangent_sum_sign_filtered(const Vec3& a, const Vec3& b, const Vec3& c,
                                              const Vec3& d) {
  {
    const Vec3 u = a - c, v = b - c, w = a - d, z = b - d;
    const double nu = norm2(u), nv = norm2(v), nw = norm2(w), nz = norm2(z), uv = dot(u, v), wz = dot(w, z);
    // both opposite angles certainly acute: locally Delaunay, no square root needed
    if (certainly_acute(nu + nv, uv) && certainly_acute(nw + nz, wz)) return CGAL::POSITIVE;
    auto in_range = [](double l2) { return l2 > 1e-100 && l2 < 1e100; };  // no underflow or overflow below
    if (in_range(nu) && in_range(nv) && in_range(nw) && in_range(nz)) {
      // L from two square roots, not four (a few units of 2^-53 apart: far inside the margin)
      const double L = std::sqrt(nu * nv) * std::sqrt(nw * nz);
      const double val = uv * norm(cross(w, z)) + wz * norm(cross(u, v));
      if (std::abs(val) > 1e-13 * L) return val > 0 ? CGAL::POSITIVE : CGAL::NEGATIVE;
    }
  }
  {
    CGAL::Protect_FPU_rounding<true> guard;
    try {
      return cotangent_sum_sign<CGAL::Interval_nt_advanced>(a, b, c, d);
    } catch (CGAL::Uncertain_conversion_exception&) {
    }
  }
  return cotangent_sum_sign<Exact_predicate_nt>(a, b, c, d);
}

/// True when edge ab (opposite vertices c, d) violates the Delaunay angle
/// criterion strictly: the opposite angles sum to more than pi. Ties keep the edge.
inline bool should_flip(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return cotangent_sum_sign_filtered(a, b, c, d) == CGAL::NEGATIVE;
}

}  // namespace internal
}  // namespace Renka

#endif
