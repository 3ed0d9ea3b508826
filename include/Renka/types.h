// The public types of the package: the choices a caller makes (method,
// feature detection, flip guard), what the categorization says of a vertex,
// the exception for bad input, and what a run reports.
#ifndef RENKA_TYPES_H
#define RENKA_TYPES_H

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

/// The library: Renka::smooth_mesh and the measures, densities and categories it uses.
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

/// What the categorization made of a vertex; `fixed` covers border vertices,
/// user-constrained vertices and vertices of a part not smoothed.
enum class Vertex_category : std::uint8_t { smooth = 0, crease = 1, corner = 2, fixed = 3 };

/// How the vertices without a constrained edge are categorized.
enum class Feature_detection {
  /// the edges whose two faces' normals differ by more than `sharp_angle` are
  /// constrained, as `edge_is_constrained_map` edges are: a vertex on two of them is a
  /// crease and slides along their polyline, one on one or three or more is a corner;
  /// every other vertex is smooth. Measured on the input and kept for the run.
  sharp_edges,
  /// seed 2.1 exactly, every sweep: the normal structure tensor with w_k = |A_k| / A_max * exp(-g_k / l)
  structure_tensor,
  /// the seed's weights times the square of the triangle's shape factor
  /// 4 sqrt(3) area / (sum of squared sides), so that needles and caps, whose normals
  /// are noise, barely vote (squared rather than plain: fewer spurious corners on scans,
  /// the same creases on CAD models; see README)
  shape_weighted
};

/// Which edges Lawson's loop leaves alone besides border, user-constrained and unflippable ones.
enum class Flip_guard {
  /// seed 2.5: skip every edge joining two constrained vertices (corner, crease, fixed)
  seed,
  /// skip an edge when the pair is folded (before the flip along ab, after it along cd)
  /// more than a square folded along its diagonal by `flip_dihedral_bound` would be, or when the
  /// flip would lower the smallest angle of the pair or turn a new triangle against the
  /// old pair's normal; edges between feature vertices
  /// that are not themselves sharp may then flip. The fold is measured by the height
  /// of the tetrahedron abcd (the distance between the lines ab and cd, which bounds
  /// how far the flip moves the surface) over the mean side of the quad, not by the
  /// normals, which are noise on needle triangles
  dihedral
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
  /// Why each phase ended, e.g. "uniform area 14 of 30 (stalled); angle-based 5 of 5 (bound)":
  /// bound, converged, stalled (see stall_iterations) or stopped by the visitor.
  std::string stop_reason;
  std::size_t flips = 0;          ///< edge flips in all
  std::size_t kept_flips = 0;     ///< of those, the ones in the returned iterate (the others were undone)
  std::size_t corners = 0;        ///< corners of the returned iterate
  std::size_t creases = 0;        ///< crease vertices of the returned iterate
  std::size_t rejected_moves = 0; ///< moves refused by the guards in all
  int returned_iteration = 0;     ///< iterate returned (0: the input), see protect_smallest_angle
  double seconds_density = 0;     ///< computing densities / triangle weights
  double seconds_smoothing = 0;   ///< sweeps, including categorization
  double seconds_flips = 0;       ///< Lawson flips and rebuilding the 1-rings
  double seconds_total = 0;       ///< the whole call
  std::vector<Iteration_figures> history;  ///< one entry per outer iteration
};

}  // namespace Renka

#endif
