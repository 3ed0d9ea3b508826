// Renka::smooth_mesh: improves the triangles of a surface mesh by moving its
// vertices within their tangent planes or along their creases (R. J. Renka,
// "Two Simple Methods for Improving a Triangle Mesh Surface", CGF 2015).
// The driver reads the named parameters into a request and runs it: a smoother
// over the selected faces runs the method's schedule of phases (internal/run.h,
// internal/smoother.h, internal/settings.h).
#ifndef RENKA_SMOOTH_MESH_H
#define RENKA_SMOOTH_MESH_H

#include <Renka/internal/run.h>
#include <Renka/parameters.h>
#include <Renka/types.h>

#include <chrono>
#include <iterator>
#include <type_traits>

namespace Renka {
namespace internal {

/// Reads the named parameters into a Run_request and runs it.
template <typename FaceRange, typename TriangleMesh, typename NamedParameters>
Smoothing_report smooth_mesh_impl(const FaceRange& face_range, bool whole_mesh, TriangleMesh& tmesh,
                                  const NamedParameters& np) {
  const auto start = std::chrono::steady_clock::now();
  Run_request<TriangleMesh> rq = read_request<TriangleMesh>(np);
  rq.whole_mesh = whole_mesh;
  if (!whole_mesh) rq.faces.assign(std::begin(face_range), std::end(face_range));
  Smoothing_report report = run_smoother(tmesh, vertex_point_map_of(tmesh, np), rq);
  report.seconds_total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace internal

/// Smooths the part of `tmesh` made of the faces in `face_range`: a vertex
/// moves only when all its incident faces are in the range, and only edges
/// between two faces of the range flip, so the rest of the mesh is unchanged.
/// One outer iteration (seed section 2): triangle weights for the density
/// methods, `sweeps_per_iteration` Gauss-Seidel sweeps in storage order
/// (each vertex categorized, then relocated), then Lawson flips. A method is
/// a schedule of phases: hybrid is uniform-area iterations, then angle-based
/// ones; a density method may be followed by angle-based ones too.
/// `Renka::parameters::seed_settings()` gives the seed paper's exact rules.
///
/// @tparam FaceRange a range of `boost::graph_traits<TriangleMesh>::face_descriptor`
/// @tparam TriangleMesh a model of `MutableFaceGraph` (e.g. `CGAL::Surface_mesh`,
///         `CGAL::Polyhedron_3`) whose faces in `face_range` are triangles (faces
///         outside it may have any degree; their vertices do not move)
/// @pre `tmesh` is a valid polygon mesh (`CGAL::is_valid_polygon_mesh`);
///      Invalid_input is thrown for a face of the range that is not a triangle and
///      for non-finite coordinates (any finite ones are accepted: the run computes in
///      a unit frame, so the result does not depend on the scale; but a connected
///      part of the surface that this frame, centred on the whole surface, resolves
///      more coarsely than 1e-8 of the part's own size, as a part some 5e7 times
///      smaller than the whole, or parts far apart, throws Invalid_input); removed elements
///      of a `Surface_mesh` (left by `isotropic_remeshing`) are skipped, as CGAL's
///      functions skip them; a vertex whose faces form several umbrellas stays in place.
///      The faces of `face_range` are faces of `tmesh`: the null face, and for a
///      `Surface_mesh` a removed face or one beyond its faces, throw Invalid_input
///      (a face of another mesh is not detected on other face graphs)
/// @throws std::invalid_argument for an out-of-range option (an enum value outside
///      its enumerators too), bad density bounds, or a `vertex_density_map` value
///      that is not positive and finite (before anything changes). An exception that escapes the run itself (one the
///      iteration visitor throws, `std::bad_alloc`) leaves the positions as they were
///      but the edge flips of the iterations done in the mesh: the connectivity is a
///      valid triangulation of the input's vertices, not the input's. Stop a run by
///      returning `false` from the visitor instead, which ends it with a result.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{method}
///     \cgalParamDescription{the smoothing method. `Method::feature_size_density` needs
///       `<Renka/density.h>` included in the program: it brings CGAL's 3D triangulation for the
///       poles, which this header leaves out to compile faster (std::invalid_argument otherwise).}
///     \cgalParamType{`Renka::Method`}
///     \cgalParamDefault{`Method::hybrid`}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_iterations}
///     \cgalParamDescription{upper bound on outer iterations of the main phase (for hybrid: the
///       area phase; `angle_iterations` and `lift_iterations` count the later phases). 0 runs
///       nothing at all: the later phases start from the main phase's result.}
///     \cgalParamType{`int`}
///     \cgalParamDefault{`30`}
///   \cgalParamNEnd
///   \cgalParamNBegin{lift_iterations}
///     \cgalParamDescription{outer iterations of the worst-triangle stage that ends the run, from
///       the best iterate so far: the vertices of the triangles within 5 degrees of the smallest
///       angle move, within their tangent planes or along their creases and projected as the
///       sweeps' moves are, to maximise the smallest angle of their star (a compass search; a move
///       is taken only when it raises that angle, so the mesh's smallest angle never drops), then
///       Lawson flips. 0 turns the stage off (as `seed_settings()` does).}
///     \cgalParamType{`int`}
///     \cgalParamDefault{`10` after hybrid and angle-based, `0` after the other methods}
///   \cgalParamNEnd
///   \cgalParamNBegin{stall_iterations}
///     \cgalParamDescription{a phase ends early after this many outer iterations in a row without
///       progress: neither the smallest angle of the triangles that can change rose by more than
///       0.01 degree over the phase's best, nor sigma (the area spread) fell by more than 0.1
///       percentage point below it. These are what the returned iterate is chosen by and what the
///       area methods aim at. 0: every phase runs its whole count (as `seed_settings()` does).
///       `Smoothing_report::stop_reason` says why each phase ended.}
///     \cgalParamType{`int`}
///     \cgalParamDefault{`8`}
///   \cgalParamNEnd
///   \cgalParamNBegin{sweeps_per_iteration}
///     \cgalParamDescription{Gauss-Seidel sweeps between two flip phases, at most: from the second on,
///       a sweep that moves no vertex by more than `convergence_tolerance` ends them.}
///     \cgalParamType{`int`}
///     \cgalParamDefault{`2`}
///   \cgalParamNEnd
///   \cgalParamNBegin{angle_iterations}
///     \cgalParamDescription{angle-based iterations that follow the main phase of `Method::hybrid`
///       and of the density methods (after a density method, 5 gives the seed's "Var. density",
///       Table 5); the other methods ignore it.}
///     \cgalParamType{`int`}
///     \cgalParamDefault{`5` after hybrid, `0` after a density method}
///   \cgalParamNEnd
///   \cgalParamNBegin{max_step}
///     \cgalParamDescription{largest move of a vertex in one sweep, as a fraction of the mean
///       triangle diameter (longest side); with `local_step_cap` of the input's mean and of the
///       star's own. The sweeps of the main and angle-based phases: the worst-triangle stage
///       (`lift_iterations`) takes its own steps, a compass search from a quarter of the
///       star's shortest edge.}
///     \cgalParamType{`double`}
///     \cgalParamDefault{`0.05`}
///   \cgalParamNEnd
///   \cgalParamNBegin{convergence_tolerance}
///     \cgalParamDescription{stop when an iteration flips nothing and moves no vertex farther than
///       this fraction of the mean triangle diameter.}
///     \cgalParamType{`double`}
///     \cgalParamDefault{`0.005`}
///   \cgalParamNEnd
///   \cgalParamNBegin{feature_epsilon}
///     \cgalParamDescription{the seed's eps: weight of the crease saliency.}
///     \cgalParamType{`double`}
///     \cgalParamDefault{`2`}
///   \cgalParamNEnd
///   \cgalParamNBegin{feature_eta}
///     \cgalParamDescription{the seed's eta: extra weight of the corner saliency.}
///     \cgalParamType{`double`}
///     \cgalParamDefault{`2`}
///   \cgalParamNEnd
///   \cgalParamNBegin{feature_detection}
///     \cgalParamDescription{how the vertices without a constrained edge are categorized.
///       `sharp_edges`: the edges whose faces' normals differ by more than `sharp_angle` are taken
///       as constrained edges (see `edge_is_constrained_map`), found on the input and kept for the
///       run; every other vertex is smooth. On a CAD part (at least 12% of the edges flat within
///       half a degree) that is every such edge, and, with `do_project` and the safety constraints,
///       no move or flip takes an edge across `sharp_angle` either way (within 1 degree of it an
///       edge may only move away from it; not on a part none of whose edges bends by half of
///       `sharp_angle`, a finely sampled smooth surface). Elsewhere (a scan) an edge is dropped unless both its
///       faces have another edge flat within 5 degrees, or only sharp ones, and it is dropped on a
///       loose chain of fewer than 4 edges (the dangling fragments that noise makes). `shape_weighted` (the structure tensor discounting badly shaped triangles) and
///       `structure_tensor` (the seed's) categorize every vertex at every sweep, with no feature
///       edges. Ignored for the edges when `edge_is_constrained_map` is given.}
///     \cgalParamType{`Renka::Feature_detection`}
///     \cgalParamDefault{`Feature_detection::sharp_edges`}
///   \cgalParamNEnd
///   \cgalParamNBegin{sharp_angle}
///     \cgalParamDescription{with `Feature_detection::sharp_edges`, the angle in degrees between
///       the normals of an edge's faces from which on it is a feature edge; a feature line turning by
///       as much at a vertex makes that vertex a corner. An edge or a turn within 0.001 degree below
///       it counts as at it, so that the 60-degree edges of a hexagonal prism are features whatever
///       the rounding of a rotation.}
///     \cgalParamType{`double`}
///     \cgalParamDefault{`60`}
///   \cgalParamNEnd
///   \cgalParamNBegin{do_project}
///     \cgalParamDescription{keep the input surface for the run and project every move back onto
///       it, near where the vertex was: a crease vertex onto its feature polyline, any other onto
///       the triangles; a move that takes a triangle's centroid, or a flip that takes the new
///       edge's midpoint, farther from the input than 0.1% of the bounding-box diagonal on a CAD
///       part (at least 12% of its edges flat), 0.2% on any other mesh (and farther than it was) is
///       refused. `preserve_volume(true)` wins: no projection, the volume
///       is kept.}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{preserve_volume}
///     \cgalParamDescription{no flips and crease moves projected into the tangent plane, so the
///       enclosed volume changes only by rounding (seed Theorem 1).}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{use_Delaunay_flips}
///     \cgalParamDescription{run Lawson's flips after the sweeps.}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{use_safety_constraints}
///     \cgalParamDescription{refuse a move that folds a triangle of the star (its normal turns
///       against its normal before the move, or against the vertex normal it agreed with); the move
///       is halved up to three times first.}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{protect_smallest_angle}
///     \cgalParamDescription{return the best iterate (the input included) rather than the last
///       one, judged on the triangles that can change (those of the faces smoothed with a vertex
///       that may move): of the iterates whose smallest angle there is at least the input's and
///       within 2% of the largest of any iterate, the one with the fewest of those triangles under
///       30 degrees (then the larger angle), so that the result is never worse than the input
///       there; later flips are undone and positions restored.}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{local_step_cap}
///     \cgalParamDescription{cap a move also by `max_step` times the star's mean diameter, and
///       measure the global cap on the input rather than the current mesh.}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{flip_guard}
///     \cgalParamDescription{which edges Lawson's loop leaves alone (see Renka::Flip_guard).}
///     \cgalParamType{`Renka::Flip_guard`}
///     \cgalParamDefault{`Flip_guard::dihedral`}
///   \cgalParamNEnd
///   \cgalParamNBegin{flip_dihedral_bound}
///     \cgalParamDescription{with `Flip_guard::dihedral`, the largest fold of a pair, before and
///       after the flip, in degrees between the normals of a square folded along its diagonal that
///       has the same fold height (see Renka::Flip_guard).}
///     \cgalParamType{`double`}
///     \cgalParamDefault{`28`}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_threads}
///     \cgalParamDescription{1 sweeps in storage order (the seed's Gauss-Seidel); N > 1 (0: all
///       cores) sweeps multicolour: blocks of 1024 movers in storage order, greedily coloured so
///       that the blocks of one colour touch no vertex another of them moves, move concurrently
///       with TBB, each block in storage order; the worst-triangle stage moves its vertices
///       in levels, none of which reads what another of its level moves (the moves of one
///       thread, to the bit); Lawson's flips run first in blocks of
///       triangles at once, each on the edges inside it, then on the rest in sequence.
///       The result depends on the order (1 or more than 1) but not on N. Needs
///       CGAL_LINKED_WITH_TBB when not 1.}
///     \cgalParamType{`int`}
///     \cgalParamDefault{`1`}
///   \cgalParamNEnd
///   \cgalParamNBegin{check_validity}
///     \cgalParamDescription{debug mode: after every outer iteration check the halfedge structure
///       (`CGAL::is_valid_polygon_mesh`) and the absence of NaN, and throw std::logic_error if
///       broken.}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_is_constrained_map}
///     \cgalParamDescription{vertices that never move.}
///     \cgalParamType{readable map vertex -> `bool`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{edge_is_constrained_map}
///     \cgalParamDescription{feature edges, with CGAL's `relax_constraints` meaning: a constrained
///       edge never flips; a vertex on two of them is a crease and slides along their polyline
///       (unless it turns by more than `sharp_angle` there); a vertex on one, or on three or more,
///       is a corner and stays.}
///     \cgalParamType{readable map edge -> `bool`}
///     \cgalParamDefault{none (see `feature_detection`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_category_map}
///     \cgalParamDescription{receives each vertex's category in the returned iterate: from the last
///       sweep of its iteration, or, when the input is returned, from categorizing it.}
///     \cgalParamType{writable map vertex -> `Renka::Vertex_category`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_density_map}
///     \cgalParamDescription{fixed per-vertex densities (positive, finite); triangle weight = mean
///       of its three vertex densities. Without it the density methods compute their densities
///       (Renka::curvature_density, Renka::feature_size_density) at the start of each outer
///       iteration, as the seed does.}
///     \cgalParamType{readable map vertex -> `double`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{density_bounds}
///     \cgalParamDescription{(min, max) clamp of computed densities; refused unless 0 < min <= max
///       and min is finite, whatever the method.}
///     \cgalParamType{`std::pair<double, double>`}
///     \cgalParamDefault{none (density.h: (1e-5 / D, inf) for curvature, (1 / D^2, inf) for feature
///       size, D the bounding-box diagonal)}
///   \cgalParamNEnd
///   \cgalParamNBegin{iteration_visitor}
///     \cgalParamDescription{called after each outer iteration with its Iteration_figures;
///       returning `false` stops the run. The figures are the iteration's; the mesh is
///       not: its edges are already flipped, but its points are written only when the
///       run ends, so a visitor measures nothing of `tmesh` and changes nothing in it.}
///     \cgalParamType{callable}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the positions.}
///     \cgalParamType{read-write map vertex -> `Point_3`}
///     \cgalParamDefault{`get(CGAL::vertex_point, tmesh)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{accepted for CGAL pipelines and checked, not used: the run computes in
///       double with its own exact predicate, so it must be a kernel with a floating-point `FT` (a
///       compile-time error otherwise); the points' kernel must be one too (Epeck is refused at
///       compile time rather than rounded).}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{the kernel of the points}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// Of CGAL's parameter names, `number_of_iterations`, `use_Delaunay_flips`,
/// `use_safety_constraints`, `do_project`, `vertex_point_map`, `vertex_is_constrained_map`,
/// `edge_is_constrained_map` and `geom_traits` are read as above; any other CGAL name
/// (`use_area_smoothing`, `allow_move_functor`, ...) is ignored, as CGAL's own functions ignore
/// the names they do not take, so that one pack can serve both.
template <typename FaceRange, typename TriangleMesh,
          typename NamedParameters = parameters::Default_named_parameters,
          typename = std::enable_if_t<!internal::is_named_parameters<TriangleMesh>::value &&
                                      internal::is_named_parameters<NamedParameters>::value>>
Smoothing_report smooth_mesh(const FaceRange& face_range, TriangleMesh& tmesh,
                             const NamedParameters& np = parameters::default_values()) {
  static_assert(!std::is_const_v<TriangleMesh>, "Renka::smooth_mesh moves the mesh's vertices: it needs a mesh that is not const");
  return internal::smooth_mesh_impl(face_range, false, tmesh, np);
}

/// Smooths the whole mesh; see the overload with a face range for the parameters.
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters,
          typename = std::enable_if_t<!internal::is_named_parameters<TriangleMesh>::value &&
                                      internal::is_named_parameters<NamedParameters>::value>>
Smoothing_report smooth_mesh(TriangleMesh& tmesh, const NamedParameters& np = parameters::default_values()) {
  static_assert(!std::is_const_v<TriangleMesh>, "Renka::smooth_mesh moves the mesh's vertices: it needs a mesh that is not const");
  return internal::smooth_mesh_impl(faces(tmesh), true, tmesh, np);
}

}  // namespace Renka

#endif
