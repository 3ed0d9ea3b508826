// The library Renka::compiled: the run of Renka::smooth_mesh for
// CGAL::Surface_mesh<Epick::Point_3> and its own point map, compiled once
// (see the end of <Renka/smooth_mesh.h>). A program that links it includes
// the same headers with RENKA_COMPILED_INSTANCES defined and does not
// instantiate the run itself.
#ifndef RENKA_COMPILED_INSTANCES
#error "compiled_instances.cpp is built with RENKA_COMPILED_INSTANCES defined (CMakeLists.txt)"
#endif
#include <Renka/smooth_mesh.h>

namespace Renka {
namespace internal {
template Smoothing_report run_smoother<Compiled_mesh, Compiled_point_map>(Compiled_mesh&, Compiled_point_map,
                                                                         const Run_request<Compiled_mesh>&);
}  // namespace internal
}  // namespace Renka
