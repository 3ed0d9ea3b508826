// Flat, contiguous copies of a face graph's connectivity and geometry that
// the sweeps read: positions, cyclic 1-rings in CSR form, triangles.
#ifndef RENKA_INTERNAL_MESH_ARRAYS_H
#define RENKA_INTERNAL_MESH_ARRAYS_H

#include <Renka/internal/measures.h>
#include <Renka/internal/threads.h>
#include <Renka/internal/vec3.h>
#include <Renka/types.h>

#include <boost/graph/graph_traits.hpp>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace Renka {
namespace internal {

template <typename T, typename = void>
struct has_idx : std::false_type {};
template <typename T>
struct has_idx<T, std::void_t<decltype(std::size_t(std::declval<const T&>().idx()))>> : std::true_type {};

/// "vertex N", N the vertex's place in the order of vertices(tmesh), and the
/// index of a descriptor that has one (Surface_mesh) where that differs (a
/// mesh with removed vertices), in the library's messages.
template <typename VertexDescriptor>
std::string vertex_label(std::size_t place, const VertexDescriptor& v) {
  std::string s = "vertex " + std::to_string(place);
  if constexpr (has_idx<VertexDescriptor>::value)
    if (std::size_t(v.idx()) != place) s += " (index " + std::to_string(std::size_t(v.idx())) + ")";
  return s;
}

/// A point of any CGAL kernel in doubles.
template <typename Point>
Vec3 vec3_of(const Point& p) {
  return Vec3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

/// Invalid_input unless `p`, the position of vertex `v` at `place` in
/// vertices(tmesh), is finite: what every reader of a mesh's points refuses.
template <typename VertexDescriptor>
void require_finite(const Vec3& p, std::size_t place, const VertexDescriptor& v) {
  if (!is_finite(p)) throw Invalid_input(vertex_label(place, v) + " has a non-finite coordinate");
}

/// The relative resolution below which one frame of doubles loses a part:
/// it keeps each part of the surface to 2^-52 of the whole's half extent,
/// which must be at most this much of the part's own size (a part some
/// 5e7 times smaller than the whole is refused).
constexpr double part_resolution = 1e-8;

/// A part of a surface that one Unit_frame does not resolve (unresolved_part).
struct Unresolved_part {
  Index vertex = no_index;  // a vertex of the part, or no_index: every part resolved
  double size = 0;          // the part's largest extent along an axis, user units
  double resolution = 0;    // the frame's, against that size
};

/// Of the parts of a surface (its triangles joined through their corners;
/// `each_triangle(f)` calls f(a, b, c) for each, indices into `pos`, user
/// units), the one that `frame` resolves worst against its own size, when
/// that is coarser than part_resolution. Checked per part, not per face: a
/// face of two near-duplicate vertices, as small as their own rounding, is
/// the input's, and its part is resolved (a unit sphere with such a face,
/// 5e-16 across, was refused as parts too far apart), while a sphere of
/// radius 10 with a copy 1e14 away changed its curvature densities by 11%.
template <typename EachTriangle>
Unresolved_part unresolved_part(const std::vector<Vec3>& pos, const Unit_frame& frame, const EachTriangle& each_triangle) {
  // the frame's spacing near its unit, in user units: 2^-52 / scale (scale a power of two)
  const double spacing = std::ldexp(1.0, -52) / frame.scale;
  // a part is at least as large as each of its triangles (Box3::largest_side),
  // in floating point too (its box's bounds are its points' coordinates, and
  // a rounded difference grows with the exact one): when the frame resolves
  // every triangle, it resolves every part, and the parts need not be found
  // (on a 1M sphere stored in random order, 0.44-0.46 -> 0.22-0.23 s)
  bool every_triangle_resolved = true;
  each_triangle([&](Index a, Index b, Index c) {
    Box3 box;
    for (const Index v : {a, b, c}) box.add(pos[v]);
    every_triangle_resolved = every_triangle_resolved && spacing / box.largest_side() <= part_resolution;
  });
  if (every_triangle_resolved) return {};
  std::vector<Index> parent(pos.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = Index(i);
  auto find = [&](Index v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];  // path halving
    return v;
  };
  auto join = [&](Index a, Index b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  };
  each_triangle([&](Index a, Index b, Index c) {
    join(a, b);
    join(b, c);
  });
  // each part's box, by its root's slot
  std::vector<Index> slot(pos.size(), no_index);
  std::vector<Box3> box;
  std::vector<Index> root_of;
  each_triangle([&](Index a, Index b, Index c) {
    for (const Index v : {a, b, c}) {
      const Index r = find(v);
      if (slot[r] == no_index) {
        slot[r] = Index(box.size());
        box.emplace_back();
        root_of.push_back(r);
      }
      box[slot[r]].add(pos[v]);
    }
  });
  Unresolved_part worst;
  for (std::size_t k = 0; k < box.size(); ++k) {
    const double size = box[k].largest_side();
    if (!(size > 0)) continue;  // one point: the frame keeps it one point
    const double r = spacing / size;
    if (r > part_resolution && r > worst.resolution) worst = {root_of[k], size, r};
  }
  return worst;
}

/// What a message says of an Unresolved_part, after its vertex's label.
inline std::string unresolved_part_text(const Unresolved_part& part, const Unit_frame& frame) {
  char text[240];
  std::snprintf(text, sizeof text,
                ": the part of the surface it lies on (%.3g across) is too small against the whole (%.3g across) "
                "for one frame of doubles, whose coordinates there step by %.2g times its size",
                part.size, 2 / frame.scale, part.resolution);
  return text;
}

/// Whether the face of halfedge `h` is a triangle: three halfedges, no fewer.
template <typename TriangleMesh, typename Halfedge>
bool is_triangle_face(Halfedge h, const TriangleMesh& tmesh) {
  const Halfedge n = next(h, tmesh), nn = next(n, tmesh);
  return n != h && nn != h && next(nn, tmesh) == h;
}

/// Invalid_input unless the face of halfedge `h` is a triangle.
template <typename TriangleMesh, typename Halfedge>
void require_triangle(Halfedge h, const TriangleMesh& tmesh) {
  if (!is_triangle_face(h, tmesh)) throw Invalid_input("the mesh has a face that is not a triangle");
}

struct Mesh_arrays {
  std::vector<Vec3> pos;                  // by vertex index
  Threaded_vector<Index> ring_begin;      // CSR offsets, size n + 1
  Threaded_vector<Index> ring;            // cyclic 1-rings, outward (CCW) order
  Threaded_vector<Index> outer;           // with `with_outer`, by ring entry k: the apex across (v_k, v_k+1), or no_index
  std::vector<std::array<Index, 3>> tri;  // triangles of the mesh
  std::size_t max_ring = 0;               // largest 1-ring
  bool with_outer = false;                // build `outer` too
  // refill_rings writes the new rings here, then swaps them in (kept, so that
  // a refill after each Lawson pass allocates nothing)
  Threaded_vector<Index> spare_begin, spare_ring, spare_outer;
};

/// Spreads the low 21 bits of x to every third bit (for morton_order).
inline std::uint64_t spread_bits_3(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

/// The points' indices along a Morton (Z-order) curve over their bounding box,
/// 21 bits per axis, ties by index: neighbours in space become neighbours in
/// memory. Deterministic, and the same after a translation or a uniform scale.
/// With `counts`, the grid spans the points i for which counts(i) holds (the
/// surface's vertices: one isolated vertex far off put them all in one cell),
/// the others in its nearest cells.
template <typename Counts>
std::vector<Index> morton_order(const std::vector<Vec3>& pos, const Counts& counts) {
  Box3 box;
  for (std::size_t i = 0; i < pos.size(); ++i)
    if (counts(i)) box.add(pos[i]);
  if (box.empty()) box.add(Vec3());
  const Vec3 lo = box.lo, hi = box.hi;
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  const double scale = extent > 0 ? double((1 << 21) - 1) / extent : 0.0;
  auto cell = [scale, extent](double t) { return spread_bits_3(std::uint64_t(std::clamp(t, 0.0, extent) * scale)); };
  std::vector<std::pair<std::uint64_t, Index>> key(pos.size()), buffer(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) {
    const Vec3 d = pos[i] - lo;
    key[i] = {cell(d.x) | cell(d.y) << 1 | cell(d.z) << 2, Index(i)};
  }
  // a least significant digit first radix sort of the 63-bit codes, a byte a
  // pass (256 places to write to, which the caches hold): stable, and the
  // keys start in index order, so that ties stay by index, as std::sort of
  // the pairs orders them (the whole order: 0.12 -> 0.07 s for a 1M random
  // sphere, 1.32 -> 1.05 s for a 10M one, where the passes wait for memory)
  std::array<std::size_t, 256> start;
  for (int shift = 0; shift < 64; shift += 8) {
    start.fill(0);
    for (const auto& k : key) ++start[(k.first >> shift) & 0xff];
    std::size_t sum = 0;
    for (std::size_t& s : start) sum += std::exchange(s, sum);
    for (const auto& k : key) buffer[start[(k.first >> shift) & 0xff]++] = k;
    key.swap(buffer);
  }
  std::vector<Index> order(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) order[i] = key[i].second;
  return order;
}
inline std::vector<Index> morton_order(const std::vector<Vec3>& pos) {
  return morton_order(pos, [](std::size_t) { return true; });
}

/// Fills the rings of `m` (`ring_begin`, `ring`, `outer` with `with_outer`,
/// `max_ring`): `walk(i, emit)` calls emit(neighbour, apex across the next
/// side, or no_index without `with_outer`) around vertex i, or nothing when it
/// has no ring, and `degree(i)` is the number of those calls. On one thread in
/// one pass (`reserve` entries reserved); on more: the sizes, the offsets, then
/// the rings, on the threads (the same rings).
template <typename Degree, typename Walk>
void fill_rings(Mesh_arrays& m, std::size_t reserve, int threads, const Degree& degree, const Walk& walk) {
  const std::size_t nv = m.pos.size();
  m.ring_begin.assign(nv + 1, 0);
  m.max_ring = 0;
  if (threads <= 1) {
    m.ring.clear();
    m.ring.reserve(reserve);
    m.outer.clear();
    if (m.with_outer) m.outer.reserve(reserve);
    for (std::size_t i = 0; i < nv; ++i) {
      walk(i, [&](Index v, Index across) {
        m.ring.push_back(v);
        if (m.with_outer) m.outer.push_back(across);
      });
      m.ring_begin[i + 1] = Index(m.ring.size());
      m.max_ring = std::max<std::size_t>(m.max_ring, m.ring_begin[i + 1] - m.ring_begin[i]);
    }
    return;
  }
  for_blocks(threads, nv, std::size_t(1) << 14, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) m.ring_begin[i + 1] = Index(degree(i));
  });
  for (std::size_t i = 0; i < nv; ++i) {
    m.max_ring = std::max<std::size_t>(m.max_ring, m.ring_begin[i + 1]);
    m.ring_begin[i + 1] += m.ring_begin[i];
  }
  m.ring.resize(m.ring_begin[nv]);
  m.outer.resize(m.with_outer ? m.ring_begin[nv] : 0);
  for_blocks(threads, nv, std::size_t(1) << 14, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) {
      Index k = m.ring_begin[i];
      walk(i, [&](Index v, Index across) {
        m.ring[k] = v;
        if (m.with_outer) m.outer[k] = across;
        ++k;
      });
    }
  });
}

/// fill_rings() when only the vertices `touched` marks can have new rings:
/// theirs are walked, the others' copied from the rings `m` has (runs of
/// consecutive unmarked vertices in one copy each). The same rings as
/// fill_rings() makes, for the cost of a copy of the arrays: on the seed's
/// 100K random sphere the passes mark 73% of the vertices in the first pass
/// that flips, 9-12% in the sixteenth to the twentieth, under 1% in the last four.
template <typename Degree, typename Walk>
void refill_rings(Mesh_arrays& m, const std::vector<std::uint8_t>& touched, int threads, const Degree& degree,
                  const Walk& walk) {
  const std::size_t nv = m.pos.size();
  const Threaded_vector<Index>& old_begin = m.ring_begin;
  Threaded_vector<Index>& begin = m.spare_begin;
  begin.resize(nv + 1);
  begin[0] = 0;
  m.max_ring = 0;
  // the degrees, walked on the threads, then their sums
  for_blocks(threads, nv, std::size_t(1) << 14, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) begin[i + 1] = touched[i] ? Index(degree(i)) : old_begin[i + 1] - old_begin[i];
  });
  for (std::size_t i = 0; i < nv; ++i) {
    m.max_ring = std::max<std::size_t>(m.max_ring, begin[i + 1]);
    begin[i + 1] += begin[i];
  }
  m.spare_ring.resize(begin[nv]);
  m.spare_outer.resize(m.with_outer ? begin[nv] : 0);
  for_blocks(threads, nv, std::size_t(1) << 14, [&](std::size_t lo, std::size_t hi) {
    std::size_t i = lo;
    while (i < hi) {
      if (touched[i]) {
        Index k = begin[i];
        walk(i, [&](Index v, Index across) {
          m.spare_ring[k] = v;
          if (m.with_outer) m.spare_outer[k] = across;
          ++k;
        });
        ++i;
        continue;
      }
      const std::size_t first = i;
      while (i < hi && !touched[i]) ++i;
      const auto from = std::ptrdiff_t(old_begin[first]), to = std::ptrdiff_t(old_begin[i]);
      std::copy(m.ring.begin() + from, m.ring.begin() + to, m.spare_ring.begin() + std::ptrdiff_t(begin[first]));
      if (m.with_outer)
        std::copy(m.outer.begin() + from, m.outer.begin() + to, m.spare_outer.begin() + std::ptrdiff_t(begin[first]));
    }
  });
  m.ring_begin.swap(m.spare_begin);
  m.ring.swap(m.spare_ring);
  m.outer.swap(m.spare_outer);
}

/// Rebuilds `ring_begin`, `ring`, `tri` (and `outer`) from the mesh: a ring for each
/// vertex the region lets move, a triangle for each face it selects (the
/// figures are those of the part smoothed). `vindex(v)` maps a vertex to its
/// index i, and `verts[i]` is that vertex. The rings on `threads` threads for a
/// mesh with array properties (the same rings).
template <typename TriangleMesh, typename VertexIndex, typename Region>
void build_connectivity(const TriangleMesh& tmesh, const VertexIndex& vindex,
                        const std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& verts,
                        const Region& region, Mesh_arrays& m, int threads = 1) {
  using GT = boost::graph_traits<TriangleMesh>;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  m.tri.clear();
  m.tri.reserve(num_faces(tmesh));
  for (typename GT::face_descriptor f : faces(tmesh)) {
    if (!region.selected(f)) continue;
    const halfedge_descriptor h = halfedge(f, tmesh);
    m.tri.push_back({Index(vindex(target(h, tmesh))), Index(vindex(target(next(h, tmesh), tmesh))),
                     Index(vindex(source(h, tmesh)))});
  }
  // calls f(h) for the halfedges h out of vertex i, around it: faces (v, v_k,
  // v_{k+1}) counter-clockwise, v_k = target(next(h))
  auto around = [&](std::size_t i, auto&& f) {
    const halfedge_descriptor h0 = halfedge(verts[i], tmesh);
    halfedge_descriptor h = h0;
    do {
      f(h);
      h = prev(opposite(h, tmesh), tmesh);
    } while (h != h0);
  };
  auto neighbour = [&](halfedge_descriptor h) { return Index(vindex(target(next(h, tmesh), tmesh))); };
  auto apex_across = [&](halfedge_descriptor h) {
    const halfedge_descriptor across = opposite(prev(h, tmesh), tmesh);
    return is_border(across, tmesh) ? no_index : Index(vindex(target(next(across, tmesh), tmesh)));
  };
  auto walk = [&](std::size_t i, auto&& emit) {
    if (region.movable(i))
      around(i, [&](halfedge_descriptor h) { emit(neighbour(h), m.with_outer ? apex_across(h) : no_index); });
  };
  auto degree = [&](std::size_t i) {
    Index n = 0;
    if (region.movable(i)) around(i, [&](halfedge_descriptor) { ++n; });
    return n;
  };
  fill_rings(m, 2 * num_edges(tmesh), has_array_properties<TriangleMesh>::value ? threads : 1, degree, walk);
}

/// Figures of the triangles of `m`; `density` may be null (uniform density),
/// and `movable` (by vertex) too (then no triangle is changeable).
inline Mesh_figures compute_figures(const Mesh_arrays& m, const double* density,
                                    Figure_set set = Figure_set::iteration, const std::uint8_t* movable = nullptr) {
  return measure_triangles(m.pos, m.tri, density, set, movable);
}

}  // namespace internal
}  // namespace Renka

#endif
