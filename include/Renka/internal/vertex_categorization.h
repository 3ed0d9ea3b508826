// Vertex categorization by the normal structure tensor (seed section 2.1).
#ifndef RENKA_INTERNAL_VERTEX_CATEGORIZATION_H
#define RENKA_INTERNAL_VERTEX_CATEGORIZATION_H

#include <Renka/internal/vec3.h>
#include <Renka/types.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace Renka {

namespace internal {

/// Symmetric 3x3 matrix, upper triangle.
struct Sym3 {
  double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  void add_outer(const Vec3& n, double w) {
    xx += w * n.x * n.x; xy += w * n.x * n.y; xz += w * n.x * n.z;
    yy += w * n.y * n.y; yz += w * n.y * n.z; zz += w * n.z * n.z;
  }
};

/// Eigenvalues l1 >= l2 >= l3 of a symmetric matrix, in closed form
/// (trigonometric solution of the characteristic cubic).
inline void symmetric_eigenvalues(const Sym3& m, double& l1, double& l2, double& l3) {
  const double p1 = m.xy * m.xy + m.xz * m.xz + m.yz * m.yz;
  const double q = (m.xx + m.yy + m.zz) / 3.0;
  if (p1 <= 1e-300) {  // diagonal
    double a = m.xx, b = m.yy, c = m.zz;
    if (a < b) std::swap(a, b);
    if (b < c) std::swap(b, c);
    if (a < b) std::swap(a, b);
    l1 = a; l2 = b; l3 = c;
    return;
  }
  const double dx = m.xx - q, dy = m.yy - q, dz = m.zz - q;
  const double p2 = dx * dx + dy * dy + dz * dz + 2.0 * p1;
  const double p = std::sqrt(p2 / 6.0);
  // det((m - q I) / p) / 2
  const double bxx = dx / p, byy = dy / p, bzz = dz / p;
  const double bxy = m.xy / p, bxz = m.xz / p, byz = m.yz / p;
  const double det = bxx * (byy * bzz - byz * byz) - bxy * (bxy * bzz - byz * bxz) +
                     bxz * (bxy * byz - byy * bxz);
  const double r = std::clamp(det / 2.0, -1.0, 1.0);
  const double phi = std::acos(r) / 3.0;
  const double two_pi_3 = 2.0943951023931954923;
  l1 = q + 2.0 * p * std::cos(phi);
  l3 = q + 2.0 * p * std::cos(phi + two_pi_3);
  l2 = 3.0 * q - l1 - l3;
}

/// Unit eigenvector for eigenvalue `l` of `m`: the longest cross product of
/// two rows of (m - l I). Returns false when no direction stands out.
inline bool symmetric_eigenvector(const Sym3& m, double l, Vec3& out) {
  const Vec3 r0(m.xx - l, m.xy, m.xz), r1(m.xy, m.yy - l, m.yz), r2(m.xz, m.yz, m.zz - l);
  const Vec3 c01 = cross(r0, r1), c02 = cross(r0, r2), c12 = cross(r1, r2);
  const double n01 = norm2(c01), n02 = norm2(c02), n12 = norm2(c12);
  Vec3 best = c01;
  double nb = n01;
  if (n02 > nb) { best = c02; nb = n02; }
  if (n12 > nb) { best = c12; nb = n12; }
  if (!(nb > 0) || !std::isfinite(nb)) return false;
  out = (1.0 / std::sqrt(nb)) * best;
  return true;
}

/// Read-only figures of the mesh that every vertex's categorization shares.
struct Categorization_figures {
  double inv_area_max = 0;   // 1 / A_max, A_max = twice the largest triangle area
  double inv_mean_edge = 0;  // 1 / l, l = mean edge length
  double epsilon = 2;        // seed's eps
  double eta = 2;            // seed's eta
  Feature_detection detection = Feature_detection::shape_weighted;
};

/// Result of categorizing one vertex.
struct Star_category {
  Vertex_category category = Vertex_category::smooth;
  Vec3 crease_direction;  // unit eigenvector of l3 (crease vertices only)
};

/// Weight of one triangle of a star in the structure tensor (seed 2.1):
/// |A_k| / A_max * exp(-g_k / l), times the squared shape factor with `shape_weighted`.
/// `twice_area` = |A_k|, `g` = distance from v0 to the barycentre, `sum_sq_sides`
/// = sum of the squared sides of the triangle.
inline double tensor_weight(double twice_area, double g, double sum_sq_sides, const Categorization_figures& f) {
  double w = twice_area * f.inv_area_max * std::exp(-g * f.inv_mean_edge);
  if (f.detection == Feature_detection::shape_weighted) {
    // 4 sqrt(3) area / sum of squared sides: 1 for an equilateral triangle (not the q of quality.h)
    const double shape = sum_sq_sides > 0 ? std::min(1.0, 2.0 * std::sqrt(3.0) * twice_area / sum_sq_sides) : 0.0;
    w *= shape * shape;
  }
  return w;
}

/// The seed's decision from the tensor T = sum w_k n_k n_k^T: the largest of the
/// saliencies l1 - l2 (smooth), eps (l2 - l3) (crease) and eps eta l3 (corner).
inline Star_category categorize_tensor(const Sym3& t, const Categorization_figures& f) {
  Star_category out;
  double l1, l2, l3;
  symmetric_eigenvalues(t, l1, l2, l3);
  l3 = std::max(l3, 0.0);
  const double s_smooth = l1 - l2;
  const double s_crease = f.epsilon * (l2 - l3);
  const double s_corner = f.epsilon * f.eta * l3;
  if (s_corner > s_smooth && s_corner > s_crease) {
    out.category = Vertex_category::corner;
  } else if (s_crease > s_smooth) {
    if (symmetric_eigenvector(t, l3, out.crease_direction))
      out.category = Vertex_category::crease;
    else
      out.category = Vertex_category::corner;  // no usable direction: do not move
  }
  return out;
}

}  // namespace internal
}  // namespace Renka

#endif
