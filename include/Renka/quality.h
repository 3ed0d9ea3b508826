// Mesh quality measures of the seed's section 3: q, alpha, gamma, sigma, h.
#ifndef RENKA_QUALITY_H
#define RENKA_QUALITY_H

#include <Renka/internal/measures.h>
#include <Renka/internal/mesh_arrays.h>
#include <Renka/internal/surface_model.h>
#include <Renka/internal/threads.h>
#include <Renka/internal/vec3.h>
#include <Renka/parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>
#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>
#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/parallel_invoke.h>
#endif

namespace Renka {

/// Quality figures of a triangle mesh (seed section 3).
struct Mesh_quality {
  double q_min = 0;      ///< smallest radius ratio 2 r_in / r_out (1: equilateral)
  double q_mean = 0;     ///< mean radius ratio
  double alpha_min = 0;  ///< smallest angle, degrees
  double gamma_max = 0;  ///< largest angle, degrees
  double sigma = 0;      ///< 100 std(r) / mean(r), r = area times triangle weight (percent)
  double area = 0;       ///< total surface area
  std::size_t triangles = 0;   ///< triangles measured
  std::size_t degenerate = 0;  ///< triangles of zero area
  /// Interior edges whose two faces' normals differ by more than
  /// folded_edge_degrees: the surface turns back on itself there (a fold).
  std::size_t folded_edges = 0;
};

/// The bend past which Mesh_quality counts an edge as folded, in degrees
/// between its faces' normals (180: the faces lie on each other).
constexpr double folded_edge_degrees = 120.0;

namespace internal {

/// Positions (user units, through `vpm`) and triangles of a face graph, in
/// vertex order, the corners in the order of the smoother's triangles
/// (internal/mesh_arrays.h). Throws Invalid_input, as smooth_mesh does, for
/// a face that is not a triangle or a non-finite coordinate (the figures of
/// either would be made up: a quad measured as its first three corners).
template <typename TriangleMesh, typename VertexPointMap>
void mesh_arrays_of(const TriangleMesh& tmesh, const VertexPointMap& vpm, std::vector<Vec3>& pos,
                    std::vector<std::array<Index, 3>>& tri) {
  auto vindex = get(CGAL::dynamic_vertex_property_t<Index>(), tmesh);
  pos.clear();
  tri.clear();
  for (auto v : vertices(tmesh)) {
    put(vindex, v, Index(pos.size()));
    const auto& p = get(vpm, v);
    pos.push_back(vec3_of(p));
    require_finite(pos.back(), pos.size() - 1, v);
  }
  tri.reserve(num_faces(tmesh));
  for (auto f : faces(tmesh)) {
    const auto h = halfedge(f, tmesh);
    require_triangle(h, tmesh);
    tri.push_back({get(vindex, target(h, tmesh)), get(vindex, target(next(h, tmesh), tmesh)), get(vindex, source(h, tmesh))});
  }
}

template <typename TriangleMesh>
void mesh_arrays_of(const TriangleMesh& tmesh, std::vector<Vec3>& pos, std::vector<std::array<Index, 3>>& tri) {
  mesh_arrays_of(tmesh, get_const_property_map(CGAL::vertex_point, tmesh), pos, tri);
}

/// Calls f(h) for each interior edge of `tmesh` (h one of its halfedges)
/// whose two faces' normals, from the points of `vpm` in `frame`, differ by
/// more than `degrees`; an edge of a face of zero area has no bend.
template <typename TriangleMesh, typename VertexPointMap, typename F>
void for_each_edge_bent_past(const TriangleMesh& tmesh, const VertexPointMap& vpm, const Unit_frame& frame,
                             double degrees, const F& f) {
  const double cos_bound = std::cos(degrees * CGAL_PI / 180.0);
  auto at = [&](auto v) {
    const auto& p = get(vpm, v);
    return frame.to_unit(vec3_of(p));
  };
  auto normal = [&](auto h) { return area_vector(at(source(h, tmesh)), at(target(h, tmesh)), at(target(next(h, tmesh), tmesh))); };
  for (auto e : edges(tmesh)) {
    const auto h = halfedge(e, tmesh);
    if (is_border_edge(h, tmesh)) continue;
    const Vec3 n1 = normal(h), n2 = normal(opposite(h, tmesh));
    const double l = norm(n1) * norm(n2);
    if (l > 0 && dot(n1, n2) < cos_bound * l) f(h);
  }
}

}  // namespace internal

/// Computes Mesh_quality of `tmesh`, any face graph of triangles, with the
/// measure the smoother's history uses (internal/measures.h), so that a run's
/// last `history` entry and the quality of its result agree.
/// Named parameters: `vertex_point_map`; `vertex_density_map` (readable map
/// vertex -> double): when given, sigma weighs each area by the mean density
/// of the triangle's vertices (seed: area over the target area 1 / density).
/// @throws Invalid_input for a face that is not a triangle or a non-finite
/// coordinate, std::invalid_argument for a density that is not positive and
/// finite (as smooth_mesh does).
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Mesh_quality mesh_quality(const TriangleMesh& tmesh,
                          const NamedParameters& np = parameters::default_values()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, tmesh));
  constexpr bool has_density = !is_default_parameter<NamedParameters, internal_np::vertex_density_map_t>::value;
  std::vector<internal::Vec3> pos;
  std::vector<std::array<internal::Index, 3>> tri;
  internal::mesh_arrays_of(tmesh, vpm, pos, tri);
  std::vector<double> density;
  if constexpr (has_density)
    for (auto v : vertices(tmesh)) {
      density.push_back(double(get(get_parameter(np, internal_np::vertex_density_map_tag), v)));
      // as smooth_mesh refuses them: a NaN gave sigma 0, "perfectly uniform"
      if (!(density.back() > 0) || !std::isfinite(density.back()))
        throw std::invalid_argument("Renka::mesh_quality: vertex_density_map value at " +
                                    internal::vertex_label(density.size() - 1, v) + " is not positive and finite");
    }
  internal::normalise_densities(density);  // sigma is a ratio: the same, and no area times density under- or overflows
  // in the unit frame: no squared area overflows or underflows at any scale
  const internal::Unit_frame frame = internal::Unit_frame::of_surface(pos, tri);
  for (internal::Vec3& p : pos) p = frame.to_unit(p);
  const internal::Mesh_figures fig = internal::measure_triangles(pos, tri, has_density ? density.data() : nullptr,
                                                                   internal::Figure_set::quality);
  Mesh_quality out;
  if (fig.triangles == 0) return out;
  out.q_min = fig.q_min;
  out.q_mean = fig.q_mean;
  out.alpha_min = fig.min_angle_deg;
  out.gamma_max = fig.max_angle_deg;
  out.sigma = fig.sigma;
  out.area = frame.user_length(frame.user_length(fig.area));
  out.triangles = fig.triangles;
  out.degenerate = fig.degenerate;
  internal::for_each_edge_bent_past(tmesh, vpm, frame, folded_edge_degrees, [&](auto) { ++out.folded_edges; });
  return out;
}

namespace internal {

/// The triangles of a mesh in a bounding-volume hierarchy for the rare exact
/// queries of directed_distance: sorted along a Morton curve of their
/// centroids, grouped `fan` at a time into leaves, and the leaves' boxes
/// `fan` at a time into the level above, up to one box. One sort to build
/// (CGAL's AABB tree splits every level: on a million-vertex sphere it took
/// 1.1 s to build for a few hundred queries), and each triangle in one leaf.
/// It reads the triangles from the mesh's arrays (kept by reference): a copy
/// as CGAL triangles took 72 bytes a triangle, twice over when both
/// directions of a Hausdorff distance are measured at once.
class Triangle_hierarchy {
 public:
  Triangle_hierarchy(const std::vector<Vec3>& pos, const std::vector<std::array<Index, 3>>& tri)
      : pos_(pos), tri_(tri) {
    std::vector<Vec3> centroid(tri.size());
    for (std::size_t f = 0; f < tri.size(); ++f)
      centroid[f] = (1.0 / 3.0) * (pos[tri[f][0]] + pos[tri[f][1]] + pos[tri[f][2]]);
    order_ = morton_order(centroid);
    std::vector<Box3> level((tri.size() + fan - 1) / fan);
    for (std::size_t j = 0; j < level.size(); ++j)
      for (std::size_t k = j * fan; k < std::min(tri.size(), (j + 1) * fan); ++k)
        for (Index v : tri[order_[k]]) level[j].add(pos[v]);
    levels_.push_back(std::move(level));
    while (levels_.back().size() > 1) {
      const std::vector<Box3>& below = levels_.back();
      std::vector<Box3> above((below.size() + fan - 1) / fan);
      for (std::size_t j = 0; j < above.size(); ++j)
        for (std::size_t k = j * fan; k < std::min(below.size(), (j + 1) * fan); ++k) above[j].add(below[k]);
      levels_.push_back(std::move(above));
    }
  }

  /// The squared distance from p to triangle f (closest_point_on_triangle).
  double squared_distance(const Vec3& p, std::size_t f) const {
    bool interior;
    return norm2(closest_point_on_triangle(p, pos_[tri_[f][0]], pos_[tri_[f][1]], pos_[tri_[f][2]], interior) - p);
  }

  /// The smallest squared distance (squared_distance) from p to a triangle
  /// when it is below `bound`, with that triangle in `nearest`; else `bound`,
  /// and `nearest` unchanged. Exact: a box is passed over only when it lies
  /// farther than `bound` by more than its rounding.
  double squared_distance_below(const Vec3& p, double bound, std::size_t& nearest) const {
    if (tri_.empty()) return bound;
    double best = bound;
    // the nodes still to visit, with their boxes' distances, the nearest on top
    std::vector<Visit>& stack = stack_;
    stack.assign(1, {levels_.back()[0].squared_distance(p), levels_.size() - 1, 0});
    while (!stack.empty()) {
      const Visit at = stack.back();
      stack.pop_back();
      if (!visible(at.d2, best)) continue;
      const std::size_t l = at.level, j = at.node;
      if (l > 0) {
        const std::size_t first = stack.size();
        for (std::size_t k = j * fan; k < std::min(levels_[l - 1].size(), (j + 1) * fan); ++k) {
          const double d2 = levels_[l - 1][k].squared_distance(p);
          if (visible(d2, best)) stack.push_back({d2, l - 1, k});
        }
        std::sort(stack.begin() + std::ptrdiff_t(first), stack.end(),
                  [](const Visit& a, const Visit& b) { return a.d2 > b.d2; });
        continue;
      }
      for (std::size_t k = j * fan; k < std::min(order_.size(), (j + 1) * fan); ++k) {
        const double d = squared_distance(p, order_[k]);
        if (d < best) {
          best = d;
          nearest = order_[k];
        }
      }
    }
    return best;
  }

 private:
  static constexpr std::size_t fan = 8;
  struct Visit {
    double d2;  // the squared distance to the node's box
    std::size_t level, node;
  };
  /// A box at squared distance d2 may hold a triangle nearer than `best`
  /// (the factor keeps the box's rounding out of the verdict).
  static bool visible(double d2, double best) { return (1 - 1e-9) * d2 <= best; }
  const std::vector<Vec3>& pos_;
  const std::vector<std::array<Index, 3>>& tri_;
  std::vector<Index> order_;            // the triangles along the curve
  std::vector<std::vector<Box3>> levels_;  // the leaves' boxes first, one box last
  mutable std::vector<Visit> stack_;
};

/// Steps of directed_distance's walk from triangle to nearer triangle of b.
constexpr int walk_steps = 4;

/// The largest distance from points sampled on the triangles of `a` to the
/// surface of `b` (both in one unit frame). Deterministic: each triangle is
/// sampled on a barycentric grid of spacing about `spacing` (at most `cap`
/// subdivisions), vertices and edges included, each vertex once. A sample is measured exactly
/// (Triangle_hierarchy of b) only when it could raise the maximum: its distance to
/// a triangle of b at the same vertex (when the meshes have the same vertices,
/// as a smoothed mesh and its input), to the last nearest triangle or to one
/// a short walk over b's triangles finds is an upper bound, and when that
/// bound is below the maximum so far the sample is passed over.
inline double directed_distance(const std::vector<Vec3>& pa, const std::vector<std::array<Index, 3>>& ta,
                                const std::vector<Vec3>& pb, const std::vector<std::array<Index, 3>>& tb,
                                double spacing, int cap) {
  const Triangle_hierarchy hierarchy(pb, tb);
  std::vector<Index> first, around;  // the triangles of b around each of its vertices
  incident_elements(tb, pb.size(), first, around);
  // q's squared distance to triangle f of b (Ericson's regions: cheaper than CGAL's)
  auto distance2 = [&](const Vec3& q, std::size_t f) { return hierarchy.squared_distance(q, f); };
  const bool shared = pa.size() == pb.size();  // a and b share their vertices (a smoothing)
  // a sample within a thousandth of the spacing of b counts as on it: where the
  // meshes coincide no sample needs the hierarchy (which is slow at a vertex of high valence)
  double worst2 = 1e-6 * spacing * spacing;
  std::size_t last = 0;  // the nearest triangle of b found for the last sample
  // lowers `bound` to q's distance to a triangle of b around vertex c, if nearer (at most 32 of them)
  auto try_fan = [&](const Vec3& q, Index c, double& bound, std::size_t& nearest) {
    for (Index k = first[c]; k < std::min(first[c + 1], first[c] + 32) && bound > worst2; ++k) {
      const double d = distance2(q, around[k]);
      if (d < bound) {
        bound = d;
        nearest = around[k];
      }
    }
  };
  // raises worst2 to the distance of sample q, unless a bound shows it cannot:
  // q's distances to the last nearest triangle, (shared meshes) to the
  // triangles of b at the sample's corners, `corners[0]` first, and then
  // to those around the nearest so far, a step at a time while that comes
  // nearer, all only while the bound is above worst2; the hierarchy last.
  // On the seed's 100K run the corners' fans left the bound above worst2 for
  // 5% of the samples, and for all but 29 of those 108782 the hierarchy's
  // answer did not raise worst2; with the walk, the hierarchy is asked 29
  // times in 2.5 million samples.
  auto measure = [&](const Vec3& q, const Index* corners, int count) {
    double bound = tb.empty() ? 0 : distance2(q, last);
    std::size_t nearest = last;  // the triangle of that bound
    for (int j = 0; j < count && shared && bound > worst2; ++j) try_fan(q, corners[j], bound, nearest);
    for (int step = 0; step < walk_steps && bound > worst2; ++step) {
      const std::size_t from = nearest;
      for (Index c : tb[from]) try_fan(q, c, bound, nearest);
      if (nearest == from) break;  // no triangle around it is nearer
    }
    if (bound > worst2) worst2 = std::max(worst2, hierarchy.squared_distance_below(q, bound, nearest));
    last = nearest;
  };
  // each vertex once (a grid's corners; on a mesh of a million triangles, the
  // only samples), then each triangle's other grid points
  std::vector<std::uint8_t> used(pa.size(), 0);
  for (const auto& t : ta)
    for (Index v : t) used[v] = 1;
  for (std::size_t v = 0; v < pa.size(); ++v)
    if (used[v]) {
      const Index c = Index(v);
      measure(pa[v], &c, 1);
    }
  for (const auto& t : ta) {
    const Vec3 &p0 = pa[t[0]], &p1 = pa[t[1]], &p2 = pa[t[2]];
    const double longest = std::sqrt(std::max({norm2(p1 - p0), norm2(p2 - p1), norm2(p0 - p2)}));
    const int n = std::max(1, std::min(cap, int(std::ceil(longest / spacing))));
    if (n == 1) continue;  // only the corners
    // the fan of the corner of fewest triangles first
    std::array<Index, 3> c = t;
    if (shared)
      for (int k = 1; k < 3; ++k)
        if (first[c[k] + 1] - first[c[k]] < first[c[0] + 1] - first[c[0]]) std::swap(c[0], c[k]);
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        if ((i == 0 && j == 0) || i == n || j == n) continue;  // a corner
        const double u = double(i) / n, v = double(j) / n;
        measure(p0 + u * (p1 - p0) + v * (p2 - p0), c.data(), 3);
      }
  }
  return worst2 > 1e-6 * spacing * spacing ? std::sqrt(worst2) : 0.0;
}

}  // namespace internal

/// Symmetric Hausdorff distance between `original` and `smoothed`, in percent
/// of the diagonal of the smoothed mesh's bounding box (seed section 3, h).
/// Each mesh is sampled on a grid of about 1/1000 of the diagonal, or coarser
/// so that at most about two million points are sampled (every vertex and
/// every edge is sampled), and the largest distance of a sample to the other
/// surface is exact (a hierarchy of boxes of its triangles), so the figure is the Hausdorff distance
/// to within about the spacing. Deterministic, in the unit frame (any scale),
/// and finite on any finite input (zero or degenerate areas included) where
/// the figure is a double (meshes farther apart than 2^500 times their sizes:
/// the distance of their boxes' centres, exact to rounding), but infinity
/// where the original lies beyond 2^500 of the smoothed one's size from it
/// and is not so far apart (one more than 2^500 times the other); 0 when
/// either has no face. Where the smoothed mesh's triangles are one point (a
/// zero diagonal), 0 if the original's are that point too, else infinity. The
/// diagonal is that of the smoothed mesh's triangles (not of isolated vertices).
/// @throws Invalid_input, as mesh_quality does, for a face that is not a
/// triangle or a non-finite coordinate of either mesh. With
/// `threads` other than 1 (0: all cores) and TBB, the two directed distances
/// are measured at once, on two threads: the same figure.
template <typename TriangleMesh1, typename TriangleMesh2>
double hausdorff_percent(const TriangleMesh1& original, const TriangleMesh2& smoothed, int threads = 1);

namespace internal {

/// hausdorff_percent with the original as its positions and triangles
/// (mesh_arrays_of, user units): a copy of a mesh to measure against at 48
/// bytes per vertex, where a copy of a Surface_mesh takes some 130. With
/// `of_original`, the same distance in percent of the original's diagonal
/// there too: the seed's figure, in percent of the result's own diagonal,
/// stays below some 100% however far a result is thrown (the seed's unguarded
/// S-ODT with an unbounded step sent cow.off a million diagonals away: h 38%).
template <typename TriangleMesh>
double hausdorff_percent_of(std::vector<Vec3> pa, std::vector<std::array<Index, 3>> ta, const TriangleMesh& smoothed,
                            int threads = 1, double* of_original = nullptr) {
  if (of_original) *of_original = 0.0;
  if (ta.empty() || num_faces(smoothed) == 0) return 0.0;
  std::vector<Vec3> pb;
  std::vector<std::array<Index, 3>> tb;
  mesh_arrays_of(smoothed, pb, tb);
  for (const auto* pos : {&pa, &pb})
    for (const Vec3& p : *pos)
      if (!is_finite(p)) {
        if (of_original) *of_original = std::numeric_limits<double>::quiet_NaN();
        return std::numeric_limits<double>::quiet_NaN();
      }
  const Unit_frame frame = Unit_frame::of_surface(pb, tb);
  // the original far off the result, beyond 2^500 of its size (a mesh set
  // beside a copy 1e300 away): their squared distances, in any one frame,
  // overflow or underflow the doubles. When the two lie farther apart than
  // 2^500 times their sizes, every distance between them is that of their
  // boxes' centres to within less than 2^-500 of it: that is the figure to
  // the last bit. Else one is more than 2^500 times the other's size, and
  // the figure, beyond what this measures, infinity.
  const auto far_off = [&](const std::array<Index, 3>& t) {
    const Vec3 q = frame.to_unit(pa[t[0]]);
    return !(std::fmax(std::fabs(q.x), std::fmax(std::fabs(q.y), std::fabs(q.z))) <= std::ldexp(1.0, 500));
  };
  if (std::any_of(ta.begin(), ta.end(), far_off)) {
    const Unit_frame fa = Unit_frame::of_surface(pa, ta);
    // user lengths: the diagonals from each one's own frame, the centres' distance from halves (no overflow)
    auto user_diagonal = [](std::vector<Vec3> p, const std::vector<std::array<Index, 3>>& t, const Unit_frame& f) {
      for (auto& x : p) x = f.to_unit(x);
      return bbox_diagonal(p, t) / f.scale;
    };
    const double da = user_diagonal(pa, ta, fa), db = user_diagonal(pb, tb, frame);
    const Vec3 half = 0.5 * fa.centre - 0.5 * frame.centre;
    const double d = 2.0 * std::hypot(half.x, half.y, half.z);
    const double inf = std::numeric_limits<double>::infinity();
    const bool apart = std::ldexp(d, -500) > da + db;
    if (of_original) *of_original = apart && da > 0 ? 100.0 * d / da : inf;
    return apart && db > 0 ? 100.0 * d / db : inf;
  }
  for (auto& p : pa) p = frame.to_unit(p);
  for (auto& p : pb) p = frame.to_unit(p);
  const double diag = bbox_diagonal(pb, tb), diag_a = bbox_diagonal(pa, ta);
  if (!(diag > 0)) {  // a distance in percent of zero: none, or beyond any
    const Vec3 c = pb[tb[0][0]];
    for (const auto& t : ta)
      for (Index v : t)
        if (!(pa[v].x == c.x && pa[v].y == c.y && pa[v].z == c.z)) {
          // the result is one point: in percent of the original, its farthest corner from it
          if (of_original) {
            double far = 0;
            for (const auto& u : ta)
              for (Index w : u) far = std::max(far, norm(pa[w] - c));
            *of_original = diag_a > 0 ? 100.0 * far / diag_a : std::numeric_limits<double>::infinity();
          }
          return std::numeric_limits<double>::infinity();
        }
    return 0.0;
  }
  const std::size_t faces = std::max(ta.size(), tb.size());
  const int cap = std::max(1, int(std::sqrt(2e6 / double(faces))));
  const double spacing = 1e-3 * diag;
  double ab = 0, ba = 0;
  auto a_to_b = [&] { ab = directed_distance(pa, ta, pb, tb, spacing, cap); };
  auto b_to_a = [&] { ba = directed_distance(pb, tb, pa, ta, spacing, cap); };
  bool measured = false;
#ifdef CGAL_LINKED_WITH_TBB
  if (threads != 1) {
    on_threads(2, [&] { tbb::parallel_invoke(a_to_b, b_to_a); });
    measured = true;
  }
#endif
  (void)threads;
  if (!measured) {
    a_to_b();
    b_to_a();
  }
  const double d = std::max(ab, ba);
  if (of_original) *of_original = diag_a > 0 ? 100.0 * d / diag_a : d > 0 ? std::numeric_limits<double>::infinity() : 0.0;
  return 100.0 * d / diag;
}

}  // namespace internal

template <typename TriangleMesh1, typename TriangleMesh2>
double hausdorff_percent(const TriangleMesh1& original, const TriangleMesh2& smoothed, int threads) {
  if (num_faces(original) == 0 || num_faces(smoothed) == 0) return 0.0;
  std::vector<internal::Vec3> pa;
  std::vector<std::array<internal::Index, 3>> ta;
  internal::mesh_arrays_of(original, pa, ta);
  return internal::hausdorff_percent_of(std::move(pa), std::move(ta), smoothed, threads);
}

namespace internal {

/// The sharp edges of `tmesh` (interior edges whose two faces' normals differ
/// by more than `degrees`) as segments of doubles in `frame`.
template <typename TriangleMesh>
std::vector<std::array<Vec3, 2>> sharp_segments(const TriangleMesh& tmesh, double degrees, const Unit_frame& frame) {
  const auto vpm = get_const_property_map(CGAL::vertex_point, tmesh);
  auto as_vec = [&](auto v) {
    const auto& p = get(vpm, v);
    return frame.to_unit(vec3_of(p));
  };
  std::vector<std::array<Vec3, 2>> out;
  for_each_edge_bent_past(tmesh, vpm, frame, degrees,
                          [&](auto h) { out.push_back({as_vec(source(h, tmesh)), as_vec(target(h, tmesh))}); });
  return out;
}

/// The largest distance from points sampled on the segments `from` (both ends
/// and three interior points each) to the nearest segment of `to`.
inline double directed_segment_distance(const std::vector<std::array<Vec3, 2>>& from,
                                        const std::vector<std::array<Vec3, 2>>& to) {
  using K = CGAL::Simple_cartesian<double>;
  std::vector<K::Segment_3> segments;
  segments.reserve(to.size());
  for (const auto& s : to) segments.emplace_back(K::Point_3(s[0].x, s[0].y, s[0].z), K::Point_3(s[1].x, s[1].y, s[1].z));
  using Primitive = CGAL::AABB_segment_primitive<K, typename std::vector<K::Segment_3>::const_iterator>;
  CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> tree(segments.cbegin(), segments.cend());
  // from the last nearest segment, not accelerate_distance_queries() (see directed_distance)
  auto near = segments.cbegin();
  double worst = 0;
  for (const auto& s : from)
    for (int k = 0; k <= 4; ++k) {
      const Vec3 p = s[0] + (s[1] - s[0]) * (k / 4.0);
      const K::Point_3 q(p.x, p.y, p.z);
      const auto hit = tree.closest_point_and_primitive(q, {near->source(), near});
      near = hit.second;
      worst = std::max(worst, CGAL::squared_distance(q, *hit.second));
    }
  return std::sqrt(worst);
}

}  // namespace internal

/// Feature distance between `original` and `smoothed`, in percent of the
/// diagonal of the smoothed mesh's bounding box: the sharp edges of each mesh
/// (faces' normals more than `degrees` apart; CGAL's `detect_sharp_edges`
/// rule) are sampled, and the largest distance from a sample to the sharp
/// edges of the other mesh, both ways, is returned. 0 when neither mesh has a
/// sharp edge; infinity when only one of them has.
template <typename TriangleMesh1, typename TriangleMesh2>
double feature_distance_percent(const TriangleMesh1& original, const TriangleMesh2& smoothed, double degrees = 60.0) {
  std::vector<internal::Vec3> pb;
  std::vector<std::array<internal::Index, 3>> tb;
  internal::mesh_arrays_of(smoothed, pb, tb);
  const internal::Unit_frame frame = internal::Unit_frame::of_surface(pb, tb);
  const auto a = internal::sharp_segments(original, degrees, frame), b = internal::sharp_segments(smoothed, degrees, frame);
  if (a.empty() && b.empty()) return 0.0;
  if (a.empty() || b.empty()) return std::numeric_limits<double>::infinity();
  for (auto& p : pb) p = frame.to_unit(p);
  const double diag = internal::bbox_diagonal(pb, tb);
  const double d = std::max(internal::directed_segment_distance(a, b), internal::directed_segment_distance(b, a));
  if (!(diag > 0)) return d > 0 ? std::numeric_limits<double>::infinity() : 0.0;  // in percent of zero
  return 100.0 * d / diag;
}

}  // namespace Renka

#endif
