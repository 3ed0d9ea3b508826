// renka-smooth: command-line front end of Renka::smooth_mesh.
#include "huge_pages.h"
#include "smooth_run.h"

#include <Renka/version.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <climits>
#include <csignal>
#include <memory>
#include <utility>
#include <vector>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace {

/// While it lives, a write to a closed pipe or past the file size limit
/// (ulimit -f) fails with EPIPE or EFBIG, which the writers report (exit 3
/// with the reason), rather than ending the process by SIGPIPE or SIGXFSZ
/// with no word.
class Write_signals_ignored {
 public:
  Write_signals_ignored() : pipe_(std::signal(SIGPIPE, SIG_IGN)), size_(std::signal(SIGXFSZ, SIG_IGN)) {}
  ~Write_signals_ignored() {
    std::signal(SIGPIPE, pipe_);
    std::signal(SIGXFSZ, size_);
  }
  /// SIGPIPE stays ignored after this guard (the summary after the commit).
  void keep_pipe_ignored() { pipe_ = SIG_IGN; }
  Write_signals_ignored(const Write_signals_ignored&) = delete;
  Write_signals_ignored& operator=(const Write_signals_ignored&) = delete;

 private:
  void (*pipe_)(int);
  void (*size_)(int);
};

// the defaults are the library's (Renka::internal::Settings), printed from there
std::string usage_text() {
  const Renka::internal::Settings d;
  auto num = [](double x) {
    std::ostringstream o;
    o << x;
    return o.str();
  };
  return "usage: renka-smooth INPUT OUTPUT [options]   (options may come anywhere; after -- none)\n"
         "  --method M            laplacian | sodt | angle | area | hybrid | curvature | feature-size\n"
         "                        (default hybrid)\n"
         "  --iterations N        upper bound on outer iterations of the main phase (default " +
         num(d.number_of_iterations) +
         "; 0: none at all)\n"
         "  --angle-iterations M  angle-based iterations after the main phase: of hybrid (default " +
         num(Renka::internal::default_angle_iterations(Renka::Method::hybrid)) +
         "),\n"
         "                        of curvature or feature-size (default " +
         num(Renka::internal::default_angle_iterations(Renka::Method::curvature_density)) +
         "; 5 gives the seed's \"Var. density\")\n"
         "  --lift-iterations L   iterations of the worst-triangle stage that ends the run: after\n"
         "                        hybrid and angle (default " +
         num(Renka::internal::default_lift_iterations(Renka::Method::hybrid)) + "), after the others (default " +
         num(Renka::internal::default_lift_iterations(Renka::Method::uniform_area)) + ")\n"
         "  --stall K             a phase ends after K iterations without progress (default " +
         num(d.stall_iterations) + "; 0: never)\n"
         "  --sweeps S            smoothing sweeps per iteration (default " +
         num(d.sweeps_per_iteration) +
         "); from the second on, a sweep that moves no\n"
         "                        vertex by more than the tolerance ends them\n"
         "  --epsilon E --eta H   feature saliency weights of the structure tensor (default " +
         num(d.feature_epsilon) + ", " + num(d.feature_eta) +
         ")\n"
         "  --sharp-angle DEG     features: the edges whose faces' normals differ by more than DEG\n"
         "                        degrees (default " + num(d.sharp_angle) + "); creases slide along them, corners stay\n"
         "  --features FILE       features: the edges of FILE, one pair of vertex indices (0-based,\n"
         "                        as in INPUT) per line; '#' starts a comment\n"
         "  --structure-tensor    no feature edges: categorize by the shape-weighted structure tensor\n"
         "                        every sweep (the releases before 0.2)\n"
         "  --no-project          do not project moved vertices back onto the input surface\n"
         "  --no-flips            no Delaunay edge flips\n"
         "  --preserve-volume     keep the enclosed volume (implies --no-flips)\n"
         "  --max-step F          largest move per sweep, fraction of the mean triangle diameter (default " +
         num(d.max_step) +
         "):\n"
         "                        of the main and angle-based phases; the worst-triangle stage takes its own\n"
         "                        steps (--lift-iterations 0: none)\n"
         "  --tolerance T         convergence tolerance, same unit (default " +
         num(d.convergence_tolerance) +
         ")\n"
         "  --seed-settings       the seed paper's exact rules: plain structure tensor, no guards,\n"
         "                        seed flip bypass, global step cap, no worst-triangle stage, no stall\n"
         "  --threads N           1: sweeps in storage order (default " +
         num(d.number_of_threads) +
         "); N > 1 or 0 (all cores):\n"
         "                        multicolour sweeps, the worst-triangle stage in levels and\n"
         "                        flips by blocks on N threads\n"
         "  --density-bounds MIN MAX  clamp of the computed densities (curvature, feature-size)\n"
         "  --write-density       with a .ply OUTPUT: store each vertex's density and category\n"
         "                        (0 smooth, 1 crease, 2 corner, 3 fixed) as vertex properties\n"
         "  --report FILE.json    write the quality and timing report ('-': to standard output)\n"
         "  --in-place            allow OUTPUT to be INPUT (still written atomically)\n"
         "  --quiet               print nothing on success\n"
         "  --version             print the version\n"
         "an option's value may also follow '=': --iterations=5\n"
         "exit status: 0 success, 1 usage error, 2 bad input, 3 an output cannot be written,\n"
         "4 the result failed its check (a fault of renka-smooth: please report it)\n"
         "(with 1 to 4 nothing is written: OUTPUT and the report go through temporaries)\n";
}

using renka_cli::Usage_error;
using renka_cli::parse_double;
using renka_cli::parse_int;

struct Options {
  std::string input, output, report;
  Renka::internal::Settings s;  // the library's defaults
  std::string method_name = "hybrid";
  std::string features;  // --features FILE
  bool seed_settings = false, quiet = false, write_density = false, in_place = false;
};

Options parse(int argc, char** argv) {
  Options o;
  std::vector<bool> attached;
  const std::vector<std::string> args = renka_cli::split_arguments(argc, argv, &attached);
  const int n = int(args.size());
  // options without a value: `--quiet=1` is an error, not a stray positional argument
  for (int i = 0; i + 1 < n; ++i) {
    if (!attached[i + 1]) continue;
    for (const char* f : {"--help", "--version", "--write-density", "--in-place", "--no-flips", "--no-project",
                          "--structure-tensor", "--preserve-volume", "--seed-settings", "--quiet"})
      if (args[i] == f) throw Usage_error(args[i] + " takes no value");
    if (args[i] == "--density-bounds") throw Usage_error("--density-bounds takes two values: --density-bounds MIN MAX");
  }
  std::vector<std::string> positional;
  bool tensor_given = false, sharp_given = false, bounds_given = false;
  const std::map<std::string, Renka::Method>& methods = renka_cli::methods_by_name();
  for (int i = 0; i < n; ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= n) throw Usage_error(a + " needs a value");
      return args[++i].c_str();
    };
    if (a == "--") {  // the end of the options: INPUT and OUTPUT may start with '-'
      positional.insert(positional.end(), args.begin() + i + 1, args.end());
      break;
    }
    if (a == "--help" || a == "-h" || a == "--version") {
      const Write_signals_ignored quiet_failure;
      if (a == "--version") std::cout << "renka-smooth " << RENKA_VERSION << "\n";
      else std::cout << usage_text();
      std::cout.flush();
      if (!std::cout) {  // a full disk or a closed pipe
        std::cerr << "renka-smooth: cannot write to standard output\n";
        std::exit(3);
      }
      std::exit(0);
    }
    else if (a == "--method") {
      o.method_name = value();
      auto it = methods.find(o.method_name);
      if (it == methods.end()) throw Usage_error("unknown method '" + o.method_name + "'");
      o.s.method = it->second;
    }
    else if (a == "--iterations") o.s.number_of_iterations = parse_int(a, value(), 0);
    else if (a == "--angle-iterations") o.s.angle_iterations = parse_int(a, value(), 0);
    else if (a == "--stall") o.s.stall_iterations = parse_int(a, value(), 0);
    else if (a == "--lift-iterations") o.s.lift_iterations = parse_int(a, value(), 0);
    else if (a == "--density-bounds") {
      bounds_given = true;
      const double lo = parse_double(a, value()), hi = parse_double(a, value());
      if (!Renka::internal::valid_density_bounds(lo, hi))
        throw Usage_error("--density-bounds needs 0 < MIN <= MAX, MIN finite");
      o.s.density_bounds = std::make_pair(lo, hi);
    }
    else if (a == "--write-density") o.write_density = true;
    else if (a == "--in-place") o.in_place = true;
    else if (a == "--sweeps") o.s.sweeps_per_iteration = parse_int(a, value(), 1);
    else if (a == "--threads") o.s.number_of_threads = parse_int(a, value(), 0);
    else if (a == "--epsilon") o.s.feature_epsilon = parse_double(a, value());
    else if (a == "--eta") o.s.feature_eta = parse_double(a, value());
    else if (a == "--max-step") o.s.max_step = parse_double(a, value());
    else if (a == "--tolerance") o.s.convergence_tolerance = parse_double(a, value());
    else if (a == "--no-flips") o.s.use_Delaunay_flips = false;
    else if (a == "--no-project") o.s.do_project = false;
    else if (a == "--structure-tensor") {
      o.s.feature_detection = Renka::Feature_detection::shape_weighted;
      tensor_given = true;
    } else if (a == "--sharp-angle") {
      sharp_given = true;
      o.s.sharp_angle = parse_double(a, value());
      if (!(o.s.sharp_angle >= 0 && o.s.sharp_angle <= 180)) throw Usage_error("--sharp-angle needs 0 <= DEG <= 180");
      o.s.feature_detection = Renka::Feature_detection::sharp_edges;
    }
    else if (a == "--features") {
      o.features = value();
      if (o.features.empty()) throw Usage_error("--features needs a file name");
    }
    else if (a == "--preserve-volume") o.s.preserve_volume = true;
    else if (a == "--seed-settings") o.seed_settings = true;
    else if (a == "--report") {
      o.report = value();
      if (o.report.empty()) throw Usage_error("--report needs a file name (or - for standard output)");
    }
    else if (a == "--quiet") o.quiet = true;
    else if (a.size() > 1 && a[0] == '-') throw Usage_error("unknown option '" + a + "'");
    else positional.push_back(a);
  }
  if (positional.size() != 2) throw Usage_error("expected INPUT and OUTPUT");
  o.input = positional[0];
  o.output = positional[1];
  if (o.input.empty()) throw Usage_error("INPUT is an empty name");
  if (o.s.feature_epsilon < 0 || o.s.feature_eta < 0) throw Usage_error("--epsilon and --eta must be >= 0");
  if (!(o.s.max_step > 0)) throw Usage_error("--max-step must be positive");
  if (o.s.convergence_tolerance < 0) throw Usage_error("--tolerance must be >= 0");
  // options that would be read over, or of which the last would win, without a word
  if (tensor_given && sharp_given)
    throw Usage_error("--structure-tensor and --sharp-angle choose the features two ways: give one");
  if (bounds_given && o.s.method != Renka::Method::curvature_density && o.s.method != Renka::Method::feature_size_density)
    throw Usage_error("--density-bounds clamps the densities of --method curvature and feature-size, not of " +
                      o.method_name);
  if (o.write_density && renka_cli::lower_extension(o.output) != "ply")
    throw Usage_error("--write-density needs a .ply OUTPUT");
  if (!renka_cli::supported_extension(renka_cli::lower_extension(o.output)))
    throw Usage_error("cannot write '" + o.output + "': the extension must be .off .obj .ply .stl or .ts");
  return o;
}

void print_quality(const char* label, const Renka::Mesh_quality& q) {
  std::fprintf(stderr, "%-7s q_min %.3f  alpha_min %6.2f  gamma_max %6.2f  sigma %6.2f%%  folded edges %zu\n", label,
               q.q_min, q.alpha_min, q.gamma_max, q.sigma, q.folded_edges);
}

}  // namespace

namespace {

using renka_cli::install_cleanup;
using renka_cli::Signals_held;

/// Refuses a report that names the INPUT or the OUTPUT, and an OUTPUT that is
/// the INPUT (unless --in-place): by the files they name once links are
/// followed, or one file under two names (renka_cli::same_file).
void check_paths(const Options& o) {
  using renka_cli::same_file;
  char buf[PATH_MAX + 1];
  const std::string input = ::realpath(o.input.c_str(), buf) ? std::string(buf) : o.input;
  const std::string output = renka_cli::target_of(o.output);
  renka_cli::check_writable(o.output, output);  // now, not after the run
  if (!o.in_place && same_file(output, input))
    throw Usage_error("OUTPUT is the INPUT file; refusing to overwrite it (--in-place allows it)");
  const std::string features = o.features.empty() ? std::string() : ::realpath(o.features.c_str(), buf) ? std::string(buf) : o.features;
  if (!features.empty() && same_file(output, features)) throw Usage_error("OUTPUT is the --features file; refusing to overwrite it");
  if (o.report.empty() || o.report == "-") return;
  const std::string report = renka_cli::target_of(o.report);
  renka_cli::check_writable(o.report, report);
  if (same_file(report, input)) throw Usage_error("--report names the INPUT file; refusing to overwrite it");
  if (same_file(report, output)) throw Usage_error("--report names the OUTPUT file");
  if (!features.empty() && same_file(report, features)) throw Usage_error("--report names the --features file; refusing to overwrite it");
}

/// Wall-clock seconds of the tool's steps around the library's run (each a Stopwatch's total).
struct Tool_seconds {
  double read = 0, quality = 0, hausdorff = 0, write = 0;
};

nlohmann::json report_json(const Options& o, const Renka::Smoothing_report& rep, const Renka::Mesh_quality& before,
                           const Renka::Mesh_quality& after, double h, double h_input, const Tool_seconds& t) {
  const renka_cli::Run_description d{o.input, o.output, o.method_name, o.seed_settings, o.s.number_of_threads};
  nlohmann::json j = renka_cli::report_json(d, rep, before, after, h, h_input);
  j["tool_seconds"] = {{"read", t.read}, {"quality", t.quality}, {"hausdorff", t.hausdorff}, {"write", t.write}};
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  install_cleanup();
  Options o;
  try {
    o = parse(argc, argv);
    check_paths(o);
  } catch (const Usage_error& e) {
    std::cerr << "renka-smooth: " << e.what() << " (renka-smooth --help lists the options)\n";
    return 1;
  } catch (const renka_cli::Write_error& e) {
    std::cerr << "renka-smooth: " << e.what() << "\n";
    return 3;
  }
  renka_cli::Mesh mesh;
  std::string ts_coordinate_system;  // of a TS input, for a TS output
  Tool_seconds tool;
  try {
    const Renka::internal::Stopwatch watch(tool.read);
    renka_cli::read_mesh(o.input, mesh, &ts_coordinate_system);
  } catch (const renka_cli::Bad_input& e) {
    std::cerr << "renka-smooth: " << o.input << ": " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "renka-smooth: " << o.input << ": the mesh does not fit in memory\n";
    return 2;
  }
  // the Hausdorff figure can cost more than the smoothing (a vertex of high
  // valence): only with --report, and only then a copy of the input is kept,
  // its positions and triangles (48 bytes a vertex, a Surface_mesh's 130)
  const bool with_h = !o.report.empty();
  std::vector<Renka::internal::Vec3> original_points;
  std::vector<std::array<Renka::internal::Index, 3>> original_triangles;
  if (with_h) Renka::internal::mesh_arrays_of(mesh, original_points, original_triangles);
  const Renka::Mesh_quality before = [&] {
    const Renka::internal::Stopwatch watch(tool.quality);
    return Renka::mesh_quality(mesh);
  }();
  const bool progress = !o.quiet && ::isatty(2);

  const Renka::internal::Settings& st = o.s;
  auto category = mesh.add_property_map<renka_cli::Mesh::Vertex_index, Renka::Vertex_category>(
                          "renka:category", Renka::Vertex_category::fixed).first;
  const auto visitor = [progress](const Renka::Iteration_figures& f) {
    if (progress) std::fprintf(stderr, "\riteration %3d  alpha_min %6.2f  flips %6zu", f.iteration, f.alpha_min, f.flips);
  };
  Renka::Smoothing_report rep;
  try {
    renka_cli::Run_options ro;
    ro.seed_settings = o.seed_settings;
    if (!o.features.empty()) {
      ro.constrained_edges = mesh.add_property_map<renka_cli::Mesh::Edge_index, bool>("e:renka-feature", false).first;
      renka_cli::read_feature_edges(o.features, mesh, *ro.constrained_edges);
    }
    rep = renka_cli::smooth_with_settings(mesh, st, ro, category, visitor);
  } catch (const Renka::Invalid_input& e) {
    std::cerr << "renka-smooth: " << o.input << ": " << e.what() << "\n";
    return 2;
  } catch (const renka_cli::Bad_input& e) {  // the features file
    std::cerr << "renka-smooth: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "renka-smooth: " << o.input << ": the run does not fit in memory\n";
    return 2;
  }
  if (progress) std::fprintf(stderr, "\n");
  // the densities of the result (for sigma and --write-density): computed on it
  auto density = mesh.add_property_map<renka_cli::Mesh::Vertex_index, double>("v:density", 1.0).first;
  Renka::Mesh_quality after;
  double h = 0, h_input = 0;
  try {  // a fault of the library's result ends the run here, before anything is written
    {
      const Renka::internal::Stopwatch watch(tool.quality);
      after = renka_cli::result_quality(mesh, st, density);
    }
    const Renka::internal::Stopwatch watch(tool.hausdorff);
    if (with_h)
      h = Renka::internal::hausdorff_percent_of(std::move(original_points), std::move(original_triangles), mesh,
                                                o.s.number_of_threads, &h_input);
  } catch (const Renka::internal::Too_many_cells& e) {
    // the feature-size density refused the result's points for lying near a
    // few lines, as the input's lay: the input's fault (with --iterations 0,
    // which computes no density in the run, they are the input's own points)
    std::cerr << "renka-smooth: " << o.input << ": the densities of the result cannot be measured, nothing is written: "
              << e.what() << "\n";
    return 2;
  } catch (const Renka::Invalid_input& e) {
    std::cerr << "renka-smooth: the result of the run is not a valid mesh, nothing is written: " << e.what() << "\n";
    return 4;
  } catch (const std::bad_alloc&) {
    std::cerr << "renka-smooth: the figures of the result do not fit in memory; nothing is written\n";
    return 2;
  }

  auto cat_out = mesh.add_property_map<renka_cli::Mesh::Vertex_index, std::uint8_t>("v:category", 0).first;
  for (auto v : mesh.vertices()) cat_out[v] = std::uint8_t(category[v]);
  mesh.remove_property_map(category);
  if (!o.write_density) {
    mesh.remove_property_map(density);
    mesh.remove_property_map(cat_out);
  }
  try {
    // both files through temporaries; renamed only when both are written
    Write_signals_ignored quiet_failure;
    renka_cli::Atomic_file out(o.output, 0);
    {
      const Renka::internal::Stopwatch watch(tool.write);
      renka_cli::write_mesh(out, renka_cli::lower_extension(o.output), mesh, o.write_density, ts_coordinate_system);
    }
    std::unique_ptr<renka_cli::Atomic_file> report;
    if (!o.report.empty() && o.report != "-") {
      report = std::make_unique<renka_cli::Atomic_file>(o.report, 1);
      report->stream() << renka_cli::report_text(report_json(o, rep, before, after, h, h_input, tool), 2) << "\n";
      report->finish(true);
    }
    // the report on standard output before OUTPUT is committed: a full disk
    // or a closed pipe there fails the run (status 3) with nothing written
    if (o.report == "-") {
      std::cout << renka_cli::report_text(report_json(o, rep, before, after, h, h_input, tool), 2) << std::endl;
      if (!std::cout) throw renka_cli::Write_error("cannot write the report to standard output");
    }
    {
      // the renames with the asynchronous signals held (on any thread), so
      // that none falls between them; once the files are in place, a closed
      // standard error (the summary below) no longer ends the run with SIGPIPE
      const Signals_held held;
      out.commit();
      if (report) report->commit();
      quiet_failure.keep_pipe_ignored();
    }
  } catch (const renka_cli::Write_error& e) {
    std::cerr << "renka-smooth: " << e.what() << "\n";
    return 3;
  }
  if (!o.quiet) {
    // STL lists triangles only: a vertex on no face is not in the file (a
    // reader makes the same mesh less that vertex, so the file is written)
    if (renka_cli::lower_extension(o.output) == "stl") {
      const auto isolated = std::count_if(mesh.vertices().begin(), mesh.vertices().end(),
                                          [&](renka_cli::Mesh::Vertex_index v) { return mesh.is_isolated(v); });
      if (isolated > 0)
        std::fprintf(stderr, "note: STL holds no vertex without a face: %lld of the %zu vertices are not in %s\n",
                     (long long)isolated, std::size_t(mesh.number_of_vertices()), o.output.c_str());
    }
    print_quality("input", before);
    print_quality("output", after);
    std::string hs;
    if (with_h) {
      char b[128];
      std::snprintf(b, sizeof b, ", h %.3f%%", h);
      hs = b;
      // the seed's h is in percent of the result's own diagonal: where that
      // is not near the input's, the input's too (a result thrown far away)
      if (!(std::fabs(h_input - h) <= 0.1 * h)) {
        std::snprintf(b, sizeof b, " (%.3g%% of the input's diagonal)", h_input);
        hs += b;
      }
    }
    std::fprintf(stderr, "%d iterations%s, %zu flips kept of %zu, %zu corners, %zu creases%s, %.3f s\n",
                 rep.iterations, rep.converged ? " (converged)" : "", rep.kept_flips, rep.flips, rep.corners,
                 rep.creases, hs.c_str(), rep.seconds_total);
    if (rep.iterations == 0)
      std::fprintf(stderr, "no iterations asked for: the input is written unchanged\n");
    else
      std::fprintf(stderr, "phases: %s\n", rep.stop_reason.c_str());
    if (rep.returned_iteration == 0 && rep.iterations > 0)
      std::fprintf(stderr, "returned the input: no iterate raised the smallest angle of the triangles that can change\n");
    else if (rep.returned_iteration < rep.iterations)
      std::fprintf(stderr, "returned iteration %d, the one with the largest smallest angle\n", rep.returned_iteration);
  }
  return 0;
}
