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
  }
}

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
    const double lab = norm2(b - a), lbc = norm2(c - b), lca = norm2(a - c);
    const double dab = std::sqrt(lab), dbc = std::sqrt(lbc), dca = std::sqrt(lca);
    sum_edge += dab + dbc + dca;
    sum_diam += std::max(dab, std::max(dbc, dca));
    const double twice_area = norm(cross(b - a, c - a));
    f.twice_area_max = std::max(f.twice_area_max, twice_area);
    f.max_cos_min_angle = std::max(f.max_cos_min_angle, max_angle_cosine(a, b, c));
    // largest angle: opposite the longest side
    double cmax;
    if (lab >= lbc && lab >= lca) cmax = dot(a - c, b - c);
    else if (lbc >= lca) cmax = dot(b - a, c - a);
    else cmax = dot(a - b, c - b);
    const double l = lab >= lbc && lab >= lca ? lbc * lca : (lbc >= lca ? lab * lca : lab * lbc);
    min_cos_max = std::min(min_cos_max, l > 0 ? cmax / std::sqrt(l) : -1.0);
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
