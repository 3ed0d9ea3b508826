// Must not compile: smooth_mesh moves the vertices of the mesh it is given.
#include <Renka/smooth_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

int main() {
  const CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> mesh;
  Renka::smooth_mesh(mesh);
}
