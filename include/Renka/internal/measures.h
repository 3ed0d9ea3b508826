// The one triangle measure of the package (seed section 3) and the sums of
// it over a mesh: the sweeps' figures, the iteration history and
// Renka::mesh_quality all come from here, with one angle convention.
#ifndef RENKA_INTERNAL_MEASURES_H
#define RENKA_INTERNAL_MEASURES_H

#include <Renka/internal/vec3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace Renka {
namespace internal {

/// Sides, area and extreme angles of the triangle (a, b, c). Decisions
/// compare cosines (no trigonometry in the loops); degrees are taken once,
/// by corner_angle_degrees(), for the extreme triangle of a mesh.
struct Triangle_measure {
  double ab = 0, bc = 0, ca = 0;  // side lengths
  double twice_area = 0;          // |(b - a) x (a - c)|
  double longest = 0;             // the triangle's diameter (seed section 3)
  double cos_smallest = 1;        // cosine of the smallest angle: 1 with a point-like side
  double cos_largest = -1;        // cosine of the largest angle: -1 with a point-like side
  int smallest_corner = 0;        // 0, 1, 2: the angle at a, b, c
  int largest_corner = 0;
};

/// The corner (0: a, 1: b, 2: c) of the smallest angle, opposite the shortest
/// side; from the squared sides.
inline int smallest_corner(double lab, double lbc, double lca) {
  // arithmetic on the comparisons, not branches (which compilers make of
  // ?: here): on an irregular mesh the corner is a coin toss
  const int k = 1 - int(lbc <= lca), c = int(lab <= lbc) & int(lab <= lca);
  return k + c * (2 - k);
}

/// The corner of the largest angle, opposite the longest side; from the squared sides.
inline int largest_corner(double lab, double lbc, double lca) {
  const int k = 1 - int(lbc >= lca), c = int(lab >= lbc) & int(lab >= lca);
  return k + c * (2 - k);
}

/// Cosine of the angle at corner k, from the edge vectors ab = b - a, bc, ca
/// and the side lengths: cos a = -ab.ca / (|ab| |ca|), and so on.
inline double corner_cosine(const Vec3& ab, const Vec3& bc, const Vec3& ca, double dab, double dbc, double dca,
                            int k) {
  if (k == 0) return -dot(ab, ca) / (dab * dca);
  if (k == 1) return -dot(ab, bc) / (dab * dbc);
  return -dot(bc, ca) / (dbc * dca);
}

/// Without `with_angles` the cosines stay 1 and -1 (the scale figures do not read them).
inline Triangle_measure measure_triangle(const Vec3& a, const Vec3& b, const Vec3& c, bool with_angles = true) {
  Triangle_measure t;
  const Vec3 ab = b - a, bc = c - b, ca = a - c;
  const double lab = norm2(ab), lbc = norm2(bc), lca = norm2(ca);
  t.ab = std::sqrt(lab);
  t.bc = std::sqrt(lbc);
  t.ca = std::sqrt(lca);
  t.twice_area = norm(cross(ab, ca));
  t.smallest_corner = smallest_corner(lab, lbc, lca);
  // the largest angle is opposite the longest side
  t.largest_corner = largest_corner(lab, lbc, lca);
  t.longest = t.largest_corner == 2 ? t.ab : (t.largest_corner == 0 ? t.bc : t.ca);
  if (with_angles && t.ab > 0 && t.bc > 0 && t.ca > 0) {
    // corner_cosine's terms, chosen by index rather than by branches
    const double dots[3] = {dot(ab, ca), dot(ab, bc), dot(bc, ca)};
    const double lens[3] = {t.ab * t.ca, t.ab * t.bc, t.bc * t.ca};
    t.cos_smallest = -dots[t.smallest_corner] / lens[t.smallest_corner];
    t.cos_largest = -dots[t.largest_corner] / lens[t.largest_corner];
  }
  return t;
}

/// The side of the sharp angle an edge is on, kept through a change of its
/// bend (cosines between the normals of its two faces). A sharp edge stays
/// sharp and a soft one soft; within `margin` of the angle an edge may move
/// away from it only, so that rounding cannot carry a 60.1-degree edge to 60.
/// Nor does a sharp edge fold: it may bend no further than it already did,
/// or than its fold bound, if more (fold_of: fold_degrees, or the angle plus
/// the margin if more; for an edge the input bent further, a degree more
/// than the input did). Staying sharp alone let it
/// bend on without bound, and Lawson's flips and the moves after them folded
/// CAD parts' sides onto each other (triceratops: a 128.6-degree side of a
/// flipped quad went to 159 and the moves took it to 174, a triangle turned).
/// The bound is fixed for the run, not measured from the edge's last bend:
/// a degree of slack per change let blade.off's 72-degree feature edges
/// creep past 100 to 141, a degree at a time, until its sides folded.
struct Sharp_side {
  double cos_sharp = -1;                 // -1: no rule
  double cos_above = -1, cos_below = 1;  // cosines of the angle plus and minus the margin
  double cos_fold = -1;                  // of the largest bend a sharp edge may grow to (but input_folds)
  /// The edges the input bent past cos_fold, by edge_key, sorted, each with
  /// the cosine of the largest bend it may grow to (Smoother::bound_folds:
  /// fold_slack_degrees more than the input's); null: none.
  const std::vector<std::pair<std::uint64_t, double>>* input_folds = nullptr;
  /// A right angle and some: a CAD part's right angles wobble across 90 as
  /// their vertices slide (patch-01's 90.8-degree edges held at 90: smallest
  /// angle 41.0 -> 26.3 degrees).
  static constexpr double fold_degrees = 100.0;
  static Sharp_side of_degrees(double degrees, double margin) {
    const double r = 3.14159265358979323846 / 180.0;
    Sharp_side s;
    if (!(degrees < 180)) return s;
    s.cos_sharp = std::cos(degrees * r);
    s.cos_above = std::cos(std::min(180.0, degrees + margin) * r);
    s.cos_below = std::cos(std::max(0.0, degrees - margin) * r);
    s.cos_fold = std::cos(std::min(180.0, std::max(fold_degrees, degrees + margin)) * r);
    return s;
  }
  bool active() const { return cos_sharp > -1; }
  /// A triangle of `twice_area` and `sum_sq_sides` (the sum of its squared
  /// sides) has a normal to measure a bend by: not flat to rounding.
  static bool has_normal(double twice_area, double sum_sq_sides) { return twice_area > 1e-12 * sum_sq_sides; }
  /// How much further than the input an edge it bent past cos_fold may bend:
  /// the wobble of a crease whose vertices slide (u.off's 120-degree edges
  /// held to the bit: nothing moved, smallest angle 2.99 -> 0.07).
  static constexpr double fold_slack_degrees = 1.0;
  /// The edge between vertices a and b, either way round.
  static std::uint64_t edge_key(Index a, Index b) {
    return (std::uint64_t(std::min(a, b)) << 32) | std::uint64_t(std::max(a, b));
  }
  /// The cosine of the largest bend the edge ab may grow to: its input_folds
  /// entry, else cos_fold (also for a or b no_index: an edge not known).
  double fold_of(Index a, Index b) const {
    if (!input_folds || a == no_index || b == no_index) return cos_fold;
    const std::uint64_t key = edge_key(a, b);
    const auto it = std::lower_bound(input_folds->begin(), input_folds->end(), std::make_pair(key, -2.0));
    return it != input_folds->end() && it->first == key ? it->second : cos_fold;
  }
  /// Whether a change of the bend of edge ab from `was` to `will` keeps its side.
  bool keeps(double was, double will, Index a = no_index, Index b = no_index) const {
    if (!(was < cos_sharp)) return will >= std::min(was, cos_below);
    if (!(will <= std::max(was, cos_above))) return false;
    // the edge's own bound only when its bend grows past cos_fold (seldom)
    return will >= std::min(was, cos_fold) || will >= fold_of(a, b);
  }
};


/// measure_triangle(a, b, c).cos_smallest, with only the square roots it needs.
inline double cos_smallest_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, bc = c - b, ca = a - c;
  const double lab = norm2(ab), lbc = norm2(bc), lca = norm2(ca);
  if (!(lab > 0 && lbc > 0 && lca > 0)) return 1.0;
  const int k = smallest_corner(lab, lbc, lca);
  // the two sides at corner k
  const double dab = k == 2 ? 0.0 : std::sqrt(lab), dbc = k == 0 ? 0.0 : std::sqrt(lbc), dca = k == 1 ? 0.0 : std::sqrt(lca);
  return corner_cosine(ab, bc, ca, dab, dbc, dca, k);
}

/// Sine of the smallest angle of triangle (a, b, c), where it may be below
/// `bound` (at least 0): twice its area over the two longer sides, accurate
/// for needles (where a cosine rounds to 1). Where it is certainly above, 2,
/// found without the square roots and the division: the squared sine exceeds
/// bound^2 with a margin of 1e-9, far beyond the rounding of either, in the
/// range where nothing underflows or overflows. A min over triangles that
/// only needs the values below the min so far (star_min_sine) gets the same min.
/// Likewise, where the sine is certainly below `floor` (by the same margin),
/// -1: a caller that stops at a sine of at most `floor` stops there too.
/// `l1` is |c - b|^2, given (sin_smallest_angle_below computes it): the
/// compass search measures each outer side of a star some hundreds of times.
inline double sin_smallest_angle_below_side(const Vec3& a, const Vec3& b, const Vec3& c, double l1, double bound,
                                            double floor) {
  const Vec3 ab = b - a, ac = c - a;
  const double l0 = norm2(ab), l2 = norm2(ac);  // |a - c|^2 to the bit
  const double shortest = std::min({l0, l1, l2});
  const double p2 = std::max(l0 * l1, std::max(l1 * l2, l2 * l0));  // the two longer sides, squared
  const double x2 = norm2(cross(ab, ac));                           // twice the area, squared
  const double b2 = bound * bound, t = b2 * p2 * (1 + 1e-9);
  const bool in_range = t > 1e-290 && t < 1e290 && shortest > 0;
  if (b2 > 1e-300 && in_range && x2 > t) return 2.0;
  // floor <= bound, so floor^2 p2 does not overflow; where it underflows the test only gets stricter
  const double f2 = floor * floor;
  if (floor > 0 && f2 > 1e-300 && in_range && x2 < f2 * p2 * (1 - 1e-9)) return -1.0;
  const double product = std::sqrt(p2);
  if (!(product > 0) || !(shortest > 0)) return 0.0;
  return std::sqrt(x2) / product;
}

/// sin_smallest_angle_below_side with |c - b|^2 computed here.
inline double sin_smallest_angle_below(const Vec3& a, const Vec3& b, const Vec3& c, double bound,
                                       double floor = -1) {
  return sin_smallest_angle_below_side(a, b, c, norm2(c - b), bound, floor);
}

/// Sine of the smallest angle of triangle (a, b, c).
inline double sin_smallest_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  return sin_smallest_angle_below(a, b, c, 0.0);
}

/// The angle of triangle (a, b, c) at corner k (0: a, 1: b, 2: c) in degrees,
/// by atan2, which stays accurate for the needles where a cosine is 1.
inline double corner_angle_degrees(const Vec3& a, const Vec3& b, const Vec3& c, int k) {
  const Vec3& o = k == 0 ? a : (k == 1 ? b : c);
  const Vec3& x = k == 0 ? b : (k == 1 ? c : a);
  const Vec3& y = k == 0 ? c : (k == 1 ? a : b);
  return std::atan2(norm(cross(x - o, y - o)), dot(x - o, y - o)) * (180.0 / 3.14159265358979323846);
}

/// Radius ratio q = 2 r_in / r_out = 16 A^2 / ((a + b + c) a b c), 0 when degenerate.
inline double radius_ratio(const Triangle_measure& t) {
  const double den = (t.ab + t.bc + t.ca) * t.ab * t.bc * t.ca;
  return den > 0 ? 4.0 * t.twice_area * t.twice_area / den : 0.0;
}

/// Figures of a set of triangles: seed section 3's q, alpha, gamma, sigma, and
/// the read-only figures the sweeps share (seed 2.1 and section 3).
struct Mesh_figures {
  std::size_t triangles = 0;
  std::size_t degenerate = 0;     // triangles of zero area
  double twice_area_max = 0;      // A_max of seed 2.1
  double mean_edge = 0;           // l of seed 2.1
  double mean_diameter = 0;       // mean longest side (seed section 3)
  double max_cos_min_angle = -1;  // cosine of the smallest angle, what "better" compares
  double min_angle_deg = 0, max_angle_deg = 0;
  double sigma = 0;               // 100 std(r) / mean(r), r = area times the triangle's weight
  double q_min = 0, q_mean = 0;   // radius ratio (Figure_sum with_quality)
  double area = 0;                // total area (Figure_sum with_quality)
  // of the triangles added as changeable (with a vertex that may move): the
  // largest cosine of a smallest angle, and how many are above cos 30 degrees
  double changeable_max_cos = -1;
  std::size_t changeable_under_30 = 0;
};

/// Which figures a Figure_sum makes: the scale (triangles, degenerate ones,
/// twice_area_max, mean_edge, mean_diameter: what a sweep reads); those and
/// the angles and sigma (what an iteration records); those and q and the area.
enum class Figure_set { scale, iteration, quality };

/// Sums triangles into Mesh_figures; add() in a fixed order gives fixed bits,
/// the same bits of a figure whichever set includes it.
class Figure_sum {
 public:
  explicit Figure_sum(Figure_set set = Figure_set::quality)
      : with_angles_(set != Figure_set::scale), with_q_(set == Figure_set::quality) {}

  /// Adds triangle (a, b, c), its area weighted by `weight` in sigma, and
  /// with the angles, when `changeable`, its smallest angle's cosine to
  /// those of the changeable triangles (the bits of cos_smallest_angle); the
  /// corners must outlive result(), which reads those of the extreme triangles.
  void add(const Vec3& a, const Vec3& b, const Vec3& c, double weight, bool changeable = false) {
    const Triangle_measure t = measure_triangle(a, b, c, with_angles_);
    f_.triangles += 1;
    f_.degenerate += t.twice_area > 0 ? 0 : 1;
    sum_edge_ += t.ab + t.bc + t.ca;
    sum_diameter_ += t.longest;
    f_.twice_area_max = std::max(f_.twice_area_max, t.twice_area);
    if (!with_angles_) return;
    if (changeable) {
      static const double cos_30 = std::sqrt(0.75);
      f_.changeable_max_cos = std::max(f_.changeable_max_cos, t.cos_smallest);
      f_.changeable_under_30 += t.cos_smallest > cos_30;
    }
    if (t.cos_smallest > f_.max_cos_min_angle) {
      f_.max_cos_min_angle = t.cos_smallest;
      smallest_ = {&a, &b, &c};
      smallest_corner_ = t.smallest_corner;
    }
    if (t.cos_largest < min_cos_max_angle_) {
      min_cos_max_angle_ = t.cos_largest;
      largest_ = {&a, &b, &c};
      largest_corner_ = t.largest_corner;
    }
    if (with_q_) {
      const double q = radius_ratio(t);
      q_min_ = std::min(q_min_, q);
      sum_q_ += q;
      f_.area += 0.5 * t.twice_area;
    }
    double r = 0.5 * t.twice_area;
    r *= weight;
    sum_r_ += r;
    sum_rr_ += r * r;
  }

  /// Adds what `o` summed, triangles that come after these in the order (on a
  /// tie, an extreme triangle stays the first one, as add() keeps it).
  void merge(const Figure_sum& o) {
    f_.triangles += o.f_.triangles;
    f_.degenerate += o.f_.degenerate;
    f_.twice_area_max = std::max(f_.twice_area_max, o.f_.twice_area_max);
    f_.area += o.f_.area;
    sum_edge_ += o.sum_edge_;
    sum_diameter_ += o.sum_diameter_;
    sum_r_ += o.sum_r_;
    sum_rr_ += o.sum_rr_;
    sum_q_ += o.sum_q_;
    q_min_ = std::min(q_min_, o.q_min_);
    f_.changeable_max_cos = std::max(f_.changeable_max_cos, o.f_.changeable_max_cos);
    f_.changeable_under_30 += o.f_.changeable_under_30;
    if (o.f_.max_cos_min_angle > f_.max_cos_min_angle) {
      f_.max_cos_min_angle = o.f_.max_cos_min_angle;
      smallest_ = o.smallest_;
      smallest_corner_ = o.smallest_corner_;
    }
    if (o.min_cos_max_angle_ < min_cos_max_angle_) {
      min_cos_max_angle_ = o.min_cos_max_angle_;
      largest_ = o.largest_;
      largest_corner_ = o.largest_corner_;
    }
  }

  Mesh_figures result() const {
    Mesh_figures f = f_;
    if (f.triangles == 0) return f;
    const double nt = double(f.triangles);
    f.mean_edge = sum_edge_ / (3 * nt);
    f.mean_diameter = sum_diameter_ / nt;
    const double mean = sum_r_ / nt, var = std::max(0.0, sum_rr_ / nt - mean * mean);
    f.sigma = mean > 0 ? 100.0 * std::sqrt(var) / mean : 0.0;
    if (with_q_) {
      f.q_min = q_min_;
      f.q_mean = sum_q_ / nt;
    }
    // a triangle of zero area has the angles 0 and 180
    const bool flat = f.degenerate > 0;
    // no extreme triangle: every cosine was NaN (sides overflowing), as bad as flat
    f.min_angle_deg = flat || f.max_cos_min_angle >= 1 || !smallest_[0] ? 0.0 : extreme_angle(smallest_, smallest_corner_);
    f.max_angle_deg = flat || min_cos_max_angle_ <= -1 || !largest_[0] ? 180.0 : extreme_angle(largest_, largest_corner_);
    return f;
  }

 private:
  static double extreme_angle(const std::array<const Vec3*, 3>& t, int corner) {
    return corner_angle_degrees(*t[0], *t[1], *t[2], corner);
  }
  bool with_angles_, with_q_;
  Mesh_figures f_;
  double sum_edge_ = 0, sum_diameter_ = 0, sum_r_ = 0, sum_rr_ = 0, sum_q_ = 0;
  double q_min_ = 1e300, min_cos_max_angle_ = 1;
  std::array<const Vec3*, 3> smallest_{}, largest_{};  // the extreme triangles' corners
  int smallest_corner_ = 0, largest_corner_ = 0;
};

/// Adds triangles `tri[lo .. hi)` of the points `pos` to `sum`, each weighted
/// by the mean `density` of its corners (null: uniform density); with
/// `movable` (by point, else null), a triangle with a movable corner is changeable.
inline void sum_triangles(const std::vector<Vec3>& pos, const std::vector<std::array<Index, 3>>& tri,
                          const double* density, std::size_t lo, std::size_t hi, Figure_sum& sum,
                          const std::uint8_t* movable = nullptr) {
  for (std::size_t k = lo; k < hi; ++k) {
    const auto& t = tri[k];
    const double weight = density ? (density[t[0]] + density[t[1]] + density[t[2]]) / 3.0 : 1.0;
    sum.add(pos[t[0]], pos[t[1]], pos[t[2]], weight, movable && (movable[t[0]] | movable[t[1]] | movable[t[2]]));
  }
}

/// Figures of the triangles `tri` of the points `pos`; `density` (by point)
/// may be null for uniform density.
inline Mesh_figures measure_triangles(const std::vector<Vec3>& pos, const std::vector<std::array<Index, 3>>& tri,
                                      const double* density, Figure_set set, const std::uint8_t* movable = nullptr) {
  Figure_sum sum(set);
  sum_triangles(pos, tri, density, 0, tri.size(), sum, movable);
  return sum.result();
}

/// Scales the densities by the power of two that brings the largest finite
/// one into [1, 2). The area functional's weights matter only relative to
/// each other, and at the ends of the doubles their products under- or
/// overflowed (curvature densities near 1e160 on a mesh at 1e-160, feature
/// size ones below 1e-150 on a mesh beyond 1e75): no vertex moved. Exact for
/// all but densities 2^1022 times below the largest, and so the same run to
/// the bit at any other scale.
inline void normalise_densities(std::vector<double>& d) {
  double top = 0;
  for (double x : d)
    if (std::isfinite(x)) top = std::max(top, x);
  if (!(top > 0)) return;
  const int e = std::ilogb(top);
  for (double& x : d) x = std::ldexp(x, -e);
}

}  // namespace internal
}  // namespace Renka

#endif
