// The worst-triangle stage (beyond the seed, whose future work names a
// combined angle objective): a vertex of a bad triangle moves, within its
// tangent plane or along its crease and projected onto the input as the
// sweeps' moves are, to the place that maximises the smallest angle of its
// star. The problem is max-min, not smooth; a compass search solves it: try
// a step in each of a few directions, take the best that raises the star's
// smallest angle, halve the step when none does. A move is taken only when
// it raises the star's smallest angle, and every triangle whose angles it
// changes is in the star, so the mesh's smallest angle never goes down.
#ifndef RENKA_INTERNAL_LIFT_H
#define RENKA_INTERNAL_LIFT_H

#include <Renka/internal/measures.h>
#include <Renka/internal/relocation.h>
#include <Renka/internal/vec3.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace Renka {
namespace internal {

/// A lifted triangle's normal turns by at most this many degrees in one move
/// (the dihedral angles with the triangles outside the star change by no more).
constexpr double lift_max_turn_degrees = 30.0;

/// The star with its centre at v neither folds nor flattens
/// (keeps_orientation) and bends no more than it did at p0, or than
/// `cos_bend` (cosine of the angle between consecutive triangles' normals),
/// and no triangle's normal turns by more than `cos_turn`. Sliding a vertex
/// along a feature line of a CAD part rotates the long triangles that span a
/// cylinder; without this they fold against their neighbours. One pass, each
/// triangle's new normal made once; the outer sides must have been gathered
/// (gather_outer_sides).
inline bool keeps_orientation_and_bends(const Star& s, const Vec3& v, double cos_turn, double cos_bend,
                                        const Facing* facing = nullptr, Index i = 0) {
  Vec3 first_new, prev_new, prev_old;
  for (int k = 0; k < s.ring.n; ++k) {
    const Star_entry& e = s.tri[k];
    const Vec3 a = cross(e.outer_a - v, e.outer_b - v);
    e.moved = a;  // for keeps_sides
    if (!keeps_orientation_of(s, k, a, facing, i)) return false;
    const double la = norm(a);
    if (!(la > 0)) return false;
    const Vec3 n = (1.0 / la) * a;
    if (e.twice_area > 0 && dot(n, e.unit_normal) < cos_turn) return false;
    if (k > 0 && dot(n, prev_new) < std::min(cos_bend, dot(e.unit_normal, prev_old))) return false;
    if (k == 0) first_new = n;
    prev_new = n;
    prev_old = e.unit_normal;
  }
  // the bend between the last triangle and the first
  return !(dot(first_new, prev_new) < std::min(cos_bend, dot(s.tri[0].unit_normal, prev_old)));
}

/// The star with its centre at v neither folds nor bends
/// (keeps_orientation_and_bends), keeps its sides of the sharp angle, and
/// stays on the input.
inline bool star_allowed(const Star& s, Index i, const Vec3& v, Index home, const Sweep_context& ctx) {
  static const double cos_turn = std::cos(lift_max_turn_degrees * 3.14159265358979323846 / 180.0);
  if (!keeps_orientation_and_bends(s, v, cos_turn, on_feature_line(ctx, i) ? ctx.cos_bend : -1.0, ctx.input_facing, i) ||
      (ctx.model && !keeps_sides(s, i, ctx.sharp)))
    return false;
  return !(ctx.model && ctx.curved[i] && !stays_on_input(s, i, surface_face(ctx, i, home), v, ctx));
}

/// Moves vertex i of the flat arrays to a maximiser of its star's smallest
/// angle (compass search, at most `max_rounds` rounds of 8 trial steps in the
/// tangent plane, or 2 along a crease); corners and stars without a normal stay.
template <typename Arrays>
Move_result lift_vertex(const Arrays& m, Index i, const Sweep_context& ctx, Star_entry* scratch) {
  constexpr int max_rounds = 40;
  Move_result out;
  out.position = m.pos[i];
  out.home = ctx.home ? ctx.home[i] : 0;
  Star s;
  Star_category sc;
  if (!movable_star(m, i, ctx, scratch, s, sc, out)) return out;
  if (sc.category == Vertex_category::corner) return out;
  gather_outer_sides(s, scratch);
  Vec3 dirs[8];
  int ndirs = 0;
  if (sc.category == Vertex_category::crease) {
    Vec3 dir;  // with preserve_volume, in the tangent plane (the volume kept)
    if (!crease_line(s, sc, ctx, dir)) return out;
    dirs[ndirs++] = dir;
    dirs[ndirs++] = -dir;
  } else {
    Vec3 e1, e2;
    if (!tangent_basis(s.p0, s.ring, s.normal, e1, e2)) return out;
    const double r = std::sqrt(0.5);
    for (const auto& [c1, c2] : {std::pair{1.0, 0.0}, {r, r}, {0.0, 1.0}, {-r, r}, {-1.0, 0.0}, {-r, -r}, {0.0, -1.0}, {r, -r}})
      dirs[ndirs++] = c1 * e1 + c2 * e2;
  }
  double shortest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < s.ring.n; ++k) shortest = std::min(shortest, norm(s.ring(k) - s.p0));
  double step = 0.25 * shortest;
  const double smallest_step = 1e-4 * step;
  Vec3 best = s.p0;
  bool moved = false;
  Index best_home = out.home;
  // a folded star may still unfold: it starts from 0
  int first[8] = {0, 0, 0, 0, 0, 0, 0, 0};  // by direction: the triangle that stopped its last trial
  double best_q = star_allowed(s, i, s.p0, best_home, ctx) ? star_min_sine(s, s.p0, -1.0, first[0]) : 0.0;
  // where the input bends enough to matter (Sweep_context::curved), every
  // trial is projected onto the input before it is measured; elsewhere the
  // projection changes a trial's angles little, and a trial is projected,
  // and measured again, only when it beats the best so far on the plane:
  // most rounds then project one trial or none (projecting every trial was
  // half of the stage's time on the random 100K sphere)
  const bool project_first = ctx.model && ctx.curved[i];
  auto onto_input = [&](const Vec3& v, Index& home) {  // with ctx.model only
    return on_feature_line(ctx, i) ? ctx.model->project_to_feature(v, home) : ctx.model->project_to_surface(v, home);
  };
  Vec3 at[8];  // the round's trial positions (a Vec3 starts at zero: made once, not every round)
  for (int round = 0; round < max_rounds && step > smallest_step; ++round) {
    Index home_at[8];
    double q_at[8];
    int order[8], nbetter = 0;
    for (int d = 0; d < ndirs; ++d) {
      home_at[d] = best_home;
      at[d] = best + step * dirs[d];
      if (project_first) at[d] = onto_input(at[d], home_at[d]);
      // the smallest angle first: most trials do not beat the best, and
      // the checks of star_allowed cost several times more
      q_at[d] = star_min_sine(s, at[d], best_q, first[d]);
      if (q_at[d] > best_q) order[nbetter++] = d;
    }
    // the candidates best first (ties: the first direction), the first that
    // holds taken: the best one allowed
    for (int k = 1; k < nbetter; ++k)  // insertion: at most 8, already in direction order
      for (int j = k; j > 0 && q_at[order[j]] > q_at[order[j - 1]]; --j) std::swap(order[j], order[j - 1]);
    bool better = false;
    for (int k = 0; k < nbetter && !better; ++k) {
      const int d = order[k];
      if (!project_first && ctx.model) {
        at[d] = onto_input(at[d], home_at[d]);
        q_at[d] = star_min_sine(s, at[d], best_q, first[d]);
      }
      if (q_at[d] > best_q * (1 + 1e-12) && star_allowed(s, i, at[d], home_at[d], ctx)) {
        best_q = q_at[d];
        best = at[d];
        best_home = home_at[d];
        moved = better = true;
      }
    }
    if (!better) step *= 0.5;
  }
  if (!moved) return out;
  out.position = best;
  out.home = best_home;
  out.displacement = norm(best - s.p0);
  return out;
}

}  // namespace internal
}  // namespace Renka

#endif
