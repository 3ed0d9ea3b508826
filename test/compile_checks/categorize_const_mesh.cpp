// Must not compile: categorize_vertices adds its temporary properties to the mesh.
#include <Renka/categorize_vertices.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <map>

#include <boost/property_map/property_map.hpp>

int main() {
  using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;
  const Mesh mesh;
  std::map<Mesh::Vertex_index, Renka::Vertex_category> category;
  Renka::categorize_vertices(mesh, boost::make_assoc_property_map(category));
}
