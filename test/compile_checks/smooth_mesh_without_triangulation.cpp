// Must compile: <Renka/smooth_mesh.h> does not pull in CGAL's 3D triangulation
// (only <Renka/density.h> does, for the feature-size density).
#include <Renka/smooth_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#ifdef CGAL_DELAUNAY_TRIANGULATION_3_H
#error "<Renka/smooth_mesh.h> includes CGAL/Delaunay_triangulation_3.h"
#endif

int main() {
  CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> mesh;
  Renka::smooth_mesh(mesh);
}
