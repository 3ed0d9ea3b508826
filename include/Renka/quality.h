// Mesh quality measures of the seed's section 3: q, alpha, gamma, sigma, h.
#ifndef RENKA_QUALITY_H
#define RENKA_QUALITY_H

#include <Renka/internal/vec3.h>
#include <Renka/parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/distance.h>

#include <algorithm>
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

/// Computes Mesh_quality of `tmesh`, any face graph of triangles.
/// Named parameters: `vertex_point_map`; `vertex_density_map` (readable map
/// vertex -> double): when given, sigma weighs each area by the mean density
/// of the triangle's vertices (seed: area over the target area 1 / density).
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Mesh_quality mesh_quality(const TriangleMesh& tmesh,
                          const NamedParameters& np = parameters::default_values()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  using internal::Vec3;
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, tmesh));
  auto P = [&](auto v) {
    const auto& p = get(vpm, v);
    return Vec3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  };
  constexpr bool has_density = !is_default_parameter<NamedParameters, internal_np::vertex_density_map_t>::value;
  Mesh_quality out;
  out.q_min = std::numeric_limits<double>::infinity();
  out.alpha_min = 180;
  out.gamma_max = 0;
  double sr = 0, srr = 0, sq = 0;
  const double rad = 180.0 / 3.14159265358979323846;
  for (auto f : faces(tmesh)) {
    const auto h = halfedge(f, tmesh);
    const auto va = source(h, tmesh), vb = target(h, tmesh), vc = target(next(h, tmesh), tmesh);
    const Vec3 a = P(va), b = P(vb), c = P(vc);
    const double twice_area = internal::norm(internal::cross(b - a, c - a));
    const double la = internal::norm(c - b), lb = internal::norm(a - c), lc = internal::norm(b - a);
    // q = 2 r_in / r_out = 16 A^2 / ((la + lb + lc) la lb lc)
    const double den = (la + lb + lc) * la * lb * lc;
    const double q = den > 0 ? 4.0 * twice_area * twice_area / den : 0.0;
    out.q_min = std::min(out.q_min, q);
    sq += q;
    auto angle = [&](const Vec3& o, const Vec3& x, const Vec3& y) {
      return std::atan2(internal::norm(internal::cross(x - o, y - o)), internal::dot(x - o, y - o)) * rad;
    };
    if (twice_area > 0) {
      for (double x : {angle(a, b, c), angle(b, c, a), angle(c, a, b)}) {
        out.alpha_min = std::min(out.alpha_min, x);
        out.gamma_max = std::max(out.gamma_max, x);
      }
    } else {  // collinear or coincident corners: angles 0 and 180
      ++out.degenerate;
      out.alpha_min = 0;
      out.gamma_max = 180;
    }
    double r = 0.5 * twice_area;
    out.area += r;
    if constexpr (has_density) {
      auto dm = get_parameter(np, internal_np::vertex_density_map_tag);
      r *= (double(get(dm, va)) + double(get(dm, vb)) + double(get(dm, vc))) / 3.0;
    }
    sr += r;
    srr += r * r;
    ++out.triangles;
  }
  if (out.triangles == 0) {
    out = Mesh_quality();
    return out;
  }
  const double nt = double(out.triangles);
  out.q_mean = sq / nt;
  const double mean = sr / nt, var = std::max(0.0, srr / nt - mean * mean);
  out.sigma = mean > 0 ? 100.0 * std::sqrt(var) / mean : 0.0;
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
