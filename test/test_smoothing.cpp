// Property and quality tests of Renka::smooth_mesh over generated meshes and
// CGAL's own test meshes (libcgal-demo, unpacked by scripts/fetch-data.sh).
#include "support/figures.h"
#include "support/generators.h"
#include "../src/mesh_io.h"

#include <Renka/categorize_vertices.h>
#include <Renka/density.h>
#include <Renka/quality.h>
#include <Renka/smooth_mesh.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <limits>
#include <sstream>
#include <string>

namespace PMP = CGAL::Polygon_mesh_processing;
using Renka::Method;
using Renka_test::K;
using Renka_test::Mesh;
using V = Mesh::Vertex_index;

namespace {

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

Mesh load_cgal_mesh(const std::string& name) {
  const std::string path = std::string(RENKA_DATA_DIR) + "/" + name;
  Mesh m;
  const bool ok = std::ifstream(path).good() && CGAL::IO::read_polygon_mesh(path, m);
  if (!ok)
    ADD_FAILURE() << "cannot read " << path << ": run scripts/fetch-data.sh (it unpacks libcgal-demo's meshes)";
  return m;
}

const std::vector<Method> all_core_methods = {Method::laplacian, Method::sodt, Method::angle_based,
                                              Method::uniform_area, Method::hybrid};

std::string method_name(Method m) {
  switch (m) {
    case Method::laplacian: return "laplacian";
    case Method::sodt: return "sodt";
    case Method::angle_based: return "angle";
    case Method::uniform_area: return "area";
    case Method::hybrid: return "hybrid";
    default: return "density";
  }
}

bool same_bits(const K::Point_3& a, const K::Point_3& b) {
  const double x[3] = {a.x(), a.y(), a.z()}, y[3] = {b.x(), b.y(), b.z()};
  return std::memcmp(x, y, sizeof x) == 0;
}

long euler(const Mesh& m) { return long(m.number_of_vertices()) - long(m.number_of_edges()) + long(m.number_of_faces()); }

// The triangles of `m` whose normal does not face along the sum of
// `normal_at` at their corners (normals of the input, by vertex).
template <typename NormalAt>
std::size_t turned_against(const Mesh& m, const NormalAt& normal_at) {
  std::size_t t = 0;
  for (auto f : m.faces()) {
    const auto h = m.halfedge(f);
    const V a = m.source(h), b = m.target(h), c = m.target(m.next(h));
    const K::Vector_3 n = CGAL::cross_product(m.point(b) - m.point(a), m.point(c) - m.point(a));
    t += !(n * (normal_at(a) + normal_at(b) + normal_at(c)) > 0);
  }
  return t;
}

// Invariants every run must keep: counts and topology, fixed vertices to the
// bit, finite coordinates, no triangle turned against the input's normals at
// its vertices, smallest angle not lowered.
void check_invariants(const Mesh& in, const Mesh& out, const std::function<bool(V)>& fixed, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(in.number_of_vertices(), out.number_of_vertices());
  ASSERT_EQ(in.number_of_faces(), out.number_of_faces());
  EXPECT_EQ(euler(in), euler(out));
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(out));
  Mesh copy = in;
  auto vn = copy.add_property_map<V, K::Vector_3>("v:n", K::Vector_3(0, 0, 0)).first;
  PMP::compute_vertex_normals(copy, vn);
  std::size_t moved_fixed = 0, non_finite = 0, inverted = 0;
  for (V v : out.vertices()) {
    const auto& p = out.point(v);
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) ++non_finite;
    if (fixed(v) && !same_bits(p, in.point(v))) ++moved_fixed;
  }
  // a triangle turned against the input's normals at its vertices; an ugly input
  // may have some already: the count must not grow
  auto normal_at = [&](V v) { return vn[v]; };
  inverted = turned_against(out, normal_at);
  const std::size_t inverted_before = turned_against(in, normal_at);
  EXPECT_EQ(non_finite, 0u);
  EXPECT_EQ(moved_fixed, 0u);
  EXPECT_LE(inverted, inverted_before);
  EXPECT_GE(Renka::mesh_quality(out).alpha_min, Renka::mesh_quality(in).alpha_min - 1e-9);
}

struct Named_mesh {
  std::string name;
  Mesh mesh;
};

std::vector<Named_mesh> property_meshes() {
  std::vector<Named_mesh> v;
  v.push_back({"random sphere 422", Renka_test::random_sphere(422, 1)});
  v.push_back({"random square 580", Renka_test::random_square(580, 80, 1)});
  v.push_back({"jittered torus", Renka_test::jittered_torus(30, 14, 0.8, 2)});
  v.push_back({"jittered box", Renka_test::jittered_box(8, 0.7, 3)});
  v.push_back({"elephant.off", load_cgal_mesh("elephant.off")});
  v.push_back({"fandisk.off", load_cgal_mesh("fandisk.off")});
  return v;
}

struct Category_counts {
  std::size_t corners = 0, creases = 0, smooth = 0, fixed = 0;
};
template <typename CategoryMap>
Category_counts count_categories(const Mesh& m, const CategoryMap& cat) {
  Category_counts c;
  for (V v : m.vertices()) {
    c.corners += cat[v] == Renka::Vertex_category::corner;
    c.creases += cat[v] == Renka::Vertex_category::crease;
    c.smooth += cat[v] == Renka::Vertex_category::smooth;
    c.fixed += cat[v] == Renka::Vertex_category::fixed;
  }
  return c;
}
}  // namespace

TEST(Properties, InvariantsOverMeshesAndMethods) {
  for (const auto& nm : property_meshes()) {
    for (Method meth : all_core_methods) {
      Mesh out = nm.mesh;
      const auto rep = Renka::smooth_mesh(out, Renka::parameters::method(meth).number_of_iterations(10));
      EXPECT_GT(rep.iterations, 0);
      check_invariants(nm.mesh, out, [&](V v) { return nm.mesh.is_border(v); }, nm.name + " / " + method_name(meth));
    }
  }
}

using Renka_test::fraction_under_30;

TEST(Properties, SmallestAngleRaisedOnBadMeshes) {
  for (const auto& nm : property_meshes()) {
    const double before = Renka::mesh_quality(nm.mesh).alpha_min;
    // the seed's methods, free to leave the input (the former defaults): the smallest angle up by 5 degrees
    Mesh free = nm.mesh;
    Renka::smooth_mesh(free, Renka::parameters::do_project(false).feature_detection(Renka::Feature_detection::shape_weighted));
    const double after_free = Renka::mesh_quality(free).alpha_min;
    if (before < 20)
      EXPECT_GT(after_free, before + 5) << nm.name;
    else  // elephant.off starts at 30 degrees: never worse
      EXPECT_GE(after_free, before) << nm.name;
    // the defaults keep the shape: never worse, and fewer triangles under 30 degrees
    Mesh kept = nm.mesh;
    Renka::smooth_mesh(kept);
    const double f0 = fraction_under_30(nm.mesh), f1 = fraction_under_30(kept);
    EXPECT_GE(Renka::mesh_quality(kept).alpha_min, before) << nm.name;
    EXPECT_LE(f1, f0) << nm.name;
    std::printf("[ figures  ] %s: alpha %.1f -> %.1f free, %.1f kept; under 30 degrees %.2f -> %.2f kept\n",
                nm.name.c_str(), before, after_free, Renka::mesh_quality(kept).alpha_min, f0, f1);
  }
}

// --- shape (defaults: features kept, vertices on the input surface) --------------

// a rigid motion and a scale: nothing in the shape-keeping rules may depend on
// the frame or the unit
Mesh rotated_and_scaled(const Mesh& in, double scale, double a = 0.7, double b = -1.1, double c = 0.4) {  // Euler angles
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b), cc = std::cos(c), sc = std::sin(c);
  const double r[3][3] = {{ca * cb, ca * sb * sc - sa * cc, ca * sb * cc + sa * sc},
                          {sa * cb, sa * sb * sc + ca * cc, sa * sb * cc - ca * sc},
                          {-sb, cb * sc, cb * cc}};
  Mesh out = in;
  for (V v : out.vertices()) {
    const auto& p = in.point(v);
    const double x[3] = {p.x(), p.y(), p.z()};
    double y[3];
    for (int i = 0; i < 3; ++i) y[i] = scale * (r[i][0] * x[0] + r[i][1] * x[1] + r[i][2] * x[2]) + 3.0 * scale;
    out.point(v) = K::Point_3(y[0], y[1], y[2]);
  }
  return out;
}

TEST(Shape, CoarsePolyhedraAreLeftAlone) {
  // star.off (six pyramids on a cube) has no flat edge, and its spikes' tips
  // slid 1% of the diagonal when it was not taken for a CAD part; rotated too
  for (const char* name : {"tetrahedron.off", "octahedron.off", "cube.off", "icosahedron.off", "star.off"}) {
    const Mesh given = load_cgal_mesh(name);
    if (given.is_empty()) continue;
    for (const Mesh& in : {given, rotated_and_scaled(given, 1.0)}) {
      Mesh out = in;
      Renka::smooth_mesh(out);
      EXPECT_LE(Renka::hausdorff_percent(in, out), 1e-4) << name;  // rounding only
      EXPECT_GE(Renka::mesh_quality(out).alpha_min, Renka::mesh_quality(in).alpha_min - 1e-9) << name;
    }
  }
}

TEST(Readers, ToolBuildsTheMeshCgalsReaderBuilds) {
  // renka-smooth's readers build every halfedge, next pointer and element
  // handle as CGAL's read_polygon_mesh does, so that the tool and a library
  // call on the same file give the same result (the starting halfedge of each
  // face and vertex orders the rings, and so the floating-point sums)
  for (const char* name : {"hand.off", "mesh_with_border.off", "elephant-with-holes.off", "cow.off"}) {
    const Mesh a = load_cgal_mesh(name);
    Mesh b;
    renka_cli::read_mesh(std::string(RENKA_DATA_DIR) + "/" + name, b);
    ASSERT_EQ(a.number_of_halfedges(), b.number_of_halfedges()) << name;
    ASSERT_EQ(a.number_of_faces(), b.number_of_faces()) << name;
    std::size_t differ = 0;
    for (auto v : a.vertices()) differ += a.halfedge(v) != b.halfedge(v);
    for (auto f : a.faces()) differ += a.halfedge(f) != b.halfedge(f);
    for (auto h : a.halfedges())
      differ += a.next(h) != b.next(h) || a.target(h) != b.target(h) || a.face(h) != b.face(h);
    EXPECT_EQ(differ, 0u) << name;
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(b)) << name;
  }
}

TEST(Readers, EveryAcceptedFileMakesAValidHalfedgeMesh) {
  // the tool does not run CGAL's validity test on what it builds
  // (mesh_from_soup): it is run here on every file of test/data/accepted
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(RENKA_SOURCE_DIR) + "/test/data/accepted")) {
    Mesh m;
    renka_cli::read_mesh(entry.path().string(), m);
    bool isolated = false;  // CGAL's test also refuses isolated vertices, which the tool keeps
    for (auto v : m.vertices()) isolated = isolated || m.is_isolated(v);
    EXPECT_TRUE(isolated || CGAL::is_valid_polygon_mesh(m)) << entry.path();
    ++files;
  }
  EXPECT_GE(files, 10u);
}

TEST(Readers, TwinsPairTheCornersOfEachEdge) {
  // check_soup's twins, from which build_mesh makes the halfedges: an
  // involution pairing a -> b with b -> a, and no twin exactly on the border
  for (const char* name : {"mesh_with_border.off", "elephant-with-holes.off", "cow.off"}) {
    const std::string bytes = renka_io::read_bytes(std::string(RENKA_DATA_DIR) + "/" + name);
    const renka_io::Soup soup = renka_io::parse("off", bytes);
    const std::vector<std::uint32_t> twin = renka_io::check_soup(soup);
    ASSERT_EQ(twin.size(), 3 * soup.triangles.size()) << name;
    auto from = [&](std::size_t c) { return soup.triangles[c / 3][c % 3]; };
    auto to = [&](std::size_t c) { return soup.triangles[c / 3][(c % 3 + 1) % 3]; };
    std::size_t bad = 0, border = 0;
    for (std::size_t c = 0; c < twin.size(); ++c) {
      if (twin[c] == renka_io::no_twin) {
        ++border;
        continue;
      }
      bad += twin[twin[c]] != c || from(twin[c]) != to(c) || to(twin[c]) != from(c);
    }
    EXPECT_EQ(bad, 0u) << name;
    Mesh m;
    renka_cli::read_mesh(std::string(RENKA_DATA_DIR) + "/" + name, m);
    std::size_t mesh_border = 0;
    for (auto h : m.halfedges()) mesh_border += m.is_border(h);
    EXPECT_EQ(border, mesh_border) << name;
  }
}

TEST(Writers, OffBytesAsCgalWritesThem) {
  // the tool's OFF writer gives the bytes of CGAL's write_OFF with 17 digits,
  // on a smoothed mesh (coordinates of 17 digits, negative ones, zeros) and
  // one with a border
  for (const char* name : {"cow.off", "mesh_with_border.off"}) {
    Mesh m = load_cgal_mesh(name);
    Renka::smooth_mesh(m, Renka::parameters::number_of_iterations(2));
    m.point(*m.vertices().begin()) = renka_cli::Point(0.0, -0.0, 1e-300);
    std::ostringstream ours, cgal;
    ASSERT_TRUE(renka_cli::write_off(ours, m));
    cgal.precision(17);
    ASSERT_TRUE(CGAL::IO::write_OFF(cgal, m, CGAL::parameters::stream_precision(17)));
    EXPECT_EQ(ours.str(), cgal.str()) << name;
  }
}

TEST(Shape, CadPartsAndScansStayOnTheirSurface) {
  // h in percent of the diagonal: at most 0.5 on CAD parts, 1.5 on scans; on
  // CAD parts the sharp edges (60 degrees) of the output within 0.5% of the
  // input's, and back; the smallest angle never lower, and no more triangles
  // under 30 degrees; on scans the smallest angle at least 5 degrees above the
  // best of CGAL's four smoothers (doc/results.md: cow 2.8, bones 3.5, hand 2.4,
  // camel 0.2); cow's worst triangle is a flap folded over, whose three sharp
  // edges must not be taken for a feature (it stayed at 6.4 degrees when they were)
  struct Case {
    const char* name;
    double bound;  // h
    double alpha;  // smallest angle at least
  };
  const std::vector<Case> meshes = {
      {"fandisk.off", 0.5, 0}, {"anchor.off", 0.5, 0}, {"mech-holes-shark.off", 0.5, 0}, {"joint.off", 0.5, 0},
      {"couplingdown.off", 0.5, 0}, {"rotor.off", 0.5, 0}, {"part.off", 0.5, 0},
      {"cow.off", 1.5, 7.8}, {"bones.off", 1.5, 8.5}, {"hand.off", 1.5, 7.4}, {"camel.off", 1.5, 5.2}};
  for (const auto& [name, bound, alpha] : meshes) {
    const Mesh in = load_cgal_mesh(name);
    Mesh out = in;
    Renka::smooth_mesh(out);
    const double h = Renka::hausdorff_percent(in, out);
    EXPECT_LE(h, bound) << name;
    if (bound == 0.5) {
      EXPECT_LE(Renka::feature_distance_percent(in, out), 0.5) << name;
    }
    EXPECT_GE(Renka::mesh_quality(out).alpha_min, Renka::mesh_quality(in).alpha_min) << name;
    EXPECT_GE(Renka::mesh_quality(out).alpha_min, alpha) << name;
    EXPECT_LE(fraction_under_30(out), fraction_under_30(in)) << name;
    std::printf("[ figures  ] %s: h %.2f%%, alpha %.1f -> %.1f, under 30 degrees %.2f -> %.2f\n", name, h,
                Renka::mesh_quality(in).alpha_min, Renka::mesh_quality(out).alpha_min, fraction_under_30(in),
                fraction_under_30(out));
  }
}

TEST(Shape, TipsAndBentFeatureLinesStayOnTheInput) {
  // coarse polyhedra whose shape guard measured its distances from a foot on
  // the wrong side of a bend (Surface_model::distance_around): tripod's tips
  // were cut by the worst-triangle stage (h 4.05%), mpi_triang's crease vertex
  // on a line bent by 49 degrees slid off (3.49%), quint_tris 2.90%
  for (const char* name : {"tripod.off", "mpi_triang.off", "quint_tris.off"}) {
    const Mesh in = load_cgal_mesh(name);
    Mesh out = in;
    Renka::smooth_mesh(out);
    EXPECT_LE(Renka::hausdorff_percent(in, out), 1.0) << name;
    // not worse, to rounding: quint_tris's worst triangle keeps its corners,
    // its angle recomputed after a flip differs in the last bits
    EXPECT_GE(Renka::mesh_quality(out).alpha_min, Renka::mesh_quality(in).alpha_min - 1e-9) << name;
  }
}

TEST(Shape, SpikeTipsStay) {
  // a tip's triangles' centroids stay near the input while it slides down
  // its spike, so that only is_tip holds it: before, the defaults slid a
  // sphere's vertex drawn out to 3 radii back by 0.08 (h 3.2%), one drawn
  // out to 100 radii down to the sphere (h 2671%), and cut blob-closed's
  // spike (h 1.45%)
  for (double F : {3.0, 100.0}) {
    Mesh in = load_cgal_mesh("sphere.off");
    const V tip = *in.vertices().begin();
    const K::Point_3 p = in.point(tip);
    in.point(tip) = K::Point_3(F * p.x(), F * p.y(), F * p.z());
    Mesh out = in;
    Renka::smooth_mesh(out);
    EXPECT_TRUE(same_bits(out.point(tip), in.point(tip))) << F;
    EXPECT_LE(Renka::hausdorff_percent(in, out), 1.0) << F;
  }
  const Mesh in = load_cgal_mesh("blob-closed.off");
  Mesh out = in;
  Renka::smooth_mesh(out);
  EXPECT_LE(Renka::hausdorff_percent(in, out), 1.0);
}

TEST(Shape, CadPartsDoNotFold) {
  // Lawson's flips and the moves after them may not bend a sharp edge on past
  // a right angle and some (Sharp_side::fold_degrees), nor one the input bent
  // further by more than a degree: triceratops's largest bend went 136.9 ->
  // 174.3 degrees with a triangle turned against the input; blade's, 71.6 ->
  // 140.9 a degree at a time (a degree of slack per change); u's 120-degree
  // edges may wobble, but not fold on
  auto largest_bend = [](const Mesh& m) {
    double worst = 0;
    for (auto e : m.edges()) {
      if (m.is_border(e)) continue;
      const auto h = m.halfedge(e);
      const auto n1 = PMP::compute_face_normal(m.face(h), m), n2 = PMP::compute_face_normal(m.face(m.opposite(h)), m);
      worst = std::max(worst, std::acos(std::clamp(n1 * n2, -1.0, 1.0)) * 180 / 3.14159265358979323846);
    }
    return worst;
  };
  for (const char* name : {"triceratops.off", "blade.off", "u.off"}) {
    const Mesh in = load_cgal_mesh(name);
    Mesh out = in;
    Renka::smooth_mesh(out);
    const double before = largest_bend(in), after = largest_bend(out);
    EXPECT_LE(after, std::max(before + 1.0, 100.0) + 0.01) << name;
    std::printf("[ figures  ] %s: largest bend %.2f -> %.2f degrees\n", name, before, after);
  }
}

TEST(Shape, ScansKeepTheirTrianglesFacingTheInput) {
  // each move held each triangle within a right angle of its last normal,
  // and many such moves turned triangles over: with the defaults armadillo
  // ended with 12 triangles facing against the input's normals at their
  // corners (the unit sums of the input's area vectors around each vertex,
  // keeps_orientation_of's), homer 5, lion 5; now none that faced the input
  auto facing = [](const Mesh& m) {
    std::vector<K::Vector_3> n(m.number_of_vertices(), K::Vector_3(0, 0, 0));
    for (auto f : m.faces()) {
      const auto h = m.halfedge(f);
      const V a = m.source(h), b = m.target(h), c = m.target(m.next(h));
      const K::Vector_3 area = CGAL::cross_product(m.point(b) - m.point(a), m.point(c) - m.point(a));
      for (V v : {a, b, c}) n[v.idx()] = n[v.idx()] + area;
    }
    for (auto& x : n) x = x.squared_length() > 0 ? x / std::sqrt(x.squared_length()) : x;
    return n;
  };
  for (const char* name : {"armadillo.off", "homer.off", "lion.off", "camel.off"}) {
    const Mesh in = load_cgal_mesh(name);
    Mesh out = in;
    Renka::smooth_mesh(out);
    const auto n = facing(in);
    auto normal_at = [&](V v) { return n[v.idx()]; };
    EXPECT_LE(turned_against(out, normal_at), turned_against(in, normal_at)) << name;
    EXPECT_GE(Renka::mesh_quality(out).alpha_min, Renka::mesh_quality(in).alpha_min) << name;
  }
}

TEST(Shape, SharpEdgesOfCadPartsStayFeatureEdges) {
  // every sharp edge (60 degrees) of the input is a feature edge: it holds two
  // crease or corner vertices after the run, and it is still an edge
  for (const char* name : {"fandisk.off", "joint.off", "anchor.off", "mech-holes-shark.off"}) {
    const Mesh in = load_cgal_mesh(name);
    Mesh out = in;
    auto cat = out.add_property_map<V, Renka::Vertex_category>("v:cat").first;
    Renka::smooth_mesh(out, Renka::parameters::vertex_category_map(cat));
    std::size_t sharp = 0, held = 0;
    for (auto e : in.edges()) {
      if (in.is_border(e)) continue;
      const auto h = in.halfedge(e);
      const auto n1 = PMP::compute_face_normal(in.face(h), in), n2 = PMP::compute_face_normal(in.face(in.opposite(h)), in);
      if (!(n1 * n2 < 0.5)) continue;  // normals within 60 degrees
      ++sharp;
      const V a = in.source(h), b = in.target(h);
      const bool kept = CGAL::halfedge(a, b, out).second && cat[a] != Renka::Vertex_category::smooth &&
                        cat[b] != Renka::Vertex_category::smooth;
      held += kept;
    }
    EXPECT_GT(sharp, 0u) << name;
    EXPECT_EQ(held, sharp) << name;
  }
}

TEST(Shape, RotatedAndScaledCadPartsKeepShapeAndFeatures) {
  for (const char* name : {"fandisk.off", "joint.off", "anchor.off", "rotor.off"})
    for (double scale : {1e-3, 1e4}) {
      const Mesh in = rotated_and_scaled(load_cgal_mesh(name), scale);
      Mesh out = in;
      Renka::smooth_mesh(out);
      const std::string what = std::string(name) + " scaled by " + std::to_string(scale);
      EXPECT_LE(Renka::hausdorff_percent(in, out), 0.5) << what;
      EXPECT_LE(Renka::feature_distance_percent(in, out), 0.5) << what;
      EXPECT_GE(Renka::mesh_quality(out).alpha_min, Renka::mesh_quality(in).alpha_min) << what;
      EXPECT_LE(fraction_under_30(out), fraction_under_30(in)) << what;
    }
}

TEST(Shape, EdgesAtTheSharpAngleAreFeaturesWhateverTheRotation) {
  // a hexagonal prism (test/data/hex_prism.off, its faces triangulated from
  // jittered grids): its side edges bend by 60 degrees, the sharp angle, and
  // were features or not with the rounding of a rotation (12 to 20 corners,
  // 103 to 121 crease vertices, corners sliding 0.35% of the diagonal)
  Mesh prism;
  renka_cli::read_mesh(std::string(RENKA_SOURCE_DIR) + "/test/data/hex_prism.off", prism);
  for (const auto& [a, b, c] : {std::array<double, 3>{0, 0, 0}, {0.7, -1.1, 0.4}, {2.1, 0.3, -0.9}, {-1.3, 1.4, 2.2}})
    for (double scale : {1.0, 1e-3}) {
      const Mesh in = rotated_and_scaled(prism, scale, a, b, c);
      Mesh out = in;
      const Renka::Smoothing_report r = Renka::smooth_mesh(out);
      const std::string what = "rotation " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) +
                               ", scale " + std::to_string(scale);
      EXPECT_EQ(r.corners, 12u) << what;
      EXPECT_EQ(r.creases, 126u) << what;
      EXPECT_LE(Renka::hausdorff_percent(in, out), 0.01) << what;
    }
}

TEST(Shape, LowSharpAngleLeavesAScanAScan) {
  // a polyhedron is a mesh most of whose edges bend by over 60 degrees,
  // whatever sharp_angle says: at 20 degrees bull.off was taken for one, its
  // edges all features (5928 corners), and its areas stayed as uneven as given
  const Mesh in = load_cgal_mesh("bull.off");
  Mesh out = in;
  Renka::smooth_mesh(out, Renka::parameters::sharp_angle(20.0));
  EXPECT_LT(Renka::mesh_quality(out).sigma, 0.5 * Renka::mesh_quality(in).sigma);
}

TEST(Shape, ScansGetNoInventedCorners) {
  // the sharp edges (60 degrees) of CGAL's scans are noise: a few hundred of
  // them, in loose fragments, which must not freeze the triangles around them
  for (const char* name : {"cow.off", "hand.off", "femur.off", "camel.off", "elephant.off"}) {
    const Mesh in = load_cgal_mesh(name);
    Mesh out = in;
    const Renka::Smoothing_report r = Renka::smooth_mesh(out);
    EXPECT_LE(r.corners, 3u) << name;
    EXPECT_LE(r.creases, 3u) << name;
    EXPECT_LE(Renka::hausdorff_percent(in, out), 1.5) << name;
  }
}

TEST(Shape, FeatureDistanceMeasure) {
  // a cube against itself, moved, and against a sphere (no sharp edges)
  const Mesh cube = load_cgal_mesh("cube.off");
  Mesh moved = cube;
  for (V v : moved.vertices()) moved.point(v) = moved.point(v) + K::Vector_3(0.01, 0, 0);
  const auto bb = PMP::bbox(moved);
  const double diag = std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin()) +
                                CGAL::square(bb.zmax() - bb.zmin()));
  EXPECT_EQ(Renka::feature_distance_percent(cube, cube), 0.0);
  EXPECT_NEAR(Renka::feature_distance_percent(cube, moved), 100 * 0.01 / diag, 1e-9);
  EXPECT_TRUE(std::isinf(Renka::feature_distance_percent(cube, Renka_test::random_sphere(100, 1))));
  EXPECT_EQ(Renka::feature_distance_percent(Renka_test::random_sphere(100, 1), Renka_test::random_sphere(100, 2)), 0.0);
}

// --- the worst-triangle stage ------------------------------------------------------

TEST(Lift, RaisesTheSmallestAngleAndKeepsTheShape) {
  // the stage starts from the best iterate and only takes moves that raise a
  // star's smallest angle: never below the run without it
  for (const char* name : {"elephant.off", "fandisk.off", "femur.off"}) {
    const Mesh in = load_cgal_mesh(name);
    Mesh with = in, without = in;
    Renka::smooth_mesh(with);
    Renka::smooth_mesh(without, Renka::parameters::lift_iterations(0));
    const double a_with = Renka::mesh_quality(with).alpha_min, a_without = Renka::mesh_quality(without).alpha_min;
    EXPECT_GE(a_with, a_without - 1e-9) << name;
    EXPECT_LE(Renka::hausdorff_percent(in, with), 1.0) << name;
    // femur, a noisy scan, ends with a few triangles turned against the input's
    // vertex normals, with or without the stage (open: the flips on its ridges)
    if (std::strcmp(name, "femur.off") != 0) check_invariants(in, with, [](V) { return false; }, name);
    std::printf("[ figures  ] %s: alpha %.1f -> %.1f without the stage, %.1f with it\n", name,
                Renka::mesh_quality(in).alpha_min, a_without, a_with);
  }
  // the decent elephant, which the seed's methods leave at 30 degrees
  const Mesh in = load_cgal_mesh("elephant.off");
  Mesh out = in;
  Renka::smooth_mesh(out);
  EXPECT_GE(Renka::mesh_quality(out).alpha_min, 33.0);
  EXPECT_LE(Renka::hausdorff_percent(in, out), 0.5);
}

TEST(Lift, TakenMovesLieOnTheInput) {
  // away from the input's bends the stage measures its trials on the tangent
  // plane and projects only those it may take: every vertex still ends on
  // the input (a sphere fine enough that no vertex is near a bend)
  const Mesh in = Renka_test::random_sphere(2000, 3);
  Mesh with = in, without = in;
  Renka::smooth_mesh(with);
  Renka::smooth_mesh(without, Renka::parameters::lift_iterations(0));
  const double a_with = Renka::mesh_quality(with).alpha_min, a_without = Renka::mesh_quality(without).alpha_min;
  EXPECT_GE(a_with, a_without + 1.0);  // the stage moved vertices
  std::vector<K::Triangle_3> input;
  for (auto f : in.faces()) {
    auto h = in.halfedge(f);
    input.emplace_back(in.point(in.source(h)), in.point(in.target(h)), in.point(in.target(in.next(h))));
  }
  double farthest = 0;
  for (V v : with.vertices()) {
    double d = std::numeric_limits<double>::infinity();
    for (const auto& t : input) d = std::min(d, CGAL::squared_distance(with.point(v), t));
    farthest = std::max(farthest, std::sqrt(d));
  }
  EXPECT_LE(farthest, 1e-12);  // the sphere's radius is 1
  std::printf("[ figures  ] sphere 2000: alpha %.1f without the stage, %.1f with it; farthest off the input %.1e\n",
              a_without, a_with, farthest);
}

TEST(Properties, FarIsolatedVertexLeavesTheShapeGuards) {
  // the guards' tolerances are fractions of the diagonal of the vertices on a
  // face: an isolated vertex 100 box widths off (kept, unmoved) took anchor's
  // h from 0.29% to 2.0% when it counted; h is measured on the triangles too
  const Mesh in = load_cgal_mesh("anchor.off");
  ASSERT_GT(in.number_of_faces(), 0u);
  Mesh out = in;
  const auto bb = CGAL::Polygon_mesh_processing::bbox(in);
  const V far = out.add_vertex(K::Point_3(bb.xmax() + 100 * (bb.xmax() - bb.xmin()), bb.ymax(), bb.zmax()));
  const K::Point_3 far_point = out.point(far);
  Renka::smooth_mesh(out);
  EXPECT_EQ(out.point(far), far_point);
  Mesh without = out;
  without.remove_vertex(far);
  without.collect_garbage();
  EXPECT_LE(Renka::hausdorff_percent(in, without), 0.5);
  // the same (the unit frame is that of the triangles)
  EXPECT_EQ(Renka::hausdorff_percent(in, out), Renka::hausdorff_percent(in, without));
}

TEST(Properties, PartsTooFarApartForOneFrameAreRefused) {
  // a triangle 1e17 widths from a unit sphere: in the frame of the whole
  // surface the sphere's x coordinates round to one value, and the run
  // flattened it onto a disc, silently. Now Invalid_input, the mesh as it
  // was; a million widths off, the frame holds the sphere and the run goes on.
  for (const double far : {1e6, 1e17}) {
    Mesh m = Renka_test::random_sphere(422, 5);
    const V a = m.add_vertex(K::Point_3(far, 0, 0)), b = m.add_vertex(K::Point_3(far, 1, 0)),
            c = m.add_vertex(K::Point_3(far, 0, 1));
    m.add_face(a, b, c);
    const Mesh in = m;
    if (far > 1e16) {
      EXPECT_THROW(Renka::smooth_mesh(m), Renka::Invalid_input);
      for (const V v : m.vertices()) EXPECT_TRUE(same_bits(m.point(v), in.point(v)));
    } else {
      EXPECT_NO_THROW(Renka::smooth_mesh(m));
    }
  }
}

TEST(Properties, PartsTooSmallForTheFrameAreRefusedByTheDensitiesToo) {
  // a sphere of radius 10 and its copy 1e14 away: in one frame of doubles the
  // copy is kept to a thousandth of its size, and its curvature densities
  // came out 11% off, feature-size densities 32%, with no word. Now
  // Invalid_input, the map as it was; 1e6 away they are computed.
  for (const double far : {1e6, 1e14}) {
    Mesh m = Renka_test::random_sphere(400, 3, 10.0);
    const Mesh copy = m;
    std::map<V, V> to;
    for (const V v : copy.vertices()) {
      const K::Point_3& p = copy.point(v);
      to[v] = m.add_vertex(K::Point_3(p.x() + far, p.y(), p.z()));
    }
    for (const auto f : copy.faces()) {
      std::vector<V> c;
      for (const V v : CGAL::vertices_around_face(copy.halfedge(f), copy)) c.push_back(to[v]);
      m.add_face(c[0], c[1], c[2]);
    }
    auto d = m.add_property_map<V, double>("v:d", -1.0).first;
    if (far > 1e13) {
      EXPECT_THROW(Renka::curvature_density(m, d), Renka::Invalid_input);
      EXPECT_THROW(Renka::feature_size_density(m, d), Renka::Invalid_input);
      EXPECT_THROW(Renka::smooth_mesh(m), Renka::Invalid_input);
      for (const V v : m.vertices()) EXPECT_EQ(d[v], -1.0);
    } else {
      EXPECT_NO_THROW(Renka::curvature_density(m, d));
      for (const V v : m.vertices()) EXPECT_GT(d[v], 0.0);
    }
  }
  // no faces, but a NaN: refused as it is in a mesh with faces
  Mesh lone;
  lone.add_vertex(K::Point_3(std::nan(""), 0, 0));
  EXPECT_THROW(Renka::smooth_mesh(lone), Renka::Invalid_input);
}

TEST(Properties, SweepsEndOnceTheyMoveNoVertexBeyondTheTolerance) {
  // a billion sweeps an iteration ran for days on a settled sphere (its moves
  // never reach exactly zero): from the second on, a sweep under the
  // tolerance ends them, so that a million and a billion give the same run,
  // at once
  const Mesh in = Renka_test::random_sphere(300, 8);
  std::vector<Mesh> out;
  for (const int sweeps : {1000000, 1000000000}) {
    Mesh m = in;
    const Renka::Smoothing_report r = Renka::smooth_mesh(
        m, Renka::parameters::number_of_iterations(3).angle_iterations(0).lift_iterations(0).sweeps_per_iteration(sweeps));
    EXPECT_LE(r.iterations, 3);
    out.push_back(m);
  }
  for (const V v : in.vertices()) EXPECT_TRUE(same_bits(out[0].point(v), out[1].point(v)));
  EXPECT_GT(Renka::mesh_quality(out[0]).alpha_min, Renka::mesh_quality(in).alpha_min);
}

TEST(Properties, FarIsolatedVertexChangesNothingElse) {
  // the unit frame is the box of the triangles: a vertex on no face 1e16
  // widths off rounded a unit sphere's coordinates to 2 in the frame of all
  // the points (mesh_quality's alpha 27.7 -> 0.4, the result's h 7.6%); one
  // past the doubles in the frame of a tiny sphere must not matter either.
  // The figures, the densities and the result are those without it, to the bit.
  for (const auto& [scale, offset] : {std::pair{1.0, 1e3}, {1.0, 1e17}, {1.0, 1e300}, {1e-300, 1e10}}) {
    SCOPED_TRACE("scale " + std::to_string(scale) + ", offset " + std::to_string(offset));
    Mesh in = Renka_test::random_sphere(422, 5);
    for (const V v : in.vertices()) {
      const K::Point_3 p = in.point(v);
      in.point(v) = K::Point_3(scale * p.x(), scale * p.y(), scale * p.z());
    }
    Mesh with = in;
    const V far = with.add_vertex(K::Point_3(offset, -offset / 3, 0));
    const std::string what = "scale " + std::to_string(scale) + ", offset " + std::to_string(offset);
    const Renka::Mesh_quality qa = Renka::mesh_quality(in), qb = Renka::mesh_quality(with);
    EXPECT_EQ(qa.alpha_min, qb.alpha_min) << what;
    EXPECT_EQ(qa.sigma, qb.sigma) << what;
    for (const bool curvature : {true, false}) {
      auto da = in.add_property_map<V, double>("v:d", 0).first;
      auto db = with.add_property_map<V, double>("v:d", 0).first;
      if (curvature) {
        Renka::curvature_density(in, da);
        Renka::curvature_density(with, db);
      } else {
        Renka::feature_size_density(in, da);
        Renka::feature_size_density(with, db);
      }
      for (const V v : in.vertices()) ASSERT_EQ(da[v], db[v]) << what << (curvature ? ", curvature" : ", feature size");
      EXPECT_TRUE(std::isfinite(db[far]) && db[far] > 0) << what;
      in.remove_property_map(da);
      with.remove_property_map(db);
    }
    for (const Method meth : {Method::hybrid, Method::feature_size_density}) {
      Mesh a = in, b = with;
      // with the checks after every iteration (they read the positions of the movers' surface only)
      Renka::smooth_mesh(a, Renka::parameters::method(meth).check_validity(true));
      Renka::smooth_mesh(b, Renka::parameters::method(meth).check_validity(true));
      EXPECT_EQ(b.point(far), with.point(far)) << what;
      for (const V v : a.vertices()) ASSERT_EQ(a.point(v), b.point(v)) << what << ", vertex " << v;
    }
  }
}

TEST(Properties, FarIsolatedVertexKeepsTheSpaceOrder) {
  // from 65 536 vertices the run numbers them along a Morton curve over the
  // surface's box: an isolated vertex far off put the whole surface in one
  // cell of the box of all points (the file's order, a third slower on a
  // random sphere); the same run as without it, to the bit
  const Mesh in = Renka_test::random_sphere(70000, 3);
  Mesh with = in;
  with.add_vertex(K::Point_3(1e9, 0, 0));
  Mesh a = in, b = with;
  const auto np = Renka::parameters::method(Method::uniform_area).number_of_iterations(2).lift_iterations(0);
  Renka::smooth_mesh(a, np);
  Renka::smooth_mesh(b, np);
  for (const V v : a.vertices()) ASSERT_EQ(a.point(v), b.point(v)) << "vertex " << v;
}

TEST(Properties, PreserveVolumeKeepsTheVolume) {
  std::vector<Named_mesh> closed;
  closed.push_back({"random sphere 422", Renka_test::random_sphere(422, 5)});
  closed.push_back({"jittered torus", Renka_test::jittered_torus(30, 14, 0.8, 6)});
  closed.push_back({"jittered box", Renka_test::jittered_box(8, 0.7, 7)});
  closed.push_back({"elephant.off", load_cgal_mesh("elephant.off")});
  // CAD parts: creases, whose moves in the worst-triangle stage once left the
  // tangent plane (anchor's volume changed by 7.7e-5 with hybrid)
  closed.push_back({"anchor.off", load_cgal_mesh("anchor.off")});
  closed.push_back({"fandisk.off", load_cgal_mesh("fandisk.off")});
  for (const auto& nm : closed) {
    for (Method meth : all_core_methods) {
      Mesh out = nm.mesh;
      // the last iterate, not the best one: something must move
      Renka::smooth_mesh(out, Renka::parameters::method(meth).preserve_volume(true).number_of_iterations(10)
                                  .protect_smallest_angle(false));
      const double v0 = PMP::volume(nm.mesh), v1 = PMP::volume(out);
      EXPECT_LE(std::abs(v1 - v0), 1e-10 * std::abs(v0)) << nm.name << " / " << method_name(meth);
      double moved = 0;
      for (V v : out.vertices()) moved = std::max(moved, std::sqrt(CGAL::squared_distance(out.point(v), nm.mesh.point(v))));
      EXPECT_GT(moved, 0.0) << nm.name;  // something did move
    }
  }
}

TEST(Quality, RandomSphereReachesTheBounds) {
  const Mesh in = Renka_test::random_sphere(422, 1);
  Mesh hybrid = in, area = in;
  // the seed's sphere: samples of a smooth surface, free to leave the input facets
  Renka::smooth_mesh(hybrid, Renka::parameters::method(Method::hybrid).number_of_iterations(60).do_project(false));
  Renka::smooth_mesh(area, Renka::parameters::method(Method::uniform_area).number_of_iterations(60).do_project(false));
  const auto qh = Renka::mesh_quality(hybrid), qa = Renka::mesh_quality(area);
  EXPECT_GE(qh.alpha_min, 45.0);  // the worst-triangle issue's bound (seed Table 2: 40.5)
  EXPECT_GE(qh.q_min, 0.75);
  EXPECT_LE(qa.sigma, 5.0);
  std::printf("[ figures  ] sphere 422: hybrid alpha %.1f q %.3f, area sigma %.2f%%\n", qh.alpha_min, qh.q_min, qa.sigma);
}

TEST(Quality, RandomSquareReachesTheBounds) {
  const Mesh in = Renka_test::random_square(580, 80, 1);
  Mesh hybrid = in, area = in;
  Renka::smooth_mesh(hybrid, Renka::parameters::method(Method::hybrid).number_of_iterations(30).angle_iterations(1));
  Renka::smooth_mesh(area, Renka::parameters::method(Method::uniform_area).number_of_iterations(30));
  const auto qh = Renka::mesh_quality(hybrid), qa = Renka::mesh_quality(area);
  EXPECT_GE(qh.alpha_min, 38.0);  // the worst-triangle issue's bound (seed Table 1: 36.1)
  EXPECT_LE(qa.sigma, 10.0);
  std::printf("[ figures  ] square 580: hybrid alpha %.1f, area sigma %.2f%%\n", qh.alpha_min, qa.sigma);
  check_invariants(in, hybrid, [&](V v) { return in.is_border(v); }, "square hybrid");
}

TEST(Scale, DensityMethodsAtAnyPowerOfTwo) {
  // the densities' weights are taken in the unit frame and scaled to a
  // largest one near 1: scaled by any power of two the run is the same to the
  // bit (in user units a density of a mesh at 2^-540 or 2^660 overflowed or
  // underflowed, and nothing moved), and so is the result's sigma
  const Mesh in = Renka_test::jittered_box(5, 0.5, 3);
  for (const Renka::Method method : {Renka::Method::curvature_density, Renka::Method::feature_size_density}) {
    const auto np = Renka::parameters::method(method).number_of_iterations(4).angle_iterations(2);
    Mesh ref = in;
    const auto rref = Renka::smooth_mesh(ref, np);
    ASSERT_GT(rref.iterations, 0);
    bool moved = false;  // the comparison below is not between two unmoved meshes
    for (V v : ref.vertices()) moved = moved || ref.point(v) != in.point(v);
    ASSERT_TRUE(moved) << int(method);
    for (int e : {-1000, -540, -200, 300, 660, 1000}) {
      auto times = [e](const Mesh& from) {
        Mesh out = from;
        for (V v : out.vertices()) {
          const auto& p = out.point(v);
          out.point(v) = K::Point_3(std::ldexp(p.x(), e), std::ldexp(p.y(), e), std::ldexp(p.z(), e));
        }
        return out;
      };
      Mesh m = times(in);
      const auto r = Renka::smooth_mesh(m, np);
      EXPECT_EQ(r.iterations, rref.iterations) << int(method) << " 2^" << e;
      const Mesh expected = times(ref);
      for (V v : m.vertices()) ASSERT_EQ(m.point(v), expected.point(v)) << int(method) << " 2^" << e;
      if (std::abs(e) < 500) {  // the public densities are in user units: representable here
        auto density = m.add_property_map<V, double>("v:d", 1.0).first;
        if (method == Renka::Method::curvature_density) Renka::curvature_density(m, density);
        else Renka::feature_size_density(m, density);
        auto dref = ref.add_property_map<V, double>("v:d", 1.0).first;
        if (method == Renka::Method::curvature_density) Renka::curvature_density(ref, dref);
        else Renka::feature_size_density(ref, dref);
        EXPECT_EQ(Renka::mesh_quality(m, Renka::parameters::vertex_density_map(density)).sigma,
                  Renka::mesh_quality(ref, Renka::parameters::vertex_density_map(dref)).sigma)
            << int(method) << " 2^" << e;
        ref.remove_property_map(dref);
      }
    }
  }
}

TEST(Scale, SameResultAtAnyScale) {
  // the run computes in the unit frame. Scaled and shifted by powers of two, which
  // is exact, the run is the same to the bit; by powers of ten the input itself is
  // rounded, and the run's discrete decisions (flips, stalls) may take that
  // rounding elsewhere, so the figures agree to within two hundredths of a
  // degree (0.016 at 1e-3 since the shape guard walks to the nearest input
  // triangle: its comparisons of nearly equal distances follow the rounding)
  const Mesh in = Renka_test::jittered_box(5, 0.5, 3);
  Mesh ref = in;
  Renka::smooth_mesh(ref);
  const auto qref = Renka::mesh_quality(ref);
  const auto bb = CGAL::Polygon_mesh_processing::bbox(ref);
  const double diag = std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin()) +
                                CGAL::square(bb.zmax() - bb.zmin()));
  auto scaled = [](const Mesh& m, double scale) {
    Mesh out = m;
    for (V v : out.vertices()) {
      const auto& p = out.point(v);
      out.point(v) = K::Point_3(scale * p.x() + 3 * scale, scale * p.y(), scale * p.z() - scale);
    }
    return out;
  };
  const Mesh shifted = scaled(in, 1.0);
  Mesh shifted_ref = shifted;
  const auto rshift = Renka::smooth_mesh(shifted_ref);
  for (double scale : {std::ldexp(1.0, -900), std::ldexp(1.0, -200), std::ldexp(1.0, 300), std::ldexp(1.0, 990)}) {
    auto times = [scale](const Mesh& from) {
      Mesh out = from;
      for (V v : out.vertices()) out.point(v) = K::Point_3(scale * out.point(v).x(), scale * out.point(v).y(), scale * out.point(v).z());
      return out;
    };
    Mesh m = times(shifted);
    const auto r = Renka::smooth_mesh(m);
    EXPECT_EQ(r.iterations, rshift.iterations) << scale;
    const Mesh expected = times(shifted_ref);
    for (V v : m.vertices()) ASSERT_EQ(m.point(v), expected.point(v)) << scale;
  }
  for (double scale : {1e-150, 1e-60, 1e-3, 7.0, 1e60, 1e150, 1e300}) {
    Mesh m = scaled(in, scale);
    Renka::smooth_mesh(m);
    const auto q = Renka::mesh_quality(m);
    EXPECT_NEAR(q.alpha_min, qref.alpha_min, 0.02) << scale;
    EXPECT_NEAR(q.q_min, qref.q_min, 1e-3) << scale;
    double worst = 0;
    for (V v : m.vertices()) {
      const auto &p = m.point(v), &o = ref.point(v);
      worst = std::max({worst, std::abs((p.x() - 3 * scale) / scale - o.x()), std::abs(p.y() / scale - o.y()),
                        std::abs((p.z() + scale) / scale - o.z())});
    }
    EXPECT_LE(worst, 0.01 * diag) << scale;
    // the figures at that scale: a shift by 1% of the diagonal is h 1% and a feature distance of 1%
    Mesh moved = m;
    for (V v : moved.vertices()) moved.point(v) = moved.point(v) + K::Vector_3(0.01 * diag * scale, 0, 0);
    EXPECT_NEAR(Renka::hausdorff_percent(m, moved), 1.0, 0.01) << scale;
    EXPECT_NEAR(Renka::feature_distance_percent(m, moved), 1.0, 0.01) << scale;
  }
}

TEST(Scale, LargeMeshesRunInSpatialOrderAndKeepTheirNumbers) {
  // from 65 536 vertices on the run numbers the vertices along a Morton curve:
  // constraints, densities and messages must still name the mesh's own vertices
  const Mesh in = Renka_test::random_sphere(70000, 3);
  ASSERT_GE(in.number_of_vertices(), 65536u);
  auto fixed = [](V v) { return v.idx() % 7 == 3; };
  Mesh out = in;
  auto vcm = out.add_property_map<V, bool>("v:fixed", false).first;
  for (V v : out.vertices()) vcm[v] = fixed(v);
  const auto r = Renka::smooth_mesh(out, Renka::parameters::method(Method::uniform_area)
                                             .number_of_iterations(2)
                                             .vertex_is_constrained_map(vcm));
  EXPECT_EQ(r.iterations, 2);
  check_invariants(in, out, fixed, "sphere 70000");
  std::size_t moved = 0;
  for (V v : out.vertices()) moved += !fixed(v) && !same_bits(in.point(v), out.point(v));
  EXPECT_GT(moved, in.number_of_vertices() / 2);
  // a bad density names the mesh's vertex, not the run's number for it
  Mesh bad = in;
  auto dm = bad.add_property_map<V, double>("v:density", 1.0).first;
  dm[V(12345)] = -1.0;
  try {
    Renka::smooth_mesh(bad, Renka::parameters::method(Method::curvature_density).vertex_density_map(dm));
    ADD_FAILURE() << "a negative density was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 12345 "), std::string::npos) << e.what();
  }
}

TEST(Quality, FiguresOfDegenerateMeshesAreFiniteAndQuick) {
  // zero area with a non-zero box, and a vertex of high valence: the figures end, finite
  Mesh line;
  const V a = line.add_vertex(K::Point_3(0, 0, 0)), b = line.add_vertex(K::Point_3(1, 0, 0)),
          c = line.add_vertex(K::Point_3(2, 0, 0));
  line.add_face(a, b, c);
  EXPECT_EQ(Renka::hausdorff_percent(line, line), 0.0);
  Mesh shifted = line;
  for (V v : shifted.vertices()) shifted.point(v) = shifted.point(v) + K::Vector_3(0, 0.02, 0);
  EXPECT_NEAR(Renka::hausdorff_percent(line, shifted), 1.0, 0.01);
  const auto q = Renka::mesh_quality(line);
  EXPECT_TRUE(std::isfinite(q.sigma) && std::isfinite(q.q_min));
  Mesh cone;  // 4000 triangles at each of two apexes
  const int n = 4000;
  const V top = cone.add_vertex(K::Point_3(0, 0, 1)), bottom = cone.add_vertex(K::Point_3(0, 0, -1));
  std::vector<V> rim;
  for (int i = 0; i < n; ++i)
    rim.push_back(cone.add_vertex(K::Point_3(std::cos(2 * CGAL_PI * i / n), std::sin(2 * CGAL_PI * i / n), 0)));
  for (int i = 0; i < n; ++i) {
    cone.add_face(top, rim[i], rim[(i + 1) % n]);
    cone.add_face(bottom, rim[(i + 1) % n], rim[i]);
  }
  Mesh out = cone;
  Renka::smooth_mesh(out);
  EXPECT_EQ(out.point(top), cone.point(top));  // beyond max_moving_valence: stays
  const double h = Renka::hausdorff_percent(cone, out);
  EXPECT_TRUE(std::isfinite(h));
  EXPECT_LE(h, 0.5);
}

TEST(Quality, FoldedEdgesAreThoseBentPast120Degrees) {
  // a unit square folded along its diagonal ab by `bend` degrees, its two
  // triangles consistently oriented, the second one scaled by `scale` (the
  // count does not depend on sizes); a box and a sphere have none
  auto folded = [](double bend, double scale) {
    Mesh m;
    const double r = bend * CGAL_PI / 180.0;
    const V a = m.add_vertex(K::Point_3(0, 0, 0)), b = m.add_vertex(K::Point_3(1, 1, 0)),
            c = m.add_vertex(K::Point_3(1, 0, 0));
    // the apex across ab, the unfolded one (0, 1, 0) turned about ab by the bend
    const K::Vector_3 out(-0.5, 0.5, 0), up(0, 0, std::sqrt(0.5));
    const V d = m.add_vertex(K::Point_3(0.5, 0.5, 0) + scale * (std::cos(r) * out + std::sin(r) * up));
    m.add_face(a, c, b);
    m.add_face(a, b, d);
    return m;
  };
  EXPECT_EQ(Renka::mesh_quality(folded(0, 1)).folded_edges, 0u);
  EXPECT_EQ(Renka::mesh_quality(folded(100, 1)).folded_edges, 0u);
  EXPECT_EQ(Renka::mesh_quality(folded(119, 1e-3)).folded_edges, 0u);
  EXPECT_EQ(Renka::mesh_quality(folded(121, 1)).folded_edges, 1u);
  EXPECT_EQ(Renka::mesh_quality(folded(170, 1e3)).folded_edges, 1u);
  EXPECT_EQ(Renka::mesh_quality(Renka_test::jittered_box(4, 0.0, 1)).folded_edges, 0u);  // 90 degrees at most
  EXPECT_EQ(Renka::mesh_quality(Renka_test::random_sphere(2000, 1)).folded_edges, 0u);
}

TEST(Quality, DensitiesThatAreNotPositiveAndFiniteAreRefused) {
  // as smooth_mesh refuses them: a single NaN density gave sigma 0
  Mesh m = Renka_test::random_sphere(422, 5);
  auto d = m.add_property_map<V, double>("v:d", 1.0).first;
  const double sigma = Renka::mesh_quality(m, Renka::parameters::vertex_density_map(d)).sigma;
  EXPECT_TRUE(sigma > 0 && std::isfinite(sigma));
  const V v = *std::next(m.vertices().begin(), 7);
  for (const double bad : {std::nan(""), 0.0, -5.0, std::numeric_limits<double>::infinity()}) {
    d[v] = bad;
    try {
      Renka::mesh_quality(m, Renka::parameters::vertex_density_map(d));
      ADD_FAILURE() << "density " << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("vertex 7 is not positive and finite"), std::string::npos) << e.what();
    }
  }
}

TEST(Quality, HausdorffInPercentOfTheOriginalShowsAResultThrownFar) {
  // the seed's h is in percent of the result's diagonal, below some 100%
  // however far the result is thrown: a sphere blown up a million times
  // scores 50%, and 5e7% of the original's diagonal
  const Mesh a = Renka_test::random_sphere(300, 4);
  Mesh b = a;
  for (const V v : b.vertices()) b.point(v) = K::Point_3(1e6 * b.point(v).x(), 1e6 * b.point(v).y(), 1e6 * b.point(v).z());
  std::vector<Renka::internal::Vec3> pa;
  std::vector<std::array<Renka::internal::Index, 3>> ta;
  Renka::internal::mesh_arrays_of(a, pa, ta);
  double of_a = -1;
  const double h = Renka::internal::hausdorff_percent_of(pa, ta, b, 1, &of_a);
  EXPECT_NEAR(h, Renka::hausdorff_percent(a, b), 1e-12 * h);
  EXPECT_LT(h, 100.0);
  EXPECT_GT(of_a, 1e7);
  // a result in the original's box: the two agree to the boxes' ratio
  Mesh c = a;
  Renka::smooth_mesh(c);
  const double hc = Renka::internal::hausdorff_percent_of(pa, ta, c, 1, &of_a);
  EXPECT_GT(hc, 0.0);
  EXPECT_NEAR(of_a, hc, 0.02 * hc);
}

TEST(Quality, HausdorffOfMeshesFarApartIsFinite) {
  // the same sphere 1e300 away: the squared distances in the result's frame
  // overflowed (h infinite), in the frame of both they do not
  const Mesh a = Renka_test::random_sphere(300, 4);
  Mesh b = a;
  for (const V v : b.vertices()) b.point(v) = K::Point_3(b.point(v).x() + 1e300, b.point(v).y(), b.point(v).z());
  const double h = Renka::hausdorff_percent(a, b);
  ASSERT_TRUE(std::isfinite(h));
  // at 1e300 the copy's x coordinates round to one value: a disc in y and z
  const auto bb = CGAL::Polygon_mesh_processing::bbox(b);
  const double diag = std::hypot(bb.xmax() - bb.xmin(), bb.ymax() - bb.ymin(), bb.zmax() - bb.zmin());
  ASSERT_GT(diag, 1.0);
  // the distance between the copies is the shift, to within the sphere's size
  EXPECT_NEAR(h / 100.0 * diag / 1e300, 1.0, 1e-6);
  // a sphere 1e200 across about the small one is no far copy: its distance
  // is its size, not that of the centres (0), beyond what this measures
  Mesh huge = a;
  for (const V v : huge.vertices()) huge.point(v) = K::Point_3(1e200 * a.point(v).x(), 1e200 * a.point(v).y(), 1e200 * a.point(v).z());
  EXPECT_EQ(Renka::hausdorff_percent(huge, a), std::numeric_limits<double>::infinity());
}

TEST(Quality, HausdorffOnTwoThreadsIsTheSameFigure) {
  // the two directed distances measured at once give the figure to the bit,
  // where they differ: one vertex of a smoothed torus pulled out, so that
  // the spike's tip is far from the input and the input near the spike
  const Mesh in = Renka_test::jittered_torus(60, 30, 0.8, 4);
  Mesh out = in;
  Renka::smooth_mesh(out);
  const V tip = *out.vertices().begin();
  out.point(tip) = out.point(tip) + K::Vector_3(0.3, 0.2, 0.4);
  const Mesh* const pair[2][2] = {{&in, &out}, {&out, &in}};
  for (const auto& [a, b] : pair) {
    const double one = Renka::hausdorff_percent(*a, *b, 1);
    EXPECT_GT(one, 1.0);
    EXPECT_EQ(Renka::hausdorff_percent(*a, *b, 2), one);
    EXPECT_EQ(Renka::hausdorff_percent(*a, *b, 0), one);
  }
}

TEST(Constraints, ConstrainedEdgesHoldTheirPolylines) {
  // CGAL's relax_constraints meaning: a constrained edge never flips; a vertex on
  // two of them slides along their polyline (a crease), on one or three or more
  // it stays (a corner), and so does a constrained vertex
  const Mesh in = Renka_test::jittered_torus(30, 14, 0.8, 9);
  Mesh out = in;
  auto vcm = out.add_property_map<V, bool>("v:c", false).first;
  auto ecm = out.add_property_map<Mesh::Edge_index, bool>("e:c", false).first;
  auto cat = out.add_property_map<V, Renka::Vertex_category>("v:cat").first;
  std::size_t i = 0;
  for (V v : out.vertices()) vcm[v] = (i++ % 7 == 0);
  std::vector<std::pair<V, V>> constrained;
  i = 0;
  for (auto e : out.edges())
    if (i++ % 11 == 0 || (out.source(out.halfedge(e)).idx() + 1 == out.target(out.halfedge(e)).idx())) {
      ecm[e] = true;
      constrained.push_back({out.vertex(e, 0), out.vertex(e, 1)});
    }
  auto rep = Renka::smooth_mesh(out, Renka::parameters::vertex_is_constrained_map(vcm).edge_is_constrained_map(ecm)
                                         .vertex_category_map(cat));
  EXPECT_GT(rep.flips, 0u);
  std::map<V, std::vector<std::pair<V, V>>> at;
  for (auto& pr : constrained) {
    EXPECT_TRUE(CGAL::halfedge(pr.first, pr.second, out).second) << "a constrained edge was flipped";
    at[pr.first].push_back(pr);
    at[pr.second].push_back(pr);
  }
  std::size_t creases_moved = 0;
  for (V v : out.vertices()) {
    if (!at.count(v) || vcm[v]) continue;
    if (at[v].size() != 2) {
      EXPECT_EQ(int(cat[v]), int(Renka::Vertex_category::corner));
      continue;
    }
    if (cat[v] != Renka::Vertex_category::crease) continue;  // a polyline that turns sharply: a corner
    // on one of the input segments of its polyline (the model keeps the input's)
    double d = 1e300;
    for (auto& [a, b] : at[v]) {
      const K::Segment_3 seg(in.point(a), in.point(b));
      d = std::min(d, std::sqrt(CGAL::squared_distance(seg, out.point(v))));
    }
    EXPECT_LE(d, 1e-9) << "crease vertex off its polyline";
    creases_moved += !same_bits(out.point(v), in.point(v));
  }
  EXPECT_GT(creases_moved, 0u) << "no crease vertex slid: the test checks nothing";
  check_invariants(in, out, [&](V v) { return vcm[v] || (at.count(v) && at[v].size() != 2); }, "constrained torus");
}

TEST(Constraints, FaceRangeLeavesTheRestAlone) {
  const Mesh in = Renka_test::random_sphere(600, 12);
  Mesh out = in;
  std::vector<Mesh::Face_index> upper;
  for (auto f : out.faces())
    if (out.point(out.target(out.halfedge(f))).z() > 0.2) upper.push_back(f);
  const Renka::Smoothing_report rep = Renka::smooth_mesh(upper, out, Renka::parameters::method(Method::hybrid));
  EXPECT_GT(rep.flips, 0u);
  // a valid mesh with no two edges between the same two vertices: at the
  // part's border Lawson's test of an existing edge asks the mesh, which the
  // flips made so far must have reached
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(out));
  for (V v : out.vertices()) {
    std::set<V> around;
    for (auto h : CGAL::halfedges_around_target(v, out)) EXPECT_TRUE(around.insert(out.source(h)).second);
  }
  std::size_t moved = 0;
  for (V v : out.vertices()) {
    bool inside = true;
    for (auto h : CGAL::halfedges_around_target(v, out))
      if (std::find(upper.begin(), upper.end(), out.face(h)) == upper.end()) inside = false;
    if (!inside) {
      EXPECT_TRUE(same_bits(out.point(v), in.point(v)));
    }
    moved += !same_bits(out.point(v), in.point(v));
  }
  EXPECT_GT(moved, 0u);
  // faces outside the range keep their vertices
  for (auto f : out.faces())
    if (std::find(upper.begin(), upper.end(), f) == upper.end()) {
      auto h = out.halfedge(f);
      auto hin = in.halfedge(f);
      std::set<V> a = {out.source(h), out.target(h), out.target(out.next(h))};
      std::set<V> b = {in.source(hin), in.target(hin), in.target(in.next(hin))};
      EXPECT_EQ(a, b);
    }
}

TEST(Categories, BoxCornersEdgesAndFaces) {
  const Mesh in = Renka_test::jittered_box(6, 0.6, 4);
  for (auto det : {Renka::Feature_detection::structure_tensor, Renka::Feature_detection::shape_weighted}) {
    Mesh out = in;
    auto cat = out.add_property_map<V, Renka::Vertex_category>("v:cat").first;
    auto rep = Renka::smooth_mesh(out, Renka::parameters::number_of_iterations(1).vertex_category_map(cat).feature_detection(det));
    EXPECT_EQ(rep.corners, 8u);
    for (V v : out.vertices()) {
      const auto& p = in.point(v);
      int on = 0;
      for (double c : {p.x(), p.y(), p.z()}) on += (c == 0.0 || c == 1.0);
      const Renka::Vertex_category expected =
          on == 3 ? Renka::Vertex_category::corner : on == 2 ? Renka::Vertex_category::crease : Renka::Vertex_category::smooth;
      EXPECT_EQ(int(cat[v]), int(expected)) << p;
    }
  }
}

TEST(Categories, SphereIsSmooth) {
  Mesh m = Renka_test::random_sphere(2000, 8);
  auto rep = Renka::smooth_mesh(m, Renka::parameters::number_of_iterations(3));
  EXPECT_EQ(rep.corners, 0u);
  EXPECT_LE(rep.creases, 20u);
}

TEST(Generic, Polyhedron3) {
  using Polyhedron = CGAL::Polyhedron_3<K>;
  const Mesh sm = Renka_test::random_sphere(422, 1);
  Polyhedron p;
  CGAL::copy_face_graph(sm, p);
  const auto q0 = Renka::mesh_quality(p);
  const auto rep = Renka::smooth_mesh(p, Renka::parameters::method(Method::hybrid).number_of_iterations(30).do_project(false));
  const auto q1 = Renka::mesh_quality(p);
  EXPECT_GT(rep.flips, 0u);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(p));
  EXPECT_EQ(p.size_of_vertices(), sm.number_of_vertices());
  EXPECT_GT(q1.alpha_min, std::max(30.0, q0.alpha_min));
}

TEST(Generic, DensitiesOnPolyhedron3WithAnAssociativeMap) {
  using Polyhedron = CGAL::Polyhedron_3<K>;
  const Mesh sm = Renka_test::random_sphere(800, 2, 2.0);
  Polyhedron p;
  CGAL::copy_face_graph(sm, p);
  using VD = boost::graph_traits<Polyhedron>::vertex_descriptor;
  std::map<VD, double> store;
  boost::associative_property_map<std::map<VD, double>> dmap(store);
  Renka::feature_size_density(p, dmap);
  std::vector<double> lfs;
  for (const auto& kv : store) lfs.push_back(1.0 / std::sqrt(kv.second));
  EXPECT_EQ(lfs.size(), sm.number_of_vertices());
  EXPECT_NEAR(median(lfs), 2.0, 0.3);
  Renka::curvature_density(p, dmap);
  const auto rep = Renka::smooth_mesh(p, Renka::parameters::method(Method::curvature_density).number_of_iterations(5));
  EXPECT_GT(rep.seconds_density, 0.0);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(p));
}

TEST(Driver, VisitorStopsTheRun) {
  Mesh m = Renka_test::random_sphere(300, 2);
  int calls = 0;
  auto rep = Renka::smooth_mesh(m, Renka::parameters::iteration_visitor([&](const Renka::Iteration_figures& f) {
    ++calls;
    EXPECT_EQ(f.iteration, calls);
    return f.iteration < 2;
  }));
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(rep.iterations, 2);
  EXPECT_EQ(rep.history.size(), 2u);
}

TEST(Driver, ConstantDensityIsUniformArea) {
  // a constant density weighs every triangle alike: the uniform-area result
  Mesh a = Renka_test::random_sphere(300, 2), b = a;
  auto dens = b.add_property_map<V, double>("v:rho", 3.0).first;
  Renka::smooth_mesh(a, Renka::parameters::method(Method::uniform_area).number_of_iterations(5));
  Renka::smooth_mesh(b, Renka::parameters::method(Method::curvature_density).vertex_density_map(dens).number_of_iterations(5));
  double d = 0;
  for (V v : a.vertices()) d = std::max(d, std::sqrt(CGAL::squared_distance(a.point(v), b.point(v))));
  EXPECT_LT(d, 1e-9);
  auto bad = b.add_property_map<V, double>("v:bad", 0.0).first;
  EXPECT_THROW(Renka::smooth_mesh(b, Renka::parameters::method(Method::curvature_density).vertex_density_map(bad)),
               std::invalid_argument);
  EXPECT_THROW(Renka::smooth_mesh(b, Renka::parameters::method(Method::curvature_density).density_bounds(std::make_pair(2.0, 1.0))),
               std::invalid_argument);
}

TEST(Driver, BadOptionsAndBadMeshesAreRefused) {
  Mesh m = Renka_test::random_sphere(100, 2);
  EXPECT_THROW(Renka::smooth_mesh(m, Renka::parameters::max_step(-1.0)), std::invalid_argument);
  EXPECT_THROW(Renka::smooth_mesh(m, Renka::parameters::sweeps_per_iteration(0)), std::invalid_argument);
  Mesh nan = m;
  nan.point(*nan.vertices().begin()) = K::Point_3(std::nan(""), 0, 0);
  EXPECT_THROW(Renka::smooth_mesh(nan), Renka::Invalid_input);
  Mesh quad;
  quad.add_face(quad.add_vertex({0, 0, 0}), quad.add_vertex({1, 0, 0}), quad.add_vertex({1, 1, 0}), quad.add_vertex({0, 1, 0}));
  EXPECT_THROW(Renka::smooth_mesh(quad), Renka::Invalid_input);
  Mesh empty;
  EXPECT_EQ(Renka::smooth_mesh(empty).iterations, 0);
  // an int parameter given a number that is not a whole int: refused by
  // name (1e10 overflowed into "must be >= 0", 2.9 ran 2 iterations)
  auto refused_by_name = [&](const auto& np, const std::string& name) {
    Mesh c = m;
    try {
      Renka::smooth_mesh(c, np);
      ADD_FAILURE() << name << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(name + " must be a whole number"), std::string::npos) << e.what();
    }
  };
  refused_by_name(Renka::parameters::number_of_iterations(1e10), "number_of_iterations");
  refused_by_name(Renka::parameters::number_of_iterations(2.9), "number_of_iterations");
  refused_by_name(Renka::parameters::lift_iterations(3e9), "lift_iterations");
  refused_by_name(Renka::parameters::angle_iterations(std::nan("")), "angle_iterations");
  refused_by_name(Renka::parameters::number_of_threads(std::size_t(1) << 40), "number_of_threads");
  refused_by_name(Renka::parameters::sweeps_per_iteration(-1e12), "sweeps_per_iteration");
  refused_by_name(Renka::parameters::stall_iterations(2147483648.0f), "stall_iterations");  // float(INT_MAX)
  Mesh whole = m;  // a whole double, and a short, are whole ints
  EXPECT_EQ(Renka::smooth_mesh(whole, Renka::parameters::number_of_iterations(2.0).angle_iterations(short(1))).iterations,
            Renka::smooth_mesh(m, Renka::parameters::number_of_iterations(2).angle_iterations(1)).iterations);
}

TEST(Driver, EnumValuesOutsideTheirEnumeratorsAreRefused) {
  // an enum holds any value of its underlying type: Method(99) once went to
  // the density phase without densities and read a null pointer
  const Mesh in = Renka_test::random_sphere(100, 2);
  namespace P = Renka::parameters;
  auto refused = [&](const auto& np, const char* what) {
    Mesh m = in;
    EXPECT_THROW(Renka::smooth_mesh(m, np), std::invalid_argument) << what;
    for (V v : m.vertices()) ASSERT_TRUE(same_bits(m.point(v), in.point(v))) << what;
  };
  refused(P::method(static_cast<Method>(99)), "Method 99");
  refused(P::method(static_cast<Method>(-1)), "Method -1");
  refused(P::feature_detection(static_cast<Renka::Feature_detection>(7)), "Feature_detection 7");
  refused(P::flip_guard(static_cast<Renka::Flip_guard>(7)), "Flip_guard 7");
  Mesh m = in;
  auto cat = m.add_property_map<V, Renka::Vertex_category>("v:cat").first;
  EXPECT_THROW(Renka::categorize_vertices(m, cat, P::feature_detection(static_cast<Renka::Feature_detection>(7))),
               std::invalid_argument);
}

TEST(Driver, MessagesNameAVertexByItsIndexToo) {
  // a Surface_mesh whose v0 is removed: vertex 100 of vertices(g) is v101,
  // and a message gives both
  const Mesh m = Renka_test::random_sphere(200, 3);
  Mesh g;
  const V gone = g.add_vertex(K::Point_3(9, 9, 9));
  for (V v : m.vertices()) g.add_vertex(m.point(v));
  auto shifted = [](V v) { return V(Mesh::size_type(std::size_t(v) + 1)); };
  for (auto f : m.faces()) {
    std::vector<V> c;
    for (V v : vertices_around_face(m.halfedge(f), m)) c.push_back(shifted(v));
    g.add_face(c);
  }
  g.remove_vertex(gone);
  g.point(V(Mesh::size_type(101))) = K::Point_3(std::nan(""), 0, 0);
  for (int k = 0; k < 2; ++k) {
    try {
      if (k == 0) Renka::smooth_mesh(g);
      else Renka::mesh_quality(g);
      ADD_FAILURE() << "no exception";
    } catch (const Renka::Invalid_input& e) {
      EXPECT_NE(std::string(e.what()).find("vertex 100 (index 101)"), std::string::npos) << e.what();
    }
  }
}

TEST(Driver, RangeFacesThatAreNotTheMeshsAreRefused) {
  // the null face, a removed face, a face beyond the mesh's: Invalid_input,
  // not a read out of bounds (the null face crashed the run)
  const Mesh in = Renka_test::random_sphere(200, 3);
  using F = Mesh::Face_index;
  Mesh removed = in;
  const F gone = *removed.faces().begin();
  CGAL::Euler::remove_face(removed.halfedge(gone), removed);
  const std::vector<std::pair<const Mesh*, F>> cases = {
      {&in, F()}, {&removed, gone}, {&in, F(Mesh::size_type(in.num_faces() + 5))}};
  for (const auto& [source, face] : cases) {
    Mesh mesh = *source;
    std::vector<F> range(std::next(mesh.faces().begin(), 10), std::next(mesh.faces().begin(), 30));
    range.push_back(face);
    const Mesh before = mesh;
    EXPECT_THROW(Renka::smooth_mesh(range, mesh), Renka::Invalid_input);
    for (V v : mesh.vertices()) ASSERT_TRUE(same_bits(mesh.point(v), before.point(v)));
  }
}

TEST(Driver, RemovedElementsAreSkippedAsCgalDoes) {
  // a Surface_mesh with removed, uncollected elements (isotropic_remeshing leaves
  // them): the valid elements are smoothed, the removed ones left alone
  Mesh holes = Renka_test::random_sphere(400, 5);
  const V gone = *holes.vertices().begin();
  std::vector<Mesh::Face_index> star;
  for (auto f : CGAL::faces_around_target(holes.halfedge(gone), holes)) star.push_back(f);
  for (auto f : star) CGAL::Euler::remove_face(holes.halfedge(f), holes);  // leaves a hole; `gone` is removed
  const V last = *std::prev(holes.vertices().end());
  std::vector<Mesh::Face_index> last_star;
  for (auto f : CGAL::faces_around_target(holes.halfedge(last), holes)) last_star.push_back(f);
  for (auto f : last_star) CGAL::Euler::remove_face(holes.halfedge(f), holes);
  ASSERT_TRUE(holes.has_garbage());
  ASSERT_TRUE(holes.is_removed(gone));
  const Mesh before = holes;
  const double alpha_in = Renka::mesh_quality(holes).alpha_min;
  const Renka::Smoothing_report r = Renka::smooth_mesh(holes);
  EXPECT_GT(r.returned_iteration, 0);
  EXPECT_GT(Renka::mesh_quality(holes).alpha_min, alpha_in + 5);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(holes));
  EXPECT_EQ(holes.number_of_vertices(), before.number_of_vertices());
  EXPECT_EQ(holes.number_of_removed_vertices(), before.number_of_removed_vertices());
  EXPECT_EQ(holes.point(gone), before.point(gone));  // a removed vertex is not touched
  std::size_t moved = 0;
  for (V v : holes.vertices()) {
    ASSERT_TRUE(std::isfinite(CGAL::to_double(holes.point(v).x())));
    moved += holes.point(v) != before.point(v);
  }
  EXPECT_GT(moved, holes.number_of_vertices() / 2);
  // a copy without the garbage gets as good a result
  Mesh collected = before;
  collected.collect_garbage();
  Renka::smooth_mesh(collected);
  EXPECT_GT(Renka::mesh_quality(collected).alpha_min, alpha_in + 5);
}

TEST(Driver, FacesOutsideTheRangeMayHaveAnyDegree) {
  // a triangulated patch beside a quad: only the patch is smoothed, the quad's
  // vertices stay to the bit; a quad inside the range is refused
  Mesh m = Renka_test::random_square(300, 12, 3);
  std::vector<Mesh::Face_index> patch(m.faces().begin(), m.faces().end());
  // a quad on a border edge of the square
  Mesh::Halfedge_index border;
  for (auto h : m.halfedges())
    if (m.is_border(h)) { border = h; break; }
  const V a = m.source(border), b = m.target(border);
  const K::Point_3 pa = m.point(a), pb = m.point(b);
  const K::Vector_3 out = CGAL::cross_product(K::Vector_3(0, 0, 1), pb - pa);  // away from the square
  const V c = m.add_vertex(pa + out), d = m.add_vertex(pb + out);
  ASSERT_NE(m.add_face(a, b, d, c), Mesh::null_face());
  const Mesh before = m;
  const Renka::Smoothing_report r = Renka::smooth_mesh(patch, m);
  EXPECT_GT(r.returned_iteration, 0);  // an iterate with a larger smallest angle than the input's
  for (V v : {a, b, c, d}) EXPECT_EQ(m.point(v), before.point(v));
  EXPECT_THROW(Renka::smooth_mesh(m), Renka::Invalid_input);
}

TEST(Driver, BadDensityBoundsAreRefusedWhateverTheMethod) {
  const Mesh in = Renka_test::random_sphere(100, 2);
  for (Method meth : {Method::uniform_area, Method::hybrid, Method::laplacian, Method::curvature_density}) {
    for (auto bounds : {std::make_pair(-1.0, 1.0), std::make_pair(2.0, 1.0), std::make_pair(0.0, 0.0),
                        std::make_pair(1.0, std::nan("")), std::make_pair(HUGE_VAL, HUGE_VAL)}) {
      Mesh m = in;
      EXPECT_THROW(Renka::smooth_mesh(m, Renka::parameters::method(meth).density_bounds(bounds)), std::invalid_argument)
          << method_name(meth) << " " << bounds.first << " " << bounds.second;
      EXPECT_EQ(m.points()[*m.vertices().begin()], in.points()[*in.vertices().begin()]);  // refused before moving
    }
  }
  // the density functions refuse the same bounds
  Mesh m = in;
  auto d = m.add_property_map<V, double>("v:d", 0.0).first;
  for (auto bounds : {std::make_pair(HUGE_VAL, HUGE_VAL), std::make_pair(2.0, 1.0)}) {
    EXPECT_THROW(Renka::curvature_density(m, d, Renka::parameters::density_bounds(bounds)), std::invalid_argument);
    EXPECT_THROW(Renka::feature_size_density(m, d, Renka::parameters::density_bounds(bounds)), std::invalid_argument);
  }
  Renka::curvature_density(m, d, Renka::parameters::density_bounds(std::make_pair(1.0, HUGE_VAL)));
  for (V v : m.vertices()) EXPECT_GE(d[v], 1.0);
}

TEST(Driver, FrozenWorstTriangleDoesNotHoldTheRunBack) {
  // the pipeline case: the worst triangle has three frozen vertices; "never
  // worse" compares only what can change, and counts only the flips it keeps
  const Mesh in = load_cgal_mesh("fandisk.off");
  Mesh out = in;
  Mesh::Face_index worst;
  double smallest = 180;
  for (auto f : in.faces()) {
    const auto h = in.halfedge(f);
    const K::Point_3 p[3] = {in.point(in.source(h)), in.point(in.target(h)), in.point(in.target(in.next(h)))};
    for (int k = 0; k < 3; ++k) {
      const double a = CGAL::to_double(CGAL::approximate_angle(p[(k + 1) % 3], p[k], p[(k + 2) % 3]));
      if (a < smallest) { smallest = a; worst = f; }
    }
  }
  auto frozen = out.add_property_map<V, bool>("v:frozen", false).first;
  for (V v : out.vertices_around_face(out.halfedge(worst))) frozen[v] = true;
  const Renka::Smoothing_report r = Renka::smooth_mesh(out, Renka::parameters::vertex_is_constrained_map(frozen));
  EXPECT_GT(r.returned_iteration, 0);
  EXPECT_LE(r.kept_flips, r.flips);
  EXPECT_GT(fraction_under_30(in), fraction_under_30(out));
  check_invariants(in, out, [&](V v) { return frozen[v]; }, "fandisk, worst triangle frozen");
  // when the input comes back, no flip is kept
  Mesh same = load_cgal_mesh("cube.off");
  const Renka::Smoothing_report c = Renka::smooth_mesh(same);
  EXPECT_EQ(c.returned_iteration, 0);
  EXPECT_EQ(c.kept_flips, 0u);
}

TEST(Driver, IterationCountsMeanWhatTheySay) {
  const Mesh in = Renka_test::random_sphere(300, 7);
  // 0 runs nothing, whatever the later phases' counts
  for (Method m : {Method::hybrid, Method::curvature_density}) {
    Mesh out = in;
    const auto r = Renka::smooth_mesh(out, Renka::parameters::method(m).number_of_iterations(0).angle_iterations(5));
    EXPECT_EQ(r.iterations, 0);
    EXPECT_TRUE(r.stop_reason.empty());
    for (V v : out.vertices()) EXPECT_TRUE(same_bits(out.point(v), in.point(v)));
  }
  // otherwise the phases' counts add up, each bounded by its own count, and the
  // report says why each ended; without stalls each runs its whole count
  Mesh out = in;
  const auto r = Renka::smooth_mesh(out, Renka::parameters::number_of_iterations(12)
                                             .angle_iterations(3)
                                             .lift_iterations(4)
                                             .stall_iterations(0)
                                             .convergence_tolerance(0));
  EXPECT_EQ(r.iterations, 12 + 3 + 4);
  EXPECT_EQ(r.stop_reason, "uniform area 12 of 12 (bound); angle-based 3 of 3 (bound); worst-triangle stage 4 of 4 (bound)");
  EXPECT_EQ(r.history.size(), std::size_t(r.iterations));
  // with the default stall rule a long bound ends early on a converged mesh
  Mesh again = in;
  const auto s = Renka::smooth_mesh(again, Renka::parameters::number_of_iterations(200).convergence_tolerance(0));
  EXPECT_LT(s.iterations, 200);
  EXPECT_NE(s.stop_reason.find("(stalled)"), std::string::npos) << s.stop_reason;
}

TEST(Driver, CategoriesDescribeTheReturnedIterate) {
  // with protect_smallest_angle an earlier iterate may be returned: its categories,
  // not the last sweep's, reach the map and the report
  int checked_earlier = 0, checked_input = 0;
  for (const char* name : {"anchor.off", "elephant.off", "fandisk.off"}) {
    const Mesh in = load_cgal_mesh(name);
    Mesh m = in;
    auto cat = m.add_property_map<V, Renka::Vertex_category>("v:cat").first;
    const auto rep = Renka::smooth_mesh(m, Renka::parameters::number_of_iterations(12).vertex_category_map(cat));
    const Category_counts c = count_categories(m, cat);
    EXPECT_EQ(c.corners, rep.corners) << name;
    EXPECT_EQ(c.creases, rep.creases) << name;
    if (rep.returned_iteration > 0) {
      const auto& h = rep.history[std::size_t(rep.returned_iteration - 1)];
      EXPECT_EQ(rep.corners, h.corners) << name;
      EXPECT_EQ(rep.creases, h.creases) << name;
      checked_earlier += rep.returned_iteration < rep.iterations;
    } else {
      // the input returned: its own categories, as categorize_vertices gives them
      Mesh copy = in;
      auto c0 = copy.add_property_map<V, Renka::Vertex_category>("v:cat").first;
      Renka::categorize_vertices(copy, c0);
      for (V v : m.vertices()) EXPECT_EQ(int(cat[v]), int(c0[v])) << name;
      ++checked_input;
    }
  }
  EXPECT_GT(checked_earlier + checked_input, 0) << "no mesh returned an earlier iterate: the test checks nothing new";
}

TEST(Driver, HistoryAndQualityAgree) {
  // one measure: the last history entry is the quality of the result (last iterate returned),
  // also on needles, where acos of a cosine and atan2 differ; to rounding, as the run's unit
  // frame is the input's bounding box and mesh_quality's the result's
  std::vector<Named_mesh> meshes = property_meshes();
  Mesh needles = Renka_test::random_sphere(300, 9);
  for (V v : needles.vertices()) {
    if (v.idx() % 5) continue;
    const V w = needles.target(needles.next(needles.halfedge(v)));
    const auto &p = needles.point(v), &q = needles.point(w);
    needles.point(v) = K::Point_3(p.x() + (1 - 1e-9) * (q.x() - p.x()), p.y() + (1 - 1e-9) * (q.y() - p.y()),
                                  p.z() + (1 - 1e-9) * (q.z() - p.z()));
  }
  meshes.push_back({"needles", needles});
  for (const auto& nm : meshes) {
    Mesh m = nm.mesh;
    const auto rep = Renka::smooth_mesh(m, Renka::parameters::number_of_iterations(3).protect_smallest_angle(false));
    ASSERT_FALSE(rep.history.empty());
    const auto q = Renka::mesh_quality(m);
    EXPECT_NEAR(rep.history.back().alpha_min, q.alpha_min, 1e-9 * q.alpha_min) << nm.name;
    EXPECT_NEAR(rep.history.back().gamma_max, q.gamma_max, 1e-9 * q.gamma_max) << nm.name;
    EXPECT_NEAR(rep.history.back().sigma, q.sigma, 1e-9 * q.sigma) << nm.name;
  }
}

TEST(Categories, CategorizeVerticesMovesNothing) {
  const Mesh in = Renka_test::jittered_box(6, 0.6, 4);
  Mesh m = in;
  auto cat = m.add_property_map<V, Renka::Vertex_category>("v:cat").first;
  Renka::categorize_vertices(m, cat);
  for (V v : m.vertices()) EXPECT_TRUE(same_bits(m.point(v), in.point(v)));
  EXPECT_EQ(m.number_of_faces(), in.number_of_faces());
  const Category_counts c = count_categories(m, cat);
  EXPECT_EQ(c.corners, 8u);
  EXPECT_GT(c.creases, 0u);
  // constrained vertices come out fixed
  auto frozen = m.add_property_map<V, bool>("v:frozen", false).first;
  std::size_t n_frozen = 0;
  for (V v : m.vertices())
    if (v.idx() % 3 == 0) frozen[v] = true, ++n_frozen;
  Renka::categorize_vertices(m, cat, Renka::parameters::vertex_is_constrained_map(frozen));
  EXPECT_EQ(count_categories(m, cat).fixed, n_frozen);
}

TEST(Driver, DegenerateStarsStayPut) {
  // a vertex whose neighbours all coincide with it, inside a sphere
  Mesh m = Renka_test::random_sphere(200, 3);
  const V v0 = *m.vertices().begin();
  for (auto w : CGAL::vertices_around_target(v0, m)) m.point(w) = m.point(v0);
  const Mesh in = m;
  Renka::smooth_mesh(m, Renka::parameters::number_of_iterations(3));
  for (V v : m.vertices()) {
    const auto& p = m.point(v);
    EXPECT_TRUE(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()));
  }
  EXPECT_TRUE(same_bits(m.point(v0), in.point(v0)));
}

TEST(Shape, FlatSliverOfACadPartIsRepaired) {
  // a planar grid (a CAD part: every edge flat) with one triangle exactly flat:
  // its vertex on the midpoint of the opposite side. Its normal is zero or
  // noise, so the rule that keeps each edge on its side of the sharp angle
  // has no bend to keep there; before, it froze the sliver (alpha stayed 0).
  const int n = 8;
  Mesh m;
  std::vector<V> g;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) g.push_back(m.add_vertex(K::Point_3(i, j, 0)));
  auto at = [&](int i, int j) { return g[std::size_t(j * (n + 1) + i)]; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  m.point(at(4, 5)) = K::Point_3(4.5, 4.5, 0);  // onto the diagonal (4, 4)-(5, 5)
  ASSERT_EQ(Renka::mesh_quality(m).degenerate, 1u);
  const Mesh in = m;
  Renka::smooth_mesh(m);
  EXPECT_GT(Renka::mesh_quality(m).alpha_min, 30.0);
  EXPECT_EQ(Renka::mesh_quality(m).degenerate, 0u);
  EXPECT_LE(Renka::hausdorff_percent(in, m), 1e-6);
}

TEST(Shape, FlipsMakeNoFlatTriangleOnAThinStrip) {
  // a planar grid a billionth as wide as long: every angle's cosine rounds to
  // 1, and the flips' test that the pair's smallest angle does not shrink,
  // made by cosines, let Lawson join three vertices of one column (160
  // triangles of zero area with the Laplacian); by sines it holds
  const int n = 19;
  Mesh m;
  std::vector<V> g;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) g.push_back(m.add_vertex(K::Point_3(double(i) / n, 1e-9 * j / n, 0)));
  auto at = [&](int i, int j) { return g[std::size_t(j * (n + 1) + i)]; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  ASSERT_EQ(Renka::mesh_quality(m).degenerate, 0u);
  for (Method meth : {Method::laplacian, Method::sodt, Method::hybrid}) {
    Mesh out = m;
    Renka::smooth_mesh(out, Renka::parameters::method(meth));
    EXPECT_EQ(Renka::mesh_quality(out).degenerate, 0u) << method_name(meth);
  }
}

TEST(NeverWorse, GoodMeshesAreNotMadeWorse) {
  for (const char* name : {"elephant.off", "cow.off", "fandisk.off", "anchor.off"}) {
    const Mesh in = load_cgal_mesh(name);
    Mesh out = in;
    Renka::smooth_mesh(out);
    const double a0 = Renka::mesh_quality(in).alpha_min, a1 = Renka::mesh_quality(out).alpha_min;
    EXPECT_GE(a1, a0) << name;
    const double h = Renka::hausdorff_percent(in, out);
    if (std::string(name) != "anchor.off") {  // anchor: 519 vertices, coarse CAD
      EXPECT_LT(h, 2.0) << name;
    }
    std::printf("[ figures  ] %s: alpha %.1f -> %.1f, h %.2f%%\n", name, a0, a1, h);
  }
}

TEST(Parallel, MulticolourSweepsKeepInvariantsAndDoNotDependOnThreads) {
  for (const auto& nm : property_meshes()) {
    Mesh two = nm.mesh, three = nm.mesh;
    const auto r2 = Renka::smooth_mesh(two, Renka::parameters::number_of_threads(2).number_of_iterations(8));
    const auto r3 = Renka::smooth_mesh(three, Renka::parameters::number_of_threads(3).number_of_iterations(8));
    EXPECT_EQ(r2.flips, r3.flips) << nm.name;
    std::size_t differ = 0;
    for (V v : two.vertices()) differ += !same_bits(two.point(v), three.point(v));
    EXPECT_EQ(differ, 0u) << nm.name;
    check_invariants(nm.mesh, two, [&](V v) { return nm.mesh.is_border(v); }, nm.name + " / 2 threads");
  }
  {  // 20 blocks of movers: colours with several blocks each, moving concurrently
    const Mesh in = Renka_test::random_sphere(20000, 5);
    Mesh one = in, two = in, three = in;
    auto run = [](Mesh& m, int threads) {
      Renka::smooth_mesh(m, Renka::parameters::number_of_threads(threads).number_of_iterations(4).angle_iterations(2)
                                .lift_iterations(0));  // the sweeps alone (the stage: Sweep.LevelsMoveAsTheOrderDoes)
    };
    run(one, 1);
    run(two, 2);
    run(three, 3);
    std::size_t differ = 0;
    for (V v : two.vertices()) differ += !same_bits(two.point(v), three.point(v));
    EXPECT_EQ(differ, 0u) << "random sphere 20000";
    check_invariants(in, two, [](V) { return false; }, "random sphere 20000 / 2 threads");
    // each block sweeps in storage order, as one thread does: the same quality to within a degree
    EXPECT_GE(Renka::mesh_quality(two).alpha_min, Renka::mesh_quality(one).alpha_min - 1.0);
    std::printf("[ figures  ] random sphere 20000: alpha %.2f on one thread, %.2f on two\n",
                Renka::mesh_quality(one).alpha_min, Renka::mesh_quality(two).alpha_min);
  }
  Mesh m = Renka_test::random_sphere(422, 1);
  Renka::smooth_mesh(m, Renka::parameters::number_of_threads(0).number_of_iterations(60).do_project(false));
  EXPECT_GE(Renka::mesh_quality(m).alpha_min, 35.0);  // same bound as the sequential order
  EXPECT_THROW(Renka::smooth_mesh(m, Renka::parameters::number_of_threads(-1)), std::invalid_argument);
}


TEST(Categories, ShapeWeightingDropsScanCornersKeepsCadCreases) {
  auto count = [](const Mesh& in, Renka::Feature_detection det) {
    Mesh m = in;
    auto cat = m.add_property_map<V, Renka::Vertex_category>("v:cat").first;
    Renka::categorize_vertices(m, cat, Renka::parameters::feature_detection(det));
    return count_categories(m, cat);
  };
  for (const char* scan : {"cow.off", "bones.off", "femur.off"}) {
    const Mesh in = load_cgal_mesh(scan);
    const auto plain = count(in, Renka::Feature_detection::structure_tensor);
    const auto shaped = count(in, Renka::Feature_detection::shape_weighted);
    EXPECT_LT(shaped.corners, plain.corners) << scan;
    std::printf("[ figures  ] %s corners: structure tensor %zu, shape weighted %zu\n", scan, plain.corners, shaped.corners);
  }
  const Mesh fandisk = load_cgal_mesh("fandisk.off");
  const auto plain = count(fandisk, Renka::Feature_detection::structure_tensor);
  const auto shaped = count(fandisk, Renka::Feature_detection::shape_weighted);
  EXPECT_EQ(shaped.corners, plain.corners);
  EXPECT_GE(double(shaped.creases), 0.98 * double(plain.creases));
}

// --- densities (seed 2.4) -------------------------------------------------------

namespace {
std::vector<double> densities(const Mesh& m, bool curvature) {
  Mesh c = m;
  auto d = c.add_property_map<V, double>("v:d", 0.0).first;
  if (curvature) Renka::curvature_density(c, d);
  else Renka::feature_size_density(c, d);
  std::vector<double> out;
  for (V v : c.vertices()) out.push_back(d[v]);
  return out;
}
std::vector<double> ranks(const std::vector<double>& x) {
  std::vector<std::size_t> idx(x.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> r(x.size());
  for (std::size_t i = 0; i < idx.size(); ++i) r[idx[i]] = double(i);
  return r;
}
double spearman(const std::vector<double>& x, const std::vector<double>& y) {
  const std::vector<double> a = ranks(x), b = ranks(y);
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) { ma += a[i]; mb += b[i]; }
  ma /= a.size(); mb /= b.size();
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb); saa += (a[i] - ma) * (a[i] - ma); sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}
// largest principal curvature of the ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 at p
double ellipsoid_curvature(const K::Point_3& p, double a, double b, double c) {
  using Renka::internal::Vec3;
  const Vec3 g(2 * p.x() / (a * a), 2 * p.y() / (b * b), 2 * p.z() / (c * c));
  const double lg = Renka::internal::norm(g);
  const Vec3 n = (1.0 / lg) * g;
  const double H[3] = {2 / (a * a), 2 / (b * b), 2 / (c * c)};
  const double nn[3] = {n.x, n.y, n.z};
  double M[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {  // P H P / |g| with P = I - n n^T
      double s = 0;
      for (int k = 0; k < 3; ++k) s += ((i == k) - nn[i] * nn[k]) * H[k] * ((k == j) - nn[k] * nn[j]);
      M[i][j] = s / lg;
    }
  Renka::internal::Sym3 S;
  S.xx = M[0][0]; S.xy = M[0][1]; S.xz = M[0][2]; S.yy = M[1][1]; S.yz = M[1][2]; S.zz = M[2][2];
  double l1, l2, l3;
  Renka::internal::symmetric_eigenvalues(S, l1, l2, l3);
  return l1;
}
}  // namespace

TEST(Density, FeatureSizeWithoutThePoleCodeSaysWhatToInclude) {
  // smooth_mesh.h leaves the 3D triangulation out; density.h registers it
  EXPECT_NE(Renka::internal::registered_feature_size(), nullptr);  // this program includes density.h
  const std::vector<Renka::internal::Vec3> pos = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  try {
    Renka::internal::feature_size_densities(pos, {1, 1, 1, 1}, {1e-3, 1e3}, Renka::internal::Unit_frame(), nullptr);
    FAIL() << "no error without a feature-size function";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("<Renka/density.h>"), std::string::npos) << e.what();
  }
}

TEST(Density, FeatureSizeIsTheSameEveryTime) {
  // the cospherical points of a CAD part: a parallel triangulation differed
  // from run to run in the last bits, and the run made a different mesh of it
  const Mesh in = load_cgal_mesh("fandisk.off");
  const std::vector<double> first = densities(in, false);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(densities(in, false), first) << k;
  Mesh a = in, b = in;
  const auto np = Renka::parameters::method(Method::feature_size_density).number_of_iterations(5);
  Renka::smooth_mesh(a, np);
  Renka::smooth_mesh(b, np);
  for (auto v : a.vertices()) ASSERT_EQ(a.point(v), b.point(v));
}

TEST(Density, AQuadraticTriangulationIsRefusedBeforeItIsBuilt) {
  // points on two skew lines: their Delaunay triangulation has some n^2 / 4
  // cells (20 000 points: 100 million, 11 GB); refused against a budget of
  // 100 MB from a sample's triangulation, where a sphere of as many points
  // (some seven cells a point) passes
  using Renka::internal::Pole_triangulation;
  using Renka::internal::Vec3;
  const std::size_t n = 20000;
  std::vector<Vec3> lines, sphere;
  Renka_test::Rng rng(5);
  for (std::size_t i = 0; i < n / 2; ++i) {
    lines.push_back(Vec3(double(i) / n, 0, 0));
    lines.push_back(Vec3(0, double(i) / n, 1));
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 p(rng.normal(), rng.normal(), rng.normal());
    sphere.push_back((1.0 / norm(p)) * p);
  }
  try {
    Renka::internal::check_pole_triangulation_size(Pole_triangulation::input(lines), 1e8);
    FAIL() << "the skew lines were not refused";
  } catch (const Renka::Invalid_input& e) {
    EXPECT_NE(std::string(e.what()).find("curvature density"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(Renka::internal::check_pole_triangulation_size(Pole_triangulation::input(sphere), 1e8));
}

TEST(Density, TheSizeCheckSamplesTheSamePointsInAnyOrder) {
  // a sphere of 18 000 points and two skew lines of 1024 each: the whole
  // triangulation is small (the lines are a tenth of the points), but a file
  // that put the lines' points at every (n / 2048)-th place made a sample of
  // the lines alone, refused as growing with the square; the same points in
  // their natural order passed. The sample is now chosen by the points.
  using Renka::internal::Pole_triangulation;
  using Renka::internal::Vec3;
  Renka_test::Rng rng(17);
  std::vector<Vec3> sphere, lines;
  for (std::size_t i = 0; i < 18000; ++i) {
    const Vec3 p(rng.normal(), rng.normal(), rng.normal());
    sphere.push_back((1.0 / norm(p)) * p);
  }
  for (std::size_t i = 0; i < 1024; ++i) {
    lines.push_back(Vec3(-2 + 4.0 * double(i) / 1024, 0, 1.5));
    lines.push_back(Vec3(0, -2 + 4.0 * double(i) / 1024, -1.5));
  }
  const std::size_t n = sphere.size() + lines.size(), stride = n / 2048;
  std::vector<Vec3> natural = sphere, aimed;
  natural.insert(natural.end(), lines.begin(), lines.end());
  std::size_t next_sphere = 0, next_line = 0;
  for (std::size_t i = 0; i < n; ++i)
    aimed.push_back((i % stride == 0 && next_line < lines.size()) || next_sphere == sphere.size() ? lines[next_line++]
                                                                                                  : sphere[next_sphere++]);
  std::vector<Vec3> shuffled = natural;
  for (std::size_t i = shuffled.size() - 1; i > 0; --i) std::swap(shuffled[i], shuffled[std::size_t(rng.engine() % (i + 1))]);
  auto sample_of = [](const std::vector<Vec3>& pos) {
    std::vector<std::array<double, 3>> out;
    for (const auto& p : Renka::internal::pole_sample(Pole_triangulation::input(pos), 2048))
      out.push_back({p.first.x(), p.first.y(), p.first.z()});
    return out;
  };
  const auto sample = sample_of(natural);
  ASSERT_EQ(sample.size(), std::size_t(2048));
  EXPECT_EQ(sample_of(aimed), sample);
  EXPECT_EQ(sample_of(shuffled), sample);
  std::size_t on_lines = 0;
  for (const auto& p : sample) on_lines += std::abs(std::abs(p[2]) - 1.5) < 1e-12;
  EXPECT_GT(on_lines, 50u);   // about a tenth of the points, a tenth of the sample
  EXPECT_LT(on_lines, 400u);
  for (const auto* pos : {&natural, &aimed, &shuffled})
    EXPECT_NO_THROW(Renka::internal::check_pole_triangulation_size(Pole_triangulation::input(*pos), 1e8));
}

TEST(Density, AQuadraticTriangulationIsRefusedWhateverTheOrderAndSize) {
  // the sample of the check above is taken at fixed places of the input: a
  // file that puts a sphere's points there, and the skew lines everywhere
  // else, passed it (and below 16 384 points there is no sample at all); the
  // triangulation's own growth is bounded too (max_pole_cells), in any order
  using Renka::internal::Vec3;
  for (const std::size_t lines_n : {std::size_t(4000), std::size_t(16000)}) {
    std::vector<Vec3> pos;
    for (std::size_t i = 0; i < lines_n; ++i) {
      pos.push_back(Vec3(double(i) / lines_n, 0, 0));
      pos.push_back(Vec3(0, double(i) / lines_n, 1));
    }
    // 2048 sphere points at the indices the sampled check reads, when there are enough points for it
    const std::size_t n = pos.size() + 2048, stride = n / 2048;
    Renka_test::Rng rng(9);
    std::vector<Vec3> all;
    std::size_t next_line = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (i % stride == 0 && i / stride < 2048) {
        const Vec3 p(rng.normal(), rng.normal(), rng.normal());
        all.push_back(Vec3(3, 3, 3) + (0.2 / norm(p)) * p);  // apart: the lines still see each other
      } else {
        all.push_back(pos[next_line++]);
      }
    }
    while (next_line < pos.size()) all.push_back(pos[next_line++]);
    const auto t0 = std::chrono::steady_clock::now();
    try {
      Renka::internal::local_feature_size(all);
      FAIL() << "skew lines of " << lines_n << " points were not refused";
    } catch (const Renka::Invalid_input& e) {
      EXPECT_NE(std::string(e.what()).find("curvature density"), std::string::npos) << e.what();
    }
    std::printf("[ figures  ] skew lines of %zu points each and a sphere: refused after %.2f s\n", lines_n,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  EXPECT_EQ(Renka::internal::max_pole_cells(1000, 0), std::size_t(32 * 1000 + (1 << 20)));
  EXPECT_EQ(Renka::internal::max_pole_cells(1000, 110.0 * 5000), std::size_t(5000));
}

TEST(Density, SpheresOfSeveralRadii) {
  for (double R : {0.5, 1.0, 3.0}) {
    // the densities are computed on the meshes being smoothed: a random sphere
    // after a few uniform-area iterations (on the raw hull, needle normals
    // inflate the largest turning angle per edge length)
    Mesh m = Renka_test::random_sphere(2000, 21, R);
    Renka::smooth_mesh(m, Renka::parameters::method(Method::uniform_area).number_of_iterations(10).do_project(false));
    std::vector<double> lfs;
    for (double d : densities(m, false)) lfs.push_back(1.0 / std::sqrt(d));
    EXPECT_NEAR(median(lfs), R, 0.15 * R) << R;
    EXPECT_NEAR(median(densities(m, true)), 1.0 / R, 0.2 / R) << R;
  }
}

TEST(Density, CylinderAwayFromTheEnds) {
  const double r = 0.5;
  const Mesh m = Renka_test::cylinder(64, 48, r, 4.0, 0.5, 3);
  const std::vector<double> fs = densities(m, false), cv = densities(m, true);
  std::vector<double> lfs, kappa;
  std::size_t i = 0;
  for (V v : m.vertices()) {
    const double z = m.point(v).z();
    if (z > 1.0 && z < 3.0) {
      lfs.push_back(1.0 / std::sqrt(fs[i]));
      kappa.push_back(cv[i]);
    }
    ++i;
  }
  EXPECT_NEAR(median(lfs), r, 0.15 * r);
  EXPECT_NEAR(median(kappa), 1.0 / r, 0.2 / r);
}

TEST(Density, FlatAndDegenerateInputsGiveBoundedDensities) {
  const Mesh square = Renka_test::random_square(300, 40, 4);
  for (bool curvature : {true, false}) {
    for (double d : densities(square, curvature)) {
      EXPECT_TRUE(std::isfinite(d));
      EXPECT_GT(d, 0.0);
    }
  }
  // duplicate vertices: two vertices of a sphere at one place
  Mesh dup = Renka_test::random_sphere(400, 6);
  auto it = dup.vertices().begin();
  const V a = *it++, b = *it;
  dup.point(b) = dup.point(a);
  for (bool curvature : {true, false})
    for (double d : densities(dup, curvature)) EXPECT_TRUE(std::isfinite(d) && d > 0);
  // a single triangle
  Mesh one;
  one.add_face(one.add_vertex({0, 0, 0}), one.add_vertex({1, 0, 0}), one.add_vertex({0, 1, 0}));
  for (bool curvature : {true, false})
    for (double d : densities(one, curvature)) EXPECT_TRUE(std::isfinite(d) && d > 0);
  // a sphere of radius 1e-300: 1 / LFS^2 is beyond the doubles, and is the
  // largest double rather than infinity (the curvature, 1e300, fits)
  Mesh tiny = Renka_test::random_sphere(400, 6);
  for (V v : tiny.vertices()) tiny.point(v) = CGAL::ORIGIN + (tiny.point(v) - CGAL::ORIGIN) * 1e-300;
  for (bool curvature : {true, false})
    for (double d : densities(tiny, curvature)) EXPECT_TRUE(std::isfinite(d) && d > 0) << d;
  // and smoothing with computed densities runs on them
  Mesh s = square;
  Renka::smooth_mesh(s, Renka::parameters::method(Method::feature_size_density).number_of_iterations(3));
  check_invariants(square, s, [&](V v) { return square.is_border(v); }, "square, feature size");
}

TEST(Density, NonFiniteCoordinatesAndQuadsAreRefused) {
  // as smooth_mesh refuses them: a NaN went on into the 3D triangulation
  // (a CGAL assertion with assertions on, made-up densities without), and a
  // quad was measured as its first three corners
  Mesh nan = Renka_test::random_sphere(200, 3);
  nan.point(*nan.vertices().begin()) = K::Point_3(std::nan(""), 0, 0);
  Mesh quad;
  quad.add_face(quad.add_vertex({0, 0, 0}), quad.add_vertex({1, 0, 0}), quad.add_vertex({1, 1, 0}), quad.add_vertex({0, 1, 0}));
  for (Mesh* m : {&nan, &quad}) {
    auto d = m->add_property_map<V, double>("v:d", -7.0).first;
    EXPECT_THROW(Renka::curvature_density(*m, d), Renka::Invalid_input);
    EXPECT_THROW(Renka::feature_size_density(*m, d), Renka::Invalid_input);
    for (V v : m->vertices()) EXPECT_EQ(d[v], -7.0);  // unchanged
    EXPECT_THROW(Renka::mesh_quality(*m), Renka::Invalid_input);
  }
}

TEST(Density, EllipsoidIsGraded) {
  const double A = 3, B = 1, C = 1;
  const Mesh in = Renka_test::random_ellipsoid(1500, A, B, C, 8);
  auto correlation = [&](Method meth) {
    Mesh m = in;
    // the last iterate (not the best-angle one), long enough for areas to migrate
    Renka::smooth_mesh(m, Renka::parameters::method(meth)
                              .number_of_iterations(200)
                              .stall_iterations(0)
                              .protect_smallest_angle(false)
                              .do_project(false));
    std::vector<double> area, kappa;
    for (auto f : m.faces()) {
      const auto h = m.halfedge(f);
      const auto& p = m.point(m.source(h));
      const auto& q = m.point(m.target(h));
      const auto& r = m.point(m.target(m.next(h)));
      area.push_back(std::sqrt(CGAL::squared_area(p, q, r)));
      const K::Point_3 g = CGAL::centroid(p, q, r);
      const double s = std::sqrt(g.x() * g.x() / (A * A) + g.y() * g.y() / (B * B) + g.z() * g.z() / (C * C));
      kappa.push_back(ellipsoid_curvature(K::Point_3(g.x() / s, g.y() / s, g.z() / s), A, B, C));
    }
    check_invariants(in, m, [](V) { return false; }, "ellipsoid");
    return spearman(area, kappa);
  };
  const double rc = correlation(Method::curvature_density), rf = correlation(Method::feature_size_density),
               ru = correlation(Method::uniform_area);
  std::printf("[ figures  ] ellipsoid 3-1-1: Spearman(area, curvature) curvature %.2f, feature size %.2f, uniform %.2f\n",
              rc, rf, ru);
  EXPECT_LE(rc, -0.6);
  EXPECT_LE(rf, -0.6);
  EXPECT_LT(std::abs(ru), 0.3);
}

TEST(Density, VariableDensityThenAngleCombination) {
  // the seed's "Var. density" (Table 5): curvature weights, then angle-based iterations, in one call
  const Mesh in = load_cgal_mesh("fandisk.off");
  Mesh density_only = in, m = in;
  const auto np = Renka::parameters::method(Method::curvature_density).number_of_iterations(30);
  const Renka::Smoothing_report first = Renka::smooth_mesh(density_only, np);
  const Renka::Smoothing_report rep = Renka::smooth_mesh(m, np.angle_iterations(5));
  EXPECT_EQ(first.history.size(), std::size_t(first.iterations));  // no angle phase by default
  // the same density phase, then up to 5 angle-based iterations; the best iterate of a superset
  ASSERT_GT(rep.iterations, first.iterations);
  EXPECT_LE(rep.iterations, first.iterations + 5);
  for (int k = 0; k < first.iterations; ++k) EXPECT_EQ(rep.history[k].flips, first.history[k].flips) << k;
  EXPECT_GE(Renka::mesh_quality(m).alpha_min, Renka::mesh_quality(density_only).alpha_min);
  ASSERT_EQ(rep.history.size(), std::size_t(rep.iterations));
  EXPECT_EQ(rep.history.back().iteration, rep.iterations);
  check_invariants(in, m, [](V) { return false; }, "fandisk, var. density");
}

TEST(Stress, RandomMeshesOfGrowingSizeAndUgliness) {
  // 20 random spheres, larger and uglier each time: radial noise, then some
  // vertices dragged almost onto a neighbour (needles and caps); every method
  // with both the defaults and the seed's settings, every invariant checked
  Renka_test::Rng rng(2024);
  const std::vector<Method> methods = {Method::laplacian, Method::sodt, Method::angle_based, Method::uniform_area,
                                       Method::hybrid, Method::curvature_density, Method::feature_size_density};
  for (int k = 0; k < 20; ++k) {
    Mesh in = Renka_test::random_sphere(std::size_t(40 + 60 * k), 100 + std::uint64_t(k));
    const double noise = 0.005 * k, drag = 0.01 * k;  // up to 10% noise and 19% dragged vertices
    for (V v : in.vertices()) {
      const auto& p = in.point(v);
      const double s = 1.0 + noise * rng.uniform(-1.0, 1.0);
      in.point(v) = K::Point_3(s * p.x(), s * p.y(), s * p.z());
    }
    for (V v : in.vertices())
      if (rng.uniform() < drag) {
        const V w = in.target(in.next(in.halfedge(v)));
        const auto& p = in.point(v);
        const auto& q = in.point(w);
        const double t = 1.0 - 1e-6 * rng.uniform();
        in.point(v) = K::Point_3(p.x() + t * (q.x() - p.x()), p.y() + t * (q.y() - p.y()), p.z() + t * (q.z() - p.z()));
      }
    for (Method meth : methods) {
      for (bool seed : {false, true}) {
        Mesh out = in;
        auto np = Renka::parameters::method(meth).number_of_iterations(6).check_validity(true);
        if (seed)
          Renka::smooth_mesh(out, np.seed_settings());
        else
          Renka::smooth_mesh(out, np);
        const std::string what = "stress mesh " + std::to_string(k) + " / " + method_name(meth) + (seed ? " / seed" : "");
        // the seed's rules promise no angle and no orientation: count, topology, finiteness only
        if (seed) {
          ASSERT_EQ(out.number_of_vertices(), in.number_of_vertices()) << what;
          EXPECT_EQ(euler(out), euler(in)) << what;
          for (V v : out.vertices()) {
            const auto& p = out.point(v);
            EXPECT_TRUE(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z())) << what;
          }
        } else {
          // the stress meshes surround the origin: a triangle is inverted when its
          // normal points inwards, more than 11.5 degrees (sine 0.2) past the plane
          // through the origin (a triangle of the noisy sphere standing almost on
          // edge to it may tip past that plane in a move of a few degrees, which the
          // guards allow); dragging made some, smoothing must not add any
          auto inward = [](const Mesh& m) {
            std::size_t t = 0;
            for (auto f : m.faces()) {
              const auto h = m.halfedge(f);
              const auto &a = m.point(m.source(h)), &b = m.point(m.target(h)), &c = m.point(m.target(m.next(h)));
              const auto n = CGAL::cross_product(b - a, c - a);
              const auto r = CGAL::centroid(a, b, c) - CGAL::ORIGIN;
              if (!(n * r > -0.2 * std::sqrt(n.squared_length() * r.squared_length()))) ++t;
            }
            return t;
          };
          ASSERT_EQ(out.number_of_vertices(), in.number_of_vertices()) << what;
          EXPECT_EQ(euler(out), euler(in)) << what;
          EXPECT_LE(inward(out), inward(in)) << what;
          EXPECT_GE(Renka::mesh_quality(out).alpha_min, Renka::mesh_quality(in).alpha_min - 1e-9) << what;
          for (V v : out.vertices()) {
            const auto& p = out.point(v);
            EXPECT_TRUE(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z())) << what;
          }
        }
      }
    }
  }
}
