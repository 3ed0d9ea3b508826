// One run of Renka::smooth_mesh from a Settings record, and its report as
// JSON: shared by renka-smooth and the Python module, so that both run and
// report the same thing for the same options.
#ifndef RENKA_SRC_SMOOTH_RUN_H
#define RENKA_SRC_SMOOTH_RUN_H

#include "mesh_io.h"

#include <Renka/density.h>  // also makes Method::feature_size_density available
#include <Renka/quality.h>
#include <Renka/smooth_mesh.h>

#include <nlohmann/json.hpp>

#include <map>
#include <optional>
#include <string>

namespace renka_cli {

using Settings = Renka::internal::Settings;
using Category_map = Mesh::Property_map<Mesh::Vertex_index, Renka::Vertex_category>;
using Edge_flags = Mesh::Property_map<Mesh::Edge_index, bool>;
using Vertex_flags = Mesh::Property_map<Mesh::Vertex_index, bool>;
using Vertex_values = Mesh::Property_map<Mesh::Vertex_index, double>;

/// The methods by the names the tool and the Python module give them.
inline const std::map<std::string, Renka::Method>& methods_by_name() {
  static const std::map<std::string, Renka::Method> m = {
      {"laplacian", Renka::Method::laplacian},       {"sodt", Renka::Method::sodt},
      {"angle", Renka::Method::angle_based},         {"area", Renka::Method::uniform_area},
      {"hybrid", Renka::Method::hybrid},             {"curvature", Renka::Method::curvature_density},
      {"feature-size", Renka::Method::feature_size_density}};
  return m;
}

/// What a run is asked for beyond the Settings.
struct Run_options {
  bool seed_settings = false;                // Renka::parameters::seed_settings() on top
  std::optional<Edge_flags> constrained_edges;
  std::optional<Vertex_flags> constrained_vertices;
  std::optional<Vertex_values> densities;  // fixed densities (vertex_density_map)
};

/// Smooths `mesh` with every option of `st` (and of `ro`), writing the
/// categories of the returned iterate into `category`; `visitor` sees each
/// iteration. Throws what smooth_mesh throws.
template <typename Visitor>
Renka::Smoothing_report smooth_with_settings(Mesh& mesh, const Settings& st, const Run_options& ro,
                                             Category_map category, Visitor visitor) {
  auto np = Renka::parameters::method(st.method)
                .number_of_iterations(st.number_of_iterations)
                .angle_iterations(st.angle_iterations.value_or(Renka::internal::default_angle_iterations(st.method)))
                .sweeps_per_iteration(st.sweeps_per_iteration)
                .stall_iterations(st.stall_iterations)
                .lift_iterations(st.lift_iterations.value_or(Renka::internal::default_lift_iterations(st.method)))
                .feature_epsilon(st.feature_epsilon)
                .feature_eta(st.feature_eta)
                .max_step(st.max_step)
                .convergence_tolerance(st.convergence_tolerance)
                .use_Delaunay_flips(st.use_Delaunay_flips)
                .preserve_volume(st.preserve_volume)
                .do_project(st.do_project)
                .feature_detection(st.feature_detection)
                .sharp_angle(st.sharp_angle)
                .protect_smallest_angle(st.protect_smallest_angle)
                .local_step_cap(st.local_step_cap)
                .flip_guard(st.flip_guard)
                .flip_dihedral_bound(st.flip_dihedral_bound)
                .use_safety_constraints(st.use_safety_constraints)
                .check_validity(st.check_validity)
                .number_of_threads(st.number_of_threads)
                .vertex_category_map(category)
                .iteration_visitor(visitor);
  // the optional parameters, each given only when set (their defaults depend on the method)
  auto with_densities = [&](const auto& p) {
    if (ro.densities) return Renka::smooth_mesh(mesh, p.vertex_density_map(*ro.densities));
    return Renka::smooth_mesh(mesh, p);
  };
  auto with_vertices = [&](const auto& p) {
    if (ro.constrained_vertices) return with_densities(p.vertex_is_constrained_map(*ro.constrained_vertices));
    return with_densities(p);
  };
  auto with_edges = [&](const auto& p) {
    if (ro.constrained_edges) return with_vertices(p.edge_is_constrained_map(*ro.constrained_edges));
    return with_vertices(p);
  };
  auto with_bounds = [&](const auto& p) {
    if (st.density_bounds) return with_edges(p.density_bounds(*st.density_bounds));
    return with_edges(p);
  };
  return ro.seed_settings ? with_bounds(np.seed_settings()) : with_bounds(np);
}

/// The densities a density method gives `mesh` (1 for the other methods),
/// or the run's fixed ones when `given`, and its quality measured with them.
inline Renka::Mesh_quality result_quality(const Mesh& mesh, const Settings& st,
                                          Mesh::Property_map<Mesh::Vertex_index, double> density,
                                          const std::optional<Vertex_values>& given = std::nullopt) {
  if (!st.density_method()) return Renka::mesh_quality(mesh);
  if (given) {
    for (auto v : mesh.vertices()) density[v] = (*given)[v];
    return Renka::mesh_quality(mesh, Renka::parameters::vertex_density_map(density));
  }
  const bool curvature = st.method == Renka::Method::curvature_density;
  if (st.density_bounds) {
    const auto np = Renka::parameters::density_bounds(*st.density_bounds);
    if (curvature) Renka::curvature_density(mesh, density, np);
    else Renka::feature_size_density(mesh, density, np);
  } else if (curvature) {
    Renka::curvature_density(mesh, density);
  } else {
    Renka::feature_size_density(mesh, density);
  }
  return Renka::mesh_quality(mesh, Renka::parameters::vertex_density_map(density));
}

inline nlohmann::json quality_json(const Renka::Mesh_quality& q) {
  return {{"q_min", q.q_min}, {"q_mean", q.q_mean},   {"alpha_min", q.alpha_min}, {"gamma_max", q.gamma_max},
          {"sigma", q.sigma}, {"triangles", q.triangles}, {"degenerate", q.degenerate},
          {"folded_edges", q.folded_edges}};
}

/// The report as JSON text: a file name that is not UTF-8 (Linux allows any
/// bytes but / and NUL) has its invalid bytes replaced by U+FFFD, since JSON
/// text holds Unicode only.
inline std::string report_text(const nlohmann::json& j, int indent = -1) {
  return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

/// What the report says of where the run came from.
struct Run_description {
  nlohmann::json input_file, output_file;  // names, or null
  std::string method_name;
  bool seed_settings = false;
  int threads = 1;
};

/// The report of a run (the tool's --report, the Python module's dict); `h`
/// is the Hausdorff figure (seed: in percent of the result's diagonal) and
/// `h_input` the same distance in percent of the input's, null when not measured.
inline nlohmann::json report_json(const Run_description& d, const Renka::Smoothing_report& rep,
                                  const Renka::Mesh_quality& before, const Renka::Mesh_quality& after,
                                  const std::optional<double>& h, const std::optional<double>& h_input) {
  nlohmann::json j;
  j["input_file"] = d.input_file;
  j["output_file"] = d.output_file;
  j["method"] = d.method_name;
  j["seed_settings"] = d.seed_settings;
  j["threads"] = d.threads;
  j["input"] = quality_json(before);
  j["output"] = quality_json(after);
  j["output"]["hausdorff_percent"] = h ? nlohmann::json(*h) : nlohmann::json();
  j["output"]["hausdorff_input_percent"] = h_input ? nlohmann::json(*h_input) : nlohmann::json();
  j["iterations"] = rep.iterations;
  j["converged"] = rep.converged;
  j["stop_reason"] = rep.stop_reason;
  j["flips"] = rep.flips;
  j["kept_flips"] = rep.kept_flips;
  j["corners"] = rep.corners;
  j["creases"] = rep.creases;
  j["rejected_moves"] = rep.rejected_moves;
  j["returned_iteration"] = rep.returned_iteration;
  j["seconds"] = {{"total", rep.seconds_total},
                  {"smoothing", rep.seconds_smoothing},
                  {"flips", rep.seconds_flips},
                  {"density", rep.seconds_density}};
  nlohmann::json hist = nlohmann::json::array();
  for (const auto& f : rep.history)
    hist.push_back({{"iteration", f.iteration}, {"alpha_min", f.alpha_min}, {"gamma_max", f.gamma_max},
                    {"sigma", f.sigma}, {"corners", f.corners}, {"creases", f.creases}, {"flips", f.flips},
                    {"max_displacement", f.max_displacement}, {"rejected_moves", f.rejected_moves}});
  j["history"] = hist;
  return j;
}

}  // namespace renka_cli

#endif
