// The smoother object behind Renka::smooth_mesh (in the manner of CGAL's
// Incremental_remesher): it owns the flat arrays of one run, the region being
// smoothed, the categories, the densities and the best iterate, and its
// methods are the steps of an outer iteration (seed section 2).
#ifndef RENKA_INTERNAL_SMOOTHER_H
#define RENKA_INTERNAL_SMOOTHER_H

#include <Renka/internal/densities.h>
#include <Renka/internal/delaunay_flips.h>
#include <Renka/internal/features.h>
#include <Renka/internal/lift.h>
#include <Renka/internal/mesh_arrays.h>
#include <Renka/internal/region.h>
#include <Renka/internal/relocation.h>
#include <Renka/internal/settings.h>
#include <Renka/internal/surface_model.h>
#include <Renka/internal/sweep.h>
#include <Renka/types.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace Renka {
namespace internal {

/// An iterate as "never worse" compares it: the smallest angle (degrees) of
/// its triangles that can change, and how many of them are under 30 degrees.
struct Iterate_score {
  double angle = 0;
  std::size_t under_30 = 0;
};

/// Whether iterate `cand` replaces `best` (protect_smallest_angle). An iterate
/// is a candidate when its angle is at least the input's and within `slack`
/// (a fraction) of the largest angle of any iterate so far, `largest` (which
/// counts `cand`); among candidates the fewest triangles under 30 degrees win,
/// then the larger angle, and a best that is no longer a candidate gives way.
/// A strict max-min rule lets one triangle decide: on bull.off it returned the
/// second iterate (4.51 degrees, 26% of the triangles under 30) over the last
/// ones (4.47, 0.4%).
inline bool replaces_best(const Iterate_score& cand, const Iterate_score& best, double input_angle, double largest,
                          double slack) {
  auto candidate = [&](double a) { return a >= input_angle && a >= (1 - slack) * largest; };
  if (!candidate(cand.angle)) return false;
  if (!candidate(best.angle)) return true;
  return cand.under_30 < best.under_30 || (cand.under_30 == best.under_30 && cand.angle > best.angle);
}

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

/// Called after each outer iteration; returning false stops the run (empty: no visitor).
using Iteration_visitor = std::function<bool(const Iteration_figures&)>;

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
  using face_descriptor = typename GT::face_descriptor;
  using Point = typename boost::property_traits<VertexPointMap>::value_type;
  // dense indices 0..n-1 in iteration order: a Surface_mesh's own indices have
  // holes where elements were removed (isotropic_remeshing leaves them)
  using Vertex_index_map = typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<Index>>::type;
  using Edge_flag_map = typename boost::property_map<TriangleMesh, CGAL::dynamic_edge_property_t<std::uint8_t>>::type;
  using Edge_cos_map = typename boost::property_map<TriangleMesh, CGAL::dynamic_edge_property_t<double>>::type;

  /// Progress within a phase, for stall_iterations: an iteration makes progress
  /// when it raises the phase's best smallest angle of the triangles that can
  /// change by more than `angle_step` degrees, or lowers its best sigma (area
  /// spread) by more than `sigma_step` percentage points.
  struct Progress {
    static constexpr double angle_step = 0.01, sigma_step = 0.1;
    double best_angle = -1, best_sigma = std::numeric_limits<double>::infinity();
    int idle = 0;  // iterations since the last progress
    bool made(double angle, double sigma) {
      const bool better = angle > best_angle + angle_step || sigma < best_sigma - sigma_step;
      best_angle = std::max(best_angle, angle);
      best_sigma = std::min(best_sigma, sigma);
      idle = better ? 0 : idle + 1;
      return better;
    }
  };

  /// The iterate a run returns with protect_smallest_angle: the one with the
  /// largest smallest angle so far, and the flips made since, to undo.
  struct Best_iterate {
    double angle = 0;            // degrees: the smallest angle of its triangles that can change
    double input_angle = 0;      // the same of the input: never returned below it
    double largest_angle = 0;    // the largest such angle of any iterate so far
    std::vector<Vec3> pos;
    std::vector<Vertex_category> category;
    std::size_t corners = 0, creases = 0;
    std::size_t under_30 = 0;    // its triangles that can change with a smallest angle under 30 degrees
    std::size_t path_flips = 0;  // flips that led to it
    std::vector<halfedge_descriptor> flips_since;
  };

 public:
  /// Reads the positions into the unit frame; Invalid_input for a non-finite coordinate.
  Smoother(TriangleMesh& tmesh, VertexPointMap vpm, const Settings& st)
      : tmesh_(tmesh), vpm_(vpm), st_(st), vindex_(get(CGAL::dynamic_vertex_property_t<Index>(), tmesh)) {
    for (vertex_descriptor v : vertices(tmesh)) {
      if (verts_.size() >= std::size_t(no_index)) throw Invalid_input("more than 2^32 - 1 vertices");
      verts_.push_back(v);
    }
    const std::size_t nv = verts_.size();
    m_.pos.resize(nv);
    for (std::size_t i = 0; i < nv; ++i) m_.pos[i] = read_position(i);
    if (nv >= spatial_order_min_vertices) order_in_space();
    for (std::size_t i = 0; i < nv; ++i) put(vindex_, verts_[i], Index(i));
    frame_ = Unit_frame::of(m_.pos, [this](std::size_t i) { return on_face(i); });
    require_frame_resolution();
    for (Vec3& p : m_.pos) p = frame_.to_unit(p);
    start_.assign(m_.pos.begin(), m_.pos.end());
    fopt_.guard = st.flip_guard;
    fopt_.fold_bound = fold_bound_from_degrees(st.flip_dihedral_bound);
    fopt_.cos_bend_bound = std::cos(std::min(st.flip_dihedral_bound, 180.0) * 3.14159265358979323846 / 180.0);
#ifdef CGAL_LINKED_WITH_TBB
    threads_ = st.number_of_threads == 0 ? tbb::this_task_arena::max_concurrency() : st.number_of_threads;
#endif
  }

  /// Fixed densities from a `vertex_density_map` (std::invalid_argument unless
  /// positive and finite); else (`density` empty) a density method computes them each iteration.
  void read_densities(const std::function<double(vertex_descriptor)>& density) {
    if (density) {
      const Stopwatch watch(report_.seconds_density);
      density_.resize(verts_.size());
      for (std::size_t i = 0; i < verts_.size(); ++i) {
        density_[i] = density(verts_[i]);
        if (!(density_[i] > 0) || !std::isfinite(density_[i]))
          throw std::invalid_argument("Renka::smooth_mesh: vertex_density_map value at vertex " + std::to_string(input_number(i)) +
                                      " is not positive and finite");
      }
      normalise_densities(density_);
    } else if (st_.density_method()) {
      compute_density_ = true;
      density_.assign(verts_.size(), 1.0);
    }
  }

  /// Selects the part to smooth (Region: `faces`, every face when `whole`)
  /// with its features: the caller's `edge_is_constrained` (unless empty), else
  /// with Feature_detection::sharp_edges the sharp edges of the input; the
  /// vertices for which `vertex_is_constrained` is true stay. Keeps the input
  /// surface when projecting; takes the input's figures.
  void select(const std::vector<face_descriptor>& faces, bool whole,
              const std::function<bool(vertex_descriptor)>& vertex_is_constrained,
              const std::function<bool(edge_descriptor)>& edge_is_constrained) {
    Edge_flag_map features;
    {
      const Edge_cos_map bends = edge_bends();
      cad_part_ = looks_like_cad_part(bends);
      if (cad_part_ && st_.use_safety_constraints && has_edge_bent_by(bends, 0.5 * st_.sharp_angle)) {
        fopt_.sharp = Sharp_side::of_degrees(st_.sharp_angle, sharp_margin_degrees);
        m_.with_outer = fopt_.sharp.active();
        if (fopt_.sharp.active()) bound_folds(bends);
      }
      features = find_features(edge_is_constrained, bends);
    }
    auto is_feature = [&](edge_descriptor e) { return get(features, e) != 0; };
    region_.emplace(tmesh_, faces, whole, is_feature, [this](vertex_descriptor v) { return index(v); }, verts_, m_.pos,
                    cos_sharp(), vertex_is_constrained, threads_);
    rebuild_rings();
    if (st_.use_safety_constraints) face_input();
    movable_.assign(verts_.size(), 0);
    for (Index i : region_->movers()) movable_[i] = 1;
    fig_ = figures(Figure_set::iteration, st_.protect_smallest_angle);
    input_mean_diameter_ = fig_.mean_diameter;
    for (std::size_t i = 0; i < verts_.size(); ++i) category_.push_back(region_->role(i));
    if (st_.projects()) keep_input_surface();
    if (st_.protect_smallest_angle) {
      best_.pos = m_.pos;
      best_.angle = best_.input_angle = best_.largest_angle = degrees_of_cos(fig_.changeable_max_cos);
      best_.under_30 = fig_.changeable_under_30;
    }
  }

  /// Runs the phases, then returns to the best iterate when asked to; the
  /// visitor may stop the run after any iteration.
  void run(const std::vector<Phase>& phases, const Iteration_visitor& visitor) {
    for (const Phase& phase : phases) {
      if (phase.iterations == 0 || stop_) continue;
      if (phase.from_best) continue_from_best();
      Progress progress;
      const char* why = "bound";
      int it = 0;
      while (it < phase.iterations) {
        iterate(phase, visitor);
        ++it;
        if (stop_) { why = "stopped by the visitor"; break; }
        if (report_.converged) { why = "converged"; break; }
        if (!progress.made(changeable_angle_deg_, fig_.sigma) && progress.idle >= st_.stall_iterations &&
            st_.stall_iterations > 0) {
          why = "stalled";
          break;
        }
      }
      if (!report_.stop_reason.empty()) report_.stop_reason += "; ";
      report_.stop_reason += std::string(phase_name(phase.rule, phase.weighting)) + " " + std::to_string(it) +
                             " of " + std::to_string(phase.iterations) + " (" + why + ")";
    }
    if (!st_.protect_smallest_angle) report_.returned_iteration = report_.iterations;
    else if (report_.returned_iteration != report_.iterations) restore_best();
    report_.kept_flips = path_flips_;
    if (report_.returned_iteration == 0) categorize();  // the input's own categories
  }

  /// Categorizes the current positions, moving nothing (seed 2.1).
  void categorize() {
    const Stopwatch watch(report_.seconds_smoothing);
    rebuild_rings();
    fig_ = figures();
    const Sweep_context ctx = context(Phase());
    scratch_.resize(std::max(scratch_.size(), m_.max_ring));
    category_.clear();
    for (std::size_t i = 0; i < verts_.size(); ++i) category_.push_back(region_->role(i));
    for (Index i : region_->movers()) {
      Star s;
      const Index b = m_.ring_begin[i];
      const bool ok =
          measure_star(m_.pos, m_.ring.data() + b, int(m_.ring_begin[i + 1] - b), i, scratch_.data(), s, false);
      category_[i] = ok ? star_category(s, i, ctx).category : Vertex_category::smooth;
    }
    report_.corners = std::size_t(std::count(category_.begin(), category_.end(), Vertex_category::corner));
    report_.creases = std::size_t(std::count(category_.begin(), category_.end(), Vertex_category::crease));
  }

  /// Writes the positions of the vertices that moved, back in user units (a
  /// vertex that did not move keeps its coordinates to the bit).
  void write_positions() {
    const Big_vector<Vec3>& start = model_ ? model_->positions() : start_;
    for (Index i : region_->movers()) {
      const Vec3& p = m_.pos[i];
      if (p.x == start[i].x && p.y == start[i].y && p.z == start[i].z) continue;
      const Vec3 u = frame_.to_user(p);
      put(vpm_, verts_[i], Point(u.x, u.y, u.z));
    }
  }

  /// Hands every vertex's category to `put_category(v, category)`.
  void write_categories(const std::function<void(vertex_descriptor, Vertex_category)>& put_category) const {
    for (std::size_t i = 0; i < verts_.size(); ++i) put_category(verts_[i], category_[i]);
  }

  Smoothing_report& report() { return report_; }

 private:
  std::size_t index(vertex_descriptor v) const { return std::size_t(get(vindex_, v)); }

  /// From this many vertices on, the run numbers them along a Morton curve
  /// (morton_order) rather than in the mesh's order, and sweeps them in that
  /// order: on a random sphere of 200 000 vertices, whose vertex order is
  /// random (a cache miss for every neighbour), the sweeps cost half as much
  /// then, and the flips, whose corner table is sorted the same way, gain
  /// too. Smaller meshes fit in the caches and keep their order, and so their results.
  static constexpr std::size_t spatial_order_min_vertices = std::size_t(1) << 16;

  /// Renumbers verts_ and m_.pos along the Morton curve; input_number_ keeps
  /// each vertex's place in the mesh's order, for messages.
  void order_in_space() {
    const std::vector<Index> order = morton_order(m_.pos, [this](std::size_t i) { return on_face(i); });
    std::vector<vertex_descriptor> verts(order.size());
    std::vector<Vec3> pos(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
      verts[i] = verts_[order[i]];
      pos[i] = m_.pos[order[i]];
    }
    verts_.swap(verts);
    m_.pos.swap(pos);
    input_number_ = order;
  }

  /// Vertex i's place in the order of vertices(tmesh), the number messages give.
  std::size_t input_number(std::size_t i) const { return input_number_.empty() ? i : input_number_[i]; }

  /// Invalid_input when one frame of doubles for the whole surface cannot
  /// resolve one of its parts (unresolved_part), m_.pos still in user
  /// units: a unit sphere with a triangle 1e17 away came out flattened onto a
  /// disc (all its x coordinates rounded to one in the frame), silently.
  void require_frame_resolution() const {
    const Unresolved_part part = unresolved_part(m_.pos, frame_, [&](const auto& f) {
      for (face_descriptor fd : faces(tmesh_)) {
        const halfedge_descriptor h = halfedge(fd, tmesh_);
        f(Index(index(source(h, tmesh_))), Index(index(target(h, tmesh_))), Index(index(target(next(h, tmesh_), tmesh_))));
      }
    });
    if (part.vertex == no_index) return;
    throw Invalid_input(vertex_label(input_number(part.vertex), verts_[part.vertex]) + unresolved_part_text(part, frame_) +
                        "; smooth the parts apart");
  }

  Vec3 read_position(std::size_t i) const {
    const Point& p = get(vpm_, verts_[i]);
    const Vec3 x = vec3_of(p);
    require_finite(x, i, verts_[i]);
    return x;
  }

  /// By vertex: the unit sum of its triangles' area vectors in the input
  /// (keeps_orientation_of), read by the moves and the flips.
  /// Summed in place, in single precision (no copy of 24 bytes a vertex at
  /// the set-up's peak): the unit frame's areas are near 1, and only a sign
  /// is read.
  void face_input() {
    input_facing_.assign(verts_.size(), Facing());
    for (const auto& t : m_.tri) {
      const Vec3 a = area_vector(m_.pos[t[0]], m_.pos[t[1]], m_.pos[t[2]]);
      for (Index v : t) input_facing_[v] = Facing(input_facing_[v].vec() + a);
    }
    for (Facing& f : input_facing_) {
      const Vec3 v = f.vec();
      const double l = norm(v);
      f = Facing(l > 0 ? (1.0 / l) * v : Vec3());
    }
    fopt_.input_facing = input_facing_.data();
  }

  /// The 1-rings and triangles of the flat arrays anew, after flips.
  void rebuild_rings() {
    build_connectivity(tmesh_, [this](vertex_descriptor v) { return index(v); }, verts_, *region_, m_, threads_);
    corners_stale_ = true;
    rings_from_table_ = false;
  }

  /// The feature edges: the caller's `edge_is_constrained_map` (`constrained`,
  /// unless empty), else with Feature_detection::sharp_edges the sharp edges of
  /// the input less their loose short fragments (prune_loose_features), else none.
  Edge_flag_map find_features(const std::function<bool(edge_descriptor)>& constrained, const Edge_cos_map& bends) const {
    Edge_flag_map features = get(CGAL::dynamic_edge_property_t<std::uint8_t>(), tmesh_);
    for (edge_descriptor e : edges(tmesh_)) put(features, e, std::uint8_t(0));
    if (constrained) {
      for (edge_descriptor e : edges(tmesh_)) put(features, e, std::uint8_t(constrained(e) ? 1 : 0));
    } else if (st_.feature_detection == Feature_detection::sharp_edges) {
      const double cos_flat = std::cos(flat_degrees * 3.14159265358979323846 / 180.0), cos_sharp_edge = cos_sharp();
      // a face next to a feature edge has a flat edge too, or only sharp ones (CAD
      // faces are planar, or a coarse polyhedron's; a sharp edge among bent ones is
      // a scan's noise)
      auto is_sharp = [&](edge_descriptor e, double cos_limit) { return get(bends, e) < cos_limit; };
      auto has_flat_edge = [&](halfedge_descriptor g) {
        const edge_descriptor e1 = edge(next(g, tmesh_), tmesh_), e2 = edge(prev(g, tmesh_), tmesh_);
        return !is_sharp(e1, cos_flat) || !is_sharp(e2, cos_flat) || (is_sharp(e1, cos_sharp_edge) && is_sharp(e2, cos_sharp_edge));
      };
      std::vector<edge_descriptor> sharp;
      std::vector<std::array<Index, 2>> ends;
      for (edge_descriptor e : edges(tmesh_))
        if (is_sharp(e, cos_sharp_edge) && (cad_part_ || (has_flat_edge(halfedge(e, tmesh_)) && has_flat_edge(opposite(halfedge(e, tmesh_), tmesh_))))) {
          sharp.push_back(e);
          ends.push_back({Index(index(source(e, tmesh_))), Index(index(target(e, tmesh_)))});
        }
      const std::vector<std::uint8_t> keep =
          prune_loose_features(ends, verts_.size(), cad_part_ ? 0 : min_feature_edges);
      for (std::size_t k = 0; k < sharp.size(); ++k) put(features, sharp[k], keep[k]);
    }
    return features;
  }

  /// A CAD part, made of planar faces: at least `cad_flat_fraction` of the
  /// interior edges bend by under half a degree (CGAL's scans have 2-7%, its CAD
  /// parts 16-78%), or a polyhedron most of whose edges bend by over 60 degrees (star.off,
  /// six pyramids on a cube: no flat edge, and a scan's rule, which takes a
  /// sharp edge for a feature only between flat ones, let its tips slide 1% of
  /// the diagonal down the spikes). Its moves and flips keep every edge on its
  /// side of the sharp angle (Sharp_side), and its feature graph is not
  /// pruned. Only with the input kept (projection) and the sharp edges found
  /// by the run.
  bool looks_like_cad_part(const Edge_cos_map& bends) const {
    if (!st_.projects() || st_.feature_detection != Feature_detection::sharp_edges) return false;
    const double cos_half = std::cos(0.5 * 3.14159265358979323846 / 180.0);
    // sharp by the default angle, not the caller's: a sharp_angle of 20 took bull.off for a polyhedron
    const double cos_cad_sharp = std::cos((60.0 - sharp_tolerance_degrees) * 3.14159265358979323846 / 180.0);
    std::size_t interior = 0, flat = 0, sharp = 0;
    for (edge_descriptor e : edges(tmesh_)) {
      const double c = get(bends, e);
      if (c > 1.5) continue;
      ++interior;
      flat += c >= cos_half;
      sharp += c < cos_cad_sharp;
    }
    return interior > 0 && (double(flat) >= cad_flat_fraction * double(interior) ||
                            double(sharp) >= cad_sharp_fraction * double(interior));
  }
  static constexpr double cad_flat_fraction = 0.12;
  static constexpr double cad_sharp_fraction = 0.5;

  /// Sharp_side::input_folds: the edges the input bent past the rule's
  /// largest bend (cos_fold), each with the cosine of fold_slack_degrees
  /// more. Fixed for the run: the vertices keep their indices through the flips.
  void bound_folds(const Edge_cos_map& bends) {
    const double r = 3.14159265358979323846 / 180.0;
    input_folds_.clear();
    for (edge_descriptor e : edges(tmesh_)) {
      const double c = get(bends, e);
      if (!(c < fopt_.sharp.cos_fold)) continue;  // bent less, or on the border
      const double bound = std::cos(std::min(180.0 * r, std::acos(std::max(c, -1.0)) + Sharp_side::fold_slack_degrees * r));
      input_folds_.emplace_back(Sharp_side::edge_key(Index(index(source(e, tmesh_))), Index(index(target(e, tmesh_)))), bound);
    }
    std::sort(input_folds_.begin(), input_folds_.end());
    fopt_.sharp.input_folds = &input_folds_;
  }

  /// Some interior edge of the input bends by at least `degrees`. The sharp
  /// side rule guards the edges of a CAD part that bend by about the sharp
  /// angle; a part all of whose edges bend by less than half of it is smooth
  /// and finely sampled (a sphere of 200 000 vertices has 83% of its edges under
  /// half a degree), and the rule would only cost time there.
  bool has_edge_bent_by(const Edge_cos_map& bends, double degrees) const {
    const double c = std::cos(degrees * 3.14159265358979323846 / 180.0);
    for (edge_descriptor e : edges(tmesh_))
      if (get(bends, e) <= c) return true;
    return false;
  }
  /// Within this of the sharp angle an edge of a CAD part may only move away from it (Sharp_side).
  static constexpr double sharp_margin_degrees = 1.0;

  /// The cosine of the sharp angle, less sharp_tolerance_degrees: an edge
  /// (or a feature line's turn) at the angle itself is sharp whatever the
  /// rounding, as the 60-degree side edges of a hexagonal prism, which were
  /// sharp or not with the rotation of the part (12 to 20 corners found).
  double cos_sharp() const {
    // 0 (every bend) and 180 (none) as they are
    const double a = st_.sharp_angle >= 180 ? 180.0 : std::max(0.0, st_.sharp_angle - sharp_tolerance_degrees);
    return std::cos(a * 3.14159265358979323846 / 180.0);
  }
  /// Far above the rounding of a bend (some 1e-14 degrees), far below any
  /// angle a design gives.
  static constexpr double sharp_tolerance_degrees = 1e-3;

  /// An edge whose faces' normals differ by less than this is flat (degrees).
  static constexpr double flat_degrees = 5.0;

  /// A loose chain of sharp edges shorter than this is noise (prune_loose_features):
  /// on CGAL's scans (cow, hand, femur, camel, elephant) 4 leaves 0 to 3 feature
  /// edges of 31 to 147, where 2 left about half; on its CAD parts (fandisk, anchor,
  /// joint, couplingdown, cube-meshed) it keeps every sharp edge, on rotor and part 98%.
  static constexpr int min_feature_edges = 4;

  /// The area vectors of the edge's two faces: false on the border or when one is zero.
  bool face_normals(edge_descriptor e, Vec3& n1, Vec3& n2) const {
    const halfedge_descriptor h = halfedge(e, tmesh_), o = opposite(h, tmesh_);
    if (is_border(h, tmesh_) || is_border(o, tmesh_)) return false;
    auto normal = [this](halfedge_descriptor g) {
      return area_vector(m_.pos[index(target(g, tmesh_))], m_.pos[index(target(next(g, tmesh_), tmesh_))],
                         m_.pos[index(source(g, tmesh_))]);
    };
    n1 = normal(h);
    n2 = normal(o);
    return norm(n1) * norm(n2) > 0;
  }

  /// By edge: the cosine of the angle between its faces' normals, or 2 on the
  /// border or next to a face of zero area (no bend to measure): one pass for
  /// every test of the set-up that reads bends.
  /// On threads_ threads for a mesh with array properties (each edge writes its own entry).
  Edge_cos_map edge_bends() const {
    Edge_cos_map c = get(CGAL::dynamic_edge_property_t<double>(), tmesh_);
    auto bend = [&](edge_descriptor e) {
      Vec3 n1, n2;
      put(c, e, face_normals(e, n1, n2) ? dot(n1, n2) / (norm(n1) * norm(n2)) : 2.0);
    };
    if (has_array_properties<TriangleMesh>::value && threads_ > 1) {
      const std::vector<edge_descriptor> all(edges(tmesh_).begin(), edges(tmesh_).end());
      for_blocks(threads_, all.size(), std::size_t(1) << 14, [&](std::size_t lo, std::size_t hi) {
        for (std::size_t k = lo; k < hi; ++k) bend(all[k]);
      });
    } else {
      for (edge_descriptor e : edges(tmesh_)) bend(e);
    }
    return c;
  }

  /// A flip may put its new edge, and a move a triangle's centroid, this far
  /// from the input, in bounding-box diagonals (or no farther than it was): on
  /// a CAD part 0.1%, on any other mesh 0.2%. Over the 86 meshes of libcgal-demo
  /// with 100 to 60 000 vertices, 0.2% on scans raised the sum of their smallest
  /// angles by 119 degrees (bones 6.1 -> 15.6, camel 30.8 -> 36.8, head 10.4 ->
  /// 27.8) with h at most 1.37% (cow); on CAD parts it took anchor's h from 0.27
  /// to 0.53%, and 0.15% gained about a quarter as much on scans.
  static constexpr double cad_surface_tolerance = 1e-3;
  static constexpr double scan_surface_tolerance = 2e-3;
  double surface_tolerance() const { return cad_part_ ? cad_surface_tolerance : scan_surface_tolerance; }

  /// The diagonal of the bounding box of the vertices on a face of the mesh,
  /// which scales the shape guards: an isolated vertex (kept, never moved)
  /// 100 box widths off took anchor's h from 0.29% to 2.0%.
  double surface_diagonal() const {
    Box3 box;
    for (std::size_t i = 0; i < verts_.size(); ++i)
      if (on_face(i)) box.add(m_.pos[i]);
    return box.diagonal();
  }
  bool on_face(std::size_t i) const { return halfedge(verts_[i], tmesh_) != GT::null_halfedge(); }

  /// The input surface for the projections, and each mover's place on it.
  void keep_input_surface() {
    input_diagonal_ = surface_diagonal();
    // the model keeps the input positions, start_'s: m_.pos has not moved yet
    model_.emplace(std::move(start_), m_.tri, region_->feature_segments(), !input_number_.empty());
    home_.assign(verts_.size(), no_index);
    for (Index i : region_->movers())
      home_[i] = region_->role(i) == Vertex_category::crease ? model_->segment_at(i) : model_->face_at(i);
    mark_curved();
  }

  /// How far from the input a star's triangles may go around each mover
  /// (surface_tolerance() diagonals), and the movers near which the input
  /// bends enough for that to matter: the turn of a triangle's normal from its
  /// vertices' normals times its longest side bounds four times the sagitta of
  /// a chord, over the vertex's star and its neighbours' stars. The vertex
  /// normals are summed in triangle order; the rest runs on threads_ threads
  /// (a largest bend is the same in any order).
  void mark_curved() {
    const std::size_t nv = verts_.size(), nt = m_.tri.size();
    Big_vector<Vec3> vertex_normal(nv);
    for (const auto& t : m_.tri) {
      const Vec3 a = area_vector(m_.pos[t[0]], m_.pos[t[1]], m_.pos[t[2]]);
      for (Index v : t) vertex_normal[v] += a;
    }
    for_blocks(threads_, nv, std::size_t(1) << 15, [&](std::size_t lo, std::size_t hi) {
      for (std::size_t v = lo; v < hi; ++v) {
        Vec3& n = vertex_normal[v];
        n = norm(n) > 0 ? (1.0 / norm(n)) * n : Vec3();
      }
    });
    Big_vector<std::atomic<double>> bend(nv);
    for_blocks(threads_, nv, std::size_t(1) << 15, [&](std::size_t lo, std::size_t hi) {
      for (std::size_t v = lo; v < hi; ++v) bend[v].store(0.0, std::memory_order_relaxed);
    });
    auto raise = [](std::atomic<double>& b, double x) {
      double now = b.load(std::memory_order_relaxed);
      while (x > now && !b.compare_exchange_weak(now, x, std::memory_order_relaxed)) {
      }
    };
    for_blocks(threads_, nt, std::size_t(1) << 14, [&](std::size_t lo, std::size_t hi) {
      for (std::size_t k = lo; k < hi; ++k) {
        const auto& t = m_.tri[k];
        const Vec3 &p0 = m_.pos[t[0]], &p1 = m_.pos[t[1]], &p2 = m_.pos[t[2]];
        const Vec3 a = area_vector(p0, p1, p2);
        const double la = norm(a);
        // measure_triangle's longest side, without its angles
        const double longest = std::sqrt(std::max({norm2(p1 - p0), norm2(p2 - p1), norm2(p0 - p2)}));
        for (Index v : t) raise(bend[v], (la > 0 ? norm((1.0 / la) * a - vertex_normal[v]) : 2.0) * longest);
      }
    });
    curved_.assign(nv, 0);
    tolerance_.assign(nv, 0.0);
    const std::vector<Index>& movers = region_->movers();
    const double tolerance = surface_tolerance() * input_diagonal_;
    for_blocks(threads_, movers.size(), std::size_t(1) << 14, [&](std::size_t lo, std::size_t hi) {
      for (std::size_t k = lo; k < hi; ++k) {
        const Index i = movers[k];
        tolerance_[i] = tolerance;
        auto over = [&](Index v) { return bend[v].load(std::memory_order_relaxed) > 4 * tolerance; };
        bool c = over(i);
        for (Index e = m_.ring_begin[i]; e < m_.ring_begin[i + 1] && !c; ++e) c = over(m_.ring[e]);
        curved_[i] = c ? 1 : 0;
      }
    });
  }

  const double* density() const { return density_.empty() ? nullptr : density_.data(); }

  /// The figures of the current triangles (on threads_ threads when more
  /// than one); with `changeable`, the smallest angle of the triangles a run
  /// can change too (those with a vertex that may move: what "better"
  /// compares, since a triangle of three corners would otherwise hold the
  /// whole run back to the input), in the same pass.
  Mesh_figures figures(Figure_set set = Figure_set::iteration, bool changeable = false) const {
    const std::uint8_t* movable = changeable ? movable_.data() : nullptr;
#ifdef CGAL_LINKED_WITH_TBB
    if (threads_ > 1) return parallel_figures(m_, density(), threads_, set, movable);
#endif
    return compute_figures(m_, density(), set, movable);
  }

  /// Between two sweeps: the scale figures the next one reads, anew
  /// (context()); the others stay those of the iteration's start until
  /// iterate() measures them after the flips.
  void update_scale_figures() {
    const Mesh_figures f = figures(Figure_set::scale);
    fig_.twice_area_max = f.twice_area_max;
    fig_.mean_edge = f.mean_edge;
    fig_.mean_diameter = f.mean_diameter;
  }

  /// Whether a sweep reads the scale figures: the structure tensor's weights
  /// (seed 2.1), or the global step cap. With feature edges and the local
  /// cap (the defaults) it reads neither, and the pass over every triangle
  /// between two sweeps is saved.
  bool sweep_reads_scale_figures() const { return categorizes_by_tensor() || !st_.local_step_cap; }
  /// Whether the sweeps categorize by the structure tensor (not by feature edges).
  bool categorizes_by_tensor() const { return st_.feature_detection != Feature_detection::sharp_edges; }

  /// One outer iteration (seed section 2): densities, sweeps, flips, figures.
  void iterate(const Phase& phase, const Iteration_visitor& visitor) {
    Iteration_figures itf;
    itf.iteration = report_.iterations + 1;
    if (compute_density_ && phase.weighting == Weighting::density) update_density();
    const double max_disp = sweep(phase, itf);
    if (st_.use_Delaunay_flips && !st_.preserve_volume) itf.flips = flip();
    fig_ = figures(Figure_set::iteration, records_changeable_angle());
    if (st_.check_validity) check_validity(itf.iteration);
    record(itf, max_disp);
    if (visitor && !visitor(itf)) stop_ = true;
  }

  /// seed 2.4, step 1 of the loop: the densities of the current positions.
  void update_density() {
    {
      const Stopwatch watch(report_.seconds_density);
      // in the unit frame, bounds and all, then scaled to a largest density
      // near 1: in user units the densities of a mesh at 1e-160 or 1e200
      // overflow or underflow (the same run to the bit at other scales:
      // every conversion is by a power of two)
      const bool curvature = st_.method == Method::curvature_density;
      const double diagonal = surface_diagonal();
      const std::pair<double, double> bounds =
          st_.density_bounds ? bounds_in_frame(*st_.density_bounds, frame_, curvature ? 1 : 2)
          : curvature        ? default_curvature_bounds(diagonal)
                             : default_feature_size_bounds(diagonal);
      std::vector<std::uint8_t> on(verts_.size());
      for (std::size_t i = 0; i < on.size(); ++i) on[i] = on_face(i);
      density_ = curvature ? curvature_densities(m_.pos, m_.tri, bounds, frame_, false)
                           : feature_size_densities(m_.pos, on, bounds, frame_, registered_feature_size(), false);
      normalise_densities(density_);
    }
    fig_ = figures();  // sigma and the sweep's figures with the new weights
  }

  /// What every vertex's move reads in a sweep of the phase.
  Sweep_context context(const Phase& phase) const {
    Sweep_context ctx;
    ctx.rule = phase.rule;
    ctx.weighting = phase.weighting;
    ctx.cat.epsilon = st_.feature_epsilon;
    ctx.cat.eta = st_.feature_eta;
    ctx.cat.detection = st_.feature_detection;
    ctx.tensor = categorizes_by_tensor();
    ctx.crease_ends = region_->crease_ends().data();
    ctx.model = model_ ? &*model_ : nullptr;
    ctx.home = home_.data();
    ctx.surface_tolerance = tolerance_.data();
    ctx.curved = curved_.data();
    ctx.cat.inv_area_max = fig_.twice_area_max > 0 ? 1.0 / fig_.twice_area_max : 0.0;
    ctx.cat.inv_mean_edge = fig_.mean_edge > 0 ? 1.0 / fig_.mean_edge : 0.0;
    ctx.max_step = st_.max_step;
    ctx.cos_bend = fopt_.cos_bend_bound;
    ctx.sharp = fopt_.sharp;
    ctx.input_facing = fopt_.input_facing;
    ctx.step_cap_global = st_.max_step * (st_.local_step_cap ? input_mean_diameter_ : fig_.mean_diameter);
    ctx.coordinate_bound = frame_.coordinate_bound();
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
      if (k > 0 && sweep_reads_scale_figures()) update_scale_figures();
      const Sweep_context ctx = context(phase);
      const Sweep_totals tot = phase.rule == Step_rule::lift ? lift_once(ctx) : sweep_once(ctx);
      itf.corners = std::size_t(std::count(category_.begin(), category_.end(), Vertex_category::corner));
      itf.creases = std::size_t(std::count(category_.begin(), category_.end(), Vertex_category::crease));
      itf.rejected_moves += tot.rejected;
      max_disp = std::max(max_disp, tot.max_displacement);
      // from the second sweep on, one that moved no vertex by more than the
      // convergence tolerance ends the iteration's sweeps: `--sweeps 1e9` on a
      // 162-vertex sphere ran on for days after the mesh had settled (its moves
      // never reach exactly zero). The first two always run, so that the
      // default of two sweeps gives the run it gave before (ending after a
      // first sweep under the tolerance moved 22 of the 143 results of the
      // defaults on libcgal-demo's meshes, cylinder.off's smallest angle 40.6 -> 37.9)
      if (k >= 1 && tot.max_displacement <= st_.convergence_tolerance * fig_.mean_diameter) break;
    }
    return max_disp;
  }

  /// One sweep in storage order, or multicolour on several threads.
  Sweep_totals sweep_once(const Sweep_context& ctx) {
    auto relocate = [&](Index i, Star_entry* buf) {
      const Move_result r = relocate_vertex(m_, i, ctx, buf);
      if (ctx.model && r.displacement > 0) home_[i] = r.home;  // each vertex writes only its own
      return r;
    };
    const std::vector<Index>& movers = region_->movers();
    if (threads_ == 1) return sweep_range(m_, movers.data(), movers.data() + movers.size(), relocate, category_, scratch_);
#ifdef CGAL_LINKED_WITH_TBB
    if (colouring_stale_) colouring_ = colour_movers(m_, movers, threads_);
    colouring_stale_ = false;
    return sweep_multicolour(m_, colouring_, relocate, category_, threads_);
#else
    return {};  // check_settings refuses threads other than 1 without TBB
#endif
  }

  /// The worst-triangle stage lifts the vertices of the triangles whose
  /// smallest angle is within this many degrees of the smallest one a run can change.
  static constexpr double lift_band_degrees = 5.0;

  /// One sweep of the worst-triangle stage: the movers of the triangles within
  /// lift_band_degrees of the worst, worst first, in the order of their worst
  /// triangle (ties by index: deterministic); on more than one thread the
  /// same moves (sweep_levels).
  Sweep_totals lift_once(const Sweep_context& ctx) {
    std::vector<double> sine(m_.tri.size());
    double worst = 1;
    for (std::size_t t = 0; t < m_.tri.size(); ++t) {
      const auto& v = m_.tri[t];
      sine[t] = sin_smallest_angle(m_.pos[v[0]], m_.pos[v[1]], m_.pos[v[2]]);
      if (region_->movable(v[0]) || region_->movable(v[1]) || region_->movable(v[2])) worst = std::min(worst, sine[t]);
    }
    const double limit = std::sin(std::min(std::asin(std::min(worst, 1.0)) + lift_band_degrees * 3.14159265358979323846 / 180.0,
                                           3.14159265358979323846 / 3));
    // counted first, so that the list of the band (up to three entries a
    // triangle) takes its size once, not twice that while it grows
    auto for_each_in_band = [&](const auto& f) {
      for (std::size_t t = 0; t < m_.tri.size(); ++t)
        if (sine[t] < limit)
          for (Index v : m_.tri[t])
            if (region_->movable(v)) f(t, v);
    };
    std::size_t in_band = 0;
    for_each_in_band([&](std::size_t, Index) { ++in_band; });
    std::vector<std::pair<double, Index>> order;
    order.reserve(in_band);
    for_each_in_band([&](std::size_t t, Index v) { order.emplace_back(sine[t], v); });
    std::sort(order.begin(), order.end());
    std::vector<Index> movers;
    std::vector<std::uint8_t> taken(verts_.size(), 0);
    for (const auto& [s, v] : order)
      if (!taken[v]) {
        taken[v] = 1;
        movers.push_back(v);
      }
    auto lift = [&](Index i, Star_entry* buf) {
      const Move_result r = lift_vertex(m_, i, ctx, buf);
      if (ctx.model && r.displacement > 0) home_[i] = r.home;
      return r;
    };
#ifdef CGAL_LINKED_WITH_TBB
    // in levels of movers that read nothing another of the level writes: the
    // order's moves to the bit, on the threads
    if (threads_ > 1) return sweep_levels(m_, level_movers(m_, movers), lift, category_, threads_);
#endif
    return sweep_range(m_, movers.data(), movers.data() + movers.size(), lift, category_, scratch_);
  }

  /// Lawson's flips (seed 2.5) inside the region, on the corner table (made
  /// from the mesh after anything else changed it), each flip made on the mesh
  /// too; then the rings anew from the table.
  std::size_t flip() {
    const Stopwatch watch(report_.seconds_flips);
    if (corners_stale_) {
      build_corner_table(
          tmesh_, [this](vertex_descriptor v) { return index(v); }, verts_.size(),
          [this](face_descriptor f) { return region_->selected(f); },
          [this](edge_descriptor e) { return region_->flippable(e); }, !input_number_.empty(), m_.tri, corners_,
          threads_);
      corners_stale_ = false;
      rings_from_table_ = false;
    }
    auto movable = [this](Index i) { return category_[i] == Vertex_category::smooth; };
    // the new edge's midpoint stays within surface_tolerance() of the input:
    // within it of c's input position, a corner of the input triangle at c
    // (on the 1M sphere, whose half edges are a third of the tolerance,
    // nearly always), or of that triangle, since the projection ends no
    // farther than the triangle it starts from, or of the projection
    auto near_input = [this](Index c, Index d) {
      if (!model_) return true;
      const Vec3 mid = 0.5 * (m_.pos[c] + m_.pos[d]);
      const double tol = surface_tolerance() * input_diagonal_;
      if (norm(mid - model_->positions()[c]) <= tol) return true;
      Index face = model_->face_at(c);
      if (face == no_index) return true;
      return model_->distance_bound(mid, face) <= tol || norm(model_->project_to_surface(mid, face) - mid) <= tol;
    };
    // the flips reach the mesh in the order made (Mesh_flips)
    Mesh_flips<TriangleMesh> on_mesh(tmesh_, verts_, st_.protect_smallest_angle ? &best_.flips_since : nullptr);
    auto on_flip = [&](Index a, Index b, Index number) { on_mesh.add(a, b, number); };
    auto edge_exists = [&](Index c, Index d) {
      const int known = corners_.joined(c, d);
      return known >= 0 ? known == 1 : on_mesh.has_edge(c, d);
    };
    touched_.assign(verts_.size(), 0);
    const std::size_t flips =
        lawson_flips(corners_, m_.pos, fopt_, movable, near_input, edge_exists, on_flip, threads_, &touched_,
                     m_.with_outer);
    // the rings of the vertices the flips touched anew, when the others are
    // the table's already (else all, each starting where the table's does),
    // read from the table while the flips left reach the mesh
    auto rings = [&] {
      if (flips > 0)
        rings_from_corners(corners_, [this](std::size_t i) { return region_->movable(i); }, m_, threads_,
                           rings_from_table_ ? &touched_ : nullptr);
    };
    both(threads_, [&] { on_mesh.flush(); }, rings);
    if (flips > 0) {
      rings_from_table_ = true;
      if (!colouring_stale_ && !colouring_holds(m_, colouring_, touched_, threads_)) colouring_stale_ = true;
    }
    return flips;
  }

  /// check_validity: the halfedge structure and the positions after an iteration.
  void check_validity(int iteration) const {
    // CGAL's tests also reject isolated vertices, which are valid here
    if (!(region_->has_isolated_vertex() ? valid_structure(tmesh_) : CGAL::is_valid_polygon_mesh(tmesh_)))
      throw std::logic_error("Renka::smooth_mesh: invalid halfedge structure after iteration " +
                             std::to_string(iteration));
    // a vertex on no face is never moved, and far off a tiny surface it
    // lies beyond the doubles in the unit frame
    for (std::size_t i = 0; i < m_.pos.size(); ++i)
      if (on_face(i) && !is_finite(m_.pos[i]))
        throw std::logic_error("Renka::smooth_mesh: non-finite position after iteration " + std::to_string(iteration));
  }

  /// Whether record() reads the smallest angle of the triangles a run can
  /// change, which iterate() measures with the figures.
  bool records_changeable_angle() const { return st_.protect_smallest_angle || st_.stall_iterations > 0; }

  /// The iteration's figures into the report and the history (fig_, measured
  /// after the iteration's flips); remembers the best iterate.
  void record(Iteration_figures& itf, double max_disp) {
    itf.alpha_min = fig_.min_angle_deg;
    itf.gamma_max = fig_.max_angle_deg;
    itf.sigma = fig_.sigma;
    itf.max_displacement = fig_.mean_diameter > 0 ? max_disp / fig_.mean_diameter : 0.0;
    report_.iterations += 1;
    report_.flips += itf.flips;
    path_flips_ += itf.flips;
    report_.corners = itf.corners;
    report_.creases = itf.creases;
    report_.rejected_moves += itf.rejected_moves;
    report_.history.push_back(itf);
    const std::size_t under_30 = fig_.changeable_under_30;
    const double max_cos = records_changeable_angle() ? fig_.changeable_max_cos : 1.0;
    changeable_angle_deg_ = degrees_of_cos(max_cos);
    if (st_.protect_smallest_angle && prefer_iterate(changeable_angle_deg_, under_30)) {
      best_.angle = changeable_angle_deg_;
      best_.under_30 = under_30;
      best_.pos = m_.pos;
      best_.category = category_;
      best_.corners = itf.corners;
      best_.creases = itf.creases;
      best_.flips_since.clear();
      best_.path_flips = path_flips_;
      report_.returned_iteration = report_.iterations;
    }
    report_.converged = itf.flips == 0 && itf.max_displacement <= st_.convergence_tolerance;
  }

  /// Within this fraction of the largest smallest angle of any iterate, the
  /// smallest angles of two iterates count as equal (prefer_iterate).
  static constexpr double angle_slack = 0.02;

  /// Whether the iterate just recorded replaces the best one (replaces_best).
  bool prefer_iterate(double angle, std::size_t under_30) {
    best_.largest_angle = std::max(best_.largest_angle, angle);
    return replaces_best({angle, under_30}, {best_.angle, best_.under_30}, best_.input_angle, best_.largest_angle,
                         angle_slack);
  }

  static double degrees_of_cos(double c) {
    return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
  }

  /// Back to the best iterate: later flips undone, positions and categories
  /// restored (the input's categories are not known: categorize() gives them).
  void restore_best() {
    const Stopwatch watch(report_.seconds_flips);
    for (auto it = best_.flips_since.rbegin(); it != best_.flips_since.rend(); ++it)
      CGAL::Euler::flip_edge(*it, tmesh_);
    if (!best_.flips_since.empty()) corners_stale_ = true;
    best_.flips_since.clear();
    path_flips_ = best_.path_flips;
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
      fig_ = figures();
    }
    colouring_stale_ = true;
  }

  TriangleMesh& tmesh_;
  VertexPointMap vpm_;
  const Settings st_;
  Vertex_index_map vindex_;
  Corner_table corners_;       // the flips' view of m_.tri
  bool corners_stale_ = true;  // the mesh changed since corners_ was made
  bool rings_from_table_ = false;      // m_'s rings are those rings_from_corners makes from corners_
  std::vector<std::uint8_t> touched_;  // flip(): the vertices whose rings the flips changed
  Flip_options fopt_;
  int threads_ = 1;
  std::vector<vertex_descriptor> verts_;  // by index
  std::vector<Index> input_number_;       // by index: its place in vertices(tmesh), when renumbered
  Mesh_arrays m_;
  std::optional<Region<TriangleMesh>> region_;
  std::vector<std::uint8_t> movable_;  // by index: region_->movable(), for the figures
  std::optional<Surface_model> model_;  // the input surface, when projecting
  std::vector<Index> home_;              // by vertex: its triangle or segment of model_
  double input_diagonal_ = 0;
  Unit_frame frame_;        // the run computes in it (m_.pos)
  Big_vector<Vec3> start_;  // the input positions in the frame (in the model, once there is one)
  bool cad_part_ = false;                 // looks_like_cad_part()
  std::vector<std::uint8_t> curved_;     // by vertex: mark_curved()
  std::vector<double> tolerance_;        // by vertex: mark_curved()
  std::vector<std::pair<std::uint64_t, double>> input_folds_;  // bound_folds()
  std::vector<Facing> input_facing_;                             // face_input()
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
  std::size_t path_flips_ = 0;  // flips that led to the current iterate
  double changeable_angle_deg_ = 0;  // record(): smallest angle of the triangles that can change
  bool stop_ = false;
};

}  // namespace internal
}  // namespace Renka

#endif
