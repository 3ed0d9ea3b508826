// Mesh quality measures of the seed's section 3: q, alpha, gamma, sigma, h.
#ifndef RENKA_QUALITY_H
#define RENKA_QUALITY_H

#include <Renka/internal/measures.h>
#include <Renka/internal/vec3.h>
#include <Renka/parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/distance.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace Renka {

/// Quality figures of a triangle mesh (seed section 3).
struct Mesh_quality {
  double q_min = 0;      ///< smallest radius ratio 2 r_in / r_out (1: equilateral)
  double q_mean = 0;     ///< mean radius ratio
  double alpha_min = 0;  ///< smallest angle, degrees
  double gamma_max = 0;  ///< largest angle, degrees
  double sigma = 0;      ///< 100 std(r) / mean(r), r = area times triangle weight (percent)
  double area = 0;       ///< total surface area
  std::size_t triangles = 0;
  std::size_t degenerate = 0;  ///< triangles of zero area
};

/// Computes Mesh_quality of `tmesh`, any face graph of triangles, with the
/// measure the smoother's history uses (internal/measures.h), so that a run's
/// last `history` entry and the quality of its result agree.
/// Named parameters: `vertex_point_map`; `vertex_density_map` (readable map
/// vertex -> double): when given, sigma weighs each area by the mean density
/// of the triangle's vertices (seed: area over the target area 1 / density).
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Mesh_quality mesh_quality(const TriangleMesh& tmesh,
                          const NamedParameters& np = parameters::default_values()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, tmesh));
  constexpr bool has_density = !is_default_parameter<NamedParameters, internal_np::vertex_density_map_t>::value;
  // flat arrays, the corners in the order of the smoother's triangles (internal/mesh_arrays.h)
  auto vindex = get(CGAL::dynamic_vertex_property_t<internal::Index>(), tmesh);
  std::vector<internal::Vec3> pos;
  std::vector<double> density;
  for (auto v : vertices(tmesh)) {
    put(vindex, v, internal::Index(pos.size()));
    const auto& p = get(vpm, v);
    pos.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    if constexpr (has_density) density.push_back(double(get(get_parameter(np, internal_np::vertex_density_map_tag), v)));
  }
  std::vector<std::array<internal::Index, 3>> tri;
  tri.reserve(num_faces(tmesh));
  for (auto f : faces(tmesh)) {
    const auto h = halfedge(f, tmesh);
    tri.push_back({get(vindex, target(h, tmesh)), get(vindex, target(next(h, tmesh), tmesh)), get(vindex, source(h, tmesh))});
  }
  const internal::Mesh_figures fig = internal::measure_triangles(pos, tri, has_density ? density.data() : nullptr, true);
  Mesh_quality out;
  if (fig.triangles == 0) return out;
  out.q_min = fig.q_min;
  out.q_mean = fig.q_mean;
  out.alpha_min = fig.min_angle_deg;
  out.gamma_max = fig.max_angle_deg;
  out.sigma = fig.sigma;
  out.area = fig.area;
  out.triangles = fig.triangles;
  out.degenerate = fig.degenerate;
  return out;
}

/// Symmetric Hausdorff distance between `original` and `smoothed`, in percent
/// of the diagonal of the smoothed mesh's bounding box (seed section 3, h),
/// approximated by CGAL::Polygon_mesh_processing on sampled points.
template <typename TriangleMesh1, typename TriangleMesh2>
double hausdorff_percent(const TriangleMesh1& original, const TriangleMesh2& smoothed) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  if (num_faces(original) == 0 || num_faces(smoothed) == 0) return 0.0;
  const CGAL::Bbox_3 bb = PMP::bbox(smoothed);
  const double dx = bb.xmax() - bb.xmin(), dy = bb.ymax() - bb.ymin(), dz = bb.zmax() - bb.zmin();
  const double diag = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (!(diag > 0)) return 0.0;
  const double h = PMP::approximate_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(
      original, smoothed, CGAL::parameters::default_values(), CGAL::parameters::default_values());
  return 100.0 * h / diag;
}

namespace internal {

/// The sharp edges of `tmesh` (interior edges whose two faces' normals differ
/// by more than `degrees`) as segments of doubles.
template <typename TriangleMesh>
std::vector<std::array<Vec3, 2>> sharp_segments(const TriangleMesh& tmesh, double degrees) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  const double cos_sharp = std::cos(degrees * CGAL_PI / 180.0);
  auto as_vec = [&](auto v) {
    const auto& p = get(CGAL::vertex_point, tmesh, v);
    return Vec3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  };
  std::vector<std::array<Vec3, 2>> out;
  for (auto e : edges(tmesh)) {
    const auto h = halfedge(e, tmesh);
    if (is_border_edge(h, tmesh)) continue;
    const auto n1 = PMP::compute_face_normal(face(h, tmesh), tmesh);
    const auto n2 = PMP::compute_face_normal(face(opposite(h, tmesh), tmesh), tmesh);
    if (CGAL::to_double(n1 * n2) < cos_sharp) out.push_back({as_vec(source(h, tmesh)), as_vec(target(h, tmesh))});
  }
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
  tree.accelerate_distance_queries();
  double worst = 0;
  for (const auto& s : from)
    for (int k = 0; k <= 4; ++k) {
      const Vec3 p = s[0] + (s[1] - s[0]) * (k / 4.0);
      worst = std::max(worst, tree.squared_distance(K::Point_3(p.x, p.y, p.z)));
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
  const auto a = internal::sharp_segments(original, degrees), b = internal::sharp_segments(smoothed, degrees);
  if (a.empty() && b.empty()) return 0.0;
  if (a.empty() || b.empty()) return std::numeric_limits<double>::infinity();
  const CGAL::Bbox_3 bb = CGAL::Polygon_mesh_processing::bbox(smoothed);
  const double dx = bb.xmax() - bb.xmin(), dy = bb.ymax() - bb.ymin(), dz = bb.zmax() - bb.zmin();
  const double diag = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (!(diag > 0)) return 0.0;
  return 100.0 * std::max(internal::directed_segment_distance(a, b), internal::directed_segment_distance(b, a)) / diag;
}

}  // namespace Renka

#endif
