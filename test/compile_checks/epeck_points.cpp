// Must not compile: an exact-constructions kernel would be rounded to double.
#include <Renka/smooth_mesh.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

int main() {
  CGAL::Surface_mesh<CGAL::Exact_predicates_exact_constructions_kernel::Point_3> mesh;
  Renka::smooth_mesh(mesh);
}
