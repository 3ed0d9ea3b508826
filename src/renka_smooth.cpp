// renka-smooth: command-line front end of Renka::smooth_mesh.
#include "mesh_io.h"

#include <Renka/quality.h>
#include <Renka/smooth_mesh.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <nlohmann/json.hpp>

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace {

const char* const usage_text =
    "usage: renka-smooth INPUT OUTPUT [options]\n"
    "  --method M            laplacian | sodt | angle | area | hybrid | curvature | feature-size\n"
    "                        (default hybrid)\n"
    "  --iterations N        outer iterations (hybrid: of the area phase; default 30)\n"
    "  --angle-iterations M  angle-based iterations after the area phase of hybrid (default 5);\n"
    "                        given with curvature or feature-size, M angle-based iterations follow\n"
    "                        them (the seed's \"Var. density\")\n"
    "  --sweeps S            smoothing sweeps per iteration (default 2)\n"
    "  --epsilon E --eta H   feature saliency weights of the structure tensor (default 2, 2)\n"
    "  --no-flips            no Delaunay edge flips\n"
    "  --preserve-volume     keep the enclosed volume (implies --no-flips)\n"
    "  --max-step F          largest move per sweep, fraction of the mean triangle diameter (0.05)\n"
    "  --tolerance T         convergence tolerance, same unit (0.005)\n"
    "  --seed-settings       the seed paper's exact rules: plain structure tensor, no guards,\n"
    "                        seed flip bypass, global step cap\n"
    "  --threads N           1: sweeps in storage order (default); N > 1 or 0 (all cores):\n"
    "                        multicolour sweeps on N threads\n"
    "  --density-bounds MIN MAX  clamp of the computed densities (curvature, feature-size)\n"
    "  --write-density       with a .ply OUTPUT: store each vertex's density and category\n"
    "                        (0 smooth, 1 crease, 2 corner, 3 fixed) as vertex properties\n"
    "  --report FILE.json    write the quality and timing report\n"
    "  --in-place            allow OUTPUT to be INPUT (still written atomically)\n"
    "  --quiet               print nothing on success\n"
    "exit status: 0 success, 1 usage error, 2 bad input (nothing is written)\n";

struct Usage_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Options {
  std::string input, output, report;
  Renka::Method method = Renka::Method::hybrid;
  std::string method_name = "hybrid";
  int iterations = 30, angle_iterations = 5, sweeps = 2, threads = 1;
  double epsilon = 2, eta = 2, max_step = 0.05, tolerance = 0.005;
  bool flips = true, preserve_volume = false, seed_settings = false, quiet = false;
  bool angle_iterations_given = false, write_density = false, bounds_given = false, in_place = false;
  double density_min = 0, density_max = 0;
};

double parse_double(const std::string& flag, const char* s) {
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  if (end == s || *end != '\0' || !std::isfinite(v)) throw Usage_error(flag + " needs a number, got '" + s + "'");
  return v;
}

int parse_int(const std::string& flag, const char* s, int lo) {
  char* end = nullptr;
  const long v = std::strtol(s, &end, 10);
  if (end == s || *end != '\0' || v < lo || v > 1000000000L)
    throw Usage_error(flag + " needs an integer >= " + std::to_string(lo) + ", got '" + s + "'");
  return int(v);
}

Options parse(int argc, char** argv) {
  Options o;
  std::vector<std::string> positional;
  const std::map<std::string, Renka::Method> methods = {
      {"laplacian", Renka::Method::laplacian},       {"sodt", Renka::Method::sodt},
      {"angle", Renka::Method::angle_based},         {"area", Renka::Method::uniform_area},
      {"hybrid", Renka::Method::hybrid},             {"curvature", Renka::Method::curvature_density},
      {"feature-size", Renka::Method::feature_size_density}};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) throw Usage_error(a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") { std::cout << usage_text; std::exit(0); }
    else if (a == "--method") {
      o.method_name = value();
      auto it = methods.find(o.method_name);
      if (it == methods.end()) throw Usage_error("unknown method '" + o.method_name + "'");
      o.method = it->second;
    }
    else if (a == "--iterations") o.iterations = parse_int(a, value(), 0);
    else if (a == "--angle-iterations") {
      o.angle_iterations = parse_int(a, value(), 0);
      o.angle_iterations_given = true;
    }
    else if (a == "--density-bounds") {
      o.density_min = parse_double(a, value());
      o.density_max = parse_double(a, value());
      if (!(o.density_min > 0) || !(o.density_max >= o.density_min))
        throw Usage_error("--density-bounds needs 0 < MIN <= MAX");
      o.bounds_given = true;
    }
    else if (a == "--write-density") o.write_density = true;
    else if (a == "--in-place") o.in_place = true;
    else if (a == "--sweeps") o.sweeps = parse_int(a, value(), 1);
    else if (a == "--threads") o.threads = parse_int(a, value(), 0);
    else if (a == "--epsilon") o.epsilon = parse_double(a, value());
    else if (a == "--eta") o.eta = parse_double(a, value());
    else if (a == "--max-step") o.max_step = parse_double(a, value());
    else if (a == "--tolerance") o.tolerance = parse_double(a, value());
    else if (a == "--no-flips") o.flips = false;
    else if (a == "--preserve-volume") o.preserve_volume = true;
    else if (a == "--seed-settings") o.seed_settings = true;
    else if (a == "--report") o.report = value();
    else if (a == "--quiet") o.quiet = true;
    else if (a.size() > 1 && a[0] == '-') throw Usage_error("unknown option '" + a + "'");
    else positional.push_back(a);
  }
  if (positional.size() != 2) throw Usage_error("expected INPUT and OUTPUT");
  o.input = positional[0];
  o.output = positional[1];
  if (o.epsilon < 0 || o.eta < 0) throw Usage_error("--epsilon and --eta must be >= 0");
  if (!(o.max_step > 0)) throw Usage_error("--max-step must be positive");
  if (o.tolerance < 0) throw Usage_error("--tolerance must be >= 0");
  if (o.write_density && renka_cli::lower_extension(o.output) != "ply")
    throw Usage_error("--write-density needs a .ply OUTPUT");
  if (!renka_cli::supported_extension(renka_cli::lower_extension(o.output)))
    throw Usage_error("cannot write '" + o.output + "': the extension must be .off .obj .ply .stl or .ts");
  struct stat si, so;
  if (!o.in_place && ::stat(o.input.c_str(), &si) == 0 && ::stat(o.output.c_str(), &so) == 0 &&
      si.st_dev == so.st_dev && si.st_ino == so.st_ino)
    throw Usage_error("OUTPUT is the INPUT file; refusing to overwrite it (--in-place allows it)");
  return o;
}

nlohmann::json quality_json(const Renka::Mesh_quality& q) {
  return {{"q_min", q.q_min}, {"q_mean", q.q_mean},   {"alpha_min", q.alpha_min}, {"gamma_max", q.gamma_max},
          {"sigma", q.sigma}, {"triangles", q.triangles}, {"degenerate", q.degenerate}};
}

void print_quality(const char* label, const Renka::Mesh_quality& q) {
  std::fprintf(stderr, "%-7s q_min %.3f  alpha_min %6.2f  gamma_max %6.2f  sigma %6.2f%%\n", label, q.q_min,
               q.alpha_min, q.gamma_max, q.sigma);
}

}  // namespace

extern "C" void on_signal(int sig) {
  // leave no partial output: the input is never written, the temporary goes
  const char* tmp = renka_cli::pending_temporary();
  if (tmp[0]) ::unlink(tmp);
  ::_exit(128 + sig);
}

int main(int argc, char** argv) {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  Options o;
  try {
    o = parse(argc, argv);
  } catch (const Usage_error& e) {
    std::cerr << "renka-smooth: " << e.what() << "\n" << usage_text;
    return 1;
  }
  renka_cli::Mesh mesh;
  try {
    renka_cli::read_mesh(o.input, mesh);
  } catch (const renka_cli::Bad_input& e) {
    std::cerr << "renka-smooth: " << o.input << ": " << e.what() << "\n";
    return 2;
  }
  const renka_cli::Mesh original = mesh;
  const Renka::Mesh_quality before = Renka::mesh_quality(mesh);
  const bool progress = !o.quiet && ::isatty(2);

  auto np = Renka::parameters::method(o.method)
                .number_of_iterations(o.iterations)
                .angle_iterations(o.angle_iterations)
                .sweeps_per_iteration(o.sweeps)
                .feature_epsilon(o.epsilon)
                .feature_eta(o.eta)
                .max_step(o.max_step)
                .convergence_tolerance(o.tolerance)
                .use_Delaunay_flips(o.flips)
                .preserve_volume(o.preserve_volume)
                .number_of_threads(o.threads)
                .iteration_visitor([progress](const Renka::Iteration_figures& f) {
                  if (progress)
                    std::fprintf(stderr, "\riteration %3d  alpha_min %6.2f  flips %6zu", f.iteration, f.alpha_min,
                                 f.flips);
                });
  auto category = mesh.add_property_map<renka_cli::Mesh::Vertex_index, Renka::Vertex_category>(
                          "renka:category", Renka::Vertex_category::fixed).first;
  const bool density_method =
      o.method == Renka::Method::curvature_density || o.method == Renka::Method::feature_size_density;
  const std::pair<double, double> bounds(o.density_min, o.density_max);
  Renka::Smoothing_report rep;
  try {
    auto run = [&](const auto& params) {
      auto with_maps = params.vertex_category_map(category);
      if (o.bounds_given) return Renka::smooth_mesh(mesh, with_maps.density_bounds(bounds));
      return Renka::smooth_mesh(mesh, with_maps);
    };
    if (o.seed_settings)
      rep = run(np.feature_detection(Renka::Feature_detection::structure_tensor)
                    .use_safety_constraints(false)
                    .protect_smallest_angle(false)
                    .local_step_cap(false)
                    .flip_guard(Renka::Flip_guard::seed));
    else
      rep = run(np);
    if (density_method && o.angle_iterations_given && o.angle_iterations > 0) {
      // the seed's "Var. density": angle-based iterations on the graded mesh
      const Renka::Smoothing_report more = run(np.method(Renka::Method::angle_based).number_of_iterations(o.angle_iterations));
      rep.append(more);
    }
  } catch (const Renka::Invalid_input& e) {
    std::cerr << "renka-smooth: " << o.input << ": " << e.what() << "\n";
    return 2;
  }
  if (progress) std::fprintf(stderr, "\n");
  // the densities of the result (for sigma and --write-density): computed on it
  auto density = mesh.add_property_map<renka_cli::Mesh::Vertex_index, double>("v:density", 1.0).first;
  if (density_method) {
    const bool curv = o.method == Renka::Method::curvature_density;
    if (o.bounds_given && curv) Renka::curvature_density(mesh, density, Renka::parameters::density_bounds(bounds));
    else if (curv) Renka::curvature_density(mesh, density);
    else if (o.bounds_given) Renka::feature_size_density(mesh, density, Renka::parameters::density_bounds(bounds));
    else Renka::feature_size_density(mesh, density);
  }
  const Renka::Mesh_quality after =
      density_method ? Renka::mesh_quality(mesh, Renka::parameters::vertex_density_map(density)) : Renka::mesh_quality(mesh);
  const double h = Renka::hausdorff_percent(original, mesh);

  auto cat_out = mesh.add_property_map<renka_cli::Mesh::Vertex_index, std::uint8_t>("v:category", 0).first;
  for (auto v : mesh.vertices()) cat_out[v] = std::uint8_t(category[v]);
  mesh.remove_property_map(category);
  if (!o.write_density) {
    mesh.remove_property_map(density);
    mesh.remove_property_map(cat_out);
  }
  try {
    renka_cli::write_mesh_atomically(o.output, mesh, o.write_density);
  } catch (const std::exception& e) {
    std::cerr << "renka-smooth: " << e.what() << "\n";
    return 2;
  }
  if (!o.report.empty()) {
    nlohmann::json j;
    j["input_file"] = o.input;
    j["output_file"] = o.output;
    j["method"] = o.method_name;
    j["seed_settings"] = o.seed_settings;
    j["threads"] = o.threads;
    j["input"] = quality_json(before);
    j["output"] = quality_json(after);
    j["output"]["hausdorff_percent"] = h;
    j["iterations"] = rep.iterations;
    j["converged"] = rep.converged;
    j["flips"] = rep.flips;
    j["corners"] = rep.corners;
    j["creases"] = rep.creases;
    j["rejected_moves"] = rep.rejected_moves;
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
    std::ofstream out(o.report);
    out << j.dump(2) << "\n";
    if (!out) {
      std::cerr << "renka-smooth: cannot write report " << o.report << "\n";
      return 2;
    }
  }
  if (!o.quiet) {
    print_quality("input", before);
    print_quality("output", after);
    std::fprintf(stderr, "%d iterations%s, %zu flips, %zu corners, %zu creases, h %.3f%%, %.3f s\n", rep.iterations,
                 rep.converged ? " (converged)" : "", rep.flips, rep.corners, rep.creases, h, rep.seconds_total);
  }
  return 0;
}
