// Flat, contiguous copies of a face graph's connectivity and geometry that
// the sweeps read: positions, cyclic 1-rings in CSR form, triangles.
#ifndef RENKA_INTERNAL_MESH_ARRAYS_H
#define RENKA_INTERNAL_MESH_ARRAYS_H

#include <Renka/internal/vec3.h>

#include <boost/graph/graph_traits.hpp>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace Renka {
namespace internal {

using Index = std::uint32_t;

struct Mesh_arrays {
  std::vector<Vec3> pos;                  // by vertex index
  std::vector<Index> ring_begin;          // CSR offsets, size n + 1
  std::vector<Index> ring;                // cyclic 1-rings, outward (CCW) order
  std::vector<std::array<Index, 3>> tri;  // triangles of the mesh
  std::size_t max_ring = 0;               // largest 1-ring
};

/// Rebuilds `ring_begin`, `ring` and `tri` from the mesh. Only vertices with
/// `needs_ring[i]` get a ring (interior vertices that may move). `vindex(v)`
/// maps a vertex to its index i, and `verts[i]` is that vertex. Only faces
/// with `keep_face(f)` enter `tri` (the figures are those of the part smoothed).
template <typename TriangleMesh, typename VertexIndex, typename FaceFilter>
void build_connectivity(const TriangleMesh& tmesh, const VertexIndex& vindex,
                        const std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& verts,
                        const std::vector<std::uint8_t>& needs_ring, const FaceFilter& keep_face,
                        Mesh_arrays& m) {
  using GT = boost::graph_traits<TriangleMesh>;
  const std::size_t nv = m.pos.size();
  m.ring_begin.assign(nv + 1, 0);
  m.max_ring = 0;
  m.ring.clear();
  m.ring.reserve(2 * num_edges(tmesh));
  m.tri.clear();
  m.tri.reserve(num_faces(tmesh));
  for (typename GT::face_descriptor f : faces(tmesh)) {
    if (!keep_face(f)) continue;
    const typename GT::halfedge_descriptor h = halfedge(f, tmesh);
    m.tri.push_back({Index(vindex(target(h, tmesh))), Index(vindex(target(next(h, tmesh), tmesh))),
                     Index(vindex(source(h, tmesh)))});
  }
  for (std::size_t i = 0; i < nv; ++i) {
    const typename GT::vertex_descriptor v = verts[i];
    if (needs_ring[i]) {
      const typename GT::halfedge_descriptor h0 = halfedge(v, tmesh);
      typename GT::halfedge_descriptor h = h0;
      // faces around v: (v, v_k, v_{k+1}) counter-clockwise, v_k = target(next(h))
      do {
        m.ring.push_back(Index(vindex(target(next(h, tmesh), tmesh))));
        h = prev(opposite(h, tmesh), tmesh);
      } while (h != h0);
    }
    m.ring_begin[i + 1] = Index(m.ring.size());
    m.max_ring = std::max<std::size_t>(m.max_ring, m.ring_begin[i + 1] - m.ring_begin[i]);
  }
}

/// Per-triangle data of the star being relocated (a per-sweep scratch buffer).
struct Star_entry {
  Vec3 unit_normal;         // A_k(v0) / |A_k(v0)|, zero for a flat triangle
  double twice_area = 0;    // |A_k(v0)|
  double sum_sq_sides = 0;  // sum of the squared sides
};

/// Figures of the whole mesh read by one sweep and recorded per iteration.
struct Mesh_figures {
  double twice_area_max = 0;      // A_max of seed 2.1
  double mean_edge = 0;           // l of seed 2.1
  double mean_diameter = 0;       // mean longest side (seed section 3)
  double max_cos_min_angle = -1;  // cosine of the mesh's smallest angle
  double min_angle_deg = 0, max_angle_deg = 0, sigma = 0;
};

/// One pass over the triangles. `density` may be null (uniform density).
inline Mesh_figures compute_figures(const Mesh_arrays& m, const double* density) {
  Mesh_figures f;
  double sum_edge = 0, sum_diam = 0, sr = 0, srr = 0, min_cos_max = 1;
  for (const auto& t : m.tri) {
    const Vec3 &a = m.pos[t[0]], &b = m.pos[t[1]], &c = m.pos[t[2]];
    const Vec3 ab = b - a, bc = c - b, ca = a - c;
    const double lab = norm2(ab), lbc = norm2(bc), lca = norm2(ca);
    const double dab = std::sqrt(lab), dbc = std::sqrt(lbc), dca = std::sqrt(lca);
    sum_edge += dab + dbc + dca;
    const double twice_area = norm(cross(ab, ca));
    f.twice_area_max = std::max(f.twice_area_max, twice_area);
    // smallest angle opposite the shortest side, largest opposite the longest;
    // cos at a = -ab.ca / (|ab| |ca|), at b = -ab.bc / (|ab| |bc|), at c = -bc.ca / (|bc| |ca|)
    double cmin, cmax;
    if (lab <= lbc && lab <= lca) cmin = -dot(bc, ca) / (dbc * dca);
    else if (lbc <= lca) cmin = -dot(ab, ca) / (dab * dca);
    else cmin = -dot(ab, bc) / (dab * dbc);
    if (lab >= lbc && lab >= lca) { cmax = -dot(bc, ca) / (dbc * dca); sum_diam += dab; }
    else if (lbc >= lca) { cmax = -dot(ab, ca) / (dab * dca); sum_diam += dbc; }
    else { cmax = -dot(ab, bc) / (dab * dbc); sum_diam += dca; }
    if (!(dab > 0 && dbc > 0 && dca > 0)) { cmin = 1; cmax = -1; }  // a point-like side: angles 0 and 180
    f.max_cos_min_angle = std::max(f.max_cos_min_angle, cmin);
    min_cos_max = std::min(min_cos_max, cmax);
    double r = 0.5 * twice_area;
    if (density) r *= (density[t[0]] + density[t[1]] + density[t[2]]) / 3.0;
    sr += r;
    srr += r * r;
  }
  const double nt = double(m.tri.size());
  if (nt > 0) {
    f.mean_edge = sum_edge / (3 * nt);
    f.mean_diameter = sum_diam / nt;
    const double mean = sr / nt, var = std::max(0.0, srr / nt - mean * mean);
    f.sigma = mean > 0 ? 100.0 * std::sqrt(var) / mean : 0.0;
  }
  const double rad = 180.0 / 3.14159265358979323846;
  f.min_angle_deg = std::acos(std::clamp(f.max_cos_min_angle, -1.0, 1.0)) * rad;
  f.max_angle_deg = std::acos(std::clamp(min_cos_max, -1.0, 1.0)) * rad;
  return f;
}

}  // namespace internal
}  // namespace Renka

#endif
