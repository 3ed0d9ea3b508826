// Must compile (the control of the two others): geom_traits given as the points' kernel.
#include <Renka/smooth_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

int main() {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  CGAL::Surface_mesh<K::Point_3> mesh;
  Renka::smooth_mesh(mesh, Renka::parameters::geom_traits(K()).number_of_iterations(1));
}
