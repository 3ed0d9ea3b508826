// The run behind smooth_mesh and categorize_vertices: the named parameters
// are read into a Run_request (read_request), whose maps and callbacks are
// std::function, so that the run itself (run_smoother) depends only on the
// mesh and point map types. With RENKA_COMPILED_INSTANCES (the library
// Renka::compiled) the run for CGAL::Surface_mesh<Epick::Point_3> is compiled
// once, outside the programs that call it.
#ifndef RENKA_INTERNAL_RUN_H
#define RENKA_INTERNAL_RUN_H

#include <Renka/internal/settings.h>
#include <Renka/internal/smoother.h>
#include <Renka/parameters.h>
#include <Renka/types.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Kernel_traits.h>

#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace Renka {
namespace internal {

/// A kernel whose FT is a floating-point type of at least double's precision.
template <typename T, typename = void>
struct has_floating_ft : std::false_type {};
template <typename T>
struct has_floating_ft<T, std::void_t<typename T::FT>>
    : std::bool_constant<std::is_floating_point<typename T::FT>::value &&
                         std::numeric_limits<typename T::FT>::digits >= std::numeric_limits<double>::digits> {};

/// What the run can serve, checked at compile time: it computes in double
/// (its own exact predicate decides the flips), so a point type or a
/// `geom_traits` whose number type is not a floating-point type of at least
/// double's precision (an exact kernel such as Epeck, whose points would be
/// rounded; float, whose points would be rounded after the guards had
/// passed them: a sphere's smallest angle of the run 54.3 degrees, of the
/// float mesh written 50.7; or no kernel at all) is refused rather than
/// rounded silently.
template <typename Point, typename NamedParameters>
constexpr void check_number_types() {
  using Point_kernel = typename CGAL::Kernel_traits<Point>::Kernel;
  static_assert(has_floating_ft<Point_kernel>::value,
                "Renka::smooth_mesh computes in double: the points' kernel must have a floating-point FT of at "
                "least double precision (Epick or Simple_cartesian<double>; not float, not an exact-constructions "
                "kernel such as Epeck)");
  if constexpr (!CGAL::parameters::is_default_parameter<NamedParameters, CGAL::internal_np::geom_traits_t>::value) {
    using Traits = std::decay_t<decltype(CGAL::parameters::get_parameter(std::declval<const NamedParameters&>(),
                                                                         CGAL::internal_np::geom_traits))>;
    static_assert(has_floating_ft<Traits>::value,
                  "Renka::smooth_mesh: geom_traits must be a kernel with a floating-point FT of at least double "
                  "precision (the run computes in double with its own exact predicate)");
  }
}

/// What a run reads besides the mesh and its points, with the named
/// parameters' maps and callbacks behind std::function, so that the run itself
/// (run_smoother) does not depend on the type of the parameter pack: it is
/// instantiated once per mesh and point map type, and can be compiled once
/// (RENKA_COMPILED_INSTANCES, below).
template <typename TriangleMesh>
struct Run_request {
  using GT = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  Settings settings;
  bool categorize_only = false;  // categorize_vertices: nothing moves
  bool whole_mesh = true;
  std::vector<typename GT::face_descriptor> faces;  // the faces to smooth, unless whole_mesh
  // each empty when the parameter is not given
  std::function<bool(vertex_descriptor)> vertex_is_constrained;
  std::function<bool(typename GT::edge_descriptor)> edge_is_constrained;
  std::function<double(vertex_descriptor)> vertex_density;
  Iteration_visitor visitor;
  std::function<void(vertex_descriptor, Vertex_category)> put_category;
};

/// Whether the mesh type can tell a removed face and its number of faces,
/// used and removed (CGAL::Surface_mesh's is_removed and num_faces).
template <typename M, typename F, typename = void>
struct tells_removed_faces : std::false_type {};
template <typename M, typename F>
struct tells_removed_faces<M, F, std::void_t<decltype(std::declval<const M&>().is_removed(std::declval<F>())),
                                             decltype(std::declval<const M&>().num_faces())>> : std::true_type {};

/// The run of smooth_mesh once its parameters are read.
template <typename TriangleMesh, typename VertexPointMap>
Smoothing_report run_smoother(TriangleMesh& tmesh, VertexPointMap vpm, const Run_request<TriangleMesh>& rq) {
  check_settings(rq.settings);
  // faces outside the range may have any degree: their vertices do not move
  auto check_degree = [&](auto f) {
    if (!is_triangle_face(halfedge(f, tmesh), tmesh))
      throw Invalid_input(rq.whole_mesh ? "the mesh has a face that is not a triangle"
                                        : "a face of the range to smooth is not a triangle");
  };
  // a face of the range that is not one of the mesh's would be read out of bounds
  auto check_in_mesh = [&](auto f) {
    using GT = boost::graph_traits<TriangleMesh>;
    if (f == GT::null_face()) throw Invalid_input("the range to smooth holds the null face");
    if constexpr (tells_removed_faces<TriangleMesh, decltype(f)>::value)
      if (std::size_t(f) >= std::size_t(tmesh.num_faces()) || tmesh.is_removed(f))
        throw Invalid_input("face " + std::to_string(std::size_t(f)) +
                            " of the range to smooth is not a face of the mesh (removed, or beyond its faces)");
  };
  if (rq.whole_mesh)
    for (auto f : faces(tmesh)) check_degree(f);
  else
    for (auto f : rq.faces) {
      check_in_mesh(f);
      check_degree(f);
    }
  if (num_faces(tmesh) == 0 && !rq.categorize_only) {
    // nothing to smooth, but a coordinate that is not finite is refused as
    // in a mesh with faces (an isolated NaN there is)
    std::size_t place = 0;
    for (auto v : vertices(tmesh)) {
      const auto& p = get(vpm, v);
      require_finite(vec3_of(p), place++, v);
    }
    return Smoothing_report();
  }
  Smoother<TriangleMesh, VertexPointMap> smoother(tmesh, vpm, rq.settings);
  if (rq.categorize_only) {
    smoother.select(rq.faces, rq.whole_mesh, rq.vertex_is_constrained, rq.edge_is_constrained);
    smoother.categorize();
  } else {
    smoother.read_densities(rq.vertex_density);
    smoother.select(rq.faces, rq.whole_mesh, rq.vertex_is_constrained, rq.edge_is_constrained);
    smoother.run(schedule(rq.settings), rq.visitor);
    smoother.write_positions();
  }
  if (rq.put_category) smoother.write_categories(rq.put_category);
  return smoother.report();
}

/// The named parameter `vertex_point_map`, else the mesh's points; checked by check_number_types.
template <typename TriangleMesh, typename NamedParameters>
auto vertex_point_map_of(TriangleMesh& tmesh, const NamedParameters& np) {
  auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                get_property_map(CGAL::vertex_point, tmesh));
  check_number_types<typename boost::property_traits<decltype(vpm)>::value_type, NamedParameters>();
  return vpm;
}

/// The settings, maps and callbacks of the named parameters (the whole mesh;
/// the caller sets the face range).
template <typename TriangleMesh, typename NamedParameters>
Run_request<TriangleMesh> read_request(const NamedParameters& np) {
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  using GT = boost::graph_traits<TriangleMesh>;
  Run_request<TriangleMesh> rq;
  rq.settings = read_settings(np);
  if constexpr (!is_default_parameter<NamedParameters, CGAL::internal_np::vertex_is_constrained_t>::value) {
    auto vcm = get_parameter(np, CGAL::internal_np::vertex_is_constrained);
    rq.vertex_is_constrained = [vcm](typename GT::vertex_descriptor v) { return bool(get(vcm, v)); };
  }
  if constexpr (!is_default_parameter<NamedParameters, CGAL::internal_np::edge_is_constrained_t>::value) {
    auto ecm = get_parameter(np, CGAL::internal_np::edge_is_constrained);
    rq.edge_is_constrained = [ecm](typename GT::edge_descriptor e) { return bool(get(ecm, e)); };
  }
  if constexpr (!is_default_parameter<NamedParameters, internal_np::vertex_density_map_t>::value) {
    auto dm = get_parameter(np, internal_np::vertex_density_map_tag);
    rq.vertex_density = [dm](typename GT::vertex_descriptor v) { return double(get(dm, v)); };
  }
  auto visitor = get_parameter(np, internal_np::iteration_visitor_tag);
  if constexpr (!std::is_same<decltype(visitor), CGAL::internal_np::Param_not_found>::value) {
    rq.visitor = [visitor](const Iteration_figures& f) mutable {  // returning false stops the run
      if constexpr (std::is_convertible<decltype(visitor(f)), bool>::value) {
        return bool(visitor(f));
      } else {
        visitor(f);
        return true;
      }
    };
  }
  auto categories = get_parameter(np, internal_np::vertex_category_map_tag);
  if constexpr (!std::is_same<decltype(categories), CGAL::internal_np::Param_not_found>::value)
    rq.put_category = [categories](typename GT::vertex_descriptor v, Vertex_category c) mutable {
      put(categories, v, c);
    };
  return rq;
}

}  // namespace internal
}  // namespace Renka

#ifdef RENKA_COMPILED_INSTANCES
// The run for CGAL::Surface_mesh<Epick::Point_3> with its own point map is
// compiled once, in the library Renka::compiled (src/compiled_instances.cpp),
// which defines this macro for the programs that link it: their calls of
// smooth_mesh and categorize_vertices on such a mesh, with any named
// parameters, instantiate only the reading of the parameters, and compile in
// about the time of a client of CGAL's tangential_relaxation
// (benchmarks/compile_time.sh). Other meshes and point maps are instantiated in
// the program, as without it.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

namespace Renka {
namespace internal {
using Compiled_mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
using Compiled_point_map = typename boost::property_map<Compiled_mesh, CGAL::vertex_point_t>::type;
extern template Smoothing_report run_smoother<Compiled_mesh, Compiled_point_map>(Compiled_mesh&, Compiled_point_map,
                                                                                const Run_request<Compiled_mesh>&);
}  // namespace internal
}  // namespace Renka
#endif

#endif
