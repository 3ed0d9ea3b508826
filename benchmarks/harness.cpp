// The benchmark harness: the seed's data sets (as closely as CGAL's test meshes
// allow), our methods with the seed's settings and with the project's
// defaults, and CGAL 5.5's smoothers, measured alike in one run. Writes JSON
// lines for benchmarks/make_report.py and meshes for the renders.
//
//   renka-harness DATA_DIR OUT_DIR
#include "support/figures.h"
#include "support/generators.h"

#include <Renka/density.h>
#include <Renka/quality.h>
#include <Renka/smooth_mesh.h>

#include <CGAL/Polygon_mesh_processing/angle_and_area_smoothing.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/tangential_relaxation.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace PMP = CGAL::Polygon_mesh_processing;
namespace SMS = CGAL::Surface_mesh_simplification;
using Renka::Method;
using Renka_test::Mesh;
using json = nlohmann::json;
using V = Mesh::Vertex_index;
using E = Mesh::Edge_index;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Input {
  std::string name;
  Mesh mesh;
  bool closed = true;
  bool render = false;
  int bound = 30;  // upper bound on the iteration count when choosing it as the seed does
  bool all_methods = true;  // else the shape table's runs only: hybrid with and without the lift, the peers
  bool shape_render = false;  // write hybrid's and CGAL's angle smoothing's results for the CAD render page
};

using Renka_test::fraction_under_30;

Mesh decimate(Mesh m, std::size_t target_edges) {
  SMS::Count_stop_predicate<Mesh> stop(target_edges);
  SMS::edge_collapse(m, stop);
  m.collect_garbage();
  return m;
}

json measures(const Input& in, const Mesh& out, bool density_method, Method method) {
  Renka::Mesh_quality q;
  if (density_method) {
    Mesh copy = out;
    auto d = copy.add_property_map<V, double>("v:d", 1.0).first;
    if (method == Method::feature_size_density) Renka::feature_size_density(copy, d);
    else Renka::curvature_density(copy, d);
    q = Renka::mesh_quality(copy, Renka::parameters::vertex_density_map(d));
  } else {
    q = Renka::mesh_quality(out);
  }
  json j = {{"q", q.q_min}, {"alpha", q.alpha_min}, {"gamma", q.gamma_max}, {"sigma", q.sigma},
            {"h", Renka::hausdorff_percent(in.mesh, out)}, {"feature", Renka::feature_distance_percent(in.mesh, out)},
            {"f30", fraction_under_30(out)}, {"triangles", q.triangles}, {"folds", q.folded_edges}};
  if (in.closed) {
    const double v0 = PMP::volume(in.mesh), v1 = PMP::volume(out);
    j["volume_change"] = v0 != 0 ? (v1 - v0) / v0 : 0.0;
  }
  return j;
}

struct Ours {
  std::string label;
  Method method;
  bool var_density = false;  // then 5 angle-based iterations (seed Table 5)
  bool no_lift = false;      // without the worst-triangle stage (defaults only: the seed's has none)
};

template <typename NP>
Renka::Smoothing_report run_ours(Mesh& m, const Ours& o, const NP& np, int iterations, int angle_iterations) {
  // hybrid: its angle phase; Var. density: a density method, then 5 angle-based iterations
  const int angle = o.method == Method::hybrid ? angle_iterations : (o.var_density ? 5 : 0);
  const auto base = np.method(o.method).number_of_iterations(iterations).angle_iterations(angle);
  return o.no_lift ? Renka::smooth_mesh(m, base.lift_iterations(0)) : Renka::smooth_mesh(m, base);
}

json history_json(const Renka::Smoothing_report& r) {
  json h = json::array();
  for (const auto& f : r.history)
    h.push_back({{"alpha", f.alpha_min}, {"gamma", f.gamma_max}, {"sigma", f.sigma}, {"corners", f.corners},
                 {"creases", f.creases}, {"flips", f.flips}});
  return h;
}

std::string slug(const std::string& s) {
  std::string o;
  for (char c : s) o += (std::isalnum(static_cast<unsigned char>(c)) ? c : '-');
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: renka-harness DATA_DIR OUT_DIR\n";
    return 1;
  }
  const std::string data = argv[1], out_dir = argv[2];
  std::filesystem::create_directories(out_dir + "/meshes");
  std::ofstream runs(out_dir + "/runs.jsonl");
  auto load = [&](const std::string& name) {
    Mesh m;
    if (!CGAL::IO::read_polygon_mesh(data + "/" + name, m) || m.is_empty()) {
      std::cerr << "renka-harness: cannot read " << data << "/" << name << "\n";
      std::exit(2);
    }
    return m;
  };

  std::vector<Input> inputs;
  inputs.push_back({"square", Renka_test::random_square(580, 80, 1), false, true, 30});
  inputs.push_back({"sphere", Renka_test::random_sphere(422, 1), true, true, 60});
  const Mesh elephant = load("elephant.off"), fandisk = load("fandisk.off");
  inputs.push_back({"elephant-1336", decimate(elephant, 3 * 1336 + 12), true, true, 20});  // genus 3
  inputs.push_back({"fandisk-3049", decimate(fandisk, 3 * 3049 - 6), true, true, 100});
  inputs.push_back({"elephant", elephant, true, false, 20});
  inputs.push_back({"fandisk", fandisk, true, false, 30});
  for (const char* extra : {"cow.off", "bones.off", "anchor.off", "mech-holes-shark.off", "elephant-with-holes.off"}) {
    Mesh m = load(extra);
    const bool closed = CGAL::is_closed(m);
    inputs.push_back({std::string(extra).substr(0, std::string(extra).size() - 4), m, closed, false, 30});
  }
  // the shape table: more CAD parts and scans, hybrid and the peers only
  for (const char* extra : {"joint.off", "rotor.off", "part.off", "couplingdown.off", "femur.off", "hand.off", "camel.off"}) {
    Mesh m = load(extra);
    const bool closed = CGAL::is_closed(m);
    inputs.push_back({std::string(extra).substr(0, std::string(extra).size() - 4), m, closed, false, 30, false});
  }
  for (Input& in : inputs)
    in.shape_render = in.name == "fandisk" || in.name == "anchor" || in.name == "joint" || in.name == "rotor" ||
                      in.name == "part" || in.name == "mech-holes-shark";
  for (auto& in : inputs) {
    CGAL::IO::write_polygon_mesh(out_dir + "/meshes/" + slug(in.name) + "__input.off", in.mesh,
                                 CGAL::parameters::stream_precision(17));
    for (const char* count : {"fixed", "chosen"}) {
      json j = {{"input", in.name}, {"method", "None"}, {"settings", "input"}, {"count", count}, {"nit", 0}, {"seconds", 0.0}};
      j.update(measures(in, in.mesh, false, Method::uniform_area));
      runs << j.dump() << "\n";
    }
  }

  const std::vector<Ours> ours = {{"Laplacian", Method::laplacian},
                                  {"S-ODT", Method::sodt},
                                  {"Angle-based", Method::angle_based},
                                  {"Uniform area", Method::uniform_area},
                                  {"Hybrid", Method::hybrid},
                                  {"Hybrid without lift", Method::hybrid, false, true},
                                  {"Curvature density", Method::curvature_density},
                                  {"Feature-size density", Method::feature_size_density},
                                  {"Var. density", Method::curvature_density, true}};
  const auto seed_np = Renka::parameters::seed_settings();
  const auto defaults_np = Renka::parameters::protect_smallest_angle(true);
  int done = 0;
  auto progress = [&](const std::string& what) {
    std::fprintf(stderr, "[%3d] %s\n", ++done, what.c_str());
  };

  for (const Input& in : inputs) {
    for (const Ours& o : ours) {
      if (in.name == "square" && (o.method == Method::curvature_density || o.method == Method::feature_size_density))
        continue;  // seed Table 1: constant curvature, no density method
      if (!in.all_methods && o.method != Method::hybrid) continue;
      for (int settings = 0; settings < 2; ++settings) {
        if ((o.no_lift || !in.all_methods) && settings == 0) continue;
        const std::string set = settings == 0 ? "seed" : "defaults";
        auto body = [&](const auto& np) {
          // fixed count: 30 iterations (hybrid: 30 + 5)
          Mesh fixed = in.mesh;
          auto t0 = std::chrono::steady_clock::now();
          const auto rf = run_ours(fixed, o, np, 30, 5);
          const double wall = seconds_since(t0);
          json j = {{"input", in.name},    {"method", o.label},           {"settings", set},
                    {"count", "fixed"},    {"nit", rf.iterations},        {"seconds", wall},
                    {"profile", {{"density", rf.seconds_density}, {"flips", rf.flips ? rf.seconds_flips : 0.0},
                                 {"smoothing", rf.seconds_smoothing}, {"total", rf.seconds_total}}},
                    {"history", history_json(rf)}};
          j.update(measures(in, fixed, o.method == Method::curvature_density || o.method == Method::feature_size_density, o.method));
          runs << j.dump() << "\n";
          // chosen as the seed does: the iteration count up to the bound with the best alpha
          // (hybrid: the angle-based count after the area phase; the defaults pick it themselves)
          Mesh chosen = in.mesh;
          int nit = 0;
          t0 = std::chrono::steady_clock::now();
          Renka::Smoothing_report rc;
          if (settings == 1) {
            rc = run_ours(chosen, o, np, in.bound, 5);
            nit = rc.returned_iteration;
          } else if (o.method == Method::hybrid) {
            double best = -1;
            for (int k = 1; k <= 10; ++k) {
              Mesh m = in.mesh;
              run_ours(m, o, np, in.bound, k);
              const double a = Renka::mesh_quality(m).alpha_min;
              if (a > best) { best = a; nit = k; chosen = m; }
            }
          } else {
            Mesh probe = in.mesh;
            const auto rp = run_ours(probe, o, np, in.bound, 5);
            double best = -1;
            for (std::size_t k = 0; k < rp.history.size(); ++k)
              if (rp.history[k].alpha_min > best) { best = rp.history[k].alpha_min; nit = int(k) + 1; }
            if (o.var_density) nit = std::max(1, nit - 5);  // the density phase; the 5 angle iterations follow
            rc = run_ours(chosen, o, np, nit, 5);
          }
          json c = {{"input", in.name}, {"method", o.label}, {"settings", set}, {"count", "chosen"},
                    {"nit", nit},       {"seconds", seconds_since(t0)}};
          c.update(measures(in, chosen, o.method == Method::curvature_density || o.method == Method::feature_size_density, o.method));
          runs << c.dump() << "\n";
          if (in.render || (in.shape_render && settings == 1 && o.method == Method::hybrid && !o.no_lift))
            CGAL::IO::write_polygon_mesh(out_dir + "/meshes/" + slug(in.name) + "__" + slug(o.label) + "__" + set + ".off",
                                         chosen, CGAL::parameters::stream_precision(17));
          progress(in.name + " / " + o.label + " / " + set + ": alpha " + std::to_string(c["alpha"].get<double>()));
        };
        if (settings == 0) body(seed_np);
        else body(defaults_np);
      }
    }

    // CGAL's smoothers, sharp edges detected at 60 degrees for all of them
    struct Peer {
      std::string label;
      std::function<void(Mesh&, Mesh::Property_map<E, bool>)> one_iteration;
    };
    std::vector<Peer> peers = {
        {"CGAL angle smoothing",
         [](Mesh& m, Mesh::Property_map<E, bool> ecm) {
           PMP::angle_and_area_smoothing(m, CGAL::parameters::number_of_iterations(1).use_area_smoothing(false)
                                                .edge_is_constrained_map(ecm));
         }},
#ifdef CGAL_PMP_USE_CERES_SOLVER
        {"CGAL angle and area smoothing",
         [](Mesh& m, Mesh::Property_map<E, bool> ecm) {
           PMP::angle_and_area_smoothing(m, CGAL::parameters::number_of_iterations(1).edge_is_constrained_map(ecm));
         }},
#endif
        {"CGAL tangential relaxation",
         [](Mesh& m, Mesh::Property_map<E, bool> ecm) {
           PMP::tangential_relaxation(m, CGAL::parameters::number_of_iterations(1).edge_is_constrained_map(ecm));
         }},
        {"CGAL isotropic remeshing (L = 0)",
         [](Mesh& m, Mesh::Property_map<E, bool> ecm) {
           PMP::isotropic_remeshing(faces(m), 0.0, m,
                                    CGAL::parameters::number_of_iterations(1).edge_is_constrained_map(ecm).protect_constraints(true));
         }}};
    for (const Peer& p : peers) {
      Mesh m = in.mesh;
      auto ecm = m.add_property_map<E, bool>("e:sharp", false).first;
      PMP::detect_sharp_edges(m, 60.0, ecm);
      Mesh best = m;
      double best_alpha = Renka::mesh_quality(m).alpha_min;
      int best_nit = 0;
      json hist = json::array();
      const auto t0 = std::chrono::steady_clock::now();
      double t_fixed = 0;
      for (int k = 1; k <= std::max(30, in.bound); ++k) {
        p.one_iteration(m, ecm);
        const auto q = Renka::mesh_quality(m);
        hist.push_back({{"alpha", q.alpha_min}, {"gamma", q.gamma_max}, {"sigma", q.sigma}});
        if (k <= in.bound && q.alpha_min > best_alpha) {
          best_alpha = q.alpha_min;
          best = m;
          best_nit = k;
        }
        if (k == 30) {
          t_fixed = seconds_since(t0);
          json j = {{"input", in.name}, {"method", p.label}, {"settings", "CGAL"}, {"count", "fixed"},
                    {"nit", 30},        {"seconds", t_fixed}, {"history", hist}};
          j.update(measures(in, m, false, Method::uniform_area));
          runs << j.dump() << "\n";
        }
      }
      json c = {{"input", in.name}, {"method", p.label}, {"settings", "CGAL"}, {"count", "chosen"},
                {"nit", best_nit},  {"seconds", t_fixed * best_nit / 30.0}};
      c.update(measures(in, best, false, Method::uniform_area));
      runs << c.dump() << "\n";
      if (in.render || (in.shape_render && p.label == "CGAL angle smoothing"))
        CGAL::IO::write_polygon_mesh(out_dir + "/meshes/" + slug(in.name) + "__" + slug(p.label) + "__CGAL.off", best,
                                     CGAL::parameters::stream_precision(17));
      progress(in.name + " / " + p.label + ": alpha " + std::to_string(best_alpha));
    }
  }

  // the seed's timing paragraph: 10 uniform-area iterations on large random spheres
  for (std::size_t n : {25000, 50000, 100000, 200000}) {
    const Mesh s = Renka_test::random_sphere(n, 99);
    for (int settings = 0; settings < 2; ++settings) {
      Mesh m = s;
      const auto t0 = std::chrono::steady_clock::now();
      const auto r = settings == 0 ? Renka::smooth_mesh(m, seed_np.method(Method::uniform_area).number_of_iterations(10))
                                   : Renka::smooth_mesh(m, defaults_np.method(Method::uniform_area).number_of_iterations(10));
      const double wall = seconds_since(t0);
      json j = {{"input", "sphere-" + std::to_string(n / 1000) + "K"}, {"method", "Uniform area"},
                {"settings", settings == 0 ? "seed" : "defaults"}, {"count", "timing"}, {"nit", r.iterations},
                {"seconds", wall}, {"vertices", n}};
      runs << j.dump() << "\n";
      progress("timing sphere " + std::to_string(n) + " (" + (settings == 0 ? "seed" : "defaults") + "): " +
               std::to_string(wall / r.iterations) + " s per iteration");
    }
  }
  return 0;
}
