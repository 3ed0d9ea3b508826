// Vertex densities for the variable-density methods (seed section 2.4): the
// largest normal curvature, or 1 / LFS^2 with the local feature size LFS
// estimated as the distance to the nearer pole of the 3D Voronoi diagram of
// the vertices (Amenta, Bern and Kamvysselis 1998).
#ifndef RENKA_DENSITY_H
#define RENKA_DENSITY_H

#include <Renka/internal/densities.h>
#include <Renka/internal/vec3.h>
#include <Renka/parameters.h>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_with_circumcenter_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/exceptions.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#if defined(__has_include)
#if __has_include(<unistd.h>)
#include <unistd.h>  // sysconf, for physical_memory_bytes
#endif
#endif

namespace Renka {
namespace internal {
/// local_feature_size() refuses points whose triangulation would not fit
/// (points near a few lines): a fault of the points' geometry, told apart
/// from the other faults of an input.
class Too_many_cells : public Invalid_input {
 public:
  using Invalid_input::Invalid_input;
};

/// The triangulation behind local_feature_size(): vertices carry their input
/// index, cells cache their circumcentre. Built sequentially: CGAL's parallel
/// insertion makes a different triangulation of the cospherical points of a CAD
/// part from run to run, whose circumcentres differ in the last bits, and the
/// run amplifies that into a different mesh; the spatial sort behind insert()
/// is seeded, so the sequential build is the same every time.
struct Pole_triangulation {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Vb = CGAL::Triangulation_vertex_base_with_info_3<std::size_t, K>;
  using Cb = CGAL::Delaunay_triangulation_cell_base_with_circumcenter_3<K>;
  using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
  using DT = CGAL::Delaunay_triangulation_3<K, Tds>;
  using Input = std::vector<std::pair<K::Point_3, std::size_t>>;

  static Input input(const std::vector<Vec3>& pos) {
    Input pts;
    pts.reserve(pos.size());
    for (std::size_t i = 0; i < pos.size(); ++i) pts.emplace_back(K::Point_3(pos[i].x, pos[i].y, pos[i].z), i);
    return pts;
  }
  /// Spatially sorted insertion, as CGAL's insert() of a range of points with
  /// their info makes it (the same sort, seeded; the same hints: the same
  /// triangulation), but refusing (Invalid_input) once the triangulation
  /// holds more than `max_cells` cells.
  static void build(DT& dt, const Input& pts, std::size_t max_cells = std::numeric_limits<std::size_t>::max()) {
    std::vector<K::Point_3> points;
    points.reserve(pts.size());
    for (const auto& p : pts) points.push_back(p.first);
    std::vector<std::size_t> order(pts.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    using Traits = CGAL::Spatial_sort_traits_adapter_3<K, CGAL::Pointer_property_map<K::Point_3>::type>;
    CGAL::spatial_sort<CGAL::Sequential_tag>(order.begin(), order.end(),
                                             Traits(CGAL::make_property_map(points), dt.geom_traits()));
    DT::Vertex_handle hint;
    for (std::size_t k = 0; k < order.size(); ++k) {
      hint = dt.insert(points[order[k]], hint);
      if (hint != DT::Vertex_handle()) hint->info() = pts[order[k]].second;
      if (k % 1024 == 1023 && dt.number_of_cells() > max_cells)
        throw Too_many_cells("the feature-size density's Delaunay triangulation of these " + std::to_string(pts.size()) +
                            " vertices grew past " + std::to_string(max_cells) + " cells after " +
                            std::to_string(k + 1) + " of them (vertices near a few lines make one that grows " +
                            "with the square of their number): use the curvature density");
    }
  }
};

/// About the bytes a cell of the pole triangulation takes (its handles, the
/// cached circumcentre, the container's share): 1.76 GB held the 16 million
/// cells of two skew lines of 4000 points each.
constexpr double pole_cell_bytes = 110;

/// The most cells local_feature_size() lets the triangulation of `n` points
/// have: 32 a point (a surface's has some seven; at most 10.1 over the
/// libcgal-demo meshes) and a million more, and no more than `budget` bytes
/// hold (0: no such bound). Past it the points lie near a few lines, whose
/// triangulation grows with the square of their number (10 000 such vertices
/// took a minute and 1.5 GB to triangulate, and a run does so every
/// iteration), whatever their order in the file.
inline std::size_t max_pole_cells(std::size_t n, double budget) {
  const double cells = std::min(32.0 * double(n) + double(1 << 20),
                                budget > 0 ? budget / pole_cell_bytes : std::numeric_limits<double>::infinity());
  return std::size_t(cells);
}

/// The machine's memory in bytes, or 0 where the system does not say.
inline double physical_memory_bytes() {
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGE_SIZE)
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? double(pages) * double(page) : 0.0;
#else
  return 0.0;
#endif
}

/// A 64-bit hash of a point's coordinates (their bits, mixed by the
/// finaliser of SplitMix64): the same point, the same hash, wherever it lies
/// in the input.
inline std::uint64_t point_hash(const Pole_triangulation::K::Point_3& p) {
  auto bits = [](double x) {
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
  };
  auto mix = [](std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  return mix(bits(p.x()) ^ mix(bits(p.y()) ^ mix(bits(p.z()))));
}

/// `sample` of the points, chosen by their coordinates alone (the smallest
/// point_hash(), ties by the coordinates): a spread over the input that is
/// the same set, in the same order, whatever the order of the points. A
/// choice by place in the input let a file whose every (n / sample)-th
/// vertex lay on a few lines be refused, and the same mesh in another order
/// pass.
inline Pole_triangulation::Input pole_sample(const Pole_triangulation::Input& pts, std::size_t sample) {
  using Key = std::pair<std::uint64_t, std::size_t>;  // hash, place in pts
  std::vector<Key> keys(pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k) keys[k] = {point_hash(pts[k].first), k};
  auto before = [&](const Key& a, const Key& b) {
    if (a.first != b.first) return a.first < b.first;
    return CGAL::compare_xyz(pts[a.second].first, pts[b.second].first) == CGAL::SMALLER;
  };
  sample = std::min(sample, keys.size());
  std::nth_element(keys.begin(), keys.begin() + std::ptrdiff_t(sample), keys.end(), before);
  keys.resize(sample);
  std::sort(keys.begin(), keys.end(), before);
  Pole_triangulation::Input few;
  few.reserve(sample);
  for (const Key& k : keys) few.push_back(pts[k.second]);
  return few;
}

/// Refuses (Invalid_input) points whose Delaunay triangulation would take
/// more than `budget` bytes: points near a few lines make one that grows with
/// the square of their number (two skew lines of 16 000 points: tens of GB,
/// which no error would have stopped before the system ended the program).
/// The triangulation of `sample` points spread over the input (pole_sample:
/// the same whatever the points' order) tells: a surface's has some seven
/// cells a point at any size; one of more than 30 is taken to grow with the
/// square. Nothing else depends on it: the densities are those of the whole
/// triangulation, built after it.
inline void check_pole_triangulation_size(const Pole_triangulation::Input& pts, double budget,
                                          std::size_t sample = 2048) {
  const std::size_t n = pts.size();
  if (!(budget > 0) || n < 8 * sample) return;
  const Pole_triangulation::Input few = pole_sample(pts, sample);
  Pole_triangulation::DT dt;
  Pole_triangulation::build(dt, few);
  const double per_point = double(dt.number_of_finite_cells()) / double(sample);
  if (per_point <= 30) return;
  const double bytes = per_point * double(n) * (double(n) / double(sample)) * pole_cell_bytes;
  if (bytes > budget)
    throw Too_many_cells("the feature-size density's Delaunay triangulation of these " + std::to_string(n) +
                        " vertices would take some " + std::to_string(int(bytes / 1e9)) + " GB, more than the " +
                        std::to_string(int(budget / 1e9)) + " GB there are (vertices near a few lines make one " +
                        "that grows with the square of their number): use the curvature density");
}

/// What the passes over the Voronoi vertices gather per input point.
struct Pole_search {
  std::vector<double> far2;          // squared distance to the farthest Voronoi vertex (-1: none)
  std::vector<Vec3> far, outer;      // that vertex; the sum of the unit outer normals of hull facets
  std::vector<std::uint8_t> on_hull;
  std::vector<double> minus2;        // squared distance to the negative pole (-1: none)
  explicit Pole_search(std::size_t n) : far2(n, -1.0), far(n), outer(n), on_hull(n, 0), minus2(n, -1.0) {}
};

inline Vec3 to_vec3(const Pole_triangulation::K::Point_3& p) { return Vec3(p.x(), p.y(), p.z()); }

/// A hull facet (the finite facet of an infinite cell): its three vertices
/// are on the hull, and its unit normal, away from the interior, adds to theirs.
inline void add_hull_facet(const Pole_triangulation::DT::Cell_handle& c, int i, Pole_search& ps) {
  const auto v0 = c->vertex((i + 1) & 3), v1 = c->vertex((i + 2) & 3), v2 = c->vertex((i + 3) & 3);
  const Vec3 q0 = to_vec3(v0->point());
  Vec3 nrm = cross(to_vec3(v1->point()) - q0, to_vec3(v2->point()) - q0);
  // orient away from the interior, where the vertex across the facet lies
  const auto inside = c->neighbor(i);
  if (dot(to_vec3(inside->vertex(inside->index(c))->point()) - q0, nrm) > 0) nrm = -nrm;
  const double l = norm(nrm);
  for (const auto& v : {v0, v1, v2}) {
    ps.on_hull[v->info()] = 1;
    if (l > 0) ps.outer[v->info()] += (1.0 / l) * nrm;
  }
}

/// The circumcentre of a finite cell; false where CGAL, with its assertions
/// on (a program built without NDEBUG), refuses the cell as flat (its
/// determinant zero in doubles, as for four corners on a CAD part's plane):
/// that cell is passed over. Built with NDEBUG, CGAL divides by the zero and
/// the cell's centre is infinite, which the passes below take as they find it
/// (the densities every table of this project was made with).
template <typename Cell_handle>
bool finite_circumcentre(const Cell_handle& c, Vec3& out) {
  try {
    out = to_vec3(c->circumcenter());
  } catch (const CGAL::Failure_exception&) {
    return false;
  }
  return true;
}

/// Pass 1: the farthest Voronoi vertex of each point, and the hull's outer normals.
inline void positive_poles(const Pole_triangulation::DT& dt, const std::vector<Vec3>& pos, Pole_search& ps) {
  for (auto c = dt.all_cells_begin(); c != dt.all_cells_end(); ++c) {
    if (dt.is_infinite(c)) {
      add_hull_facet(c, c->index(dt.infinite_vertex()), ps);
      continue;
    }
    Vec3 cc;
    if (!finite_circumcentre(c, cc)) continue;
    for (int k = 0; k < 4; ++k) {
      const std::size_t v = c->vertex(k)->info();
      const double d2 = norm2(cc - pos[v]);
      if (d2 > ps.far2[v]) {
        ps.far2[v] = d2;
        ps.far[v] = cc;
      }
    }
  }
}

/// Pass 2: the farthest Voronoi vertex on the other side of the positive pole,
/// which is at infinity along the outer normal for a point of the hull.
inline void negative_poles(const Pole_triangulation::DT& dt, const std::vector<Vec3>& pos, Pole_search& ps) {
  std::vector<Vec3> u(pos.size());
  for (std::size_t v = 0; v < pos.size(); ++v) u[v] = ps.on_hull[v] ? ps.outer[v] : ps.far[v] - pos[v];
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    Vec3 cc;
    if (!finite_circumcentre(c, cc)) continue;
    for (int k = 0; k < 4; ++k) {
      const std::size_t v = c->vertex(k)->info();
      const Vec3 d = cc - pos[v];
      if (dot(d, u[v]) < 0) ps.minus2[v] = std::max(ps.minus2[v], norm2(d));
    }
  }
}

/// Local feature size at each point: distance to the nearer pole of its
/// Voronoi cell. Infinity where a side has no pole (flat or nearly flat input,
/// a triangulation of dimension < 3). Duplicate points share their value.
/// Two passes over the cells of the Delaunay triangulation (each circumcentre
/// computed once, cached by the cell base): positive poles, then negative ones.
inline std::vector<double> local_feature_size(const std::vector<Vec3>& pos) {
  using DT = Pole_triangulation::DT;
  const double inf = std::numeric_limits<double>::infinity();
  const std::size_t n = pos.size();
  std::vector<double> lfs(n, inf);
  if (n == 0) return lfs;
  const Pole_triangulation::Input pts = Pole_triangulation::input(pos);
  const double budget = physical_memory_bytes();
  check_pole_triangulation_size(pts, budget);
  DT dt;
  Pole_triangulation::build(dt, pts, max_pole_cells(n, budget));
  if (dt.dimension() < 3) return lfs;
  Pole_search ps(n);
  positive_poles(dt, pos, ps);
  negative_poles(dt, pos, ps);
  std::vector<std::uint8_t> inserted(n, 0);
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) {
    const std::size_t i = v->info();
    inserted[i] = 1;
    const double plus = ps.on_hull[i] || ps.far2[i] < 0 ? inf : std::sqrt(ps.far2[i]);
    const double minus = ps.minus2[i] >= 0 ? std::sqrt(ps.minus2[i]) : inf;
    lfs[i] = (ps.on_hull[i] && !(norm2(ps.outer[i]) > 0)) ? inf : std::min(plus, minus);
  }
  // duplicates were not inserted: they share the value of the vertex they fell on
  for (std::size_t i = 0; i < n; ++i)
    if (!inserted[i]) {
      DT::Locate_type lt;
      int li, lj;
      const DT::Cell_handle c = dt.locate(pts[i].first, lt, li, lj);
      if (lt == DT::VERTEX) lfs[i] = lfs[c->vertex(li)->info()];
    }
  return lfs;
}

/// Makes local_feature_size() the one smooth_mesh uses (registered_feature_size()),
/// once per program, before main.
inline const bool feature_size_registered = (registered_feature_size() = &local_feature_size, true);

}  // namespace internal

/// Writes into `density` (a writable map vertex -> double) the largest normal
/// curvature at each vertex (seed 2.4), clamped to `density_bounds`.
/// Named parameters: `vertex_point_map`; `density_bounds`: a
/// `std::pair<double, double>` (min, max), default (1e-5 / D, +infinity) with D
/// the diagonal of the triangles' bounding box (isolated vertices left out):
/// the seed's lower bound on curvature for a mesh of unit diagonal, the same
/// at any scale. Every density written is finite: one
/// beyond the doubles (or infinite, where the upper bound lets it be) is
/// the largest double. @throws Invalid_input for a face that is not a
/// triangle or a non-finite coordinate, with `density` unchanged;
/// std::invalid_argument for `density_bounds` other than 0 < min <= max with
/// min finite.
template <typename TriangleMesh, typename VertexDensityMap,
          typename NamedParameters = parameters::Default_named_parameters>
void curvature_density(const TriangleMesh& tmesh, VertexDensityMap density,
                       const NamedParameters& np = parameters::default_values()) {
  internal::check_given_bounds_of(np);
  internal::write_densities(tmesh, density, np, [&](const auto& pos, const auto& tri, const auto& frame) {
    const auto bounds = CGAL::parameters::choose_parameter(
        CGAL::parameters::get_parameter(np, internal_np::density_bounds_tag),
        internal::default_curvature_bounds(frame.user_length(internal::surface_diagonal(pos, tri))));
    return internal::curvature_densities(pos, tri, bounds, frame);
  });
}

/// Writes into `density` (a writable map vertex -> double) 1 / LFS^2, with the
/// local feature size LFS the distance to the nearer pole of a
/// CGAL::Delaunay_triangulation_3 of the vertices (positive pole: the farthest
/// Voronoi vertex, at infinity along the mean outer normal for a vertex of the
/// convex hull; negative pole: the farthest Voronoi vertex on the other side).
/// Named parameters: `vertex_point_map`; `density_bounds` (min, max), default
/// (1 / D^2, +infinity) with D the diagonal of the triangles' bounding box,
/// so that a vertex with no pole on a side, as on a flat input, or on no
/// face (no sample of the surface), gets the lower bound. Every
/// density written is finite, as with curvature_density(). @throws
/// Invalid_input as curvature_density() does.
template <typename TriangleMesh, typename VertexDensityMap,
          typename NamedParameters = parameters::Default_named_parameters>
void feature_size_density(const TriangleMesh& tmesh, VertexDensityMap density,
                          const NamedParameters& np = parameters::default_values()) {
  internal::check_given_bounds_of(np);
  internal::write_densities(tmesh, density, np, [&](const auto& pos, const auto& tri, const auto& frame) {
    const auto bounds = CGAL::parameters::choose_parameter(
        CGAL::parameters::get_parameter(np, internal_np::density_bounds_tag),
        internal::default_feature_size_bounds(frame.user_length(internal::surface_diagonal(pos, tri))));
    return internal::feature_size_densities(pos, internal::corner_flags(pos.size(), tri), bounds, frame, &internal::local_feature_size);
  });
}

}  // namespace Renka

#endif
