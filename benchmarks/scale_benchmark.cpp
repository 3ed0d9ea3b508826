// The library at scale, one configuration per process (peak memory is per
// process): a random sphere of N vertices, then one run of ours with the
// given method, iterations and threads, or one of CGAL's smoothers. Prints one
// JSON line: seconds by phase (set-up is the total less the others), peak
// resident memory and its growth over the mesh alone, in bytes per vertex,
// and the result's smallest angle.
//
//   scale_benchmark N WHAT [iterations=3] [threads=1] [order=random]
//     WHAT: defaults | area (uniform area, no angle or worst-triangle stage) |
//           area-seed (the same with the seed's settings: no projection onto
//           the input, no safety constraints) |
//           floor (what no uniform-area iteration can do without, on flat
//           arrays in Morton order: the seed's bare area step in two sweeps,
//           with and without each move's projection onto the input, and the
//           exact Delaunay test of every edge once; no categorization, step
//           cap, guard, flip or bookkeeping) |
//           cgal-relax (tangential_relaxation) | cgal-angle (angle_and_area_smoothing, angle only)
//     order: random (the sphere's points in the order drawn) or hilbert (the
//            vertices renumbered along a Hilbert curve, faces by first vertex)
//   scale_benchmark N write FILE.off [order=random]: writes the sphere (17 digits), for the tool
//
// benchmarks/scale.sh runs the configurations of issue "speed at scale" and
// sets the ratios side by side.
#include "support/generators.h"

#include <Renka/internal/mesh_arrays.h>
#include <Renka/internal/predicates.h>
#include <Renka/internal/relocation.h>
#include <Renka/internal/surface_model.h>
#include <Renka/quality.h>
#include <Renka/smooth_mesh.h>

#include <CGAL/Polygon_mesh_processing/angle_and_area_smoothing.h>
#include <CGAL/Polygon_mesh_processing/tangential_relaxation.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <malloc.h>
#include <string>

namespace PMP = CGAL::Polygon_mesh_processing;
using Renka_test::Mesh;

namespace {

/// A field of /proc/self/status in bytes (VmRSS, VmHWM), 0 when unknown.
double status_bytes(const std::string& field) {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == field + ":") {
      double kib = 0;
      in >> kib;
      return kib * 1024.0;
    }
    std::getline(in, key);
  }
  return 0;
}

/// Resets the peak resident size to the current one (Linux 4.0 and later).
void reset_peak() { std::ofstream("/proc/self/clear_refs") << "5"; }

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The mesh with its vertices in Hilbert order and its faces sorted by their vertices.
Mesh hilbert_ordered(const Mesh& in) {
  std::vector<Renka_test::Point> pts;
  for (auto v : in.vertices()) pts.push_back(in.point(v));
  std::vector<std::size_t> order(pts.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  using Pmap = CGAL::Pointer_property_map<Renka_test::Point>::type;
  CGAL::hilbert_sort(order.begin(), order.end(),
                     CGAL::Spatial_sort_traits_adapter_3<Renka_test::K, Pmap>(CGAL::make_property_map(pts)));
  std::vector<std::size_t> rank(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) rank[order[i]] = i;
  std::vector<std::array<std::size_t, 3>> tris;
  for (auto f : in.faces()) {
    std::array<std::size_t, 3> t;
    int k = 0;
    for (auto v : vertices_around_face(in.halfedge(f), in)) t[k++] = rank[v.idx()];
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    tris.push_back(t);
  }
  std::sort(tris.begin(), tris.end());
  Mesh out;
  std::vector<Renka_test::Vertex> vs;
  for (std::size_t i : order) vs.push_back(out.add_vertex(pts[i]));
  for (const auto& t : tris) out.add_face(vs[t[0]], vs[t[1]], vs[t[2]]);
  return out;
}

/// The floor of a uniform-area iteration (WHAT = floor): seconds per
/// iteration, over `iterations`, of two Gauss-Seidel sweeps of the seed's area step alone (eq. (1) normal, the
/// minimiser of section 2.2 in the tangent plane, the move capped as in
/// section 3 at 0.05 times the mean triangle diameter), of the same sweeps
/// with each move projected onto the input (Surface_model, as the defaults
/// do), and of one exact Delaunay test (the filtered predicate of Lawson's
/// flips) of every interior edge at the positions the projected sweeps left
/// (one pass).
/// The vertices in Morton order, as the run numbers a large mesh. Prints
/// one JSON line.
int run_floor(const Mesh& in, int iterations, const std::string& order_name) {
  namespace RI = Renka::internal;
  std::vector<RI::Vec3> pos0;
  for (auto v : in.vertices()) pos0.push_back(RI::Vec3(in.point(v).x(), in.point(v).y(), in.point(v).z()));
  const std::vector<RI::Index> order = RI::morton_order(pos0);
  std::vector<RI::Index> rank(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) rank[order[k]] = RI::Index(k);
  std::vector<RI::Vec3> pos(pos0.size());
  for (std::size_t k = 0; k < order.size(); ++k) pos[k] = pos0[order[k]];
  // the 1-rings, outward, and the triangles, in the new numbers, as the run makes them
  struct Whole {
    bool selected(Mesh::Face_index) const { return true; }
    bool movable(std::size_t) const { return true; }
  };
  std::vector<Mesh::Vertex_index> verts(order.size());
  for (auto v : in.vertices()) verts[rank[v.idx()]] = v;
  RI::Mesh_arrays m;
  m.pos = pos;
  RI::build_connectivity(in, [&](Mesh::Vertex_index v) { return rank[v.idx()]; }, verts, Whole(), m);
  const auto &ring_begin = m.ring_begin, &ring = m.ring;
  // each edge once, from its smaller end, in space order as the flips' corner
  // table holds them: ab with the apexes before and after b in a's ring
  std::vector<std::array<RI::Index, 4>> quads;
  for (RI::Index a = 0; a < RI::Index(pos.size()); ++a)
    for (RI::Index e = ring_begin[a], n = ring_begin[a + 1] - e, k = 0; k < n; ++k)
      if (ring[e + k] > a) quads.push_back({a, ring[e + k], ring[e + (k + n - 1) % n], ring[e + (k + 1) % n]});
  const RI::Surface_model model(pos, m.tri, {}, true);
  const double cap = 0.05 * RI::compute_figures(m, nullptr).mean_diameter;
  std::vector<RI::Vec3> p;
  auto sweeps = [&](bool projected) {
    p = pos;
    std::vector<RI::Index> home(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) home[i] = model.face_at(RI::Index(i));
    const auto t0 = std::chrono::steady_clock::now();
    for (int sweep = 0; sweep < 2 * iterations; ++sweep)
      for (std::size_t i = 0; i < p.size(); ++i) {
        const RI::Ring r{p.data(), ring.data() + ring_begin[i], int(ring_begin[i + 1] - ring_begin[i])};
        const RI::Vec3 p0 = p[i];
        RI::Vec3 nsum;
        for (int k = 0; k < r.n; ++k) nsum += RI::area_vector(p0, r(k), r(r.next(k)));
        const double l = RI::norm(nsum);
        if (!(l > 0)) continue;
        RI::Vec3 e1, e2;
        RI::normal_basis((1.0 / l) * nsum, e1, e2);
        RI::Vec3 d = RI::area_step_plane(p0, r, e1, e2, RI::Unit_weight{});
        const double len = RI::norm(d);
        if (len > cap) d *= cap / len;
        const RI::Vec3 v = p0 + d;
        p[i] = projected && home[i] != RI::no_index ? model.project_to_surface(v, home[i]) : v;
      }
    return seconds_since(t0) / iterations;
  };
  const double bare = sweeps(false), projected = sweeps(true);
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t bad = 0;
  for (const auto& q : quads) bad += RI::should_flip(p[q[0]], p[q[1]], p[q[2]], p[q[3]]);
  const double delaunay = seconds_since(t0);
  std::printf(
      "{\"vertices\": %zu, \"what\": \"floor\", \"order\": \"%s\", \"threads\": 1, \"iterations\": %d, \"sweeps_bare\": %.4f, \"sweeps_projected\": %.4f, "
      "\"delaunay_test\": %.4f, \"per_iteration\": %.4f, \"edges\": %zu, \"not_delaunay\": %zu}\n",
      pos.size(), order_name.c_str(), iterations, bare, projected, delaunay, projected + delaunay, quads.size(), bad);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: scale_benchmark N defaults|area|area-seed|floor|cgal-relax|cgal-angle [iterations] [threads]\n");
    return 1;
  }
  const std::size_t n = std::strtoul(argv[1], nullptr, 10);
  const std::string what = argv[2];
  if (what == "write") {
    if (argc < 4) return 1;
    Mesh m = Renka_test::random_sphere(n, 42);
    if (argc > 4 && std::string(argv[4]) == "hilbert") m = hilbert_ordered(m);
    return CGAL::IO::write_polygon_mesh(argv[3], m, CGAL::parameters::stream_precision(17)) ? 0 : 1;
  }
  const int iterations = argc > 3 ? std::atoi(argv[3]) : 3;
  const int threads = argc > 4 ? std::atoi(argv[4]) : 1;
  const std::string order = argc > 5 ? argv[5] : "random";

  auto t0 = std::chrono::steady_clock::now();
  Mesh m = Renka_test::random_sphere(n, 42);
  if (order == "hilbert") m = hilbert_ordered(m);
  const double generate = seconds_since(t0);
  malloc_trim(0);  // the hull's memory back to the system: the baseline is the mesh
  reset_peak();
  const double rss_mesh = status_bytes("VmRSS");

  if (what == "floor") return run_floor(m, std::max(1, iterations), order);
  Renka::Smoothing_report r;
  t0 = std::chrono::steady_clock::now();
  if (what == "defaults") {
    r = Renka::smooth_mesh(m, Renka::parameters::number_of_iterations(iterations).number_of_threads(threads));
  } else if (what == "area" || what == "area-seed") {
    const auto area = Renka::parameters::method(Renka::Method::uniform_area)
                          .number_of_iterations(iterations)
                          .lift_iterations(0)
                          .convergence_tolerance(0.0)
                          .stall_iterations(0)
                          .number_of_threads(threads);
    r = what == "area" ? Renka::smooth_mesh(m, area)
                       : Renka::smooth_mesh(m, area.do_project(false).use_safety_constraints(false));
  } else if (what == "cgal-relax") {
    PMP::tangential_relaxation(m, CGAL::parameters::number_of_iterations(iterations));
  } else if (what == "cgal-angle") {
    PMP::angle_and_area_smoothing(m, CGAL::parameters::number_of_iterations(iterations).use_area_smoothing(false));
  } else {
    std::fprintf(stderr, "scale_benchmark: unknown configuration %s\n", what.c_str());
    return 1;
  }
  const double total = seconds_since(t0);
  const double peak = status_bytes("VmHWM");
  // the result's smallest angle: runs that moved differently (one thread's
  // sweeps against the multicolour ones) may face different work after
  const double alpha = Renka::mesh_quality(m).alpha_min;
  const double setup = r.seconds_total - r.seconds_density - r.seconds_smoothing - r.seconds_flips;
  // ours: the sweeps, flips and densities of one outer iteration, set-up apart; CGAL's: the whole call
  const bool ours = what == "defaults" || what == "area" || what == "area-seed";
  const double per_iteration =
      ours ? (r.seconds_smoothing + r.seconds_flips + r.seconds_density) / std::max(1, r.iterations) : total / iterations;
  std::printf(
      "{\"vertices\": %zu, \"what\": \"%s\", \"iterations\": %d, \"ran\": %d, \"threads\": %d, \"seconds\": %.4f, "
      "\"per_iteration\": %.4f, \"sweeps\": %.4f, \"flips\": %.4f, \"density\": %.4f, \"setup\": %.4f, "
      "\"order\": \"%s\", \"generate\": %.2f, \"peak_bytes\": %.0f, \"bytes_per_vertex_beyond_mesh\": %.1f, "
      "\"alpha_min\": %.2f}\n",
      std::size_t(m.number_of_vertices()), what.c_str(), iterations, ours ? r.iterations : iterations, threads, total,
      per_iteration, r.seconds_smoothing, r.seconds_flips,
      r.seconds_density, setup, order.c_str(), generate, peak, (peak - rss_mesh) / double(n), alpha);
  return 0;
}
