// Renka::categorize_vertices: corners, creases and smooth vertices by the
// normal structure tensor (seed section 2.1), as smooth_mesh sees them,
// without moving anything.
#ifndef RENKA_CATEGORIZE_VERTICES_H
#define RENKA_CATEGORIZE_VERTICES_H

#include <Renka/internal/settings.h>
#include <Renka/internal/smoother.h>
#include <Renka/parameters.h>
#include <Renka/types.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>

namespace Renka {

/// Writes into `category_map` (a writable map vertex -> Renka::Vertex_category)
/// the category smooth_mesh gives each vertex of `tmesh` before it moves:
/// `fixed` for border, isolated and constrained vertices and the end vertices
/// of constrained edges, else corner, crease or smooth.
///
/// @tparam TriangleMesh a model of `FaceGraph` whose faces are all triangles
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
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const internal::Settings st = internal::read_settings(np);
  internal::check_settings(st);
  if (!CGAL::is_triangle_mesh(tmesh)) throw Invalid_input("the mesh has a face that is not a triangle");
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                              get_property_map(CGAL::vertex_point, tmesh));
  internal::Smoother<TriangleMesh, decltype(vpm)> smoother(tmesh, vpm, st);
  smoother.select(faces(tmesh), true, np);
  smoother.categorize();
  smoother.write_categories(category_map);
}

}  // namespace Renka

#endif
