// Renka::smooth_mesh: improves the triangles of a surface mesh by moving its
// vertices within their tangent planes or along their creases (R. J. Renka,
// "Two Simple Methods for Improving a Triangle Mesh Surface", CGF 2015).
#ifndef RENKA_SMOOTH_MESH_H
#define RENKA_SMOOTH_MESH_H

#include <Renka/density.h>
#include <Renka/internal/delaunay_flips.h>
#include <Renka/internal/mesh_arrays.h>
#include <Renka/internal/relocation.h>
#include <Renka/internal/sweep.h>
#include <Renka/internal/vertex_categorization.h>
#include <Renka/parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <chrono>
#include <iterator>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace Renka {

/// The smoothing methods (seed sections 2.4 and 3).
enum class Method {
  laplacian,            ///< centroid of the 1-ring, projected (baseline)
  sodt,                 ///< suboptimal Delaunay triangulation smoothing (baseline)
  angle_based,          ///< weights 1 / |opposite edge|: uniform angles
  uniform_area,         ///< weights 1: uniform triangle areas
  hybrid,               ///< uniform area, then `angle_iterations` angle-based iterations
  curvature_density,    ///< area-based, triangle weights from curvature densities
  feature_size_density  ///< area-based, triangle weights from 1 / LFS^2 densities
};

/// Bad input the library cannot smooth (not a triangle mesh, non-finite coordinates, ...).
class Invalid_input : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Figures of one outer iteration, as passed to the iteration visitor.
struct Iteration_figures {
  int iteration = 0;              ///< 1-based
  double alpha_min = 0;           ///< smallest angle, degrees
  double gamma_max = 0;           ///< largest angle, degrees
  double sigma = 0;               ///< 100 std(r) / mean(r), r = area times triangle weight
  std::size_t corners = 0;        ///< corners found in the iteration's last sweep
  std::size_t creases = 0;        ///< crease vertices found in the iteration's last sweep
  std::size_t flips = 0;          ///< edge flips of the iteration
  double max_displacement = 0;    ///< largest move, relative to the mean triangle diameter
  std::size_t rejected_moves = 0; ///< moves refused by the guards
};

/// What a run did.
struct Smoothing_report {
  int iterations = 0;             ///< outer iterations run
  bool converged = false;         ///< the last iteration met the convergence test
  std::size_t flips = 0;          ///< edge flips in all
  std::size_t corners = 0;        ///< corners in the last sweep
  std::size_t creases = 0;        ///< crease vertices in the last sweep
  std::size_t rejected_moves = 0; ///< moves refused by the guards in all
  int returned_iteration = 0;     ///< iterate returned (0: the input), see protect_smallest_angle
  double seconds_density = 0;     ///< computing densities / triangle weights
  double seconds_smoothing = 0;   ///< sweeps, including categorization
  double seconds_flips = 0;       ///< Lawson flips and rebuilding the 1-rings
  double seconds_total = 0;
  std::vector<Iteration_figures> history;  ///< one entry per outer iteration

  /// Appends the report of a run that continued this one (for example the
  /// angle-based iterations of the seed's "Var. density" after a density method).
  void append(const Smoothing_report& more) {
    const int offset = iterations;
    iterations += more.iterations;
    converged = more.converged;
    flips += more.flips;
    corners = more.corners;
    creases = more.creases;
    rejected_moves += more.rejected_moves;
    returned_iteration = offset + more.returned_iteration;
    seconds_density += more.seconds_density;
    seconds_smoothing += more.seconds_smoothing;
    seconds_flips += more.seconds_flips;
    seconds_total += more.seconds_total;
    for (Iteration_figures f : more.history) {
      f.iteration += offset;
      history.push_back(f);
    }
  }
};

namespace internal {

/// Every option of smooth_mesh, with its default. The defaults here are the
/// ones documented at smooth_mesh() and are checked against it by a test.
struct Settings {
  Method method = Method::hybrid;
  int number_of_iterations = 30;
  int sweeps_per_iteration = 2;
  int angle_iterations = 5;
  double max_step = 0.05;
  double convergence_tolerance = 0.005;
  double feature_epsilon = 2.0;
  double feature_eta = 2.0;
  Feature_detection feature_detection = Feature_detection::shape_weighted;
  bool preserve_volume = false;
  bool use_Delaunay_flips = true;
  bool use_safety_constraints = true;
  bool protect_smallest_angle = true;
  bool local_step_cap = true;
  Flip_guard flip_guard = Flip_guard::dihedral;
  double flip_dihedral_bound = 28.0;
  int number_of_threads = 1;
  bool check_validity = false;
  bool density_bounds_given = false;
  std::pair<double, double> density_bounds{0, 0};  // default: per method, see density.h
};

template <typename NP>
Settings read_settings(const NP& np) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Settings d, s;
  s.method = choose_parameter(get_parameter(np, internal_np::method_tag), d.method);
  s.number_of_iterations = int(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations),
                                                d.number_of_iterations));
  s.sweeps_per_iteration = int(choose_parameter(get_parameter(np, internal_np::sweeps_per_iteration_tag),
                                                d.sweeps_per_iteration));
  s.angle_iterations = int(choose_parameter(get_parameter(np, internal_np::angle_iterations_tag),
                                            d.angle_iterations));
  s.max_step = choose_parameter(get_parameter(np, internal_np::max_step_tag), d.max_step);
  s.convergence_tolerance = choose_parameter(get_parameter(np, internal_np::convergence_tolerance_tag),
                                             d.convergence_tolerance);
  s.feature_epsilon = choose_parameter(get_parameter(np, internal_np::feature_epsilon_tag), d.feature_epsilon);
  s.feature_eta = choose_parameter(get_parameter(np, internal_np::feature_eta_tag), d.feature_eta);
  s.feature_detection = choose_parameter(get_parameter(np, internal_np::feature_detection_tag),
                                         d.feature_detection);
  s.preserve_volume = choose_parameter(get_parameter(np, internal_np::preserve_volume_tag), d.preserve_volume);
  s.use_Delaunay_flips = choose_parameter(get_parameter(np, CGAL::internal_np::use_Delaunay_flips),
                                          d.use_Delaunay_flips);
  s.use_safety_constraints = choose_parameter(get_parameter(np, CGAL::internal_np::use_safety_constraints),
                                              d.use_safety_constraints);
  s.protect_smallest_angle = choose_parameter(get_parameter(np, internal_np::protect_smallest_angle_tag),
                                              d.protect_smallest_angle);
  s.local_step_cap = choose_parameter(get_parameter(np, internal_np::local_step_cap_tag), d.local_step_cap);
  s.flip_guard = choose_parameter(get_parameter(np, internal_np::flip_guard_tag), d.flip_guard);
  s.flip_dihedral_bound = choose_parameter(get_parameter(np, internal_np::flip_dihedral_bound_tag),
                                           d.flip_dihedral_bound);
  if constexpr (!CGAL::parameters::is_default_parameter<NP, internal_np::density_bounds_t>::value) {
    s.density_bounds_given = true;
    const auto b = get_parameter(np, internal_np::density_bounds_tag);
    s.density_bounds = {double(b.first), double(b.second)};
  }
  s.check_validity = choose_parameter(get_parameter(np, internal_np::check_validity_tag), d.check_validity);
  s.number_of_threads = int(choose_parameter(get_parameter(np, internal_np::number_of_threads_tag),
                                             d.number_of_threads));
  return s;
}

inline void check_settings(const Settings& s) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("Renka::smooth_mesh: " + what); };
  if (s.number_of_iterations < 0) fail("number_of_iterations must be >= 0");
  if (s.sweeps_per_iteration < 1) fail("sweeps_per_iteration must be >= 1");
  if (s.angle_iterations < 0) fail("angle_iterations must be >= 0");
  if (!(s.max_step > 0) || !std::isfinite(s.max_step)) fail("max_step must be positive and finite");
  if (!(s.convergence_tolerance >= 0)) fail("convergence_tolerance must be >= 0");
  if (!(s.feature_epsilon >= 0) || !(s.feature_eta >= 0)) fail("feature_epsilon and feature_eta must be >= 0");
  if (!(s.flip_dihedral_bound >= 0)) fail("flip_dihedral_bound must be >= 0");
  if (s.number_of_threads < 0) fail("number_of_threads must be >= 0");
}

/// The halfedge structure's own consistency, isolated vertices allowed: every
/// halfedge's next, prev and opposite agree, every face is a triangle, every
/// vertex with a halfedge is its target.
template <typename TriangleMesh>
bool valid_structure(const TriangleMesh& tmesh) {
  using GT = boost::graph_traits<TriangleMesh>;
  for (auto h : halfedges(tmesh)) {
    if (next(prev(h, tmesh), tmesh) != h || opposite(opposite(h, tmesh), tmesh) == GT::null_halfedge() ||
        opposite(opposite(h, tmesh), tmesh) != h || target(h, tmesh) != source(next(h, tmesh), tmesh))
      return false;
    if (!is_border(h, tmesh) && next(next(next(h, tmesh), tmesh), tmesh) != h) return false;
  }
  for (auto v : vertices(tmesh)) {
    const auto h = halfedge(v, tmesh);
    if (h != GT::null_halfedge() && target(h, tmesh) != v) return false;
  }
  return true;
}

/// Largest accepted |coordinate|: squares of areas (degree 4) must stay finite.
constexpr double max_coordinate = 1e100;

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Calls the visitor; a visitor returning bool stops the run with false.
template <typename Visitor>
bool visit(Visitor& v, const Iteration_figures& f) {
  if constexpr (std::is_same<Visitor, CGAL::internal_np::Param_not_found>::value) {
    return true;
  } else if constexpr (std::is_convertible<decltype(v(f)), bool>::value) {
    return bool(v(f));
  } else {
    v(f);
    return true;
  }
}

/// Weighting of the area functional (seed section 2.4).
enum class Weighting { uniform, angle, density };

/// Shared read-only data of one sweep; the update of one vertex is a pure
/// function of its 1-ring positions and this (for a later multicolour sweep).
struct Sweep_context {
  Method kind = Method::uniform_area;  // laplacian, sodt, or one of the area methods
  Weighting weighting = Weighting::uniform;
  Categorization_figures cat;
  double max_step = 0.05;
  double step_cap_global = 0;  // max_step times the mean diameter used for capping
  bool local_cap = true;
  bool preserve_volume = false;
  bool safety = true;
  const double* density = nullptr;
};

struct Move_result {
  Vec3 position;
  Vertex_category category = Vertex_category::smooth;
  double displacement = 0;
  bool rejected = false;
};

/// Relocates vertex i of `m` (seed 2.2, with the guards of smooth_mesh).
/// `star` holds at least as many entries as the largest 1-ring.
inline Move_result relocate_vertex(const Mesh_arrays& m, Index i, const Sweep_context& ctx, Star_entry* star) {
  const Index* ring = m.ring.data() + m.ring_begin[i];
  const int n = int(m.ring_begin[i + 1] - m.ring_begin[i]);
  const Vec3 p0 = m.pos[i];
  Move_result out;
  out.position = p0;
  if (n < 3) return out;
  auto R = [&](int k) -> const Vec3& { return m.pos[ring[k]]; };
  // one pass over the star: A_k(v0), the normal of eq. (1), the star's mean diameter
  Vec3 nsum;
  double diam = 0;
  for (int k = 0; k < n; ++k) {
    const Vec3 &a = R(k), &b = R(k + 1 == n ? 0 : k + 1);
    const Vec3 da = a - p0, db = b - p0;
    const Vec3 ak = cross(da, db);
    nsum += ak;
    const double la = norm2(da), lb = norm2(db), lab = norm2(b - a);
    diam += std::sqrt(std::max(la, std::max(lb, lab)));
    const double len = norm(ak);
    star[k].unit_normal = len > 0 ? (1.0 / len) * ak : Vec3();
    star[k].twice_area = len;
    star[k].sum_sq_sides = la + lb + lab;
  }
  const double nlen = norm(nsum);
  if (!(nlen > 0) || !std::isfinite(nlen)) return out;  // seed 2.2: normal undefined, stay
  const Vec3 nrm = (1.0 / nlen) * nsum;
  // seed 2.1. Shortcut, exact in arithmetic: if every triangle normal n_k has
  // sin^2(n_k, n) <= s, then l1 - l2 >= W (1 - 2 s) and l2 + l3 <= W s
  // (W = sum of weights), so with (1 - 2 s) > max(eps, eps eta) s the vertex
  // is smooth whatever the weights; a 10% margin keeps rounding out of it.
  double s_max = 0;
  for (int k = 0; k < n; ++k)
    if (star[k].twice_area > 0) {
      const double c = dot(star[k].unit_normal, nrm);
      s_max = std::max(s_max, c > 0 ? 1.0 - c * c : 1.0);
    }
  Star_category sc;
  if (!(s_max < 0.9 / (2.0 + std::max(ctx.cat.epsilon, ctx.cat.epsilon * ctx.cat.eta)))) {
    Sym3 tensor;
    for (int k = 0; k < n; ++k) {
      if (!(star[k].twice_area > 0)) continue;
      const double g = norm((1.0 / 3.0) * (R(k) + R(k + 1 == n ? 0 : k + 1)) - (2.0 / 3.0) * p0);
      tensor.add_outer(star[k].unit_normal, tensor_weight(star[k].twice_area, g, star[k].sum_sq_sides, ctx.cat));
    }
    sc = categorize_tensor(tensor, ctx.cat);
  }
  out.category = sc.category;
  if (sc.category == Vertex_category::corner) return out;

  Vec3 dir = sc.crease_direction;
  const bool crease = sc.category == Vertex_category::crease;
  if (crease && ctx.preserve_volume) {  // seed 2.1: keep the volume along a crease too
    dir = dir - dot(dir, nrm) * nrm;
    const double l = norm(dir);
    if (!(l > 1e-8)) return out;
    dir *= 1.0 / l;
  }
  auto weight = [&](int k, const Vec3& ek) -> double {
    switch (ctx.weighting) {
      case Weighting::angle: {
        const double l = norm(ek);
        return l > 0 ? 1.0 / l : 0.0;
      }
      case Weighting::density:
        return (ctx.density[i] + ctx.density[ring[k]] + ctx.density[ring[k + 1 == n ? 0 : k + 1]]) / 3.0;
      default:
        return 1.0;
    }
  };
  Vec3 d;
  if (ctx.kind == Method::laplacian) {
    d = crease ? laplacian_step_line(p0, R, n, dir) : laplacian_step_plane(p0, R, n, nrm);
  } else if (ctx.kind == Method::sodt) {
    d = crease ? sodt_step_line(p0, R, n, nrm, dir) : sodt_step_plane(p0, R, n, nrm);
  } else if (crease) {
    d = area_step_line(p0, R, n, dir, weight);
  } else {
    Vec3 e1, e2;
    if (!tangent_basis(p0, R, n, nrm, e1, e2)) return out;
    d = area_step_plane(p0, R, n, e1, e2, weight);
  }
  if (!is_finite(d)) return out;

  // seed section 3: cap the move; the cap also follows the star's own scale
  double cap = ctx.step_cap_global;
  if (ctx.local_cap) cap = std::min(cap, ctx.max_step * diam / n);  // mean longest side of the star
  const double len = norm(d);
  if (len > cap) d *= cap / len;

  if (!ctx.safety) {
    out.position = p0 + d;
    out.displacement = norm(d);
    return out;
  }
  // never fold or flatten a triangle of the star: back off by halving, then stay
  double t = 1.0;
  for (int attempt = 0; attempt < 4; ++attempt, t *= 0.5) {
    const Vec3 v = p0 + t * d;
    bool ok = true;
    for (int k = 0; k < n && ok; ++k) {
      const Vec3 &a = R(k), &b = R(k + 1 == n ? 0 : k + 1);
      const Vec3 after = cross(a - v, b - v);
      // a triangle flat before the move must come out facing along the normal,
      // and one that faced along the normal must not turn away from it
      const Vec3& ref = star[k].twice_area > 0 ? star[k].unit_normal : nrm;
      if (!(dot(ref, after) > 0)) ok = false;
      if (ok && dot(ref, nrm) > 0 && !(dot(after, nrm) > 0)) ok = false;
    }
    if (ok) {
      out.position = v;
      out.displacement = t * norm(d);
      return out;
    }
  }
  out.rejected = true;
  return out;
}

}  // namespace internal

/// Smooths the part of `tmesh` made of the faces in `face_range`: a vertex
/// moves only when all its incident faces are in the range, and only edges
/// between two faces of the range flip, so the rest of the mesh is unchanged.
/// One outer iteration (seed section 2): triangle weights for the density
/// methods, `sweeps_per_iteration` Gauss-Seidel sweeps in storage order
/// (each vertex categorized, then relocated), then Lawson flips.
///
/// @tparam FaceRange a range of `boost::graph_traits<TriangleMesh>::face_descriptor`
/// @tparam TriangleMesh a model of `MutableFaceGraph` (e.g. `CGAL::Surface_mesh`,
///         `CGAL::Polyhedron_3`) whose faces are all triangles
/// @pre `tmesh` is a valid triangle mesh (`CGAL::is_valid_polygon_mesh`);
///      Invalid_input is thrown for a face that is not a triangle, for non-finite
///      coordinates or coordinates beyond 1e100 in magnitude, and for a vertex index map out of range (a `Surface_mesh`
///      with removed elements: call `collect_garbage()` first); a vertex whose
///      faces form several umbrellas stays in place
/// @throws std::invalid_argument for an out-of-range option or bad density bounds
///
/// Named parameters (name: description; type; default):
/// - `method`: the smoothing method.
///   type: `Renka::Method`; default: `Method::hybrid`
/// - `number_of_iterations`: upper bound on outer iterations (for hybrid: of the area phase).
///   type: `int`; default: `30`
/// - `sweeps_per_iteration`: Gauss-Seidel sweeps between two flip phases.
///   type: `int`; default: `2`
/// - `angle_iterations`: angle-based iterations that follow the area phase of `Method::hybrid`.
///   type: `int`; default: `5`
/// - `max_step`: largest move of a vertex in one sweep, as a fraction of the mean triangle
///   diameter (longest side); with `local_step_cap` of the input's mean and of the star's own.
///   type: `double`; default: `0.05`
/// - `convergence_tolerance`: stop when an iteration flips nothing and moves no vertex farther
///   than this fraction of the mean triangle diameter.
///   type: `double`; default: `0.005`
/// - `feature_epsilon`: the seed's eps: weight of the crease saliency.
///   type: `double`; default: `2`
/// - `feature_eta`: the seed's eta: extra weight of the corner saliency.
///   type: `double`; default: `2`
/// - `feature_detection`: the structure tensor's triangle weights; `shape_weighted`
///   discounts badly shaped triangles, `structure_tensor` is the seed's.
///   type: `Renka::Feature_detection`; default: `Feature_detection::shape_weighted`
/// - `preserve_volume`: no flips and crease moves projected into the tangent plane,
///   so the enclosed volume changes only by rounding (seed Theorem 1).
///   type: `bool`; default: `false`
/// - `use_Delaunay_flips`: run Lawson's flips after the sweeps.
///   type: `bool`; default: `true`
/// - `use_safety_constraints`: refuse a move that folds a triangle of the star (its normal
///   turns against its normal before the move, or against the vertex normal it agreed
///   with); the move is halved up to three times first.
///   type: `bool`; default: `true`
/// - `protect_smallest_angle`: return the iterate (the input included) with the largest
///   smallest angle (over the faces smoothed) rather than the last one, so that the result is never worse than the
///   input in smallest angle; later flips are undone and positions restored.
///   type: `bool`; default: `true`
/// - `local_step_cap`: cap a move also by `max_step` times the star's mean diameter, and
///   measure the global cap on the input rather than the current mesh.
///   type: `bool`; default: `true`
/// - `flip_guard`: which edges Lawson's loop leaves alone (see Renka::Flip_guard).
///   type: `Renka::Flip_guard`; default: `Flip_guard::dihedral`
/// - `flip_dihedral_bound`: with `Flip_guard::dihedral`, the largest fold of a pair, before
///   and after the flip, in degrees between the normals of a square folded along its
///   diagonal that has the same fold height (see Renka::Flip_guard).
///   type: `double`; default: `28`
/// - `number_of_threads`: 1 sweeps in storage order (the seed's Gauss-Seidel); N > 1 (0: all
///   cores) sweeps multicolour, a greedy colouring of the vertices in storage order, the
///   vertices of one colour moving concurrently with TBB. The result depends on the order
///   (1 or more than 1) but not on N. Needs CGAL_LINKED_WITH_TBB when not 1.
///   type: `int`; default: `1`
/// - `check_validity`: debug mode: after every outer iteration check the halfedge structure
///   (`CGAL::is_valid_polygon_mesh`) and the absence of NaN, and throw std::logic_error if broken.
///   type: `bool`; default: `false`
/// - `vertex_is_constrained_map`: vertices that never move.
///   type: readable map vertex -> `bool`; default: none
/// - `edge_is_constrained_map`: edges never flipped; their end vertices never move.
///   type: readable map edge -> `bool`; default: none
/// - `vertex_category_map`: receives each vertex's category from the last sweep.
///   type: writable map vertex -> `Renka::Vertex_category`; default: none
/// - `vertex_density_map`: fixed per-vertex densities (positive, finite); triangle weight =
///   mean of its three vertex densities. Without it the density methods compute their
///   densities (Renka::curvature_density, Renka::feature_size_density) at the start of each
///   outer iteration, as the seed does.
///   type: readable map vertex -> `double`; default: none
/// - `density_bounds`: (min, max) clamp of computed densities.
///   type: `std::pair<double, double>`; default: none (density.h: (1e-5, inf) for
///   curvature, (1 / D^2, inf) for feature size, D the bounding-box diagonal)
/// - `iteration_visitor`: called after each outer iteration with its Iteration_figures;
///   returning `false` stops the run.
///   type: callable; default: none
/// - `vertex_point_map`: the positions.
///   type: read-write map vertex -> `Point_3`; default: `get(CGAL::vertex_point, tmesh)`
namespace internal {
template <typename FaceRange, typename TriangleMesh, typename NamedParameters>
Smoothing_report smooth_mesh_impl(const FaceRange& face_range, bool whole_mesh, TriangleMesh& tmesh,
                                  const NamedParameters& np);
}

template <typename FaceRange, typename TriangleMesh,
          typename NamedParameters = parameters::Default_named_parameters,
          typename = std::enable_if_t<!internal::is_named_parameters<TriangleMesh>::value &&
                                      internal::is_named_parameters<NamedParameters>::value>>
Smoothing_report smooth_mesh(const FaceRange& face_range, TriangleMesh& tmesh,
                             const NamedParameters& np = parameters::default_values()) {
  return internal::smooth_mesh_impl(face_range, false, tmesh, np);
}

/// Smooths the whole mesh; see the overload with a face range for the parameters.
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters,
          typename = std::enable_if_t<!internal::is_named_parameters<TriangleMesh>::value &&
                                      internal::is_named_parameters<NamedParameters>::value>>
Smoothing_report smooth_mesh(TriangleMesh& tmesh, const NamedParameters& np = parameters::default_values()) {
  return internal::smooth_mesh_impl(faces(tmesh), true, tmesh, np);
}

namespace internal {
template <typename FaceRange, typename TriangleMesh, typename NamedParameters>
Smoothing_report smooth_mesh_impl(const FaceRange& face_range, bool whole_mesh, TriangleMesh& tmesh,
                                  const NamedParameters& np) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  using GT = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using face_descriptor = typename GT::face_descriptor;
  using edge_descriptor = typename GT::edge_descriptor;

  const auto t_start = std::chrono::steady_clock::now();
  const Settings st = read_settings(np);
  check_settings(st);
  Smoothing_report report;

  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                              get_property_map(CGAL::vertex_point, tmesh));
  using VPM = decltype(vpm);
  using Point = typename boost::property_traits<VPM>::value_type;

  const bool density_method =
      st.method == Method::curvature_density || st.method == Method::feature_size_density;
  constexpr bool has_density = !is_default_parameter<NamedParameters, internal_np::vertex_density_map_t>::value;
  // the density methods compute their densities each outer iteration (seed 2.4,
  // step 1 of the loop) unless the caller fixes them with a vertex_density_map
  const bool compute_density = density_method && !has_density;

  if (!CGAL::is_triangle_mesh(tmesh)) throw Invalid_input("the mesh has a face that is not a triangle");
  if (num_faces(tmesh) == 0) {
    report.seconds_total = seconds_since(t_start);
    return report;
  }

  // vertex indices in [0, n): the mesh's own when valid (Surface_mesh), else made here
  auto vindex = CGAL::get_initialized_vertex_index_map(tmesh);
  const std::size_t nv = std::size_t(std::distance(vertices(tmesh).begin(), vertices(tmesh).end()));
  std::vector<vertex_descriptor> verts(nv);
  for (vertex_descriptor v : vertices(tmesh)) {
    const std::size_t i = get(vindex, v);
    if (i >= nv)
      throw Invalid_input("vertex index " + std::to_string(i) + " out of range (removed elements? collect_garbage())");
    verts[i] = v;
  }
  auto idx = [&](vertex_descriptor v) { return std::size_t(get(vindex, v)); };

  Mesh_arrays m;
  m.pos.resize(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    const Point& p = get(vpm, verts[i]);
    m.pos[i] = Vec3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    if (!is_finite(m.pos[i]))
      throw Invalid_input("vertex " + std::to_string(i) + " has a non-finite coordinate");
    if (std::max({std::abs(m.pos[i].x), std::abs(m.pos[i].y), std::abs(m.pos[i].z)}) > max_coordinate)
      throw Invalid_input("vertex " + std::to_string(i) + " has a coordinate beyond 1e100, where squared areas "
                          "overflow; rescale the mesh");
  }

  // which vertices may move: interior, all faces selected, not constrained
  // bytes, not bools: Surface_mesh stores bool properties as a std::vector<bool>
  auto in_range = get(CGAL::dynamic_face_property_t<std::uint8_t>(), tmesh);
  const bool all_faces = whole_mesh;
  if (!all_faces) {
    for (face_descriptor f : faces(tmesh)) put(in_range, f, std::uint8_t(0));
    for (face_descriptor f : face_range) put(in_range, f, std::uint8_t(1));
  }
  std::vector<std::uint8_t> free_vertex(nv, 1);
  bool has_isolated = false;
  std::vector<std::uint32_t> in_degree(nv, 0);  // halfedges pointing at each vertex
  for (auto h : halfedges(tmesh)) ++in_degree[idx(target(h, tmesh))];
  for (std::size_t i = 0; i < nv; ++i) {
    const vertex_descriptor v = verts[i];
    if (halfedge(v, tmesh) == GT::null_halfedge()) {  // isolated vertex
      has_isolated = true;
      free_vertex[i] = 0;
      continue;
    }
    std::size_t degree = 0;
    for (auto h : CGAL::halfedges_around_target(v, tmesh)) {
      ++degree;
      // a border vertex, or one with a face outside the range, stays
      if (is_border(h, tmesh) || (!all_faces && !get(in_range, face(h, tmesh)))) free_vertex[i] = 0;
    }
    // several umbrellas (a non-manifold vertex: the walk misses halfedges) or a degenerate star: stay
    if (degree != in_degree[i] || degree < 3) free_vertex[i] = 0;
  }
  if constexpr (!is_default_parameter<NamedParameters, CGAL::internal_np::vertex_is_constrained_t>::value) {
    auto vcm = get_parameter(np, CGAL::internal_np::vertex_is_constrained);
    for (std::size_t i = 0; i < nv; ++i)
      if (get(vcm, verts[i])) free_vertex[i] = 0;
  }
  auto ecm = choose_parameter(get_parameter(np, CGAL::internal_np::edge_is_constrained),
                              CGAL::Constant_property_map<edge_descriptor, bool>(false));
  constexpr bool has_ecm = !is_default_parameter<NamedParameters, CGAL::internal_np::edge_is_constrained_t>::value;
  if (has_ecm)
    for (edge_descriptor e : edges(tmesh))
      if (get(ecm, e)) {
        free_vertex[idx(source(e, tmesh))] = 0;
        free_vertex[idx(target(e, tmesh))] = 0;
      }
  std::vector<Index> movers;
  for (std::size_t i = 0; i < nv; ++i)
    if (free_vertex[i]) movers.push_back(Index(i));

  std::vector<double> density;
  if constexpr (has_density) {
    const auto t0 = std::chrono::steady_clock::now();
    auto dm = get_parameter(np, internal_np::vertex_density_map_tag);
    density.resize(nv);
    for (std::size_t i = 0; i < nv; ++i) {
      density[i] = double(get(dm, verts[i]));
      if (!(density[i] > 0) || !std::isfinite(density[i]))
        throw std::invalid_argument("Renka::smooth_mesh: vertex_density_map value at vertex " +
                                    std::to_string(i) + " is not positive and finite");
    }
    report.seconds_density += seconds_since(t0);
  }
  if (compute_density) density.assign(nv, 1.0);
  const double* dens = (has_density || compute_density) ? density.data() : nullptr;
  auto keep_face = [&](face_descriptor f) { return all_faces || get(in_range, f) != 0; };

  build_connectivity(tmesh, idx, verts, free_vertex, keep_face, m);
  Mesh_figures fig = compute_figures(m, dens);
  const double input_mean_diameter = fig.mean_diameter;

  std::vector<Vertex_category> category(nv, Vertex_category::fixed);
  for (Index i : movers) category[i] = Vertex_category::smooth;

  auto queued = get(CGAL::dynamic_edge_property_t<std::uint8_t>(), tmesh);
  for (edge_descriptor e : edges(tmesh)) put(queued, e, std::uint8_t(0));
  Flip_options fopt;
  fopt.guard = st.flip_guard;
  fopt.fold_bound = fold_bound_from_degrees(st.flip_dihedral_bound);
  const bool flips_on = st.use_Delaunay_flips && !st.preserve_volume;

  auto visitor = get_parameter(np, internal_np::iteration_visitor_tag);

  // phases: (method of the sweeps, iteration bound)
  std::vector<std::pair<Method, int>> phases;
  if (st.method == Method::hybrid) {
    phases.push_back({Method::uniform_area, st.number_of_iterations});
    phases.push_back({Method::angle_based, st.angle_iterations});
  } else {
    phases.push_back({st.method, st.number_of_iterations});
  }

  // best iterate by smallest angle (protect_smallest_angle): positions, and the
  // flips made since, to undo
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  std::vector<Vec3> best_pos;
  std::vector<halfedge_descriptor> flips_since_best;
  double best_cos = fig.max_cos_min_angle;
  if (st.protect_smallest_angle) best_pos = m.pos;

  std::vector<Star_entry> scratch;
  int threads = st.number_of_threads;
#ifdef CGAL_LINKED_WITH_TBB
  if (threads == 0) threads = tbb::this_task_arena::max_concurrency();
#else
  if (threads != 1)
    throw std::invalid_argument("Renka::smooth_mesh: number_of_threads other than 1 needs TBB "
                                "(link CGAL::TBB_support, which defines CGAL_LINKED_WITH_TBB)");
#endif
  Colouring colouring;
  bool colouring_stale = true;
  bool stop = false;
  for (const auto& phase : phases) {
    if (stop) break;
    Sweep_context ctx;
    ctx.kind = phase.first;
    ctx.weighting = phase.first == Method::angle_based ? Weighting::angle
                    : density_method                    ? Weighting::density
                                                        : Weighting::uniform;
    ctx.cat.epsilon = st.feature_epsilon;
    ctx.cat.eta = st.feature_eta;
    ctx.cat.detection = st.feature_detection;
    ctx.max_step = st.max_step;
    ctx.local_cap = st.local_step_cap;
    ctx.preserve_volume = st.preserve_volume;
    ctx.safety = st.use_safety_constraints;
    ctx.density = dens;
    for (int it = 0; it < phase.second && !stop; ++it) {
      if (compute_density && phase.first != Method::angle_based) {
        const auto t0 = std::chrono::steady_clock::now();
        std::vector<double> d = st.method == Method::curvature_density
                                    ? curvature_densities(m.pos, m.tri, st.density_bounds_given ? st.density_bounds : default_curvature_bounds())
                                    : feature_size_densities(m.pos, st.density_bounds_given ? st.density_bounds
                                                                     : default_feature_size_bounds(bbox_diagonal(m.pos)));
        density.swap(d);
        ctx.density = density.data();
        dens = density.data();
        report.seconds_density += seconds_since(t0);
        fig = compute_figures(m, dens);  // sigma and the sweep's figures with the new weights
      }
      const auto t_smooth = std::chrono::steady_clock::now();
      Iteration_figures itf;
      itf.iteration = report.iterations + 1;
      double max_disp = 0;
      for (int sweep = 0; sweep < st.sweeps_per_iteration; ++sweep) {
        if (sweep > 0) fig = compute_figures(m, dens);
        ctx.cat.inv_area_max = fig.twice_area_max > 0 ? 1.0 / fig.twice_area_max : 0.0;
        ctx.cat.inv_mean_edge = fig.mean_edge > 0 ? 1.0 / fig.mean_edge : 0.0;
        ctx.step_cap_global = st.max_step * (st.local_step_cap ? input_mean_diameter : fig.mean_diameter);
        auto relocate = [&](Index i, Star_entry* buf) { return relocate_vertex(m, i, ctx, buf); };
        Sweep_totals tot;
        if (threads == 1) {
          tot = sweep_range(m, movers.data(), movers.data() + movers.size(), relocate, category, scratch);
        } else {
#ifdef CGAL_LINKED_WITH_TBB
          if (colouring_stale) {
            colouring = colour_movers(m, movers);
            colouring_stale = false;
          }
          tot = sweep_multicolour(m, colouring, relocate, category, threads);
#endif
        }
        itf.corners = tot.corners;
        itf.creases = tot.creases;
        itf.rejected_moves += tot.rejected;
        max_disp = std::max(max_disp, tot.max_displacement);
      }
      report.seconds_smoothing += seconds_since(t_smooth);

      if (flips_on) {
        const auto t_flip = std::chrono::steady_clock::now();
        auto pos_of = [&](vertex_descriptor v) -> const Vec3& { return m.pos[idx(v)]; };
        auto movable = [&](vertex_descriptor v) { return category[idx(v)] == Vertex_category::smooth; };
        auto frozen = [&](edge_descriptor e) {
          if (has_ecm && get(ecm, e)) return true;
          if (all_faces) return false;
          const auto h = halfedge(e, tmesh);
          return get(in_range, face(h, tmesh)) == 0 || get(in_range, face(opposite(h, tmesh), tmesh)) == 0;
        };
        itf.flips = lawson_flips(tmesh, pos_of, movable, frozen, queued, fopt,
                                 st.protect_smallest_angle ? &flips_since_best : nullptr);
        if (itf.flips > 0) {
          build_connectivity(tmesh, idx, verts, free_vertex, keep_face, m);
          colouring_stale = true;
        }
        report.seconds_flips += seconds_since(t_flip);
      }
      fig = compute_figures(m, dens);
      if (st.check_validity) {
        // CGAL's tests also reject isolated vertices, which are valid here
        if (!(has_isolated ? valid_structure(tmesh) : CGAL::is_valid_polygon_mesh(tmesh)))
          throw std::logic_error("Renka::smooth_mesh: invalid halfedge structure after iteration " +
                                 std::to_string(report.iterations + 1));
        for (const Vec3& p : m.pos)
          if (!is_finite(p))
            throw std::logic_error("Renka::smooth_mesh: non-finite position after iteration " +
                                   std::to_string(report.iterations + 1));
      }
      itf.alpha_min = fig.min_angle_deg;
      itf.gamma_max = fig.max_angle_deg;
      itf.sigma = fig.sigma;
      itf.max_displacement = fig.mean_diameter > 0 ? max_disp / fig.mean_diameter : 0.0;
      report.iterations += 1;
      report.flips += itf.flips;
      report.corners = itf.corners;
      report.creases = itf.creases;
      report.rejected_moves += itf.rejected_moves;
      report.history.push_back(itf);
      if (st.protect_smallest_angle && fig.max_cos_min_angle < best_cos) {
        best_cos = fig.max_cos_min_angle;
        best_pos = m.pos;
        flips_since_best.clear();
        report.returned_iteration = report.iterations;
      }
      report.converged = itf.flips == 0 && itf.max_displacement <= st.convergence_tolerance;
      if (!visit(visitor, itf)) stop = true;
      if (report.converged) break;
    }
  }

  if (!st.protect_smallest_angle) {
    report.returned_iteration = report.iterations;
  } else if (report.returned_iteration != report.iterations) {
    const auto t_flip = std::chrono::steady_clock::now();
    for (auto it = flips_since_best.rbegin(); it != flips_since_best.rend(); ++it) CGAL::Euler::flip_edge(*it, tmesh);
    m.pos.swap(best_pos);
    report.seconds_flips += seconds_since(t_flip);
  }
  for (std::size_t i = 0; i < nv; ++i)
    if (free_vertex[i]) put(vpm, verts[i], Point(m.pos[i].x, m.pos[i].y, m.pos[i].z));
  if constexpr (!is_default_parameter<NamedParameters, internal_np::vertex_category_map_t>::value) {
    auto cm = get_parameter(np, internal_np::vertex_category_map_tag);
    for (std::size_t i = 0; i < nv; ++i) put(cm, verts[i], category[i]);
  }
  report.seconds_total = seconds_since(t_start);
  return report;
}
}  // namespace internal

}  // namespace Renka

#endif
