// Per-vertex minimisers (seed sections 2.2 and 3): each returns the
// displacement of the centre vertex `p0` of a star with cyclic 1-ring
// positions ring(0..n), constrained to the tangent plane of unit normal `nrm`
// or to the line of unit direction `dir`. A zero displacement means "stay".
#ifndef RENKA_INTERNAL_RELOCATION_H
#define RENKA_INTERNAL_RELOCATION_H

#include <Renka/internal/vec3.h>

#include <cmath>

namespace Renka {
namespace internal {

/// seed eq. (1): sum of A_k(v0) = (v_k - v0) x (v_{k+1} - v0), unnormalised.
template <typename Ring>
Vec3 area_normal_sum(const Vec3& p0, const Ring& ring, int n) {
  Vec3 s;
  for (int k = 0; k < n; ++k) s += cross(ring(k) - p0, ring(k + 1 == n ? 0 : k + 1) - p0);
  return s;
}

/// Tangent basis e1, e2 = n x e1; e1 from the ring edge whose projection onto
/// the plane is longest, so that a tiny edge never sets the frame.
template <typename Ring>
bool tangent_basis(const Vec3& p0, const Ring& ring, int n, const Vec3& nrm, Vec3& e1, Vec3& e2) {
  double best = 0;
  for (int k = 0; k < n; ++k) {
    const Vec3 d = ring(k) - p0;
    const Vec3 t = d - dot(d, nrm) * nrm;
    const double l = norm2(t);
    if (l > best) { best = l; e1 = t; }
  }
  if (!(best > 0)) return false;
  e1 *= 1.0 / std::sqrt(best);
  e2 = cross(nrm, e1);
  return true;
}

/// Minimiser of phi(v) = 1/2 sum w_k |A_k(v)|^2 (seed eq. 2) over the plane
/// v = p0 + s1 e1 + s2 e2. `weight(k, e_k)` gives w_k. The seed builds the
/// matrix from h = a + c, true only when every e_k lies in the plane; here h
/// is summed directly, giving A = [[h - c, -b], [-b, h - a]].
template <typename Ring, typename Weight>
Vec3 area_step_plane(const Vec3& p0, const Ring& ring, int n, const Vec3& e1, const Vec3& e2,
                     const Weight& weight) {
  double h = 0, a = 0, b = 0, c = 0, f1 = 0, f2 = 0;
  for (int k = 0; k < n; ++k) {
    const Vec3& vk = ring(k);
    const Vec3 ek = ring(k + 1 == n ? 0 : k + 1) - vk;
    const double w = weight(k, ek);
    const double ee = norm2(ek), e1k = dot(ek, e1), e2k = dot(ek, e2);
    h += w * ee;
    a += w * e2k * e2k;
    b += w * e1k * e2k;
    c += w * e1k * e1k;
    // r_k(v_k - v0) = |e_k|^2 (v_k - v0) - <v_k - v0, e_k> e_k
    const Vec3 d = vk - p0;
    const double de = dot(d, ek);
    f1 += w * (ee * dot(d, e1) - de * e1k);
    f2 += w * (ee * dot(d, e2) - de * e2k);
  }
  const double m11 = h - c, m12 = -b, m22 = h - a;
  const double det = m11 * m22 - m12 * m12;
  // Theorem 2: det > 0 unless the star is flat in a plane other than the tangent one
  if (!(det > 1e-14 * (m11 * m11 + m22 * m22 + 1e-300))) return {};
  const double s1 = (m22 * f1 - m12 * f2) / det;
  const double s2 = (m11 * f2 - m12 * f1) / det;
  return s1 * e1 + s2 * e2;
}

/// The same functional along the line p0 + s dir (crease vertex). The
/// seed's denominator drops the weights; here it is sum w_k (|e_k|^2 - <dir, e_k>^2).
template <typename Ring, typename Weight>
Vec3 area_step_line(const Vec3& p0, const Ring& ring, int n, const Vec3& dir, const Weight& weight) {
  double num = 0, den = 0;
  for (int k = 0; k < n; ++k) {
    const Vec3& vk = ring(k);
    const Vec3 ek = ring(k + 1 == n ? 0 : k + 1) - vk;
    const double w = weight(k, ek);
    const double ee = norm2(ek), de0 = dot(dir, ek);
    const Vec3 d = vk - p0;
    num += w * (ee * dot(d, dir) - dot(d, ek) * de0);
    den += w * (ee - de0 * de0);
  }
  if (!(den > 0)) return {};
  return (num / den) * dir;
}

/// Laplacian (seed section 3): the centroid of the ring projected onto the
/// plane of unit normal `nrm`.
template <typename Ring>
Vec3 laplacian_step_plane(const Vec3& p0, const Ring& ring, int n, const Vec3& nrm) {
  Vec3 c;
  for (int k = 0; k < n; ++k) c += ring(k);
  const Vec3 d = (1.0 / n) * c - p0;
  return d - dot(d, nrm) * nrm;
}

/// Laplacian along a crease: the centroid projected onto the line.
template <typename Ring>
Vec3 laplacian_step_line(const Vec3& p0, const Ring& ring, int n, const Vec3& dir) {
  Vec3 c;
  for (int k = 0; k < n; ++k) c += ring(k);
  return dot((1.0 / n) * c - p0, dir) * dir;
}

/// S-ODT (seed section 3, quadratic reading of architecture.md): with
/// P_k(v) = <A_k(v), n>, P = sum P_k (constant in the plane) and
/// s_k = |v_k - v0|^2 + |v_{k+1} - v0|^2, the energy
/// E(v) = (P |v - v0|^2 + sum s_k P_k(v)) / 3 has the unconstrained minimiser
/// v - v0 = -sum s_k (n x e_k) / (2 P), which already lies in the plane.
template <typename Ring>
Vec3 sodt_gradient_sum(const Vec3& p0, const Ring& ring, int n, const Vec3& nrm, double& P) {
  Vec3 g;
  P = 0;
  for (int k = 0; k < n; ++k) {
    const Vec3& vk = ring(k);
    const Vec3& vk1 = ring(k + 1 == n ? 0 : k + 1);
    const Vec3 ek = vk1 - vk;
    P += dot(cross(vk - p0, vk1 - p0), nrm);
    const double sk = norm2(vk - p0) + norm2(vk1 - p0);
    g += sk * cross(nrm, ek);
  }
  return g;
}

template <typename Ring>
Vec3 sodt_step_plane(const Vec3& p0, const Ring& ring, int n, const Vec3& nrm) {
  double P;
  const Vec3 g = sodt_gradient_sum(p0, ring, n, nrm, P);
  if (!(P > 0)) return {};
  return (-0.5 / P) * g;
}

/// S-ODT along a crease: s = -sum s_k <dir, n x e_k> / (2 P).
template <typename Ring>
Vec3 sodt_step_line(const Vec3& p0, const Ring& ring, int n, const Vec3& nrm, const Vec3& dir) {
  double P;
  const Vec3 g = sodt_gradient_sum(p0, ring, n, nrm, P);
  if (!(P > 0)) return {};
  return (-0.5 * dot(dir, g) / P) * dir;
}

}  // namespace internal
}  // namespace Renka

#endif
