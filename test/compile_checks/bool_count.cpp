// Must not compile: a count parameter given a bool.
#include <Renka/smooth_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

int main() {
  CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> mesh;
  Renka::smooth_mesh(mesh, Renka::parameters::number_of_iterations(true));
}
