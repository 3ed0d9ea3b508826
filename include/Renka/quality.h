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

}  // namespace Renka

#endif
