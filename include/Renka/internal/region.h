// Which part of a mesh a run smooths, encoded once: a status per halfedge,
// as CGAL's isotropic remesher encodes its patch. Every question a run asks
// (may this face be measured, this edge flip, this vertex move) reads it.
#ifndef RENKA_INTERNAL_REGION_H
#define RENKA_INTERNAL_REGION_H

#include <Renka/internal/vec3.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Named_function_parameters.h>
#include <boost/graph/graph_traits.hpp>

#include <cstdint>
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
  // edge is also one the caller constrained, `outside` otherwise (a border
  // halfedge, or a face left alone); flips inside the region keep it valid
  enum Status : std::uint8_t { outside = 0, inside = 1, constrained = 2 };
  using Status_map = typename boost::property_map<TriangleMesh, CGAL::dynamic_halfedge_property_t<std::uint8_t>>::type;

 public:
  /// The faces of `faces` (every face when `whole`), less what the named
  /// parameters `vertex_is_constrained_map` and `edge_is_constrained_map` hold.
  /// `index(v)` is the vertex index of v, `verts[i]` the vertex of index i.
  template <typename FaceRange, typename VertexIndex, typename NamedParameters>
  Region(TriangleMesh& tmesh, const FaceRange& faces, bool whole, const VertexIndex& index,
         const std::vector<vertex_descriptor>& verts, const NamedParameters& np)
      : tmesh_(tmesh), status_(get(CGAL::dynamic_halfedge_property_t<std::uint8_t>(), tmesh)) {
    mark_faces(faces, whole);
    using CGAL::parameters::get_parameter;
    using CGAL::parameters::is_default_parameter;
    if constexpr (!is_default_parameter<NamedParameters, CGAL::internal_np::edge_is_constrained_t>::value)
      mark_constrained_edges(get_parameter(np, CGAL::internal_np::edge_is_constrained));
    mark_movable(index, verts);
    if constexpr (!is_default_parameter<NamedParameters, CGAL::internal_np::vertex_is_constrained_t>::value) {
      auto vcm = get_parameter(np, CGAL::internal_np::vertex_is_constrained);
      for (std::size_t i = 0; i < verts.size(); ++i)
        if (get(vcm, verts[i])) movable_[i] = 0;
    }
    for (std::size_t i = 0; i < verts.size(); ++i)
      if (movable_[i]) movers_.push_back(Index(i));
  }

  /// The face is smoothed: it counts in the figures, its interior vertices may move.
  bool selected(face_descriptor f) const { return get(status_, halfedge(f, tmesh_)) != outside; }
  /// The edge lies between two smoothed faces and is not constrained.
  bool flippable(edge_descriptor e) const {
    const halfedge_descriptor h = halfedge(e, tmesh_);
    return get(status_, h) == inside && get(status_, opposite(h, tmesh_)) == inside;
  }
  /// Vertex i may move: every face around it is smoothed, none of its edges is
  /// on the border or constrained, it is not constrained, its star is one umbrella
  /// of three triangles or more.
  bool movable(std::size_t i) const { return movable_[i] != 0; }
  const std::vector<std::uint8_t>& movable_flags() const { return movable_; }
  /// The movable vertices in storage order.
  const std::vector<Index>& movers() const { return movers_; }
  /// The mesh has a vertex without faces.
  bool has_isolated_vertex() const { return has_isolated_; }

 private:
  template <typename FaceRange>
  void mark_faces(const FaceRange& faces, bool whole) {
    for (halfedge_descriptor h : halfedges(tmesh_))
      put(status_, h, std::uint8_t(whole && !is_border(h, tmesh_) ? inside : outside));
    if (whole) return;
    for (face_descriptor f : faces)
      for (halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, tmesh_), tmesh_))
        put(status_, h, std::uint8_t(inside));
  }

  template <typename EdgeConstraintMap>
  void mark_constrained_edges(const EdgeConstraintMap& ecm) {
    for (edge_descriptor e : edges(tmesh_)) {
      if (!get(ecm, e)) continue;
      for (halfedge_descriptor h : {halfedge(e, tmesh_), opposite(halfedge(e, tmesh_), tmesh_)})
        if (get(status_, h) == inside) put(status_, h, std::uint8_t(constrained));
    }
  }

  template <typename VertexIndex>
  void mark_movable(const VertexIndex& index, const std::vector<vertex_descriptor>& verts) {
    const std::size_t nv = verts.size();
    movable_.assign(nv, 1);
    std::vector<std::uint32_t> in_degree(nv, 0);  // halfedges pointing at each vertex
    for (halfedge_descriptor h : halfedges(tmesh_)) ++in_degree[index(target(h, tmesh_))];
    for (std::size_t i = 0; i < nv; ++i) {
      if (halfedge(verts[i], tmesh_) == GT::null_halfedge()) {  // an isolated vertex
        has_isolated_ = true;
        movable_[i] = 0;
        continue;
      }
      std::size_t degree = 0;
      for (halfedge_descriptor h : CGAL::halfedges_around_target(verts[i], tmesh_)) {
        ++degree;
        if (get(status_, h) != inside) movable_[i] = 0;
      }
      // several umbrellas (a non-manifold vertex: the walk misses halfedges) or a degenerate star: stay
      if (degree != in_degree[i] || degree < 3) movable_[i] = 0;
    }
  }

  TriangleMesh& tmesh_;
  Status_map status_;
  std::vector<std::uint8_t> movable_;
  std::vector<Index> movers_;
  bool has_isolated_ = false;
};

}  // namespace internal
}  // namespace Renka

#endif
