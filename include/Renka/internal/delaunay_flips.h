// Lawson's edge-flip queue restoring the Delaunay angle criterion (seed 2.5).
#ifndef RENKA_INTERNAL_DELAUNAY_FLIPS_H
#define RENKA_INTERNAL_DELAUNAY_FLIPS_H

#include <Renka/internal/measures.h>
#include <Renka/internal/mesh_arrays.h>
#include <Renka/internal/predicates.h>
#include <Renka/internal/threads.h>
#include <Renka/internal/vec3.h>
#include <Renka/types.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>
#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

namespace Renka {

namespace internal {

struct Flip_options {
  Flip_guard guard = Flip_guard::dihedral;
  double fold_bound = std::sin(14.0 * 3.14159265358979323846 / 180.0) / std::sqrt(2.0);  // 28 degrees
  double cos_bend_bound = std::cos(28.0 * 3.14159265358979323846 / 180.0);  // the new pair's normals
  Sharp_side sharp;  // the quad's four sides keep their side of the sharp angle (inactive: no rule)
  const Facing* input_facing = nullptr;  // by vertex: the input's unit normal (no new pair turned against it)
};

/// Fold of the quad a c b d: distance between the lines ab and cd over the
/// mean of the four sides. A planar quad gives 0; a square folded along its
/// diagonal by the angle phi between its normals gives sin(phi / 2) / sqrt(2).
inline double fold_height(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 x = cross(b - a, d - c);
  const double lx = norm(x);
  const double side = 0.25 * (norm(c - a) + norm(b - c) + norm(d - b) + norm(a - d));
  if (!(lx > 0) || !(side > 0)) return std::numeric_limits<double>::infinity();
  return std::abs(dot(x, c - a)) / lx / side;
}

/// The fold_height() of a square folded along its diagonal by `degrees`.
inline double fold_bound_from_degrees(double degrees) {
  return std::sin(0.5 * std::min(degrees, 180.0) * 3.14159265358979323846 / 180.0) / std::sqrt(2.0);
}

/// The triangles of the part smoothed as a corner table: corner 3t + k is
/// vertex k of triangle t of `*tri` (counter-clockwise, the flat arrays'
/// triangles); `opp` gives the corner across the edge opposite it inside the
/// part, or, flagged with `outside`, the vertex across it in a face not
/// smoothed, or no_index on the border; `fixed` whether the edge may not flip.
/// Lawson's flips run on it, in the order of the flat arrays, and CGAL's
/// halfedges are touched only for the flips made.
struct Corner_table {
  static constexpr Index outside = Index(1) << 31;
  std::vector<std::array<Index, 3>>* tri = nullptr;
  Threaded_vector<Index> opp;
  Threaded_vector<std::uint8_t> fixed;
  Threaded_vector<Index> corner_of;  // by vertex: a corner at it, or no_index
  /// By corner inside the part: the number of the mesh's halfedge along the
  /// edge opposite it, in its triangle (from vertex(next(c)) to
  /// vertex(prev(c))), kept through the flips as CGAL::Euler::flip_edge
  /// moves the halfedges; empty when the mesh does not number them
  /// (has_numbered_halfedges), and then the flips look them up.
  Threaded_vector<Index> side;
  Index vertex(Index c) const { return (*tri)[c / 3][c % 3]; }
  static Index next(Index c) { return c % 3 == 2 ? c - 2 : c + 1; }
  static Index prev(Index c) { return c % 3 == 0 ? c + 2 : c - 1; }
  /// An entry of `opp` that is a corner (not the border, not a face outside).
  static bool is_corner(Index o) { return o < outside; }
  /// The vertex across the edge opposite corner c, in any face; no_index on the border.
  Index across(Index c) const {
    const Index o = opp[c];
    return o == no_index ? no_index : is_corner(o) ? vertex(o) : o & ~outside;
  }
  /// Whether vertex u has w for a neighbour, read from the table when the
  /// triangles around u close in it (1: yes, 0: no); -1 when they do not
  /// (u on the border of the part), and only the mesh knows.
  int joined(Index u, Index w) const {
    const Index c0 = corner_of[u];
    if (c0 == no_index) return -1;
    Index c = c0;
    for (std::size_t turns = 0; turns < opp.size(); ++turns) {
      if (vertex(next(c)) == w || vertex(prev(c)) == w) return 1;
      const Index o = opp[next(c)];  // the next triangle around u, across (u, vertex(prev(c)))
      if (!is_corner(o)) return -1;
      c = next(o);
      if (c == c0) return 0;
    }
    return -1;
  }
  /// Flips the edge AB opposite corner c (a corner d = opp[c] across it, of
  /// vertex D; C at c): the triangles become (C, A, D) at c's place and
  /// (D, B, C) at d's. Each side keeps what lay across it, its `fixed` and
  /// its halfedge number; the halfedge that ran from A to B runs from C to D,
  /// its opposite from D to C (as CGAL::Euler::flip_edge moves them). Returns
  /// the two triangles' first corners, t and u: their outer sides are those
  /// opposite t, t + 2, u and u + 2.
  std::array<Index, 2> flip(Index c) {
    const Index d = opp[c];
    const Index C = vertex(c), A = vertex(next(c)), B = vertex(prev(c)), D = vertex(d);
    const bool sides = !side.empty();
    const Index t = c - c % 3, u = d - d % 3;
    struct Side { Index opp; std::uint8_t fixed; Index side; };
    auto take = [&](Index k) { return Side{opp[k], fixed[k], sides ? side[k] : no_index}; };
    const Side ad = take(next(d)), ca = take(prev(c)), bc = take(next(c)), db = take(prev(d));
    const Index cd_side = sides ? side[c] : no_index, dc_side = sides ? side[d] : no_index;
    (*tri)[t / 3] = {C, A, D};
    (*tri)[u / 3] = {D, B, C};
    auto put_side = [&](Index k, const Side& s) {
      opp[k] = s.opp;
      fixed[k] = s.fixed;
      if (sides) side[k] = s.side;
      if (is_corner(s.opp)) opp[s.opp] = k;
    };
    put_side(t, ad);
    put_side(t + 2, ca);
    put_side(u, bc);
    put_side(u + 2, db);
    put_side(t + 1, Side{u + 1, 0, dc_side});
    put_side(u + 1, Side{t + 1, 0, cd_side});
    corner_of[C] = t;
    corner_of[A] = t + 1;
    corner_of[D] = t + 2;
    corner_of[B] = u + 1;
    return {t, u};
  }
};

/// Builds `ct` and its triangles `tri` from the faces of `tmesh` that
/// `selected(f)` keeps, in face order or, with `by_vertex`, by their smallest
/// vertex index (the space order of a renumbered run); `vindex(v)` is a
/// vertex's index below `nv` (below 2^31), `flippable(e)` whether an edge
/// between two selected faces may flip. On `threads` threads for a mesh with
/// array properties (the table is the same).
template <typename TriangleMesh, typename VertexIndex, typename Selected, typename Flippable>
void build_corner_table(const TriangleMesh& tmesh, const VertexIndex& vindex, std::size_t nv, const Selected& selected,
                        const Flippable& flippable, bool by_vertex, std::vector<std::array<Index, 3>>& tri,
                        Corner_table& ct, int threads = 1) {
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  if (nv >= std::size_t(Corner_table::outside)) throw std::length_error("Renka: 2^31 vertices or more");
  // the faces kept, in face order, and the table's order of them
  std::vector<halfedge_descriptor> faces_in;
  faces_in.reserve(num_faces(tmesh));
  for (auto f : faces(tmesh))
    if (selected(f)) faces_in.push_back(halfedge(f, tmesh));
  const std::size_t nt = faces_in.size();
  if (3 * nt >= std::size_t(Corner_table::outside)) throw std::length_error("Renka: 2^31 / 3 triangles or more");
  const int writers = has_array_properties<TriangleMesh>::value ? threads : 1;
  Threaded_vector<Index> order;  // by_vertex: by the table's triangle, its place in faces_in
  if (by_vertex) {  // a counting sort by smallest vertex: stable, in linear time
    Threaded_vector<Index> key, start;
    key.resize(nt);  // each entry written once, on the threads
    for_blocks(writers, nt, std::size_t(1) << 14, [&](std::size_t lo, std::size_t hi) {
      for (std::size_t t = lo; t < hi; ++t) {
        const halfedge_descriptor h = faces_in[t];
        key[t] = std::min({Index(vindex(target(h, tmesh))), Index(vindex(target(next(h, tmesh), tmesh))),
                           Index(vindex(source(h, tmesh)))});
      }
    });
    assign_on_threads(start, nv + 1, Index(0), threads);
    assign_on_threads(order, nt, Index(0), threads);
    for (std::size_t t = 0; t < nt; ++t) ++start[key[t] + 1];
    for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
    for (std::size_t t = 0; t < nt; ++t) order[start[key[t]]++] = Index(t);
  }
  // the face of the table's triangle t
  auto face_halfedge = [&](std::size_t t) { return by_vertex ? faces_in[order[t]] : faces_in[t]; };
  ct.tri = &tri;
  tri.resize(nt);
  // the table's own arrays, first written on the threads (their page faults:
  // with the sort's above, the 1M Hilbert sphere's table took 0.26 -> 0.19 s on two threads)
  assign_on_threads(ct.opp, 3 * nt, no_index, threads);
  assign_on_threads(ct.fixed, 3 * nt, std::uint8_t(1), threads);
  assign_on_threads(ct.corner_of, nv, no_index, threads);
  constexpr bool numbered = has_numbered_halfedges<TriangleMesh>::value;
  if (numbered) assign_on_threads(ct.side, 3 * nt, no_index, threads);
  else ct.side.clear();
  // the corner of each halfedge in a face kept, no_index on the others (so
  // that it tells the faces kept too): by number in a flat array when the mesh
  // numbers its halfedges, which the triangles' loop below asks of memory
  // ahead, else in a property
  Threaded_vector<Index> corner_by_number;
  auto corner_map = [&] {
    if constexpr (numbered) return 0;
    else return get(CGAL::dynamic_halfedge_property_t<Index>(), tmesh);
  }();
  if constexpr (numbered) assign_on_threads(corner_by_number, std::size_t(tmesh.num_halfedges()), no_index, threads);
  else
    for (auto h : halfedges(tmesh)) put(corner_map, h, no_index);
  auto set_corner = [&](halfedge_descriptor h, Index c) {
    if constexpr (numbered) corner_by_number[Index(h)] = c;
    else put(corner_map, h, c);
  };
  auto corner = [&](halfedge_descriptor h) {
    if constexpr (numbered) return corner_by_number[Index(h)];
    else return Index(get(corner_map, h));
  };
  // the halfedge opposite corner k of the face of h: prev(h), h, next(h)
  auto side = [&](halfedge_descriptor h, int k) { return k == 0 ? prev(h, tmesh) : k == 1 ? h : next(h, tmesh); };
  // each triangle writes its own entries: its corners, and their halfedges' in `corner`
  auto corners_of = [&](std::size_t lo, std::size_t hi) {
    for (std::size_t t = lo; t < hi; ++t) {
      const halfedge_descriptor h = face_halfedge(t);
      tri[t] = {Index(vindex(target(h, tmesh))), Index(vindex(target(next(h, tmesh), tmesh))),
                Index(vindex(source(h, tmesh)))};
      for (int k = 0; k < 3; ++k) {
        set_corner(side(h, k), Index(3 * t + k));
        if constexpr (numbered) ct.side[3 * t + std::size_t(k)] = Index(side(h, k));
      }
    }
  };
  // the triangles in space order and the mesh in storage order, each read
  // below is at random: the sides come from `ct.side` when numbered, not
  // from the mesh, and the opposite halfedge's corner, asked of memory a few
  // triangles ahead, tells a face kept without reading the mesh's faces
  auto opposites_of = [&](std::size_t lo, std::size_t hi) {
    for (std::size_t c = 3 * lo; c < 3 * hi; ++c) {
      halfedge_descriptor g;
      if constexpr (numbered) {
#if defined(__GNUC__)
        if (c + 24 < 3 * hi)
          __builtin_prefetch(&corner_by_number[Index(opposite(halfedge_descriptor(ct.side[c + 24]), tmesh))]);
#endif
        g = halfedge_descriptor(ct.side[c]);
      } else {
        g = side(face_halfedge(c / 3), int(c % 3));
      }
      const halfedge_descriptor o = opposite(g, tmesh);
      const Index co = corner(o);
      if (co != no_index) {
        ct.opp[c] = co;
        ct.fixed[c] = !flippable(edge(g, tmesh));
      } else if (!is_border(o, tmesh)) {
        ct.opp[c] = Corner_table::outside | Index(vindex(target(next(o, tmesh), tmesh)));
      }
    }
  };
  for_blocks(writers, nt, std::size_t(1) << 14, corners_of);
  for_blocks(writers, nt, std::size_t(1) << 14, opposites_of);
  // a corner at each vertex: its last triangle's
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) ct.corner_of[tri[t][k]] = Index(3 * t + k);
}

/// The flips of a Lawson pass on the corner table, made on CGAL's mesh too.
/// A mesh that numbers its halfedges has them queued and made in one tight
/// loop (flush(), at the end of the pass): flip_edge reads the halfedges of a
/// mesh stored in the input's order, scattered over memory, and made one
/// after the other the cache misses of several flips overlap. Without the
/// numbers a flip finds its halfedge in the mesh, which must have the flips
/// before it: at once. Either way the mesh is asked whether an edge exists
/// (has_edge(), where the table cannot tell: at the border of the part) only
/// with every flip made. `verts[i]` is vertex i of the table; with `log`,
/// each flip's halfedge is recorded there, in the order made.
template <typename TriangleMesh>
class Mesh_flips {
  using GT = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  static constexpr bool numbered = has_numbered_halfedges<TriangleMesh>::value;

 public:
  Mesh_flips(TriangleMesh& tmesh, const std::vector<vertex_descriptor>& verts,
             std::vector<halfedge_descriptor>* log = nullptr)
      : tmesh_(tmesh), verts_(verts), log_(log) {}

  /// The flip of edge ab, `number` the table's number of the halfedge a -> b
  /// (Corner_table::side; unread without numbers).
  void add(Index a, Index b, Index number) {
    if constexpr (numbered) pending_.push_back({a, b, number});
    else make(a, b, number);
  }
  /// Makes the flips queued, in the order added.
  void flush() {
    for (const auto& f : pending_) make(f[0], f[1], f[2]);
    pending_.clear();
  }
  /// Whether the mesh has the edge cd, every flip added made first.
  bool has_edge(Index c, Index d) {
    flush();
    return halfedge(verts_[c], verts_[d], tmesh_).second;
  }

 private:
  void make([[maybe_unused]] Index a, [[maybe_unused]] Index b, [[maybe_unused]] Index number) {
    halfedge_descriptor h;
    if constexpr (numbered) {
      h = halfedge_descriptor(number);
      CGAL_assertion(source(h, tmesh_) == verts_[a] && target(h, tmesh_) == verts_[b]);
    } else {
      bool found;
      std::tie(h, found) = halfedge(verts_[a], verts_[b], tmesh_);
      if (!found) throw std::logic_error("Renka::smooth_mesh: the corner table lost the mesh's edge");
    }
    CGAL::Euler::flip_edge(h, tmesh_);
    if (log_) log_->push_back(h);
  }

  TriangleMesh& tmesh_;
  const std::vector<vertex_descriptor>& verts_;
  std::vector<halfedge_descriptor>* log_;
  std::vector<std::array<Index, 3>> pending_;  // a, b, halfedge number
};

/// The cyclic 1-rings of the vertices `movable(i)` keeps, from `ct`, into `m`
/// (as build_connectivity makes them from the mesh; each ring starts at
/// ct.corner_of), on `threads` threads (the rings are the same). A mover's
/// star is closed inside the part. With `touched` (lawson_flips' marks, the
/// rings in `m` those of the table before its flips), only the rings of the
/// vertices marked are walked, the others copied: the same rings.
template <typename Movable>
void rings_from_corners(const Corner_table& ct, const Movable& movable, Mesh_arrays& m, int threads = 1,
                        const std::vector<std::uint8_t>* touched = nullptr) {
  // calls f(corner) for the corners at vertex i, around it: triangle (v, a, b)
  // at corner c, a enters the ring; the next triangle around v lies across
  // (v, b), the edge opposite a
  auto around = [&](std::size_t i, auto&& f) {
    const Index c0 = ct.corner_of[i];
    Index c = c0;
    std::size_t count = 0;
    do {
      f(c);
      const Index o = ct.opp[Corner_table::next(c)];
      if (!Corner_table::is_corner(o) || ++count > ct.opp.size())
        throw std::logic_error("Renka: the star of a moving vertex is not closed");
      c = Corner_table::next(o);
    } while (c != c0);
  };
  auto has_ring = [&](std::size_t i) { return movable(i) && ct.corner_of[i] != no_index; };
  auto walk = [&](std::size_t i, auto&& emit) {
    if (has_ring(i))
      around(i, [&](Index c) { emit(ct.vertex(Corner_table::next(c)), m.with_outer ? ct.across(c) : no_index); });
  };
  auto degree = [&](std::size_t i) {
    Index n = 0;
    if (has_ring(i)) around(i, [&](Index) { ++n; });
    return n;
  };
  if (touched) refill_rings(m, *touched, threads, degree, walk);
  else fill_rings(m, ct.opp.size(), threads, degree, walk);
}

/// Whether the guard lets Lawson flip the edge ab of the quad with apexes c
/// (beside a,b in triangle abc) and d: with the dihedral guard no fold, no
/// turn of the pair, no smaller angle and no side carried across the sharp
/// angle. `beyond[k]` is the apex across side k of the quad (bc, ca, ad, db),
/// or null on the border; `quad` the indices of a, b, c, d, for the sides'
/// Sharp_side::fold_of (null: cos_fold for each).
inline bool flip_allowed(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3* const beyond[4],
                         const Flip_options& opt, const Index* quad = nullptr) {
  if (opt.guard != Flip_guard::dihedral) return true;
  if (fold_height(a, b, c, d) > opt.fold_bound) return false;
  // the new pair must face the way the old pair faced (no fold-over on a
  // quad that is not convex)
  const Vec3 m1 = cross(b - a, c - a), m2 = cross(a - b, d - b), old_n = m1 + m2;
  const Vec3 n1 = cross(d - c, b - c), n2 = cross(c - d, a - d);
  if (!(dot(n1, old_n) > 0) || !(dot(n2, old_n) > 0)) return false;
  // nor turn against the input a pair that faced the way it faces (keeps_orientation_of)
  if (opt.input_facing && quad) {
    const Vec3 fa = opt.input_facing[quad[0]].vec(), fb = opt.input_facing[quad[1]].vec(),
               fc = opt.input_facing[quad[2]].vec(), fd = opt.input_facing[quad[3]].vec();
    if (dot(m1, fa + fb + fc) > 0 && dot(m2, fb + fa + fd) > 0 &&
        (!(dot(n1, fc + fd + fb) > 0) || !(dot(n2, fd + fc + fa) > 0)))
      return false;
  }
  // nor bend more than the bound where the old pair bent less: a quad of
  // long thin triangles across a cylinder folds without a height to show it
  const double cos_new = dot(n1, n2) / (norm(n1) * norm(n2));
  const double cos_old = dot(m1, m2) / (norm(m1) * norm(m2));
  if (cos_new < std::min(cos_old, opt.cos_bend_bound)) return false;
  // the pair's smallest angle must not shrink, by the sines, which stay
  // accurate for needles: on a strip a billionth as wide as long every
  // cosine rounds to 1, and flips made triangles of three collinear vertices
  const double before = std::min(sin_smallest_angle(a, b, c), sin_smallest_angle(b, a, d));
  const double after = std::min(sin_smallest_angle(c, d, b), sin_smallest_angle(d, c, a));
  if (after < before) return false;
  // nor carry one of the quad's four sides across the sharp angle with the
  // triangle beyond (a side of a flat triangle has no bend to keep)
  if (opt.sharp.active()) {
    const double l1 = norm(n1), l2 = norm(n2), k1 = norm(m1), k2 = norm(m2);
    // side k runs q -> p as the quad's boundary goes; y is the quad's apex beside it
    const Vec3* const p_of[4] = {&c, &a, &d, &b};
    const Vec3* const q_of[4] = {&b, &c, &a, &d};
    const Vec3* const y_of[4] = {&a, &b, &b, &a};
    const int p_at[4] = {2, 0, 3, 1}, q_at[4] = {1, 2, 0, 3};  // p and q as corners of the quad a, b, c, d
    for (int k = 0; k < 4; ++k) {
      if (!beyond[k]) continue;
      const Vec3 &p = *p_of[k], &q = *q_of[k], &x = *beyond[k], &y = *y_of[k];
      const Vec3 out = cross(q - p, x - p);
      const double lb = norm(out);
      if (!Sharp_side::has_normal(lb, norm2(q - p) + norm2(x - p) + norm2(x - q)) ||
          !Sharp_side::has_normal(k < 2 ? k1 : k2, norm2(q - p) + norm2(y - p) + norm2(y - q)))
        continue;
      const double was = dot(k < 2 ? m1 : m2, out) / ((k < 2 ? k1 : k2) * lb);
      const double will = dot(k == 0 || k == 3 ? n1 : n2, out) / ((k == 0 || k == 3 ? l1 : l2) * lb);
      if (!opt.sharp.keeps(was, will, quad ? quad[p_at[k]] : no_index, quad ? quad[q_at[k]] : no_index)) return false;
    }
  }
  return true;
}

/// Whether Lawson flips the edge ab of that quad: the exact Delaunay test, then the guard.
inline bool flip_wanted(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3* const beyond[4],
                        const Flip_options& opt) {
  return should_flip(a, b, c, d) && flip_allowed(a, b, c, d, beyond, opt);
}

/// Triangles per block of lawson_flips' parallel pass: fixed, so that the
/// flips do not depend on the number of threads.
constexpr std::size_t flip_block_size = std::size_t(1) << 14;

/// By corner: whether Lawson's loop tries the edge opposite corner c in its
/// scan, c the edge's first corner (the corner d across it a larger one):
/// when `wanted(c)`, unless the angles at c and d are both certainly acute,
/// which makes the edge locally Delaunay (most edges of a decent mesh: the
/// corners' test reads three points a triangle, the edges' four an edge).
/// On `threads` threads: the marks are a function of the positions alone.
template <typename Wanted>
std::vector<std::uint8_t> marked_edges(const Corner_table& ct, const std::vector<Vec3>& pos, const Wanted& wanted,
                                       int threads) {
  const std::vector<std::array<Index, 3>>& tri = *ct.tri;
  std::vector<std::uint8_t> acute(ct.opp.size(), 0);
  for_blocks(threads, tri.size(), std::size_t(1) << 13, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t t = lo; t < hi; ++t) {
      const std::array<bool, 3> a = corners_certainly_acute(pos[tri[t][0]], pos[tri[t][1]], pos[tri[t][2]]);
      for (int k = 0; k < 3; ++k) acute[3 * t + std::size_t(k)] = a[std::size_t(k)];
    }
  });
  std::vector<std::uint8_t> marked(ct.opp.size(), 0);
  for_blocks(threads, ct.opp.size(), std::size_t(1) << 14, [&](std::size_t lo, std::size_t hi) {
    for (Index c = Index(lo); c < Index(hi); ++c) {
      const Index d = ct.opp[c];
      marked[c] = Corner_table::is_corner(d) && d > c && !(acute[c] && acute[d]) && wanted(c);
    }
  });
  return marked;
}

/// By vertex: the block of flip_block_size triangles that holds its whole
/// star, closed in the table, else no_index: the block of its corner_of,
/// unless one of its corners lies in another block or has an edge with no
/// corner across. On `threads` threads (the same blocks).
inline std::vector<Index> star_blocks(const Corner_table& ct, int threads) {
  auto block_of = [](Index c) { return c / 3 / Index(flip_block_size); };
  std::vector<std::atomic<std::uint8_t>> apart(ct.corner_of.size());  // zeros; stores in any order give the same
  for_blocks(threads, ct.opp.size(), std::size_t(1) << 15, [&](std::size_t lo, std::size_t hi) {
    for (Index c = Index(lo); c < Index(hi); ++c) {
      const Index v = ct.vertex(c);
      if (block_of(ct.corner_of[v]) != block_of(c) || !Corner_table::is_corner(ct.opp[Corner_table::next(c)]) ||
          !Corner_table::is_corner(ct.opp[Corner_table::prev(c)]))
        apart[v].store(1, std::memory_order_relaxed);
    }
  });
  std::vector<Index> owner(ct.corner_of.size());
  for_blocks(threads, owner.size(), std::size_t(1) << 15, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t v = lo; v < hi; ++v)
      owner[v] = ct.corner_of[v] == no_index || apart[v].load(std::memory_order_relaxed) ? no_index
                                                                                        : block_of(ct.corner_of[v]);
  });
  return owner;
}

/// Runs Lawson's loop on `ct`. First every edge is marked when flip_wanted()
/// and the seed's guard want it flipped (on `threads` threads: the marks are a
/// function of the positions alone); then the marked edges are tried in
/// corner order, a flip queueing the four sides of its new pair, and that
/// queue drained before the scan goes on. An edge not marked can only come to
/// be wanted when its quad changes (or, with the sharp-side rule, a triangle
/// across one of its sides), which queues it. `movable(i)` says whether a
/// vertex is free (the seed's guard), `new_edge_allowed(c, d)` may refuse a
/// new edge (one that leaves the input surface), `edge_exists(c, d)` whether
/// the mesh has the edge already (then no flip); `on_flip(a, b, h)` is called
/// for each flip of edge ab, in an order in which the flips can be made, h the
/// number of its halfedge from a to b (Corner_table::side) or no_index.
/// Returns the number of flips. With `touched` (by vertex, all 0 on entry),
/// marks every vertex whose 1-ring a flip changed, the quad's four corners,
/// and with `apexes` (for rings that keep the apexes across their outer
/// edges, Mesh_arrays::outer) every vertex for which the apex across one of
/// its star's outer edges changed: the apexes across the quad's four sides.
///
/// On more than one thread the loop runs in two passes. First the blocks of
/// flip_block_size triangles (patches of the mesh in a renumbered run) run it
/// concurrently, each on the edges whose quad's four vertices have their whole
/// star in the block: such a flip reads and writes only the block's
/// triangles, so the blocks cannot meet, and each ends as it would alone.
/// The other edges, and those a block queues outside it, wait for the second
/// pass, the sequential loop over them. The flips differ from those of one
/// thread (another order), but not with the number of threads; `on_flip` is
/// called from the calling thread, after the first pass, block by block, and
/// `edge_exists` only in the second pass.
template <typename Movable, typename NewEdgeAllowed, typename EdgeExists, typename OnFlip>
std::size_t lawson_flips(Corner_table& ct, const std::vector<Vec3>& pos, const Flip_options& opt, const Movable& movable,
                         const NewEdgeAllowed& new_edge_allowed, const EdgeExists& edge_exists, const OnFlip& on_flip,
                         int threads = 1, std::vector<std::uint8_t>* touched = nullptr, bool apexes = true) {
  using CT = Corner_table;
  const Index nc_all = Index(ct.opp.size());
  // whether the edge opposite corner c (its first corner) is to flip, by the quad alone
  auto wanted = [&](Index c) {
    const Index d = ct.opp[c];
    if (!CT::is_corner(d) || ct.fixed[c]) return false;
    const Index nc = CT::next(c), pc = CT::prev(c), nd = CT::next(d), pd = CT::prev(d);
    const Index A = ct.vertex(nc), B = ct.vertex(pc);
    if (opt.guard == Flip_guard::seed && !movable(A) && !movable(B)) return false;
    const Vec3 &a = pos[A], &b = pos[B], &cc = pos[ct.vertex(c)], &dd = pos[ct.vertex(d)];
    // the Delaunay test first: most quads fail it, and only the guard reads the apexes beyond
    if (!should_flip(a, b, cc, dd)) return false;
    const Vec3* beyond[4] = {nullptr, nullptr, nullptr, nullptr};
    if (opt.sharp.active()) {  // only the sharp-side rule reads them
      const Index across[4] = {ct.across(nc), ct.across(pc), ct.across(nd), ct.across(pd)};
      for (int k = 0; k < 4; ++k) beyond[k] = across[k] == no_index ? nullptr : &pos[across[k]];
    }
    const Index quad[4] = {A, B, ct.vertex(c), ct.vertex(d)};
    return flip_allowed(a, b, cc, dd, beyond, opt, quad);
  };
  const std::vector<std::uint8_t> marked = marked_edges(ct, pos, wanted, threads);
  const std::vector<std::array<Index, 3>>& tri = *ct.tri;
  std::vector<std::uint8_t> queued(nc_all, 0);
  const std::size_t cap = 50 * ct.opp.size();  // 100 per edge
  const bool sides = !ct.side.empty();  // the table keeps the halfedges' numbers
  // by triangle: whether a flip rewrote it. A marked edge whose two
  // triangles, and the triangles across their four sides, no flip rewrote
  // still has the quad and the apexes beyond it that the first pass tested:
  // it is still wanted.
  std::vector<std::uint8_t> rewritten(tri.size(), 0);
  auto as_marked = [&](Index c) {
    const Index d = ct.opp[c];
    if (rewritten[c / 3] || rewritten[d / 3]) return false;
    for (Index k : {CT::next(c), CT::prev(c), CT::next(d), CT::prev(d)})
      if (CT::is_corner(ct.opp[k]) && rewritten[ct.opp[k] / 3]) return false;
    return true;
  };
  // the parallel pass, on the blocks of flip_block_size triangles
  const std::size_t nblocks = (tri.size() + flip_block_size - 1) / flip_block_size;
  const bool blocked = threads > 1 && nblocks > 1;
  const std::vector<Index> owner = blocked ? star_blocks(ct, threads) : std::vector<Index>();
  // one loop's state: its queue and count and, in a block of the parallel
  // pass, the flips to make on the mesh, the vertices to mark and the
  // corners left to the sequential pass
  struct Loop {
    Index block = no_index;  // no_index: the sequential loop
    std::vector<Index> stack, deferred, marks;
    std::vector<std::array<Index, 3>> made;  // a, b, halfedge number
    std::size_t flips = 0, cap = 0;
  };
  // whether a block's loop may try the edge opposite corner c (the vertices
  // of its quad each have their whole star in the block)
  auto inside = [&](Index c, Index b) {
    if (c / 3 / Index(flip_block_size) != b) return false;
    if (owner[ct.vertex(CT::next(c))] != b || owner[ct.vertex(CT::prev(c))] != b) return false;
    const Index d = ct.opp[c];
    return !CT::is_corner(d) || (owner[ct.vertex(c)] == b && owner[ct.vertex(d)] == b);
  };
  auto test_and_flip = [&](Index c, bool from_scan, Loop& w) {
    if (w.block != no_index && !inside(c, w.block)) {
      w.deferred.push_back(c);
      return;
    }
    if (!(from_scan && as_marked(c)) && !wanted(c)) return;
    const Index C = ct.vertex(c), A = ct.vertex(CT::next(c)), B = ct.vertex(CT::prev(c)), D = ct.vertex(ct.opp[c]);
    if (C == D) return;  // unflippable
    // a block's C has its star closed in the table, which tells; the mesh waits for the flips
    if (w.block != no_index ? ct.joined(C, D) == 1 : edge_exists(C, D)) return;
    if (!new_edge_allowed(C, D)) return;
    if (w.block == no_index) on_flip(A, B, sides ? ct.side[c] : no_index);
    else w.made.push_back({A, B, sides ? ct.side[c] : no_index});
    ++w.flips;
    const auto [t, u] = ct.flip(c);  // the new pair: (C, A, D) and (D, B, C)
    rewritten[t / 3] = rewritten[u / 3] = 1;
    if (touched) {
      auto mark = [&](Index v) {
        if (w.block == no_index) (*touched)[v] = 1;
        else w.marks.push_back(v);  // an apex may be another block's
      };
      for (Index v : {A, B, C, D}) mark(v);
      // an apex across a side keeps its ring: only rings that keep the
      // apexes across their outer edges (Mesh_arrays::outer) change there
      if (apexes)
        for (Index k : {t, t + 2, u, u + 2})
          if (const Index x = ct.across(k); x != no_index) mark(x);
    }
    auto queue = [&](Index k) {
      if (!queued[k]) {
        queued[k] = 1;
        w.stack.push_back(k);
      }
    };
    for (Index k : {t, t + 2, u, u + 2}) queue(k);
    // the sharp-side rule reads the triangles across a quad's sides: the
    // quads of the other two edges of each triangle across the new pair
    // changed too
    if (opt.sharp.active())
      for (Index k : {t, t + 2, u, u + 2})
        if (CT::is_corner(ct.opp[k])) {
          queue(CT::next(ct.opp[k]));
          queue(CT::prev(ct.opp[k]));
        }
  };
  // tries corner c, then the edges its flips queue
  auto try_corner = [&](Index c, bool from_scan, Loop& w) {
    test_and_flip(c, from_scan, w);
    while (!w.stack.empty() && w.flips < w.cap) {
      const Index k = w.stack.back();
      w.stack.pop_back();
      queued[k] = 0;
      test_and_flip(k, false, w);
    }
  };
  Loop last;  // the sequential loop
  std::size_t flips = 0;
  if (blocked) {
    std::vector<Loop> loops(nblocks);
    for_blocks(threads, nblocks, 1, [&](std::size_t lo, std::size_t hi) {
      for (std::size_t b = lo; b != hi; ++b) {
        Loop& w = loops[b];
        w.block = Index(b);
        const Index first = Index(3 * b * flip_block_size), end = Index(3 * std::min(tri.size(), (b + 1) * flip_block_size));
        w.cap = 50 * std::size_t(end - first);
        for (Index c = first; c < end && w.flips < w.cap; ++c)
          if (marked[c]) try_corner(c, true, w);
        for (Index k : w.stack) {  // left by the cap
          queued[k] = 0;
          w.deferred.push_back(k);
        }
      }
    });
    for (const Loop& w : loops) {
      for (const auto& f : w.made) on_flip(f[0], f[1], f[2]);
      if (touched)
        for (Index v : w.marks) (*touched)[v] = 1;
      flips += w.flips;
    }
    last.cap = cap - std::min(cap, flips);
    for (const Loop& w : loops)
      for (Index c : w.deferred)
        if (last.flips < last.cap) try_corner(c, false, last);
  } else {
    last.cap = cap;
    for (Index c = 0; c < nc_all && last.flips < last.cap; ++c)
      if (marked[c]) try_corner(c, true, last);
  }
  return flips + last.flips;
}

}  // namespace internal
}  // namespace Renka

#endif
