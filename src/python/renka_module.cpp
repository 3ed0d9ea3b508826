// The Python module renka (its compiled part, renka._renka): Renka::smooth_mesh
// and its measures on NumPy arrays of vertices and faces. The arrays are read
// into a CGAL::Surface_mesh with the tool's own checks (src/mesh_io.h), the
// work runs without the GIL, and the report is the tool's JSON as a dict.
#include "../smooth_run.h"

#include <Renka/categorize_vertices.h>
#include <Renka/version.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <new>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace py = pybind11;
using renka_cli::Mesh;

namespace {

/// A bad argument: ValueError.
struct Bad_argument : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// The int keyword `name`: TypeError for a bool or what is not an integer,
/// ValueError for one beyond int, each naming the keyword (pybind's own
/// conversion took True for 1 and answered 2**31 with a TypeError that
/// listed the whole signature).
int int_keyword(const py::object& obj, const char* name) {
  if (py::isinstance<py::bool_>(obj) || !py::hasattr(obj, "__index__"))
    throw py::type_error(std::string(name) + " must be an int, not " + std::string(py::str(py::type::of(obj).attr("__name__"))));
  const py::int_ value = obj.attr("__index__")();
  const py::int_ lo(std::numeric_limits<int>::min()), hi(std::numeric_limits<int>::max());
  if (value < lo || value > hi)
    throw Bad_argument(std::string(name) + " = " + std::string(py::repr(value)) + " is beyond the range of int");
  return value.cast<int>();
}
std::optional<int> int_keyword_or_none(const py::object& obj, const char* name) {
  if (obj.is_none()) return std::nullopt;
  return int_keyword(obj, name);
}

/// `obj` as an array (numpy.asarray: lists and other array-likes too, no copy of an array).
py::array as_array(const py::object& obj) {
  return py::module_::import("numpy").attr("asarray")(obj);
}

/// "(2, 4)": the shape of `a`.
std::string shape_of(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

/// The (n, 3) float array `a` as points; ValueError unless it is one.
/// An array that py::array_t::ensure made: a null one means that the copy it
/// needed did not fit in memory (ensure clears NumPy's error): MemoryError.
template <typename Array>
Array checked(Array a) {
  if (!a) throw std::bad_alloc();
  return a;
}

std::vector<std::array<double, 3>> read_vertices(const py::array& a, const char* name) {
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw Bad_argument(std::string(name) + " must be an (n, 3) array, got shape " + shape_of(a));
  const char kind = a.dtype().kind();
  if (kind != 'f' || (a.itemsize() != 4 && a.itemsize() != 8))
    throw Bad_argument(std::string(name) + " must hold float64 (or float32) numbers, got dtype " +
                       std::string(py::str(a.dtype())));
  // float32 widens exactly; any strides are read as they are
  const auto d = checked(py::array_t<double, py::array::forcecast>::ensure(a));  // float32 widened
  const auto r = d.unchecked<2>();
  std::vector<std::array<double, 3>> out(std::size_t(r.shape(0)));
  for (py::ssize_t i = 0; i < r.shape(0); ++i) out[std::size_t(i)] = {r(i, 0), r(i, 1), r(i, 2)};
  return out;
}

/// The (m, k) integer array `a` as index tuples below `bound`; ValueError
/// unless it is one, or for a negative index (an index at or beyond `bound`
/// is left to the mesh checks, which name the face).
template <std::size_t K>
std::vector<std::array<std::size_t, K>> read_indices(const py::array& a, const char* name) {
  if (a.ndim() != 2 || a.shape(1) != py::ssize_t(K))
    throw Bad_argument(std::string(name) + " must be an (m, " + std::to_string(K) + ") array, got shape " + shape_of(a));
  const char kind = a.dtype().kind();
  if (kind != 'i' && kind != 'u')
    throw Bad_argument(std::string(name) + " must hold integers, got dtype " + std::string(py::str(a.dtype())));
  if (kind == 'u' && a.itemsize() == 8) {  // forcecast would wrap 2^63 and beyond to negative numbers
    const auto u = checked(py::array_t<unsigned long long, py::array::forcecast>::ensure(a));
    const auto r = u.unchecked<2>();
    for (py::ssize_t i = 0; i < r.shape(0); ++i)
      for (py::ssize_t k = 0; k < py::ssize_t(K); ++k)
        if (r(i, k) > 9223372036854775807ull)
          throw Bad_argument(std::string(name) + "[" + std::to_string(i) + "] has the index " + std::to_string(r(i, k)) +
                             ", beyond the range of int64");
  }
  const auto d = checked(py::array_t<long long, py::array::forcecast>::ensure(a));
  const auto r = d.unchecked<2>();
  std::vector<std::array<std::size_t, K>> out(std::size_t(r.shape(0)));
  for (py::ssize_t i = 0; i < r.shape(0); ++i)
    for (std::size_t k = 0; k < K; ++k) {
      const long long v = r(i, py::ssize_t(k));
      if (v < 0)
        throw Bad_argument(std::string(name) + "[" + std::to_string(i) + "] has the negative index " + std::to_string(v));
      out[std::size_t(i)][k] = std::size_t(v);
    }
  return out;
}

/// The mesh of `vertices` and `faces` with the tool's checks: InvalidInput
/// naming the fault (non-manifold, a repeated vertex, NaN, an index out of range).
Mesh read_mesh(const py::object& vertices, const py::object& faces) {
  renka_io::Soup soup;
  soup.points = read_vertices(as_array(vertices), "vertices");
  soup.triangles = read_indices<3>(as_array(faces), "faces");
  Mesh mesh;
  py::gil_scoped_release free;
  renka_cli::mesh_from_soup(soup, mesh);
  return mesh;
}

py::array_t<double> vertex_array(const Mesh& mesh) {
  py::array_t<double> out({py::ssize_t(mesh.number_of_vertices()), py::ssize_t(3)});
  auto w = out.mutable_unchecked<2>();
  py::ssize_t i = 0;
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    w(i, 0) = p.x();
    w(i, 1) = p.y();
    w(i, 2) = p.z();
    ++i;
  }
  return out;
}

/// The faces in the mesh's order, each from its halfedge's source, as CGAL writes them.
py::array_t<std::int64_t> face_array(const Mesh& mesh) {
  py::array_t<std::int64_t> out({py::ssize_t(mesh.number_of_faces()), py::ssize_t(3)});
  auto w = out.mutable_unchecked<2>();
  py::ssize_t i = 0;
  for (auto f : mesh.faces()) {
    int k = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) w(i, k++) = std::int64_t(std::size_t(v));
    ++i;
  }
  return out;
}

py::object to_python(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(renka_cli::report_text(j));
}

py::dict quality_dict(const Renka::Mesh_quality& q) {
  return to_python(renka_cli::quality_json(q));
}

template <typename E>
E choice(const std::string& name, const std::string& what, const std::vector<std::pair<const char*, E>>& options) {
  std::string known;
  for (const auto& [n, e] : options) {
    if (name == n) return e;
    known += std::string(known.empty() ? "" : ", ") + "'" + n + "'";
  }
  throw Bad_argument("unknown " + what + " '" + name + "' (one of " + known + ")");
}

Renka::Method method_of(const std::string& name) {
  std::vector<std::pair<const char*, Renka::Method>> options;
  for (const auto& [n, e] : renka_cli::methods_by_name()) options.emplace_back(n.c_str(), e);
  return choice<Renka::Method>(name, "method", options);
}

Renka::Feature_detection detection_of(const std::string& name) {
  return choice<Renka::Feature_detection>(name, "feature_detection",
                                          {{"sharp_edges", Renka::Feature_detection::sharp_edges},
                                           {"shape_weighted", Renka::Feature_detection::shape_weighted},
                                           {"structure_tensor", Renka::Feature_detection::structure_tensor}});
}

Renka::Flip_guard guard_of(const std::string& name) {
  return choice<Renka::Flip_guard>(name, "flip_guard",
                                   {{"dihedral", Renka::Flip_guard::dihedral}, {"seed", Renka::Flip_guard::seed}});
}

/// Marks the vertices of `sel` (a 1-D array of indices, or a boolean mask of
/// one entry per vertex) in `flags`.
void mark_vertices(const py::object& selection, Mesh& mesh, renka_cli::Vertex_flags flags) {
  const py::array sel = as_array(selection);
  const std::size_t n = mesh.number_of_vertices();
  if (sel.ndim() != 1) throw Bad_argument("constrained_vertices must be a 1-D array of indices or a boolean mask");
  // no indices: an empty list, which numpy reads as floats
  if (sel.size() == 0 && sel.dtype().kind() != 'b') return;
  if (sel.dtype().kind() == 'b') {
    if (std::size_t(sel.shape(0)) != n)
      throw Bad_argument("constrained_vertices as a mask needs one entry per vertex (" + std::to_string(n) + "), got " +
                         std::to_string(sel.shape(0)));
    // the converted array named: a view into a temporary would outlive it
    const auto mask = checked(py::array_t<bool, py::array::forcecast>::ensure(sel));
    const auto m = mask.unchecked<1>();
    for (std::size_t i = 0; i < n; ++i) flags[Mesh::Vertex_index(Mesh::size_type(i))] = m(py::ssize_t(i));
    return;
  }
  const py::array column = sel.attr("reshape")(-1, 1);
  for (const auto& t : read_indices<1>(column, "constrained_vertices")) {
    if (t[0] >= n)
      throw Bad_argument("constrained_vertices names vertex " + std::to_string(t[0]) + " of " + std::to_string(n));
    flags[Mesh::Vertex_index(Mesh::size_type(t[0]))] = true;
  }
}

/// Marks the edges of `pairs` ((k, 2) vertex indices, each an edge of the mesh) in `flags`.
void mark_edges(const py::object& pairs, Mesh& mesh, renka_cli::Edge_flags flags) {
  const std::size_t n = mesh.number_of_vertices();
  const py::array a = as_array(pairs);
  if (a.size() == 0 && a.ndim() == 1) return;  // no pairs: an empty list, which numpy reads as shape (0,)
  std::size_t k = 0;
  for (const auto& e : read_indices<2>(a, "constrained_edges")) {
    const std::string which = "constrained_edges[" + std::to_string(k++) + "] = (" + std::to_string(e[0]) + ", " +
                              std::to_string(e[1]) + ")";
    if (e[0] >= n || e[1] >= n) throw Bad_argument(which + " names a vertex beyond the " + std::to_string(n));
    const auto h = CGAL::halfedge(Mesh::Vertex_index(Mesh::size_type(e[0])), Mesh::Vertex_index(Mesh::size_type(e[1])), mesh);
    if (!h.second) throw Bad_argument(which + " is not an edge of the mesh");
    flags[mesh.edge(h.first)] = true;
  }
}

/// `values` (one positive, finite float per vertex) into `density`; ValueError otherwise.
void read_densities(const py::object& values, Mesh& mesh, renka_cli::Vertex_values density) {
  const py::array a = as_array(values);
  const std::size_t n = mesh.number_of_vertices();
  if (a.ndim() != 1 || std::size_t(a.shape(0)) != n || a.dtype().kind() != 'f')
    throw Bad_argument("vertex_density must be a 1-D float array of one entry per vertex (" + std::to_string(n) +
                       "), got shape " + shape_of(a) + " and dtype " + std::string(py::str(a.dtype())));
  // the converted array named (float32, big-endian): its view must not outlive it
  const auto d = checked(py::array_t<double, py::array::forcecast>::ensure(a));
  const auto r = d.unchecked<1>();
  for (std::size_t i = 0; i < n; ++i) {
    const double x = r(py::ssize_t(i));
    if (!(x > 0) || !std::isfinite(x))
      throw Bad_argument("vertex_density[" + std::to_string(i) + "] is not positive and finite");
    density[Mesh::Vertex_index(Mesh::size_type(i))] = x;
  }
}

py::tuple smooth(const py::object& vertices, const py::object& faces, const std::string& method,
                 const py::object& iterations_, const py::object& angle_iterations_, const py::object& lift_iterations_,
                 const py::object& stall_iterations_, const py::object& sweeps_per_iteration_, double max_step,
                 double convergence_tolerance,
                 double feature_epsilon, double feature_eta, const std::string& feature_detection, double sharp_angle,
                 bool do_project, bool preserve_volume, bool use_delaunay_flips, bool protect_smallest_angle,
                 bool local_step_cap, bool use_safety_constraints, const std::string& flip_guard,
                 double flip_dihedral_bound, std::optional<std::pair<double, double>> density_bounds,
                 bool seed_settings, std::optional<py::object> constrained_vertices,
                 std::optional<py::object> constrained_edges, std::optional<py::object> vertex_density,
                 const py::object& threads_, bool hausdorff) {
  const std::optional<int> iterations = int_keyword_or_none(iterations_, "iterations"),
                           angle_iterations = int_keyword_or_none(angle_iterations_, "angle_iterations"),
                           lift_iterations = int_keyword_or_none(lift_iterations_, "lift_iterations");
  const int stall_iterations = int_keyword(stall_iterations_, "stall_iterations"),
            sweeps_per_iteration = int_keyword(sweeps_per_iteration_, "sweeps_per_iteration"),
            threads = int_keyword(threads_, "threads");
  renka_cli::Settings st;
  st.method = method_of(method);
  if (iterations) st.number_of_iterations = *iterations;
  st.angle_iterations = angle_iterations;
  st.lift_iterations = lift_iterations;
  st.stall_iterations = stall_iterations;
  st.sweeps_per_iteration = sweeps_per_iteration;
  st.max_step = max_step;
  st.convergence_tolerance = convergence_tolerance;
  st.feature_epsilon = feature_epsilon;
  st.feature_eta = feature_eta;
  st.feature_detection = detection_of(feature_detection);
  st.sharp_angle = sharp_angle;
  st.do_project = do_project;
  st.preserve_volume = preserve_volume;
  st.use_Delaunay_flips = use_delaunay_flips;
  st.protect_smallest_angle = protect_smallest_angle;
  st.local_step_cap = local_step_cap;
  st.use_safety_constraints = use_safety_constraints;
  st.flip_guard = guard_of(flip_guard);
  st.flip_dihedral_bound = flip_dihedral_bound;
  st.density_bounds = density_bounds;
  st.number_of_threads = threads;
  // the library's own checks, as ValueError, before any work
  Renka::internal::check_settings(st);

  Mesh mesh = read_mesh(vertices, faces);
  renka_cli::Run_options ro;
  ro.seed_settings = seed_settings;
  if (constrained_vertices) {
    ro.constrained_vertices = mesh.add_property_map<Mesh::Vertex_index, bool>("v:renka-constrained", false).first;
    mark_vertices(*constrained_vertices, mesh, *ro.constrained_vertices);
  }
  if (constrained_edges) {
    ro.constrained_edges = mesh.add_property_map<Mesh::Edge_index, bool>("e:renka-constrained", false).first;
    mark_edges(*constrained_edges, mesh, *ro.constrained_edges);
  }
  if (vertex_density) {
    ro.densities = mesh.add_property_map<Mesh::Vertex_index, double>("v:renka-given-density", 1.0).first;
    read_densities(*vertex_density, mesh, *ro.densities);
  }
  nlohmann::json report;
  bool interrupted = false;
  {
    py::gil_scoped_release free;
    // the input for h as arrays (48 bytes a vertex), not a copy of the mesh, as the tool keeps it
    std::vector<Renka::internal::Vec3> original_points;
    std::vector<std::array<Renka::internal::Index, 3>> original_triangles;
    if (hausdorff) Renka::internal::mesh_arrays_of(mesh, original_points, original_triangles);
    const Renka::Mesh_quality before = Renka::mesh_quality(mesh);
    auto category = mesh.add_property_map<Mesh::Vertex_index, Renka::Vertex_category>("v:renka-category").first;
    // after each iteration: a Ctrl-C (or another signal's handler raising)
    // stops the run, and smooth() raises it
    auto visitor = [&interrupted](const Renka::Iteration_figures&) {
      py::gil_scoped_acquire gil;
      interrupted = PyErr_CheckSignals() != 0;
      return !interrupted;
    };
    const Renka::Smoothing_report rep = renka_cli::smooth_with_settings(mesh, st, ro, category, visitor);
    if (!interrupted) {
      auto density = mesh.add_property_map<Mesh::Vertex_index, double>("v:renka-density", 1.0).first;
      const Renka::Mesh_quality after = renka_cli::result_quality(mesh, st, density, ro.densities);
      std::optional<double> h, h_input;
      if (hausdorff) {
        double of_input = 0;
        h = Renka::internal::hausdorff_percent_of(std::move(original_points), std::move(original_triangles), mesh,
                                                  threads, &of_input);
        h_input = of_input;
      }
      const renka_cli::Run_description d{nullptr, nullptr, method, seed_settings, threads};
      report = renka_cli::report_json(d, rep, before, after, h, h_input);
    }
  }
  if (interrupted) throw py::error_already_set();  // the KeyboardInterrupt PyErr_CheckSignals set
  return py::make_tuple(vertex_array(mesh), face_array(mesh), to_python(report));
}

py::dict quality(const py::object& vertices, const py::object& faces) {
  const Mesh mesh = read_mesh(vertices, faces);
  Renka::Mesh_quality q;
  {
    py::gil_scoped_release free;
    q = Renka::mesh_quality(mesh);
  }
  return quality_dict(q);
}

double hausdorff(const py::object& v1, const py::object& f1, const py::object& v2, const py::object& f2) {
  const Mesh a = read_mesh(v1, f1), b = read_mesh(v2, f2);
  py::gil_scoped_release free;
  return Renka::hausdorff_percent(a, b);
}

/// The densities of a density method (curvature or feature size) at each vertex.
template <Renka::Method M>
py::array_t<double> densities(const py::object& vertices, const py::object& faces,
                              std::optional<std::pair<double, double>> bounds) {
  if (bounds && !Renka::internal::valid_density_bounds(bounds->first, bounds->second))
    throw Bad_argument("density_bounds must be (min, max) with 0 < min <= max, min finite");
  renka_cli::Settings st;
  st.method = M;
  st.density_bounds = bounds;
  Mesh mesh = read_mesh(vertices, faces);
  auto density = mesh.add_property_map<Mesh::Vertex_index, double>("v:renka-density", 1.0).first;
  {
    py::gil_scoped_release free;
    renka_cli::result_quality(mesh, st, density);
  }
  py::array_t<double> out(py::ssize_t(mesh.number_of_vertices()));
  auto w = out.mutable_unchecked<1>();
  for (auto v : mesh.vertices()) w(py::ssize_t(std::size_t(v))) = density[v];
  return out;
}

py::array_t<std::uint8_t> categorize(const py::object& vertices, const py::object& faces,
                                     const std::string& feature_detection, double sharp_angle, double feature_epsilon,
                                     double feature_eta, std::optional<py::object> constrained_vertices,
                                     std::optional<py::object> constrained_edges) {
  renka_cli::Settings st;
  st.feature_detection = detection_of(feature_detection);
  st.sharp_angle = sharp_angle;
  st.feature_epsilon = feature_epsilon;
  st.feature_eta = feature_eta;
  Renka::internal::check_settings(st);
  Mesh mesh = read_mesh(vertices, faces);
  auto cverts = mesh.add_property_map<Mesh::Vertex_index, bool>("v:renka-constrained", false).first;
  auto cedges = mesh.add_property_map<Mesh::Edge_index, bool>("e:renka-constrained", false).first;
  if (constrained_vertices) mark_vertices(*constrained_vertices, mesh, cverts);
  if (constrained_edges) mark_edges(*constrained_edges, mesh, cedges);
  auto category = mesh.add_property_map<Mesh::Vertex_index, Renka::Vertex_category>("v:renka-category").first;
  {
    py::gil_scoped_release free;
    const auto np = Renka::parameters::feature_detection(st.feature_detection)
                        .sharp_angle(st.sharp_angle)
                        .feature_epsilon(st.feature_epsilon)
                        .feature_eta(st.feature_eta)
                        .vertex_is_constrained_map(cverts);
    if (constrained_edges) Renka::categorize_vertices(mesh, category, np.edge_is_constrained_map(cedges));
    else Renka::categorize_vertices(mesh, category, np);
  }
  py::array_t<std::uint8_t> out(py::ssize_t(mesh.number_of_vertices()));
  auto w = out.mutable_unchecked<1>();
  for (auto v : mesh.vertices()) w(py::ssize_t(std::size_t(v))) = std::uint8_t(category[v]);
  return out;
}

}  // namespace

PYBIND11_MODULE(_renka, m) {
  m.doc() = "Renka's two simple methods for improving a triangle mesh surface, on NumPy arrays (see renka/__init__.pyi).";
  m.attr("__version__") = RENKA_VERSION;
  // bad meshes: renka.InvalidInput, a ValueError
  static py::exception<Renka::Invalid_input> invalid(m, "InvalidInput", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Renka::Invalid_input& e) {
      invalid(e.what());
    } catch (const renka_io::Bad_input& e) {
      invalid(e.what());
    } catch (const std::bad_alloc&) {
      PyErr_SetString(PyExc_MemoryError, "the mesh does not fit in memory");
    }
  });

  const renka_cli::Settings d;  // the library's defaults
  using py::arg;
  // the switches take True or False (NumPy's too), not any object: None once
  // meant False for do_project, whose default is True
  m.def("smooth", &smooth, arg("vertices"), arg("faces"), py::kw_only(), arg("method") = "hybrid",
        arg("iterations") = py::none(), arg("angle_iterations") = py::none(), arg("lift_iterations") = py::none(),
        arg("stall_iterations") = d.stall_iterations, arg("sweeps_per_iteration") = d.sweeps_per_iteration,
        arg("max_step") = d.max_step, arg("convergence_tolerance") = d.convergence_tolerance,
        arg("feature_epsilon") = d.feature_epsilon, arg("feature_eta") = d.feature_eta,
        arg("feature_detection") = "sharp_edges", arg("sharp_angle") = d.sharp_angle, arg("do_project").noconvert() = d.do_project,
        arg("preserve_volume").noconvert() = d.preserve_volume, arg("use_delaunay_flips").noconvert() = d.use_Delaunay_flips,
        arg("protect_smallest_angle").noconvert() = d.protect_smallest_angle, arg("local_step_cap").noconvert() = d.local_step_cap,
        arg("use_safety_constraints").noconvert() = d.use_safety_constraints, arg("flip_guard") = "dihedral",
        arg("flip_dihedral_bound") = d.flip_dihedral_bound, arg("density_bounds") = py::none(),
        arg("seed_settings").noconvert() = false, arg("constrained_vertices") = py::none(), arg("constrained_edges") = py::none(),
        arg("vertex_density") = py::none(), arg("threads") = d.number_of_threads, arg("hausdorff").noconvert() = false,
        "Improves the triangles of the mesh without changing its shape (Renka::smooth_mesh).\n\n"
        "Returns (vertices, faces, report): new float64 (n, 3) positions in the input's vertex order, int64\n"
        "(m, 3) faces after the flips in the input's face order, and the report of renka-smooth --report as a\n"
        "dict. The keywords are the library's named parameters with its defaults (None: chosen by method).\n"
        "ValueError for a bad array or option, renka.InvalidInput for a bad mesh. renka/__init__.pyi says more.");
  m.def("quality", &quality, arg("vertices"), arg("faces"), "q, alpha, gamma and sigma of the mesh, as a dict.");
  m.def("hausdorff", &hausdorff, arg("vertices1"), arg("faces1"), arg("vertices2"), arg("faces2"),
        "Symmetric Hausdorff distance between two meshes, in percent of the second one's bounding-box diagonal.");
  m.def("curvature_density", &densities<Renka::Method::curvature_density>, arg("vertices"), arg("faces"),
        py::kw_only(), arg("density_bounds") = py::none(),
        "The largest normal curvature at each vertex (seed 2.4), clamped to density_bounds.");
  m.def("feature_size_density", &densities<Renka::Method::feature_size_density>, arg("vertices"), arg("faces"),
        py::kw_only(), arg("density_bounds") = py::none(),
        "1 / LFS^2 at each vertex, LFS the distance to the nearer pole, clamped to density_bounds.");
  m.def("categorize", &categorize, arg("vertices"), arg("faces"), py::kw_only(),
        arg("feature_detection") = "sharp_edges", arg("sharp_angle") = d.sharp_angle,
        arg("feature_epsilon") = d.feature_epsilon, arg("feature_eta") = d.feature_eta,
        arg("constrained_vertices") = py::none(), arg("constrained_edges") = py::none(),
        "Each vertex's category before any move: 0 smooth, 1 crease, 2 corner, 3 fixed.");
}
