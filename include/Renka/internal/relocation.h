// The star kernel: one vertex's move, as the sweeps make it (seed section 2):
// measure the star once (eq. (1) normal, per-triangle data), categorize it
// (section 2.1), take the step of the phase's rule (the minimisers of
// sections 2.2 and 3), guard the move (cap, no fold). Each minimiser returns
// the displacement of the centre vertex `p0` of a star with cyclic 1-ring
// `ring`, constrained to the tangent plane of unit normal `nrm` or to the line
// of unit direction `dir`; a zero displacement means "stay".
#ifndef RENKA_INTERNAL_RELOCATION_H
#define RENKA_INTERNAL_RELOCATION_H

#include <Renka/internal/measures.h>
#include <Renka/internal/surface_model.h>
#include <Renka/internal/vec3.h>
#include <Renka/internal/vertex_categorization.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace Renka {
namespace internal {

/// A cyclic 1-ring: the neighbours of a vertex in outward (counter-clockwise) order.
struct Ring {
  const Vec3* pos = nullptr;  // positions by vertex index
  const Index* id = nullptr;  // the neighbours' indices
  int n = 0;
  const Vec3& operator()(int k) const { return pos[id[k]]; }
  int next(int k) const { return k + 1 == n ? 0 : k + 1; }
};


/// Tangent basis e1, e2 = n x e1; e1 from the ring edge whose projection onto
/// the plane is longest, so that a tiny edge never sets the frame.
inline bool tangent_basis(const Vec3& p0, const Ring& ring, const Vec3& nrm, Vec3& e1, Vec3& e2) {
  // copies, e1 written once: a store into e1 could alias p0 or nrm, which made
  // every step of the loop reload them
  const Vec3 c = p0, n = nrm;
  auto projected = [&](int k) {
    const Vec3 d = ring(k) - c;
    return d - dot(d, n) * n;
  };
  // the index of the longest, chosen without a branch (a random ring
  // mispredicts one in three: a sixth of the sweep's time on a random
  // sphere), and its projection made again after the loop, to the same bits
  double best = 0;
  int longest = 0;
  for (int k = 0; k < ring.n; ++k) {
    const double l = norm2(projected(k));
    longest = l > best ? k : longest;
    best = l > best ? l : best;
  }
  if (!(best > 0)) return false;
  e1 = (1.0 / std::sqrt(best)) * projected(longest);
  e2 = cross(n, e1);
  return true;
}

/// An orthonormal basis e1, e2 = n x e1 of the plane of unit normal n, from
/// n alone, without a branch on its direction (T. Duff et al., "Building an
/// Orthonormal Basis, Revisited", JCGT 6(1), 2017). The area step uses it:
/// its minimiser does not depend on the frame, and this costs less than
/// tangent_basis's pass over the ring.
inline void normal_basis(const Vec3& n, Vec3& e1, Vec3& e2) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z), b = n.x * n.y * a;
  e1 = Vec3(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x);
  e2 = Vec3(b, sign + n.y * n.y * a, -n.y);
}

/// Minimiser of phi(v) = 1/2 sum w_k |A_k(v)|^2 (seed eq. 2) over the plane
/// v = p0 + s1 e1 + s2 e2. `weight(k, e_k)` gives w_k. The seed builds the
/// matrix from h = a + c, true only when every e_k lies in the plane; here h
/// is summed directly, giving A = [[h - c, -b], [-b, h - a]].
template <typename Weight>
Vec3 area_step_plane(const Vec3& p0, const Ring& ring, const Vec3& e1, const Vec3& e2,
                     const Weight& weight) {
  double h = 0, a = 0, b = 0, c = 0, f1 = 0, f2 = 0;
  for (int k = 0; k < ring.n; ++k) {
    const Vec3& vk = ring(k);
    const Vec3 ek = ring(ring.next(k)) - vk;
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
template <typename Weight>
Vec3 area_step_line(const Vec3& p0, const Ring& ring, const Vec3& dir, const Weight& weight) {
  double num = 0, den = 0;
  for (int k = 0; k < ring.n; ++k) {
    const Vec3& vk = ring(k);
    const Vec3 ek = ring(ring.next(k)) - vk;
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
inline Vec3 laplacian_step_plane(const Vec3& p0, const Ring& ring, const Vec3& nrm) {
  Vec3 c;
  for (int k = 0; k < ring.n; ++k) c += ring(k);
  const Vec3 d = (1.0 / ring.n) * c - p0;
  return d - dot(d, nrm) * nrm;
}

/// Laplacian along a crease: the centroid projected onto the line.
inline Vec3 laplacian_step_line(const Vec3& p0, const Ring& ring, const Vec3& dir) {
  Vec3 c;
  for (int k = 0; k < ring.n; ++k) c += ring(k);
  return dot((1.0 / ring.n) * c - p0, dir) * dir;
}

/// S-ODT (seed section 3), read as a quadratic (our derivation, checked by a test): with
/// P_k(v) = <A_k(v), n>, P = sum P_k (constant in the plane) and
/// s_k = |v_k - v0|^2 + |v_{k+1} - v0|^2, the energy
/// E(v) = (P |v - v0|^2 + sum s_k P_k(v)) / 3 has the unconstrained minimiser
/// v - v0 = -sum s_k (n x e_k) / (2 P), which already lies in the plane.
inline Vec3 sodt_gradient_sum(const Vec3& p0, const Ring& ring, const Vec3& nrm, double& P) {
  Vec3 g;
  P = 0;
  for (int k = 0; k < ring.n; ++k) {
    const Vec3& vk = ring(k);
    const Vec3& vk1 = ring(ring.next(k));
    const Vec3 ek = vk1 - vk;
    P += dot(area_vector(p0, vk, vk1), nrm);
    const double sk = norm2(vk - p0) + norm2(vk1 - p0);
    g += sk * cross(nrm, ek);
  }
  return g;
}

inline Vec3 sodt_step_plane(const Vec3& p0, const Ring& ring, const Vec3& nrm) {
  double P;
  const Vec3 g = sodt_gradient_sum(p0, ring, nrm, P);
  if (!(P > 0)) return {};
  return (-0.5 / P) * g;
}

/// S-ODT along a crease: s = -sum s_k <dir, n x e_k> / (2 P).
inline Vec3 sodt_step_line(const Vec3& p0, const Ring& ring, const Vec3& nrm, const Vec3& dir) {
  double P;
  const Vec3 g = sodt_gradient_sum(p0, ring, nrm, P);
  if (!(P > 0)) return {};
  return (-0.5 * dot(dir, g) / P) * dir;
}

// --- the star kernel ------------------------------------------------------------

/// a / len, the unit vector of a vector `a` of length `len`; zero when len is not positive.
inline Vec3 unit_or_zero(const Vec3& a, double len) { return len > 0 ? (1.0 / len) * a : Vec3(); }

/// Per-triangle data of the star being relocated (a per-sweep scratch buffer).
struct Star_entry {
  Vec3 area;                // A_k(v0), twice the triangle's area vector
  double area2 = 0;         // |A_k(v0)|^2
  // with_normals (measure_star) only: A_k(v0) / |A_k(v0)|, zero for a flat
  // triangle, and |A_k(v0)|
  Vec3 unit_normal;
  double twice_area = 0;
  double sum_sq_sides = 0;  // sum of the squared sides
  // stays_on_input: the distance of the triangle's centroid at v0 from the
  // input, measured at the first trial that needs it (negative: not yet)
  mutable double input_distance = -1;
  // the compass search's copies (gather_outer_sides): the triangle's corners
  // k and k + 1 of the ring and the squared side between them
  Vec3 outer_a, outer_b;
  double outer_side2 = 0;
  // keeps_orientation: the triangle's area vector with the centre at the
  // trial position, for keeps_sides to read rather than make again
  mutable Vec3 moved;
};

/// A measured star: centre, ring, the normal of eq. (1) and its triangles.
struct Star {
  Vec3 p0;
  Ring ring;
  Vec3 normal;              // unit normal of eq. (1)
  double diameter_sum = 0;  // sum of the triangles' longest sides (measure_star with_diameters, else 0)
  const Star_entry* tri = nullptr;
  const Index* outer = nullptr;  // by triangle k: the apex across its outer edge, or no_index
};

/// Measures the star of vertex i in one pass; false when it has no normal
/// (fewer than three neighbours, or A_k summing to zero: seed 2.2, the vertex stays).
/// `scratch` holds at least as many entries as the ring. The diameter sum
/// (six square roots on a regular star) only `with_diameters`: only the local
/// step cap reads it. The triangles' unit normals and areas (a square root
/// and a division each) only `with_normals`: the sign tests of the guards
/// read the area vectors, and only the sharp-side rule and the
/// worst-triangle stage read the normals (categorize_star makes its own
/// where it needs them).
RENKA_HOT_INLINE bool measure_star(const std::vector<Vec3>& pos, const Index* ring_ids, int n, Index i, Star_entry* scratch,
                         Star& s, bool with_diameters = true, bool with_normals = true) {
  // locals, not members of s, in the loop: the stores into scratch cannot
  // alias them; read from pos, not back from s.p0 (a load that the stores
  // just made could not forward)
  const Vec3 p0 = pos[i];
  const Ring ring{pos.data(), ring_ids, n};
  s.p0 = p0;
  s.ring = ring;
  s.tri = scratch;
  if (n < 3) return false;
  Vec3 nsum;
  double diameter_sum = 0;
  // each spoke's squared length once: the second side of triangle k is the first of k + 1
  const double l_first = norm2(ring(0) - p0);
  double la = l_first;
  for (int k = 0; k < n; ++k) {
    const Vec3 &a = ring(k), &b = ring(ring.next(k));
    const Vec3 ak = area_vector(p0, a, b);
    nsum += ak;
    const double lb = k + 1 == n ? l_first : norm2(b - p0), lab = norm2(b - a);
    if (with_diameters) diameter_sum += std::sqrt(std::max(la, std::max(lb, lab)));
    const double a2 = norm2(ak);
    scratch[k].area = ak;
    scratch[k].area2 = a2;
    if (with_normals) {
      const double len = std::sqrt(a2);
      scratch[k].unit_normal = unit_or_zero(ak, len);
      scratch[k].twice_area = len;
    }
    scratch[k].sum_sq_sides = la + lb + lab;
    scratch[k].input_distance = -1;
    la = lb;
  }
  s.diameter_sum = diameter_sum;
  const double nlen = norm(nsum);
  if (!(nlen > 0) || !std::isfinite(nlen)) return false;
  s.normal = (1.0 / nlen) * nsum;
  return true;
}

/// seed 2.1. Shortcut, exact in arithmetic: if every triangle normal n_k has
/// sin^2(n_k, n) <= s, then l1 - l2 >= W (1 - 2 s) and l2 + l3 <= W s
/// (W = sum of weights), so with (1 - 2 s) > max(eps, eps eta) s the vertex
/// is smooth whatever the weights; a 10% margin keeps rounding out of it.
inline bool surely_smooth(const Star& s, const Categorization_figures& f) {
  // sin^2 = 1 - <A_k, n>^2 / |A_k|^2, compared times |A_k|^2: no root, no division
  const double bound = 0.9 / (2.0 + std::max(f.epsilon, f.epsilon * f.eta));
  for (int k = 0; k < s.ring.n; ++k) {
    const double a2 = s.tri[k].area2;
    if (!(a2 > 0)) continue;
    const double c = dot(s.tri[k].area, s.normal);
    if (!(c > 0) || !(a2 - c * c < bound * a2)) return false;
  }
  return true;
}

/// Categorizes a measured star by its normal structure tensor (seed 2.1).
RENKA_HOT_INLINE Star_category categorize_star(const Star& s, const Categorization_figures& f) {
  if (surely_smooth(s, f)) return {};
  Sym3 tensor;
  for (int k = 0; k < s.ring.n; ++k) {
    const double len = std::sqrt(s.tri[k].area2);
    if (!(len > 0)) continue;
    const double g = norm((1.0 / 3.0) * (s.ring(k) + s.ring(s.ring.next(k))) - (2.0 / 3.0) * s.p0);
    tensor.add_outer(unit_or_zero(s.tri[k].area, len), tensor_weight(len, g, s.tri[k].sum_sq_sides, f));
  }
  return categorize_tensor(tensor, f);
}

/// The minimiser a phase uses (seed sections 2.2 and 3), or the worst-triangle
/// stage's maximiser of the smallest angle (internal/lift.h).
enum class Step_rule { laplacian, sodt, area, lift };
/// Triangle weights of the area functional (seed section 2.4).
enum class Weighting { uniform, angle, density };

/// Shared read-only data of one sweep; the move of one vertex is a pure
/// function of its 1-ring positions and this (so colour classes move concurrently).
struct Sweep_context {
  Step_rule rule = Step_rule::area;
  Weighting weighting = Weighting::uniform;
  Categorization_figures cat;
  bool tensor = true;          // categorize by the structure tensor (else: smooth) unless a crease
  const std::array<Index, 2>* crease_ends = nullptr;  // by vertex: a crease's feature neighbours
  const Surface_model* model = nullptr;               // project onto the input when given
  const Index* home = nullptr;                        // by vertex: its triangle or segment of the model
  const double* surface_tolerance = nullptr;  // by vertex: how far from the input its triangles may always be
  const std::uint8_t* curved = nullptr;  // by vertex: the input around it bends enough to leave
  double max_step = 0.05;
  double cos_bend = 0.88;  // the worst-triangle stage: cosine of the largest new bend (flip_dihedral_bound)
  double step_cap_global = 0;  // max_step times the mean diameter used for capping
  Vec3 coordinate_bound{HUGE_VAL, HUGE_VAL, HUGE_VAL};  // no move goes beyond it (Unit_frame::coordinate_bound)
  bool local_cap = true;
  bool preserve_volume = false;
  bool safety = true;
  Sharp_side sharp;  // with the model: every edge of the star keeps its side (keeps_sides)
  const Facing* input_facing = nullptr;  // by vertex: the input's unit normal there (keeps_orientation_of)
  const double* density = nullptr;
  /// Whether a move reads the star's unit normals (Star_entry::unit_normal):
  /// the worst-triangle stage's, and the sharp-side rule's (keeps_sides).
  bool reads_normals() const { return rule == Step_rule::lift || (model && safety && sharp.active()); }
};

struct Move_result {
  Vec3 position;
  Vertex_category category = Vertex_category::smooth;
  double displacement = 0;
  bool rejected = false;
  Index home = 0;  // the model's triangle or segment of the new position
};

/// The cosine of the largest angle between a tip's spokes and the
/// direction from it to its ring's centroid.
constexpr double cos_tip_spread = 0.8660254037844386;  // 30 degrees

/// The star is the apex of a spike: every spoke lies within 30 degrees of
/// the direction to the ring's centroid (a cone up to 30 degrees across
/// whatever the ring, up to 60 when the ring is even). Wherever its centre
/// moves, it cuts the tip off or draws it out, and its triangles'
/// centroids stay near the input as it slides down the spike, so that no
/// other guard holds it: the defaults slid the tip of a sphere drawn out to
/// 100 radii from its centre down to the sphere, 97% of the diagonal. Only a
/// star whose ring's centroid lies far from its centre can be one: the
/// centroid's distance is the mean of the spokes' projections onto its
/// direction, each at least cos_tip_spread times the spoke, so at least
/// cos_tip_spread times the root of the sum of their squares over n.
inline bool is_tip(const Star& s) {
  const int n = s.ring.n;
  Vec3 sum;
  double spokes2 = 0;
  for (int k = 0; k < n; ++k) {
    const Vec3 d = s.ring(k) - s.p0;
    sum += d;
    spokes2 += norm2(d);
  }
  const double cc = norm2(sum), t2 = cos_tip_spread * cos_tip_spread;  // sum: n times the centroid's offset
  if (!(cc >= t2 * spokes2) || !(cc > 0)) return false;
  for (int k = 0; k < n; ++k) {
    const Vec3 d = s.ring(k) - s.p0;
    const double dc = dot(d, sum);
    if (!(dc > 0) || !(dc * dc >= t2 * norm2(d) * cc)) return false;
  }
  return true;
}

/// Vertex i is a crease along two feature edges.
inline bool on_feature_line(const Sweep_context& ctx, Index i) {
  return ctx.crease_ends && ctx.crease_ends[i][0] != no_index;
}

/// The category of a measured star: with the safety constraints a corner at
/// a tip (is_tip); else a crease along its two feature edges, else the
/// structure tensor's verdict (seed 2.1), or smooth without it.
RENKA_HOT_INLINE Star_category star_category(const Star& s, Index i, const Sweep_context& ctx) {
  Star_category sc;
  // with the model, only where the input bends enough to matter (a tip's
  // star does): the test's pass over the ring cost every other star 4% of
  // the sweep
  if (ctx.safety && (!ctx.model || ctx.curved[i]) && is_tip(s)) {
    sc.category = Vertex_category::corner;
    return sc;
  }
  if (on_feature_line(ctx, i)) {
    const Vec3 d = s.ring.pos[ctx.crease_ends[i][1]] - s.ring.pos[ctx.crease_ends[i][0]];
    const double l = norm(d);
    sc.category = l > 0 ? Vertex_category::crease : Vertex_category::corner;
    if (l > 0) sc.crease_direction = (1.0 / l) * d;
    return sc;
  }
  return ctx.tensor ? categorize_star(s, ctx.cat) : sc;
}

/// The weight w_k of triangle k of the star of vertex i, e_k its edge opposite v0.
struct Triangle_weight {
  const Sweep_context& ctx;
  const Star& star;
  Index i;
  double operator()(int k, const Vec3& ek) const {
    switch (ctx.weighting) {
      case Weighting::angle: {
        const double l = norm(ek);
        return l > 0 ? 1.0 / l : 0.0;
      }
      case Weighting::density:
        return (ctx.density[i] + ctx.density[star.ring.id[k]] + ctx.density[star.ring.id[star.ring.next(k)]]) / 3.0;
      default:
        return 1.0;
    }
  }
};

/// The weight of every triangle in the uniform-area functional.
struct Unit_weight {
  double operator()(int, const Vec3&) const { return 1.0; }
};

/// The line a crease vertex moves along: its crease direction, with
/// preserve_volume projected into the tangent plane (seed 2.1: only a move
/// across that plane changes the volume); false when that leaves none.
inline bool crease_line(const Star& s, const Star_category& sc, const Sweep_context& ctx, Vec3& dir) {
  dir = sc.crease_direction;
  if (!ctx.preserve_volume) return true;
  dir = dir - dot(dir, s.normal) * s.normal;
  const double l = norm(dir);
  if (!(l > 1e-8)) return false;
  dir *= 1.0 / l;
  return true;
}

/// The unconstrained step of the phase's rule, in the tangent plane or along
/// the crease; false when there is none (the vertex stays).
RENKA_HOT_INLINE bool take_step(const Star& s, Index i, const Star_category& sc, const Sweep_context& ctx, Vec3& d) {
  const bool crease = sc.category == Vertex_category::crease;
  Vec3 dir;
  if (crease && !crease_line(s, sc, ctx, dir)) return false;
  const Triangle_weight weight{ctx, s, i};
  switch (ctx.rule) {
    case Step_rule::laplacian:
      d = crease ? laplacian_step_line(s.p0, s.ring, dir) : laplacian_step_plane(s.p0, s.ring, s.normal);
      break;
    case Step_rule::sodt:
      d = crease ? sodt_step_line(s.p0, s.ring, s.normal, dir) : sodt_step_plane(s.p0, s.ring, s.normal);
      break;
    case Step_rule::area: {
      auto step = [&](const auto& w) {
        if (crease) return area_step_line(s.p0, s.ring, dir, w);
        Vec3 e1, e2;
        normal_basis(s.normal, e1, e2);
        return area_step_plane(s.p0, s.ring, e1, e2, w);
      };
      // uniform weights as a constant: the products by 1 fold away (the same bits)
      d = ctx.weighting == Weighting::uniform ? step(Unit_weight{}) : step(weight);
      break;
    }
    case Step_rule::lift:
      return false;  // not a minimiser: lift_vertex()
  }
  return is_finite(d);
}

/// A triangle of normal `was` (of any length) that faced along `input` (the sum of the
/// input's normals at its corners) still does with area vector `after`.
inline bool faces_as_before(const Vec3& was, const Vec3& after, const Vec3& input) {
  // the new side first: it nearly always faces along, and settles the test
  return dot(after, input) > 0 || !(dot(was, input) > 0);
}

/// Triangle k of the star of vertex i, whose area vector with the centre
/// moved is `after`, neither folds nor flattens: flat before, it must come
/// out facing along the normal, and facing along it, it must not turn away.
/// With `facing` (by vertex, the input's unit normals), a triangle that
/// faced the way the input faces at its corners (the sum of their normals)
/// must not turn against it: each move's own bound, a right angle from the
/// triangle's last normal, let many moves turn triangles over (the defaults
/// left armadillo.off 12 triangles facing against the input, homer.off 5).
inline bool keeps_orientation_of(const Star& s, int k, const Vec3& after, const Facing* facing = nullptr,
                                 Index i = 0) {
  const Vec3& ref = s.tri[k].area2 > 0 ? s.tri[k].area : s.normal;
  if (!(dot(ref, after) > 0)) return false;
  if (!(dot(after, s.normal) > 0) && dot(ref, s.normal) > 0) return false;  // the new side first, as faces_as_before
  if (!facing) return true;
  const Vec3 input = facing[i].vec() + facing[s.ring.id[k]].vec() + facing[s.ring.id[s.ring.next(k)]].vec();
  return faces_as_before(s.tri[k].area, after, input);
}

/// No triangle of the star of vertex i folds, flattens or (with `facing`)
/// turns against the input with the centre at v (keeps_orientation_of).
/// Each triangle's area vector at v is left in its entry (Star_entry::moved)
/// as far as the test went. Each ring vertex's difference from v, and its
/// input normal, is made once, though two triangles share it: the same bits
/// as keeps_orientation_of triangle by triangle.
inline bool keeps_orientation(const Star& s, const Vec3& v, const Facing* facing = nullptr, Index i = 0) {
  const int n = s.ring.n;
  const Vec3 first = s.ring(0) - v;
  const Vec3 centre = facing ? facing[i].vec() : Vec3(), first_facing = facing ? facing[s.ring.id[0]].vec() : Vec3();
  Vec3 here = first, here_facing = first_facing;
  for (int k = 0; k < n; ++k) {
    const bool last = k + 1 == n;
    const Vec3 next = last ? first : s.ring(k + 1) - v;
    const Vec3 after = cross(here, next);
    // by component: a copy of the whole, made on the stack from three
    // stores, was read back in 16 bytes, which no store forwards (a stall
    // that held a quarter of this function's time on the 1M sphere)
    Vec3& moved = s.tri[k].moved;
    moved.x = after.x;
    moved.y = after.y;
    moved.z = after.z;
    if (!keeps_orientation_of(s, k, after)) return false;
    if (facing) {
      const Vec3 next_facing = last ? first_facing : facing[s.ring.id[k + 1]].vec();
      if (!faces_as_before(s.tri[k].area, after, centre + here_facing + next_facing)) return false;
      here_facing = next_facing;
    }
    here = next;
  }
  return true;
}

/// The position v on the input, near the vertex's last projection: on its
/// feature polyline for a crease along feature edges, else on the surface.
inline Vec3 project(const Sweep_context& ctx, Index i, const Vec3& v, Index& home) {
  home = ctx.home[i];
  if (home == no_index) return v;
  return on_feature_line(ctx, i) ? ctx.model->project_to_feature(v, home) : ctx.model->project_to_surface(v, home);
}

/// A triangle of the input near the vertex: its home, or for a crease (whose
/// home is a feature segment) one at an end of that segment.
inline Index surface_face(const Sweep_context& ctx, Index i, Index home) {
  return on_feature_line(ctx, i) ? ctx.model->face_at_segment(home) : home;
}

/// Every edge of the star of vertex i (spoke, or outer edge with the triangle beyond it)
/// stays on its side of the sharp angle with the centre at the trial
/// position (Sharp_side): a move turns no 45-degree chamfer of a CAD part
/// into a fold, and no crease that the feature graph left out into a soft
/// bend. An edge of a triangle flat to rounding has no bend to keep
/// (Sharp_side::has_normal): a move may repair the triangle. The star's area
/// vectors at the trial position are those the orientation test left as it
/// passed (Star_entry::moved: keeps_orientation, keeps_orientation_and_bends).
inline bool keeps_sides(const Star& s, Index i, const Sharp_side& sharp) {
  if (!sharp.active()) return true;
  auto unit = [&](const Vec3& a) { return unit_or_zero(a, norm(a)); };
  auto has_normal = [&](int k) { return Sharp_side::has_normal(s.tri[k].twice_area, s.tri[k].sum_sq_sides); };
  Vec3 prev_new = unit(s.tri[s.ring.n - 1].moved);
  int prev = s.ring.n - 1;
  for (int k = 0; k < s.ring.n; ++k) {
    const Vec3 &a = s.ring(k), &b = s.ring(s.ring.next(k));
    const Vec3 n = unit(s.tri[k].moved);
    const Vec3& old = s.tri[k].unit_normal;
    if (has_normal(k) && has_normal(prev) &&
        !sharp.keeps(dot(old, s.tri[prev].unit_normal), dot(n, prev_new), i, s.ring.id[k]))
      return false;
    if (s.outer && s.outer[k] != no_index && has_normal(k)) {
      const Vec3& x = s.ring.pos[s.outer[k]];
      const Vec3 area = cross(a - b, x - b);
      const double l = norm(area);
      const Vec3 beyond = unit_or_zero(area, l);
      if (Sharp_side::has_normal(l, norm2(a - b) + norm2(x - b) + norm2(x - a)) &&
          !sharp.keeps(dot(old, beyond), dot(n, beyond), s.ring.id[k], s.ring.id[s.ring.next(k)]))
        return false;
    }
    prev_new = n;
    prev = k;
  }
  return true;
}

/// Copies each triangle's outer corners and squared outer side into
/// `scratch` (the star's entries), for star_min_sine: the compass search
/// measures the same outer sides some two hundred times a star.
inline void gather_outer_sides(const Star& s, Star_entry* scratch) {
  for (int k = 0; k < s.ring.n; ++k) {
    scratch[k].outer_a = s.ring(k);
    scratch[k].outer_b = s.ring(s.ring.next(k));
    scratch[k].outer_side2 = norm2(scratch[k].outer_b - scratch[k].outer_a);
  }
}

/// The smallest angle's sine over the star with its centre at v; once it is
/// at most `floor`, some value at most `floor` (the caller needs to know no
/// more: most trials of the compass search stop at their first triangle, whose
/// square roots and division are then left out). The scan starts at triangle
/// `first` and leaves there the triangle that stopped it, which is likely to
/// stop the next trial nearby too.
/// The outer sides of the star must have been gathered (gather_outer_sides).
inline double star_min_sine(const Star& s, const Vec3& v, double floor, int& first) {
  double q = 1.0;
  const int n = s.ring.n;
  for (int j = 0, k = first; j < n; ++j, k = k + 1 == n ? 0 : k + 1) {
    const Star_entry& e = s.tri[k];
    // q > floor until the loop stops: floor is at most the bound
    q = std::min(q, sin_smallest_angle_below_side(v, e.outer_a, e.outer_b, e.outer_side2, q, floor));
    if (q <= floor) {
      first = k;
      break;
    }
  }
  return q;
}

/// With the model: the star around v stays as close to the input as it was
/// around p0, or within its tolerance: no triangle's centroid moves off
/// the input surface (a vertex sliding off a tip would cut it). `face` is a
/// triangle of the input near v. The distances are the walk's from there
/// whatever the foot on `face` (Surface_model::distance_around): a foot
/// inside it can lie far from the nearest point where the input bends in
/// between, and every move off tripod.off's tips looked no farther than before
/// (0.118 against 0.120, where the input was 0.0023 and 0.0184 away).
inline bool stays_on_input(const Star& s, Index i, Index face, const Vec3& v, const Sweep_context& ctx) {
  if (face == no_index) return true;
  const double tol = ctx.surface_tolerance[i];
  for (int k = 0; k < s.ring.n; ++k) {
    const Vec3 a = s.ring(k) + s.ring(s.ring.next(k));
    const Vec3 c_new = (1.0 / 3.0) * (a + v);
    // within the tolerance of `face` itself (the usual case, cheap), or of the input around it
    const double d_new = ctx.model->distance_around(c_new, face, tol);
    if (d_new <= tol) continue;
    // the centroid at p0 is the same for every trial of the star: measured
    // once, from the triangle near p0
    double& d_old = s.tri[k].input_distance;
    if (d_old < 0) {
      const Index old_face = surface_face(ctx, i, ctx.home[i]);
      d_old = old_face == no_index ? 0.0 : ctx.model->distance_around((1.0 / 3.0) * (a + s.p0), old_face);
    }
    if (d_new > d_old) return false;
  }
  return true;
}

/// Caps the step (seed section 3; with local_cap also by the star's own scale),
/// projects it onto the input when asked to and, with the safety constraints,
/// backs off by halving, then stays. Fills `out` in place: passed by value,
/// its copy read back in 16 bytes what the caller had just stored in 8, a
/// load that no store forwards.
inline void guard_move(const Star& s, Index i, Vec3 d, const Sweep_context& ctx, Move_result& out) {
  double cap = ctx.step_cap_global;
  if (ctx.local_cap) cap = std::min(cap, ctx.max_step * s.diameter_sum / s.ring.n);  // mean longest side of the star
  const double len = norm(d);
  if (len > cap) d *= cap / len;
  double t = 1.0;
  for (int attempt = 0; attempt < 4; ++attempt, t *= 0.5) {
    Vec3 v = s.p0 + t * d;
    if (ctx.model) v = project(ctx, i, v, out.home);
    const bool check_surface = ctx.model && ctx.curved[i];
    // projected, v lies on the input, in the frame's box
    const Vec3& most = ctx.coordinate_bound;
    if (((ctx.model && out.home != no_index) ||
         (std::fabs(v.x) <= most.x && std::fabs(v.y) <= most.y && std::fabs(v.z) <= most.z)) &&
        (!ctx.safety || keeps_orientation(s, v, ctx.input_facing, i)) &&
        (!check_surface || stays_on_input(s, i, surface_face(ctx, i, out.home), v, ctx)) &&
        (!ctx.model || !ctx.safety || keeps_sides(s, i, ctx.sharp))) {
      out.position = v;
      out.displacement = ctx.model ? norm(v - s.p0) : t * norm(d);
      return;
    }
  }
  out.rejected = true;
}

/// A vertex of more neighbours stays where it is: each trial position of it
/// checks its whole star against the input, so that its moves would cost
/// O(valence^2) (a cone's apex of 40 000 triangles: minutes).
constexpr int max_moving_valence = 1000;

/// Measures and categorizes the star of vertex i (the category goes into
/// `out`); false when the vertex stays: no normal, or more neighbours than
/// max_moving_valence. The first steps of every move (relocate, lift).
template <typename Arrays>
RENKA_HOT_INLINE bool movable_star(const Arrays& m, Index i, const Sweep_context& ctx, Star_entry* scratch, Star& s,
                                   Star_category& sc, Move_result& out) {
  const Index b = m.ring_begin[i];
  if (!measure_star(m.pos, m.ring.data() + b, int(m.ring_begin[i + 1] - b), i, scratch, s, ctx.local_cap,
                    ctx.reads_normals()))
    return false;
  s.outer = m.outer.empty() ? nullptr : m.outer.data() + b;
  sc = star_category(s, i, ctx);
  out.category = sc.category;
  return s.ring.n <= max_moving_valence;
}

/// Moves vertex i of the flat arrays (seed 2.2): measure, categorize, step, guard.
template <typename Arrays>
Move_result relocate_vertex(const Arrays& m, Index i, const Sweep_context& ctx, Star_entry* scratch) {
  Move_result out;
  out.position = m.pos[i];
  Star s;
  Star_category sc;
  if (!movable_star(m, i, ctx, scratch, s, sc, out)) return out;
  Vec3 d;
  if (sc.category == Vertex_category::corner || !take_step(s, i, sc, ctx, d)) return out;
  guard_move(s, i, d, ctx, out);
  return out;
}

}  // namespace internal
}  // namespace Renka

#endif
