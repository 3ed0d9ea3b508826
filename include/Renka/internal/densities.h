// The densities' arithmetic that needs no 3D triangulation: the curvature
// density of seed 2.4, the bounds of both densities, and the feature-size
// density from a local feature size computed elsewhere (Renka/density.h).
#ifndef RENKA_INTERNAL_DENSITIES_H
#define RENKA_INTERNAL_DENSITIES_H

#include <Renka/internal/mesh_arrays.h>
#include <Renka/internal/vec3.h>
#include <Renka/parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace Renka {
namespace internal {

/// Area-weighted vertex normals (seed eq. 1), unnormalised, from the triangles.
inline std::vector<Vec3> vertex_normal_sums(const std::vector<Vec3>& pos, const std::vector<std::array<Index, 3>>& tri) {
  std::vector<Vec3> n(pos.size());
  for (const auto& t : tri) {
    const Vec3 a = area_vector(pos[t[0]], pos[t[1]], pos[t[2]]);
    n[t[0]] += a;
    n[t[1]] += a;
    n[t[2]] += a;
  }
  return n;
}

/// seed 2.4: at each vertex the largest over its edges of turning angle over
/// edge length, the turning angle measured between the vertex normal and the
/// neighbour's normal projected onto the plane of the normal and the edge.
/// Vertices without a defined normal or edge get 0.
inline std::vector<double> largest_normal_curvature(const std::vector<Vec3>& pos,
                                                    const std::vector<std::array<Index, 3>>& tri) {
  std::vector<Vec3> n = vertex_normal_sums(pos, tri);
  for (Vec3& v : n) {
    const double l = norm(v);
    v = l > 0 && std::isfinite(l) ? (1.0 / l) * v : Vec3();
  }
  std::vector<double> kappa(pos.size(), 0.0);
  auto edge = [&](Index v, Index w) {
    const Vec3 e = pos[w] - pos[v];
    const double len = norm(e);
    if (!(len > 0) || norm2(n[v]) == 0 || norm2(n[w]) == 0) return;
    Vec3 m = cross(n[v], e);  // normal of the plane spanned by n_v and e
    const double lm = norm(m);
    if (!(lm > 0)) return;  // the edge runs along the normal: no plane
    m *= 1.0 / lm;
    const Vec3 nw = n[w] - dot(n[w], m) * m;
    const double turn = std::atan2(norm(cross(n[v], nw)), dot(n[v], nw));
    kappa[v] = std::max(kappa[v], turn / len);
  };
  for (const auto& t : tri)
    for (int k = 0; k < 3; ++k) {  // both directions of every edge, once per incident face
      edge(t[k], t[(k + 1) % 3]);
      edge(t[(k + 1) % 3], t[k]);
    }
  return kappa;
}

/// The documented default bounds of each density. Curvature: the seed's lower
/// bound 1e-5 for a mesh of unit diagonal, relative to the diagonal so that it
/// means the same at any scale.
/// Where the bound underflows (a diagonal beyond about 1e154 for the
/// feature size, or overflowing), it is the smallest positive normal double.
inline std::pair<double, double> default_curvature_bounds(double diagonal) {
  const double lo = diagonal > 0 ? 1e-5 / diagonal : 1e-5;
  return {std::max(lo, std::numeric_limits<double>::min()), std::numeric_limits<double>::infinity()};
}
inline std::pair<double, double> default_feature_size_bounds(double diagonal) {
  // an LFS beyond the bounding-box diagonal (or infinite) counts as the diagonal
  const double lo = diagonal > 0 ? 1.0 / (diagonal * diagonal) : 1.0;
  return {std::max(lo, std::numeric_limits<double>::min()), std::numeric_limits<double>::infinity()};
}

/// Density bounds of user units (1 / length^power) in the units of `frame`,
/// kept positive and ordered where the conversion under- or overflows.
inline std::pair<double, double> bounds_in_frame(std::pair<double, double> b, const Unit_frame& frame, int power) {
  for (int k = 0; k < power; ++k) {
    b.first /= frame.scale;
    b.second /= frame.scale;
  }
  b.first = std::clamp(b.first, std::numeric_limits<double>::min(), std::numeric_limits<double>::max());
  b.second = std::max(b.second, b.first);
  return b;
}

/// The rule for the density_bounds (min, max) a caller gives: 0 < min <= max,
/// and min finite (max may be infinite: no upper clamp; an infinite min
/// would clamp every density to one value).
inline bool valid_density_bounds(double lo, double hi) { return lo > 0 && lo < HUGE_VAL && hi >= lo; }

inline void check_given_bounds(const std::pair<double, double>& b) {
  if (!valid_density_bounds(b.first, b.second))
    throw std::invalid_argument("Renka: density_bounds must satisfy 0 < min <= max, min finite");
}

/// check_given_bounds for the density_bounds of `np`, when given.
template <typename NP>
void check_given_bounds_of(const NP& np) {
  if constexpr (!CGAL::parameters::is_default_parameter<NP, internal_np::density_bounds_t>::value) {
    const auto b = CGAL::parameters::get_parameter(np, internal_np::density_bounds_tag);
    check_given_bounds({double(b.first), double(b.second)});
  }
}

/// The bounds a density function clamps to, the caller's or the defaults:
/// positive and ordered. A default lower bound in user units may be
/// infinite (1 / D^2 of a surface 1e-300 across), and clamps every density
/// to the largest double (finite_in_user_units).
inline void check_bounds(const std::pair<double, double>& b) {
  if (!(b.first > 0) || !(b.second >= b.first) || std::isnan(b.second))
    throw std::invalid_argument("Renka: density_bounds must satisfy 0 < min <= max");
}

/// A density in user units beyond the doubles (a feature size of 1e-300 has
/// 1e600), or infinite where the default upper bound lets it be, is the
/// largest double: a density map, and the PLY of --write-density, holds finite
/// numbers only. The smoother's own densities (frame units) stay as they are.
inline double finite_in_user_units(double x, bool user_units) {
  return user_units ? std::min(x, std::numeric_limits<double>::max()) : x;
}

/// Curvature densities of positions in `frame` (Unit_frame), in user units
/// (1 / length), clamped to `bounds` (user units too); with `user_units`
/// false, in the frame's units and clamped to bounds in those (the smoother's
/// weights: no user unit under- or overflows).
inline std::vector<double> curvature_densities(const std::vector<Vec3>& pos, const std::vector<std::array<Index, 3>>& tri,
                                               std::pair<double, double> bounds, const Unit_frame& frame,
                                               bool user_units = true) {
  check_bounds(bounds);
  const double to_result = user_units ? frame.scale : 1.0;
  std::vector<double> d = largest_normal_curvature(pos, tri);
  for (double& x : d)
    x = finite_in_user_units(std::clamp(std::isfinite(x) ? x * to_result : bounds.second, bounds.first, bounds.second),
                             user_units);
  return d;
}

/// The local feature size at each of the positions (Renka/density.h: local_feature_size).
using Feature_size_function = std::vector<double> (*)(const std::vector<Vec3>&);

/// The feature-size function for smooth_mesh's Method::feature_size_density:
/// set when a translation unit of the program includes <Renka/density.h>, so
/// that <Renka/smooth_mesh.h> alone does not pull in the 3D triangulation.
inline Feature_size_function& registered_feature_size() {
  static Feature_size_function f = nullptr;
  return f;
}

/// 1 / LFS^2 of positions in `frame`, in user units (1 / length^2), clamped to
/// `bounds`, with the local feature size from `feature_size`; with
/// `user_units` false in the frame's units, as curvature_densities. The
/// poles are those of the vertices on a face (`on_face`, by vertex): a vertex
/// on none is no sample of the surface (one far off would change the poles of
/// the surface's), and gets the lower bound.
inline std::vector<double> feature_size_densities(const std::vector<Vec3>& pos, const std::vector<std::uint8_t>& on_face,
                                                  std::pair<double, double> bounds, const Unit_frame& frame,
                                                  Feature_size_function feature_size, bool user_units = true) {
  check_bounds(bounds);
  if (!feature_size)
    throw std::invalid_argument(
        "Renka::smooth_mesh: Method::feature_size_density needs #include <Renka/density.h> in the program "
        "(the poles come from CGAL's Delaunay_triangulation_3, which <Renka/smooth_mesh.h> leaves out)");
  std::vector<double> d;
  if (std::find(on_face.begin(), on_face.end(), 0) == on_face.end()) {
    d = feature_size(pos);
  } else {
    std::vector<Vec3> samples;
    for (std::size_t i = 0; i < pos.size(); ++i)
      if (on_face[i]) samples.push_back(pos[i]);
    const std::vector<double> at = feature_size(samples);
    d.assign(pos.size(), std::numeric_limits<double>::infinity());
    for (std::size_t i = 0, k = 0; i < pos.size(); ++i)
      if (on_face[i]) d[i] = at[k++];
  }
  for (double& x : d) {
    const double lfs = user_units ? frame.user_length(x) : x;
    const double rho = lfs > 0 ? 1.0 / lfs / lfs : std::numeric_limits<double>::infinity();
    x = finite_in_user_units(std::clamp(std::isnan(rho) ? bounds.first : rho, bounds.first, bounds.second), user_units);
  }
  return d;
}

/// Copies positions (in their Unit_frame) and triangles of `tmesh` into
/// arrays, lets `compute(pos, tri, frame)` return one density per vertex, and
/// writes them into `density`. Throws Invalid_input, as smooth_mesh does, for
/// a face that is not a triangle or a non-finite coordinate (a NaN went on
/// into the 3D triangulation, and a quad was read as its first three corners),
/// with `density` unchanged.
template <typename TriangleMesh, typename VertexDensityMap, typename NP, typename Compute>
void write_densities(const TriangleMesh& tmesh, VertexDensityMap& density, const NP& np, const Compute& compute) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, tmesh));
  auto vindex = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tmesh);
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> verts;
  std::vector<Vec3> pos;
  for (auto v : vertices(tmesh)) {
    put(vindex, v, verts.size());
    verts.push_back(v);
    const auto& p = get(vpm, v);
    pos.push_back(vec3_of(p));
    require_finite(pos.back(), pos.size() - 1, v);
  }
  std::vector<std::array<Index, 3>> tri;
  for (auto f : faces(tmesh)) {
    const auto h = halfedge(f, tmesh);
    require_triangle(h, tmesh);
    tri.push_back({Index(get(vindex, source(h, tmesh))), Index(get(vindex, target(h, tmesh))),
                   Index(get(vindex, target(next(h, tmesh), tmesh)))});
  }
  const Unit_frame frame = Unit_frame::of_surface(pos, tri);
  // as smooth_mesh: a part the frame cannot resolve would get the densities of its rounding
  const Unresolved_part part = unresolved_part(pos, frame, [&](const auto& f) {
    for (const auto& t : tri) f(t[0], t[1], t[2]);
  });
  if (part.vertex != no_index)
    throw Invalid_input(vertex_label(part.vertex, verts[part.vertex]) + unresolved_part_text(part, frame) +
                        "; compute the densities of the parts apart");
  for (Vec3& p : pos) p = frame.to_unit(p);
  const std::vector<double> d = compute(pos, tri, frame);
  for (std::size_t i = 0; i < verts.size(); ++i) put(density, verts[i], d[i]);
}

}  // namespace internal
}  // namespace Renka

#endif
