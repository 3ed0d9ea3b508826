// Renka::categorize_vertices: corners, creases and smooth vertices by the
// normal structure tensor (seed section 2.1), as smooth_mesh sees them,
// without moving anything.
#ifndef RENKA_CATEGORIZE_VERTICES_H
#define RENKA_CATEGORIZE_VERTICES_H

#include <Renka/internal/run.h>
#include <Renka/parameters.h>
#include <Renka/types.h>

#include <type_traits>

namespace Renka {

/// Writes into `category_map` (a writable map vertex -> Renka::Vertex_category)
/// the category smooth_mesh gives each vertex of `tmesh` before it moves:
/// `fixed` for border, isolated and constrained vertices; with the safety
/// constraints a corner at the tip of a spike (every edge from the vertex
/// within 30 degrees of the direction to its neighbours' centroid); else, on
/// the feature edges (`edge_is_constrained_map`, or those the run finds), a
/// crease for a vertex on two of them and a corner for one on one or on
/// three or more; else corner, crease or smooth by the structure tensor, or
/// smooth with `Feature_detection::sharp_edges`.
///
/// @tparam TriangleMesh a model of `FaceGraph` whose faces are all triangles,
///         not const: the run adds its temporary vertex and face properties
///         to the mesh (and removes them) as smooth_mesh does, and changes
///         nothing else
/// @throws Invalid_input as smooth_mesh does (a face that is not a triangle, a
///         non-finite coordinate, a vertex index out of range)
///
/// Named parameters, as for smooth_mesh: `feature_epsilon`, `feature_eta`,
/// `feature_detection`, `vertex_is_constrained_map`, `edge_is_constrained_map`,
/// `vertex_point_map`.
template <typename TriangleMesh, typename VertexCategoryMap,
          typename NamedParameters = parameters::Default_named_parameters>
void categorize_vertices(TriangleMesh& tmesh, VertexCategoryMap category_map,
                         const NamedParameters& np = parameters::default_values()) {
  static_assert(!std::is_const_v<TriangleMesh>,
                "Renka::categorize_vertices needs a mesh it may add its temporary properties to: not a const one");
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  internal::Run_request<TriangleMesh> rq = internal::read_request<TriangleMesh>(np);
  rq.categorize_only = true;
  rq.put_category = [&category_map](vertex_descriptor v, Vertex_category c) { put(category_map, v, c); };
  internal::run_smoother(tmesh, internal::vertex_point_map_of(tmesh, np), rq);
}

}  // namespace Renka

#endif
