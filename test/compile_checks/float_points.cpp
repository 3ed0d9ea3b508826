// Must not compile: float points would be rounded after the guards passed them.
#include <Renka/smooth_mesh.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

int main() {
  CGAL::Surface_mesh<CGAL::Simple_cartesian<float>::Point_3> mesh;
  Renka::smooth_mesh(mesh);
}
