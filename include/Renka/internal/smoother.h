// The smoother object behind Renka::smooth_mesh (in the manner of CGAL's
// Incremental_remesher): it owns the flat arrays of one run, the region being
// smoothed, the categories, the densities and the best iterate, and its
// methods are the steps of an outer iteration (seed section 2).
#ifndef RENKA_INTERNAL_SMOOTHER_H
#define RENKA_INTERNAL_SMOOTHER_H

#include <Renka/density.h>
#include <Renka/internal/delaunay_flips.h>
#include <Renka/internal/mesh_arrays.h>
#include <Renka/internal/region.h>
#include <Renka/internal/relocation.h>
#include <Renka/internal/settings.h>
#include <Renka/internal/sweep.h>
#include <Renka/types.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace Renka {
namespace internal {

/// Largest accepted |coordinate|: squares of areas (degree 4) must stay finite.
constexpr double max_coordinate = 1e100;

/// Adds the seconds of its lifetime to a total.
class Stopwatch {
 public:
  explicit Stopwatch(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~Stopwatch() { total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  Stopwatch(const Stopwatch&) = delete;
  Stopwatch& operator=(const Stopwatch&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};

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

/// The halfedge structure's own consistency, isolated vertices allowed: every
/// halfedge's next, prev and opposite agree, every face is a triangle, every
/// vertex with a halfedge is its target.
template <typename TriangleMesh>
bool valid_structure(const TriangleMesh& tmesh) {
  using GT = boost::graph_traits<TriangleMesh>;
  for (auto h : halfedges(tmesh)) {
    const auto o = opposite(h, tmesh);
    if (next(prev(h, tmesh), tmesh) != h || o == GT::null_halfedge() || opposite(o, tmesh) != h ||
        target(h, tmesh) != source(next(h, tmesh), tmesh))
      return false;
    if (!is_border(h, tmesh) && next(next(next(h, tmesh), tmesh), tmesh) != h) return false;
  }
  for (auto v : vertices(tmesh)) {
    const auto h = halfedge(v, tmesh);
    if (h != GT::null_halfedge() && target(h, tmesh) != v) return false;
  }
  return true;
}

template <typename TriangleMesh, typename VertexPointMap>
class Smoother {
  using GT = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using edge_descriptor = typename GT::edge_descriptor;
  using Point = typename boost::property_traits<VertexPointMap>::value_type;
  using Vertex_index_map = decltype(CGAL::get_initialized_vertex_index_map(std::declval<TriangleMesh&>()));
  using Edge_flag_map = typename boost::property_map<TriangleMesh, CGAL::dynamic_edge_property_t<std::uint8_t>>::type;

  /// The iterate a run returns with protect_smallest_angle: the one with the
  /// largest smallest angle so far, and the flips made since, to undo.
  struct Best_iterate {
    double max_cos_min_angle = -1;
    std::vector<Vec3> pos;
    std::vector<Vertex_category> category;
    std::size_t corners = 0, creases = 0;
    std::vector<halfedge_descriptor> flips_since;
  };

 public:
  /// Reads the positions; Invalid_input for a vertex index out of range, a
  /// non-finite coordinate or one beyond max_coordinate.
  Smoother(TriangleMesh& tmesh, VertexPointMap vpm, const Settings& st)
      : tmesh_(tmesh), vpm_(vpm), st_(st), vindex_(CGAL::get_initialized_vertex_index_map(tmesh)),
        queued_(get(CGAL::dynamic_edge_property_t<std::uint8_t>(), tmesh)) {
    const std::size_t nv = std::size_t(std::distance(vertices(tmesh).begin(), vertices(tmesh).end()));
    verts_.resize(nv);
    for (vertex_descriptor v : vertices(tmesh)) {
      if (index(v) >= nv)
        throw Invalid_input("vertex index " + std::to_string(index(v)) +
                            " out of range (removed elements? collect_garbage())");
      verts_[index(v)] = v;
    }
    m_.pos.resize(nv);
    for (std::size_t i = 0; i < nv; ++i) m_.pos[i] = read_position(i);
    for (edge_descriptor e : edges(tmesh)) put(queued_, e, std::uint8_t(0));
    fopt_.guard = st.flip_guard;
    fopt_.fold_bound = fold_bound_from_degrees(st.flip_dihedral_bound);
#ifdef CGAL_LINKED_WITH_TBB
    threads_ = st.number_of_threads == 0 ? tbb::this_task_arena::max_concurrency() : st.number_of_threads;
#endif
  }

  /// Fixed densities from a `vertex_density_map` (std::invalid_argument unless
  /// positive and finite); else a density method computes them each iteration.
  template <typename NamedParameters>
  void read_densities(const NamedParameters& np) {
    if constexpr (!CGAL::parameters::is_default_parameter<NamedParameters, internal_np::vertex_density_map_t>::value) {
      const Stopwatch watch(report_.seconds_density);
      auto dm = CGAL::parameters::get_parameter(np, internal_np::vertex_density_map_tag);
      density_.resize(verts_.size());
      for (std::size_t i = 0; i < verts_.size(); ++i) {
        density_[i] = double(get(dm, verts_[i]));
        if (!(density_[i] > 0) || !std::isfinite(density_[i]))
          throw std::invalid_argument("Renka::smooth_mesh: vertex_density_map value at vertex " + std::to_string(i) +
                                      " is not positive and finite");
      }
    } else if (st_.density_method()) {
      compute_density_ = true;
      density_.assign(verts_.size(), 1.0);
    }
  }

  /// Selects the part to smooth (Region) and takes the input's figures.
  template <typename FaceRange, typename NamedParameters>
  void select(const FaceRange& faces, bool whole, const NamedParameters& np) {
    region_.emplace(tmesh_, faces, whole, [this](vertex_descriptor v) { return index(v); }, verts_, np);
    rebuild_rings();
    fig_ = compute_figures(m_, density());
    input_mean_diameter_ = fig_.mean_diameter;
    category_.assign(verts_.size(), Vertex_category::fixed);
    for (Index i : region_->movers()) category_[i] = Vertex_category::smooth;
    if (st_.protect_smallest_angle) {
      best_.pos = m_.pos;
      best_.max_cos_min_angle = fig_.max_cos_min_angle;
    }
  }

  /// Runs the phases, then returns to the best iterate when asked to; the
  /// visitor may stop the run after any iteration.
  template <typename Visitor>
  void run(const std::vector<Phase>& phases, Visitor& visitor) {
    for (const Phase& phase : phases) {
      if (phase.from_best && phase.iterations > 0 && !stop_) continue_from_best();
      for (int it = 0; it < phase.iterations && !stop_; ++it) {
        iterate(phase, visitor);
        if (report_.converged) break;
      }
    }
    if (!st_.protect_smallest_angle) report_.returned_iteration = report_.iterations;
    else if (report_.returned_iteration != report_.iterations) restore_best();
    if (report_.returned_iteration == 0) categorize();  // the input's own categories
  }

  /// Categorizes the current positions, moving nothing (seed 2.1).
  void categorize() {
    const Stopwatch watch(report_.seconds_smoothing);
    category_.assign(verts_.size(), Vertex_category::fixed);
    rebuild_rings();
    fig_ = compute_figures(m_, density());
    const Categorization_figures cat = context(Phase()).cat;
    scratch_.resize(std::max(scratch_.size(), m_.max_ring));
    report_.corners = report_.creases = 0;
    for (Index i : region_->movers()) {
      Star s;
      const Index b = m_.ring_begin[i];
      const bool ok = measure_star(m_.pos, m_.ring.data() + b, int(m_.ring_begin[i + 1] - b), i, scratch_.data(), s);
      category_[i] = ok ? categorize_star(s, cat).category : Vertex_category::smooth;
      report_.corners += category_[i] == Vertex_category::corner;
      report_.creases += category_[i] == Vertex_category::crease;
    }
  }

  /// Writes the positions of the vertices that may move.
  void write_positions() {
    for (Index i : region_->movers()) put(vpm_, verts_[i], Point(m_.pos[i].x, m_.pos[i].y, m_.pos[i].z));
  }

  /// Writes every vertex's category into a writable vertex -> Vertex_category map.
  template <typename VertexCategoryMap>
  void write_categories(VertexCategoryMap& map) const {
    for (std::size_t i = 0; i < verts_.size(); ++i) put(map, verts_[i], category_[i]);
  }

  Smoothing_report& report() { return report_; }

 private:
  std::size_t index(vertex_descriptor v) const { return std::size_t(get(vindex_, v)); }

  Vec3 read_position(std::size_t i) const {
    const Point& p = get(vpm_, verts_[i]);
    const Vec3 x(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    if (!is_finite(x)) throw Invalid_input("vertex " + std::to_string(i) + " has a non-finite coordinate");
    if (std::max({std::abs(x.x), std::abs(x.y), std::abs(x.z)}) > max_coordinate)
      throw Invalid_input("vertex " + std::to_string(i) + " has a coordinate beyond 1e100, where squared areas "
                          "overflow; rescale the mesh");
    return x;
  }

  /// The 1-rings and triangles of the flat arrays anew, after flips.
  void rebuild_rings() {
    build_connectivity(tmesh_, [this](vertex_descriptor v) { return index(v); }, verts_, *region_, m_);
  }

  const double* density() const { return density_.empty() ? nullptr : density_.data(); }

  /// One outer iteration (seed section 2): densities, sweeps, flips, figures.
  template <typename Visitor>
  void iterate(const Phase& phase, Visitor& visitor) {
    Iteration_figures itf;
    itf.iteration = report_.iterations + 1;
    if (compute_density_ && phase.weighting == Weighting::density) update_density();
    const double max_disp = sweep(phase, itf);
    if (st_.use_Delaunay_flips && !st_.preserve_volume) itf.flips = flip();
    fig_ = compute_figures(m_, density());
    if (st_.check_validity) check_validity(itf.iteration);
    record(itf, max_disp);
    if (!visit(visitor, itf)) stop_ = true;
  }

  /// seed 2.4, step 1 of the loop: the densities of the current positions.
  void update_density() {
    {
      const Stopwatch watch(report_.seconds_density);
      const bool curvature = st_.method == Method::curvature_density;
      const std::pair<double, double> bounds =
          st_.density_bounds ? *st_.density_bounds
          : curvature        ? default_curvature_bounds()
                             : default_feature_size_bounds(bbox_diagonal(m_.pos));
      density_ = curvature ? curvature_densities(m_.pos, m_.tri, bounds) : feature_size_densities(m_.pos, bounds);
    }
    fig_ = compute_figures(m_, density());  // sigma and the sweep's figures with the new weights
  }

  /// What every vertex's move reads in a sweep of the phase.
  Sweep_context context(const Phase& phase) const {
    Sweep_context ctx;
    ctx.rule = phase.rule;
    ctx.weighting = phase.weighting;
    ctx.cat.epsilon = st_.feature_epsilon;
    ctx.cat.eta = st_.feature_eta;
    ctx.cat.detection = st_.feature_detection;
    ctx.cat.inv_area_max = fig_.twice_area_max > 0 ? 1.0 / fig_.twice_area_max : 0.0;
    ctx.cat.inv_mean_edge = fig_.mean_edge > 0 ? 1.0 / fig_.mean_edge : 0.0;
    ctx.max_step = st_.max_step;
    ctx.step_cap_global = st_.max_step * (st_.local_step_cap ? input_mean_diameter_ : fig_.mean_diameter);
    ctx.local_cap = st_.local_step_cap;
    ctx.preserve_volume = st_.preserve_volume;
    ctx.safety = st_.use_safety_constraints;
    ctx.density = density();
    return ctx;
  }

  /// `sweeps_per_iteration` Gauss-Seidel sweeps; returns the largest move.
  double sweep(const Phase& phase, Iteration_figures& itf) {
    const Stopwatch watch(report_.seconds_smoothing);
    double max_disp = 0;
    for (int k = 0; k < st_.sweeps_per_iteration; ++k) {
      if (k > 0) fig_ = compute_figures(m_, density());
      const Sweep_context ctx = context(phase);
      const Sweep_totals tot = sweep_once(ctx);
      itf.corners = tot.corners;
      itf.creases = tot.creases;
      itf.rejected_moves += tot.rejected;
      max_disp = std::max(max_disp, tot.max_displacement);
    }
    return max_disp;
  }

  /// One sweep in storage order, or multicolour on several threads.
  Sweep_totals sweep_once(const Sweep_context& ctx) {
    auto relocate = [&](Index i, Star_entry* buf) { return relocate_vertex(m_, i, ctx, buf); };
    const std::vector<Index>& movers = region_->movers();
    if (threads_ == 1) return sweep_range(m_, movers.data(), movers.data() + movers.size(), relocate, category_, scratch_);
#ifdef CGAL_LINKED_WITH_TBB
    if (colouring_stale_) colouring_ = colour_movers(m_, movers);
    colouring_stale_ = false;
    return sweep_multicolour(m_, colouring_, relocate, category_, threads_);
#else
    return {};  // check_settings refuses threads other than 1 without TBB
#endif
  }

  /// Lawson's flips (seed 2.5) inside the region, then the rings anew.
  std::size_t flip() {
    const Stopwatch watch(report_.seconds_flips);
    auto pos_of = [this](vertex_descriptor v) -> const Vec3& { return m_.pos[index(v)]; };
    auto movable = [this](vertex_descriptor v) { return category_[index(v)] == Vertex_category::smooth; };
    auto frozen = [this](edge_descriptor e) { return !region_->flippable(e); };
    const std::size_t flips = lawson_flips(tmesh_, pos_of, movable, frozen, queued_, fopt_,
                                           st_.protect_smallest_angle ? &best_.flips_since : nullptr);
    if (flips > 0) {
      rebuild_rings();
      colouring_stale_ = true;
    }
    return flips;
  }

  /// check_validity: the halfedge structure and the positions after an iteration.
  void check_validity(int iteration) const {
    // CGAL's tests also reject isolated vertices, which are valid here
    if (!(region_->has_isolated_vertex() ? valid_structure(tmesh_) : CGAL::is_valid_polygon_mesh(tmesh_)))
      throw std::logic_error("Renka::smooth_mesh: invalid halfedge structure after iteration " +
                             std::to_string(iteration));
    for (const Vec3& p : m_.pos)
      if (!is_finite(p))
        throw std::logic_error("Renka::smooth_mesh: non-finite position after iteration " + std::to_string(iteration));
  }

  /// The iteration's figures into the report and the history; remembers the best iterate.
  void record(Iteration_figures& itf, double max_disp) {
    itf.alpha_min = fig_.min_angle_deg;
    itf.gamma_max = fig_.max_angle_deg;
    itf.sigma = fig_.sigma;
    itf.max_displacement = fig_.mean_diameter > 0 ? max_disp / fig_.mean_diameter : 0.0;
    report_.iterations += 1;
    report_.flips += itf.flips;
    report_.corners = itf.corners;
    report_.creases = itf.creases;
    report_.rejected_moves += itf.rejected_moves;
    report_.history.push_back(itf);
    if (st_.protect_smallest_angle && fig_.max_cos_min_angle < best_.max_cos_min_angle) {
      best_.max_cos_min_angle = fig_.max_cos_min_angle;
      best_.pos = m_.pos;
      best_.category = category_;
      best_.corners = itf.corners;
      best_.creases = itf.creases;
      best_.flips_since.clear();
      report_.returned_iteration = report_.iterations;
    }
    report_.converged = itf.flips == 0 && itf.max_displacement <= st_.convergence_tolerance;
  }

  /// Back to the best iterate: later flips undone, positions and categories
  /// restored (the input's categories are not known: categorize() gives them).
  void restore_best() {
    const Stopwatch watch(report_.seconds_flips);
    for (auto it = best_.flips_since.rbegin(); it != best_.flips_since.rend(); ++it)
      CGAL::Euler::flip_edge(*it, tmesh_);
    best_.flips_since.clear();
    m_.pos = best_.pos;
    category_ = best_.category;
    report_.corners = best_.corners;
    report_.creases = best_.creases;
  }

  /// A phase with `from_best` starts from the best iterate, its rings and figures.
  void continue_from_best() {
    if (!st_.protect_smallest_angle || report_.returned_iteration == report_.iterations) return;
    restore_best();
    if (report_.returned_iteration == 0) {
      categorize();  // rebuilds the rings and the figures too
    } else {
      rebuild_rings();
      fig_ = compute_figures(m_, density());
    }
    colouring_stale_ = true;
  }

  TriangleMesh& tmesh_;
  VertexPointMap vpm_;
  const Settings st_;
  Vertex_index_map vindex_;
  Edge_flag_map queued_;  // Lawson's queue membership
  Flip_options fopt_;
  int threads_ = 1;
  std::vector<vertex_descriptor> verts_;  // by index
  Mesh_arrays m_;
  std::optional<Region<TriangleMesh>> region_;
  std::vector<Vertex_category> category_;
  std::vector<double> density_;  // by index; empty for uniform density
  bool compute_density_ = false;
  Mesh_figures fig_;
  double input_mean_diameter_ = 0;
  Best_iterate best_;
  Colouring colouring_;
  bool colouring_stale_ = true;
  std::vector<Star_entry> scratch_;
  Smoothing_report report_;
  bool stop_ = false;
};

}  // namespace internal
}  // namespace Renka

#endif
