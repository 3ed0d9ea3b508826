// Which part of a mesh a run smooths, encoded once: a status per halfedge,
// as CGAL's isotropic remesher encodes its patch. Every question a run asks
// (may this face be measured, this edge flip, this vertex move) reads it.
#ifndef RENKA_INTERNAL_REGION_H
#define RENKA_INTERNAL_REGION_H

#include <Renka/internal/threads.h>
#include <Renka/internal/vec3.h>
#include <Renka/types.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <boost/graph/graph_traits.hpp>

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

namespace Renka {
namespace internal {

template <typename TriangleMesh>
class Region {
  using GT = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using edge_descriptor = typename GT::edge_descriptor;
  using face_descriptor = typename GT::face_descriptor;
  // a halfedge is `inside` when its face is smoothed, `constrained` when its
  // edge is also a feature (given by the caller, or a sharp edge), `outside`
  // otherwise (a border halfedge, or a face left alone); flips inside the
  // region keep it valid, and feature edges never flip
  enum Status : std::uint8_t { outside = 0, inside = 1, constrained = 2 };
  using Status_map = typename boost::property_map<TriangleMesh, CGAL::dynamic_halfedge_property_t<std::uint8_t>>::type;

 public:
  /// The faces of `faces` (every face when `whole`); `is_feature(e)` tells
  /// the feature edges, and `is_constrained(v)` (unless empty) the vertices that stay. `index(v)` is the vertex index of v, `verts[i]`
  /// the vertex of index i, `pos[i]` its position; a feature line turning at a
  /// vertex by an angle whose cosine is below `cos_corner` makes it a corner.
  /// The roles are found on `threads` threads for a mesh with array
  /// properties (each vertex writes its own).
  template <typename IsFeature, typename VertexIndex>
  Region(TriangleMesh& tmesh, const std::vector<face_descriptor>& faces, bool whole, const IsFeature& is_feature,
         const VertexIndex& index, const std::vector<vertex_descriptor>& verts, const std::vector<Vec3>& pos,
         double cos_corner, const std::function<bool(vertex_descriptor)>& is_constrained, int threads = 1)
      : tmesh_(tmesh), status_(get(CGAL::dynamic_halfedge_property_t<std::uint8_t>(), tmesh)) {
    mark_faces(faces, whole);
    mark_features(is_feature, index);
    mark_roles(index, verts, has_array_properties<TriangleMesh>::value ? threads : 1);
    for (std::size_t i = 0; i < verts.size(); ++i)
      if (role_[i] == Vertex_category::crease && turns_sharply(pos, i, cos_corner)) {
        role_[i] = Vertex_category::corner;
        crease_ends_[i] = {no_index, no_index};
      }
    if (is_constrained)
      for (std::size_t i = 0; i < verts.size(); ++i)
        if (is_constrained(verts[i])) role_[i] = Vertex_category::fixed;
    for (std::size_t i = 0; i < verts.size(); ++i) {
      if (movable(i)) movers_.push_back(Index(i));
      corners_ += role_[i] == Vertex_category::corner;
    }
  }

  /// The face is smoothed: it counts in the figures, its interior vertices may move.
  bool selected(face_descriptor f) const { return get(status_, halfedge(f, tmesh_)) != outside; }
  /// The edge lies between two smoothed faces and is not a feature.
  bool flippable(edge_descriptor e) const {
    const halfedge_descriptor h = halfedge(e, tmesh_);
    return get(status_, h) == inside && get(status_, opposite(h, tmesh_)) == inside;
  }
  /// What vertex i is before any sweep: fixed (on the border, next to a face
  /// not smoothed, constrained, a non-manifold or degenerate star), a corner (on
  /// one feature edge, or three or more), a crease (on two), else smooth.
  Vertex_category role(std::size_t i) const { return role_[i]; }
  /// Vertex i may move: smooth or crease.
  bool movable(std::size_t i) const {
    return role_[i] == Vertex_category::smooth || role_[i] == Vertex_category::crease;
  }
  /// The movable vertices in storage order.
  const std::vector<Index>& movers() const { return movers_; }
  /// For a crease vertex, the other ends of its two feature edges (else no_index twice).
  const std::vector<std::array<Index, 2>>& crease_ends() const { return crease_ends_; }
  /// The feature edges inside the region, as vertex index pairs.
  const std::vector<std::array<Index, 2>>& feature_segments() const { return segments_; }
  std::size_t corners() const { return corners_; }
  /// The mesh has a vertex without faces.
  bool has_isolated_vertex() const { return has_isolated_; }

 private:
  bool turns_sharply(const std::vector<Vec3>& pos, std::size_t i, double cos_corner) const {
    const Vec3 in = pos[i] - pos[crease_ends_[i][0]], out = pos[crease_ends_[i][1]] - pos[i];
    const double l = norm(in) * norm(out);
    return !(l > 0) || dot(in, out) < cos_corner * l;
  }

  void mark_faces(const std::vector<face_descriptor>& faces, bool whole) {
    for (halfedge_descriptor h : halfedges(tmesh_))
      put(status_, h, std::uint8_t(whole && !is_border(h, tmesh_) ? inside : outside));
    if (whole) return;
    for (face_descriptor f : faces)
      for (halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, tmesh_), tmesh_))
        put(status_, h, std::uint8_t(inside));
  }

  template <typename IsFeature, typename VertexIndex>
  void mark_features(const IsFeature& is_feature, const VertexIndex& index) {
    for (edge_descriptor e : edges(tmesh_)) {
      const halfedge_descriptor h = halfedge(e, tmesh_), o = opposite(h, tmesh_);
      if ((get(status_, h) == outside && get(status_, o) == outside) || !is_feature(e)) continue;
      for (halfedge_descriptor g : {h, o})
        if (get(status_, g) == inside) put(status_, g, std::uint8_t(constrained));
      segments_.push_back({Index(index(source(h, tmesh_))), Index(index(target(h, tmesh_)))});
    }
  }

  template <typename VertexIndex>
  void mark_roles(const VertexIndex& index, const std::vector<vertex_descriptor>& verts, int threads) {
    const std::size_t nv = verts.size();
    role_.assign(nv, Vertex_category::smooth);
    crease_ends_.assign(nv, {no_index, no_index});
    std::vector<std::uint32_t> in_degree(nv, 0);  // halfedges pointing at each vertex
    for (halfedge_descriptor h : halfedges(tmesh_)) ++in_degree[index(target(h, tmesh_))];
    std::atomic<bool> isolated{false};
    for_blocks(threads, nv, std::size_t(1) << 14, [&](std::size_t lo, std::size_t hi) {
      for (std::size_t i = lo; i < hi; ++i) {
        if (halfedge(verts[i], tmesh_) == GT::null_halfedge()) {  // an isolated vertex
          isolated.store(true, std::memory_order_relaxed);
          role_[i] = Vertex_category::fixed;
          continue;
        }
        std::size_t degree = 0, features = 0;
        bool outer = false;
        for (halfedge_descriptor h : CGAL::halfedges_around_target(verts[i], tmesh_)) {
          ++degree;
          outer = outer || get(status_, h) == outside;
          if (get(status_, h) == constrained && features++ < 2)
            crease_ends_[i][features - 1] = Index(index(source(h, tmesh_)));
        }
        // several umbrellas (a non-manifold vertex: the walk misses halfedges) or a degenerate star: stay
        if (outer || degree != in_degree[i] || degree < 3) role_[i] = Vertex_category::fixed;
        else if (features == 2) role_[i] = Vertex_category::crease;
        else if (features > 0) role_[i] = Vertex_category::corner;
        if (role_[i] != Vertex_category::crease) crease_ends_[i] = {no_index, no_index};
      }
    });
    has_isolated_ = isolated.load();
  }

  TriangleMesh& tmesh_;
  Status_map status_;
  std::vector<Vertex_category> role_;
  std::vector<std::array<Index, 2>> crease_ends_;
  std::vector<std::array<Index, 2>> segments_;
  std::vector<Index> movers_;
  std::size_t corners_ = 0;
  bool has_isolated_ = false;
};

}  // namespace internal
}  // namespace Renka

#endif
