// Unit tests of each piece: eigen-solver, minimisers, categorization,
// exact predicate, Lawson flips, named parameters, documented defaults.
#include "support/generators.h"

#include <Renka/internal/delaunay_flips.h>
#include <Renka/internal/features.h>
#include <Renka/internal/lift.h>
#include <Renka/internal/surface_model.h>
#include <Renka/internal/predicates.h>
#include <Renka/internal/relocation.h>
#include <Renka/internal/vertex_categorization.h>
#include <Renka/parameters.h>
#include <Renka/quality.h>
#include <Renka/smooth_mesh.h>
#include <Renka/internal/settings.h>

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/tangential_relaxation.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <tuple>
#include <sstream>

using namespace Renka::internal;
using Renka_test::Mesh;
using Renka_test::Rng;

namespace {

// The points of a test mesh, in its vertex order, as the flat arrays hold them.
std::vector<Vec3> positions_of(const Mesh& m) {
  std::vector<Vec3> pos;
  for (auto v : m.vertices()) pos.push_back(Vec3(m.point(v).x(), m.point(v).y(), m.point(v).z()));
  return pos;
}

// The production kernel's measure of the star of p0 with cyclic ring `ring`.
struct Measured_star {
  std::vector<Vec3> pos;  // the ring, then p0
  std::vector<Index> ids;
  std::vector<Star_entry> scratch;
  Star star;
  bool ok = false;
  Measured_star(const Vec3& p0, const std::vector<Vec3>& ring) : pos(ring), ids(ring.size()), scratch(ring.size()) {
    pos.push_back(p0);
    for (std::size_t k = 0; k < ids.size(); ++k) ids[k] = Index(k);
    ok = measure_star(pos, ids.data(), int(ring.size()), Index(ring.size()), scratch.data(), star);
  }
};

Star_category categorize_ring(const Vec3& p0, const std::vector<Vec3>& ring, const Categorization_figures& f) {
  const Measured_star m(p0, ring);
  EXPECT_TRUE(m.ok);
  return categorize_star(m.star, f);
}

struct Test_star {
  Vec3 p0;
  std::vector<Vec3> ring;
  std::vector<Index> ids;
  Ring accessor() const {
    static const std::vector<Index> iota = [] {
      std::vector<Index> v(64);
      for (std::size_t k = 0; k < v.size(); ++k) v[k] = Index(k);
      return v;
    }();
    return Ring{ring.data(), iota.data(), n()};
  }
  int n() const { return int(ring.size()); }
  Vec3 normal() const { return Measured_star(p0, ring).star.normal; }  // seed eq. (1), as the sweeps take it
};

// A non-planar star: ring points on a wavy cone around p0.
Test_star random_star(Rng& rng, int n, double height) {
  Test_star s;
  s.p0 = Vec3(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), 0.0);
  for (int k = 0; k < n; ++k) {
    const double t = 6.283185307179586 * (k + rng.uniform(-0.3, 0.3)) / n;
    const double r = rng.uniform(0.5, 1.5);
    s.ring.emplace_back(r * std::cos(t), r * std::sin(t), height * rng.uniform(-1.0, 1.0));
  }
  return s;
}

template <typename W>
double phi(const Test_star& s, const Vec3& v, const W& w) {
  double e = 0;
  for (int k = 0; k < s.n(); ++k) {
    const Vec3& a = s.ring[k];
    const Vec3& b = s.ring[(k + 1) % s.n()];
    e += 0.5 * w(k, b - a) * norm2(cross(a - v, b - v));
  }
  return e;
}

double sodt_energy(const Test_star& s, const Vec3& v, const Vec3& n) {
  // (P |v - v0|^2 + sum s_k P_k(v)) / 3 with P_k(v) = <A_k(v), n>
  double P = 0, e = 0;
  for (int k = 0; k < s.n(); ++k) {
    const Vec3& a = s.ring[k];
    const Vec3& b = s.ring[(k + 1) % s.n()];
    P += dot(cross(a - s.p0, b - s.p0), n);
    e += (norm2(a - s.p0) + norm2(b - s.p0)) * dot(cross(a - v, b - v), n);
  }
  return (P * norm2(v - s.p0) + e) / 3.0;
}

}  // namespace

TEST(Eigen, ClosedFormMatchesDefinition) {
  Rng rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    Sym3 m;
    for (int k = 0; k < 4; ++k) {
      Vec3 n(rng.normal(), rng.normal(), rng.normal());
      m.add_outer((1.0 / norm(n)) * n, rng.uniform(0.0, 2.0));
    }
    double l1, l2, l3;
    symmetric_eigenvalues(m, l1, l2, l3);
    EXPECT_GE(l1 + 1e-12, l2);
    EXPECT_GE(l2 + 1e-12, l3);
    EXPECT_NEAR(l1 + l2 + l3, m.xx + m.yy + m.zz, 1e-10);
    Vec3 e;
    ASSERT_TRUE(symmetric_eigenvector(m, l3, e));
    const Vec3 me(m.xx * e.x + m.xy * e.y + m.xz * e.z, m.xy * e.x + m.yy * e.y + m.yz * e.z,
                  m.xz * e.x + m.yz * e.y + m.zz * e.z);
    EXPECT_NEAR(norm(me - l3 * e), 0.0, 1e-8);
  }
}

TEST(Relocation, PlaneStepIsTheConstrainedMinimiser) {
  Rng rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    const Test_star s = random_star(rng, 4 + trial % 6, 0.6);
    const auto R = s.accessor();
    const Vec3 n = s.normal();
    Vec3 e1, e2;
    ASSERT_TRUE(tangent_basis(s.p0, R, n, e1, e2));
    for (int weighting = 0; weighting < 2; ++weighting) {
      auto w = [&](int k, const Vec3& ek) { return weighting == 0 ? 1.0 : 1.0 / norm(ek) + 0.1 * k; };
      const Vec3 d = area_step_plane(s.p0, R, e1, e2, w);
      EXPECT_NEAR(dot(d, n), 0.0, 1e-12);
      const Vec3 v = s.p0 + d;
      const double best = phi(s, v, w);
      // brute force: no point of the plane on rings around v does better
      for (int i = 0; i < 64; ++i) {
        const double t = 6.283185307179586 * i / 64;
        for (double r : {1e-4, 1e-2, 0.3}) {
          const Vec3 u = v + r * (std::cos(t) * e1 + std::sin(t) * e2);
          EXPECT_GE(phi(s, u, w), best - 1e-12 * (1 + best));
        }
      }
    }
  }
}

TEST(Relocation, NormalBasisIsOrthonormalAndThePlaneStepIgnoresTheFrame) {
  Rng rng(12);
  std::vector<Vec3> normals = {Vec3(0, 0, 1), Vec3(0, 0, -1), Vec3(0, 0, -0.0), Vec3(1, 0, 0), Vec3(0, -1, 0)};
  normals[2].x = 1;  // (1, 0, -0): the sign of zero picks the branch-free formula's side
  for (int k = 0; k < 200; ++k) {
    Vec3 n(rng.normal(), rng.normal(), k % 4 == 0 ? -1e-9 * rng.uniform(0, 1) : rng.normal());
    normals.push_back((1.0 / norm(n)) * n);
  }
  for (const Vec3& n : normals) {
    Vec3 e1, e2;
    normal_basis(n, e1, e2);
    EXPECT_NEAR(norm(e1), 1.0, 1e-15);
    EXPECT_NEAR(norm(e2), 1.0, 1e-15);
    EXPECT_NEAR(dot(e1, n), 0.0, 1e-15);
    EXPECT_NEAR(dot(e2, n), 0.0, 1e-15);
    EXPECT_NEAR(dot(e1, e2), 0.0, 1e-15);
    EXPECT_NEAR(norm(cross(n, e1) - e2), 0.0, 1e-15);  // e2 = n x e1, as tangent_basis's
  }
  // the minimiser in the plane is the same point in either frame, to rounding
  for (int trial = 0; trial < 100; ++trial) {
    const Test_star s = random_star(rng, 4 + trial % 6, 0.6);
    const auto R = s.accessor();
    const Vec3 n = s.normal();
    Vec3 a1, a2, b1, b2;
    ASSERT_TRUE(tangent_basis(s.p0, R, n, a1, a2));
    normal_basis(n, b1, b2);
    auto w = [&](int k, const Vec3& ek) { return trial % 2 ? 1.0 : 1.0 / norm(ek) + 0.1 * k; };
    const Vec3 da = area_step_plane(s.p0, R, a1, a2, w), db = area_step_plane(s.p0, R, b1, b2, w);
    EXPECT_NEAR(norm(da - db), 0.0, 1e-12 * (1 + norm(da))) << "trial " << trial;
  }
}

TEST(Relocation, SeedMatrixIsWrongOnCurvedStars) {
  // seed 2.2 uses h = a + c, i.e. A = [[a, -b], [-b, c]]; on a non-planar
  // star its solution is not the minimiser, while ours is (previous test)
  Rng rng(5);
  const Test_star s = random_star(rng, 6, 0.8);
  const auto R = s.accessor();
  const Vec3 n = s.normal();
  Vec3 e1, e2;
  ASSERT_TRUE(tangent_basis(s.p0, R, n, e1, e2));
  double a = 0, b = 0, c = 0, f1 = 0, f2 = 0;
  for (int k = 0; k < s.n(); ++k) {
    const Vec3& vk = s.ring[k];
    const Vec3 ek = s.ring[(k + 1) % s.n()] - vk;
    a += dot(ek, e2) * dot(ek, e2);
    b += dot(ek, e1) * dot(ek, e2);
    c += dot(ek, e1) * dot(ek, e1);
    const Vec3 d = vk - s.p0;
    f1 += norm2(ek) * dot(d, e1) - dot(d, ek) * dot(ek, e1);
    f2 += norm2(ek) * dot(d, e2) - dot(d, ek) * dot(ek, e2);
  }
  const double det = a * c - b * b;
  const Vec3 seed = s.p0 + ((c * f1 + b * f2) / det) * e1 + ((b * f1 + a * f2) / det) * e2;
  auto one = [](int, const Vec3&) { return 1.0; };
  const Vec3 ours = s.p0 + area_step_plane(s.p0, R, e1, e2, one);
  EXPECT_LT(phi(s, ours, one), phi(s, seed, one) - 1e-6);
}

TEST(Relocation, LineStepIsTheConstrainedMinimiser) {
  Rng rng(13);
  for (int trial = 0; trial < 100; ++trial) {
    const Test_star s = random_star(rng, 4 + trial % 6, 0.6);
    const auto R = s.accessor();
    Vec3 dir(rng.normal(), rng.normal(), rng.normal());
    dir *= 1.0 / norm(dir);
    auto w = [&](int k, const Vec3& ek) { return 1.0 / norm(ek) + 0.3 * (k % 3); };
    const Vec3 d = area_step_line(s.p0, R, dir, w);
    EXPECT_NEAR(norm(cross(d, dir)), 0.0, 1e-12);
    const double best = phi(s, s.p0 + d, w);
    for (double t : {-0.3, -1e-3, 1e-3, 0.3}) EXPECT_GE(phi(s, s.p0 + d + t * dir, w), best - 1e-12 * (1 + best));
  }
  // the seed's denominator (no weights) misses the minimum with non-uniform weights
  const Test_star s = random_star(rng, 7, 0.5);
  const auto R = s.accessor();
  const Vec3 dir(1, 0, 0);
  auto w = [](int k, const Vec3&) { return k % 2 ? 3.0 : 0.5; };
  double num = 0, den_seed = 0;
  for (int k = 0; k < s.n(); ++k) {
    const Vec3& vk = s.ring[k];
    const Vec3 ek = s.ring[(k + 1) % s.n()] - vk;
    const Vec3 d = vk - s.p0;
    num += w(k, ek) * (norm2(ek) * dot(d, dir) - dot(d, ek) * dot(ek, dir));
    den_seed += norm2(ek) - dot(dir, ek) * dot(dir, ek);
  }
  const Vec3 seed = s.p0 + (num / den_seed) * dir;
  const Vec3 ours = s.p0 + area_step_line(s.p0, R, dir, w);
  EXPECT_LT(phi(s, ours, w), phi(s, seed, w) - 1e-9);
}

TEST(Relocation, SodtStepMinimisesItsEnergy) {
  Rng rng(17);
  for (int trial = 0; trial < 100; ++trial) {
    const Test_star s = random_star(rng, 4 + trial % 6, 0.4);
    const auto R = s.accessor();
    const Vec3 n = s.normal();
    Vec3 e1, e2;
    ASSERT_TRUE(tangent_basis(s.p0, R, n, e1, e2));
    const Vec3 v = s.p0 + sodt_step_plane(s.p0, R, n);
    EXPECT_NEAR(dot(v - s.p0, n), 0.0, 1e-12);
    const double best = sodt_energy(s, v, n);
    for (int i = 0; i < 32; ++i) {
      const double t = 6.283185307179586 * i / 32;
      EXPECT_GE(sodt_energy(s, v + 1e-2 * (std::cos(t) * e1 + std::sin(t) * e2), n), best - 1e-12);
    }
    const Vec3 dir = (1.0 / std::sqrt(2.0)) * (e1 + n);
    const Vec3 vl = s.p0 + sodt_step_line(s.p0, R, n, dir);
    const double bl = sodt_energy(s, vl, n);
    for (double t : {-1e-2, 1e-2}) EXPECT_GE(sodt_energy(s, vl + t * dir, n), bl - 1e-12);
  }
}

TEST(Relocation, LaplacianIsProjectedCentroid) {
  Rng rng(19);
  const Test_star s = random_star(rng, 6, 0.5);
  const auto R = s.accessor();
  const Vec3 n(0, 0, 1);
  Vec3 c;
  for (const Vec3& p : s.ring) c += (1.0 / s.n()) * p;
  const Vec3 d = laplacian_step_plane(s.p0, R, n);
  EXPECT_NEAR(d.x, c.x - s.p0.x, 1e-14);
  EXPECT_NEAR(d.y, c.y - s.p0.y, 1e-14);
  EXPECT_NEAR(d.z, 0.0, 1e-14);
}

TEST(Frame, CoordinateBoundComesBackFinite) {
  // the bound a move may not pass: 2^20 for an ordinary surface, and where the
  // surface nears the largest doubles, below what comes back as infinite in
  // user units, though above the surface's own points
  const Unit_frame unit = Unit_frame::of(std::vector<Vec3>{Vec3(-1, -2, 0), Vec3(3, 1, 0.5)});
  EXPECT_EQ(unit.coordinate_bound().x, std::ldexp(1.0, 20));
  EXPECT_EQ(unit.coordinate_bound().z, std::ldexp(1.0, 20));
  for (const double big : {1e300, 1e307, 1.7e308, -1.0}) {
    // the last: a box off the origin, from 1e308 to 1.7e308
    const std::vector<Vec3> box = big > 0 ? std::vector<Vec3>{Vec3(-big, -big, -big), Vec3(big, big, 0.5 * big)}
                                          : std::vector<Vec3>{Vec3(1e308, 1e308, 1e308), Vec3(1.7e308, 1.7e308, 1.7e308)};
    const Unit_frame f = Unit_frame::of(box);
    const Vec3 b = f.coordinate_bound();
    for (const Vec3& p : box) {
      const Vec3 q = f.to_unit(p);
      EXPECT_TRUE(std::fabs(q.x) <= b.x && std::fabs(q.y) <= b.y && std::fabs(q.z) <= b.z) << big;
    }
    for (const double sx : {-1.0, 1.0})
      for (const double sz : {-1.0, 1.0}) {
        const Vec3 u = f.to_user(Vec3(sx * b.x, b.y, sz * b.z));
        EXPECT_TRUE(std::isfinite(u.x) && std::isfinite(u.y) && std::isfinite(u.z)) << big;
      }
  }
}

// --- the worst-triangle stage's checks ----------------------------------------

// The bends of the star with its centre at v, as two passes define them: no
// triangle flat at v, none turned by more than cos_turn, no consecutive pair
// bent more than at p0 or than cos_bend.
bool bends_kept_by_definition(const Star& s, const Vec3& v, double cos_turn, double cos_bend) {
  std::vector<Vec3> n(s.ring.n);
  for (int k = 0; k < s.ring.n; ++k) {
    const Vec3 a = cross(s.ring(k) - v, s.ring(s.ring.next(k)) - v);
    if (!(norm(a) > 0)) return false;
    n[k] = (1.0 / norm(a)) * a;
    if (s.tri[k].twice_area > 0 && dot(n[k], s.tri[k].unit_normal) < cos_turn) return false;
  }
  for (int k = 0; k < s.ring.n; ++k) {
    const int j = s.ring.next(k);
    if (dot(n[j], n[k]) < std::min(cos_bend, dot(s.tri[j].unit_normal, s.tri[k].unit_normal))) return false;
  }
  return true;
}

TEST(Lift, OnePassChecksAreTheirDefinitions) {
  // keeps_orientation_and_bends is keeps_orientation and the bends' two-pass
  // definition, and star_min_sine the smallest sine of the star's triangles
  // (to the bit, or at most the floor where the smallest is), on random
  // stars, flat to folded, and trial centres from near p0 to far off
  Rng rng(23);
  const double cos_turn = std::cos(lift_max_turn_degrees * 3.14159265358979323846 / 180.0);
  std::size_t kept = 0, refused = 0, stopped = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Test_star t = random_star(rng, 3 + trial % 10, trial % 4 == 0 ? 0.0 : rng.uniform(0.0, 1.0));
    Measured_star m(t.p0, t.ring);
    if (!m.ok) continue;
    gather_outer_sides(m.star, m.scratch.data());
    const double reach = std::pow(10.0, rng.uniform(-4, 0));
    const Vec3 v = t.p0 + reach * Vec3(rng.normal(), rng.normal(), 0.3 * rng.normal());
    for (const double cos_bend : {-1.0, 0.0, 0.88}) {
      const bool fused = keeps_orientation_and_bends(m.star, v, cos_turn, cos_bend);
      ASSERT_EQ(fused, keeps_orientation(m.star, v) && bends_kept_by_definition(m.star, v, cos_turn, cos_bend))
          << "trial " << trial;
      ++(fused ? kept : refused);
    }
    double smallest = 1.0;
    for (int k = 0; k < m.star.ring.n; ++k)
      smallest = std::min(smallest, sin_smallest_angle(v, m.star.ring(k), m.star.ring(m.star.ring.next(k))));
    int first = trial % m.star.ring.n;
    ASSERT_EQ(star_min_sine(m.star, v, -1.0, first), smallest) << "trial " << trial;
    const double floor = smallest * (1 + 1e-3 * rng.normal());
    const double q = star_min_sine(m.star, v, floor, first);
    if (q <= floor) {
      ++stopped;
      ASSERT_LE(smallest, floor * (1 + 1e-9)) << "trial " << trial;
    } else {
      ASSERT_EQ(q, smallest) << "trial " << trial;
    }
  }
  EXPECT_GT(kept, std::size_t(5000));
  EXPECT_GT(refused, std::size_t(5000));
  EXPECT_GT(stopped, std::size_t(2000));
}

// --- categorization -------------------------------------------------------

TEST(Categorization, CubeCornerEdgeAndFace) {
  Categorization_figures f;
  f.inv_area_max = 1.0;
  f.inv_mean_edge = 1.0;
  for (auto det : {Renka::Feature_detection::structure_tensor, Renka::Feature_detection::shape_weighted}) {
    f.detection = det;
    // corner of the cube at the origin; ring on the three faces, outward normals
    const std::vector<Vec3> corner_ring = {{0.5, 0, 0}, {0.5, 0, 0.5}, {0, 0, 0.5}, {0, 0.5, 0.5},
                                           {0, 0.5, 0}, {0.5, 0.5, 0}};
        EXPECT_EQ(categorize_ring(Vec3(0, 0, 0), corner_ring, f).category, Renka::Vertex_category::corner);
    // vertex on the edge along x of the faces y = 0 and z = 0
    const std::vector<Vec3> edge_ring = {{-0.5, 0, 0}, {-0.5, 0.5, 0}, {0, 0.5, 0}, {0.5, 0.5, 0},
                                         {0.5, 0, 0},  {0.5, 0, 0.5},  {0, 0, 0.5}, {-0.5, 0, 0.5}};
        const auto ce = categorize_ring(Vec3(0, 0, 0), edge_ring, f);
    EXPECT_EQ(ce.category, Renka::Vertex_category::crease);
    EXPECT_NEAR(std::abs(ce.crease_direction.x), 1.0, 1e-9);
    // inside a face
    const std::vector<Vec3> face_ring = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
        EXPECT_EQ(categorize_ring(Vec3(0, 0, 0), face_ring, f).category, Renka::Vertex_category::smooth);
  }
}

TEST(Categorization, ShortcutAndGuardsNeedNoUnitNormals) {
  // On random stars, flat to steep: a star measured without its unit normals
  // has the same area vectors; surely_smooth (which reads only those) never
  // calls smooth a star that the structure tensor, built from the unit
  // normals, would not; the category and the orientation guard are the same
  // with or without the normals
  Rng rng(41);
  Categorization_figures f;
  f.inv_area_max = 1.0;
  f.inv_mean_edge = 1.0;
  std::size_t shortcut = 0, full = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Test_star t = random_star(rng, 3 + trial % 9, std::pow(10.0, rng.uniform(-4, 0.5)));
    const Measured_star with(t.p0, t.ring);
    std::vector<Vec3> pos = t.ring;
    pos.push_back(t.p0);
    std::vector<Index> ids(t.ring.size());
    for (std::size_t k = 0; k < ids.size(); ++k) ids[k] = Index(k);
    std::vector<Star_entry> scratch(t.ring.size());
    Star without;
    const bool ok = measure_star(pos, ids.data(), t.n(), Index(t.n()), scratch.data(), without, true, false);
    ASSERT_EQ(ok, with.ok) << "trial " << trial;
    if (!ok) continue;
    for (int k = 0; k < t.n(); ++k) {
      ASSERT_EQ(norm2(without.tri[k].area - with.star.tri[k].area), 0.0) << "trial " << trial;
      ASSERT_EQ(without.tri[k].area2, with.star.tri[k].area2) << "trial " << trial;
    }
    for (const auto det : {Renka::Feature_detection::structure_tensor, Renka::Feature_detection::shape_weighted}) {
      f.detection = det;
      Sym3 tensor;
      for (int k = 0; k < t.n(); ++k) {
        const Star_entry& e = with.star.tri[k];
        if (!(e.twice_area > 0)) continue;
        const Vec3 g = (1.0 / 3.0) * (t.ring[k] + t.ring[(k + 1) % t.n()]) - (2.0 / 3.0) * t.p0;
        tensor.add_outer(e.unit_normal, tensor_weight(e.twice_area, norm(g), e.sum_sq_sides, f));
      }
      const Star_category by_tensor = categorize_tensor(tensor, f);
      if (surely_smooth(without, f)) {
        ++shortcut;
        ASSERT_EQ(by_tensor.category, Renka::Vertex_category::smooth) << "trial " << trial;
      } else {
        ++full;
      }
      const Star_category c = categorize_star(without, f);
      ASSERT_EQ(c.category, by_tensor.category) << "trial " << trial;
      ASSERT_EQ(norm2(c.crease_direction - by_tensor.crease_direction), 0.0) << "trial " << trial;
    }
    const double reach = std::pow(10.0, rng.uniform(-4, 0.3));
    const Vec3 v = t.p0 + reach * Vec3(rng.normal(), rng.normal(), 0.5 * rng.normal());
    ASSERT_EQ(keeps_orientation(without, v), keeps_orientation(with.star, v)) << "trial " << trial;
  }
  EXPECT_GT(shortcut, std::size_t(5000));
  EXPECT_GT(full, std::size_t(5000));
}

// --- the input surface and its features -------------------------------------------

TEST(SurfaceModel, ClosestPointOnTriangleBeatsEverySample) {
  Rng rng(31);
  for (int trial = 0; trial < 300; ++trial) {
    const Vec3 a(rng.normal(), rng.normal(), rng.normal());
    // some flat, some with two corners at one point (each pair of corners)
    const Vec3 b = trial % 10 == 1 ? a : Vec3(rng.normal(), rng.normal(), rng.normal());
    const Vec3 c = trial % 10 == 0 ? a + 0.5 * (b - a)
                   : trial % 10 == 2 ? a
                   : trial % 10 == 3 ? b
                                     : Vec3(rng.normal(), rng.normal(), rng.normal());
    const Vec3 p(2 * rng.normal(), 2 * rng.normal(), 2 * rng.normal());
    bool interior;
    const Vec3 q = closest_point_on_triangle(p, a, b, c, interior);
    const double d = norm(q - p);
    for (int i = 0; i <= 40; ++i)
      for (int j = 0; i + j <= 40; ++j) {
        const Vec3 x = a + (i / 40.0) * (b - a) + (j / 40.0) * (c - a);
        EXPECT_LE(d, norm(x - p) + 1e-12);
      }
  }
}

TEST(Measures, SineBelowABoundIsTheSineOrCertainlyAbove) {
  // where sin_smallest_angle_below gives a value, it is sin_smallest_angle's to
  // the bit; where it passes (2), the sine is at least the bound; where it
  // stops (-1), the sine as computed is below the floor; over needles, flat
  // and point-like triangles, scales 1e-100 to 1e100
  Rng rng(17);
  std::size_t passed = 0, computed = 0, stopped = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    const double scale = std::pow(10.0, rng.uniform(-100, 100));
    const Vec3 a(rng.normal(), rng.normal(), rng.normal());
    Vec3 b(rng.normal(), rng.normal(), rng.normal()), c(rng.normal(), rng.normal(), rng.normal());
    if (trial % 7 == 0) c = a + rng.uniform() * (b - a) + 1e-9 * Vec3(rng.normal(), rng.normal(), rng.normal());
    if (trial % 11 == 0) b = a;
    if (trial % 13 == 0) c = a + rng.uniform() * (b - a);
    const Vec3 pa = scale * a, pb = scale * b, pc = scale * c;
    const double sine = sin_smallest_angle(pa, pb, pc);
    const double bound = trial % 5 == 0 ? sine * (1 + 1e-12 * rng.normal()) : rng.uniform();
    // a floor at most the bound, as star_min_sine gives: none, near the sine, or any
    const double floor = trial % 3 == 0   ? -1.0
                         : trial % 3 == 1 ? std::min(bound, sine * (1 + 1e-12 * rng.normal()))
                                          : bound * rng.uniform();
    const double below = sin_smallest_angle_below(pa, pb, pc, bound, floor);
    if (below == 2.0) {
      ++passed;
      ASSERT_GE(sine, bound) << "trial " << trial;
    } else if (below == -1.0) {
      ++stopped;
      ASSERT_LT(sine, floor) << "trial " << trial;
    } else {
      ++computed;
      ASSERT_TRUE(below == sine || (std::isnan(below) && std::isnan(sine))) << "trial " << trial;
    }
  }
  EXPECT_GT(passed, std::size_t(10000));
  EXPECT_GT(computed, std::size_t(10000));
  EXPECT_GT(stopped, std::size_t(10000));
}

TEST(Measures, TriangleMeasureIsItsDefinitionToTheBit) {
  // measure_triangle chooses its corners and cosines without branches: the
  // same bits as the plain definitions, on random, isosceles, equilateral,
  // flat and point-like triangles, on sides that overflow and on a NaN
  auto same = [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); };
  Rng rng(29);
  for (int trial = 0; trial < 100000; ++trial) {
    const double scale = std::pow(10.0, rng.uniform(-150, 160));
    const Vec3 a = scale * Vec3(rng.normal(), rng.normal(), rng.normal());
    Vec3 b = scale * Vec3(rng.normal(), rng.normal(), rng.normal()), c = scale * Vec3(rng.normal(), rng.normal(), rng.normal());
    switch (trial % 6) {
      case 1: c = scale * Vec3(0.5, std::sqrt(3.0) / 2, 0), b = scale * Vec3(1, 0, 0); break;  // near-equilateral
      case 2: c = a + (b - a) + (b - a); break;  // flat
      case 3: b = a; break;                       // a point-like side
      case 4: c = Vec3(-a.x, a.y, a.z), b = Vec3(0, b.y, b.z); break;  // isosceles
      case 5: c.x = std::numeric_limits<double>::quiet_NaN(); break;     // comparisons all false
      default: break;
    }
    const Triangle_measure t = measure_triangle(a, b, c);
    const Vec3 ab = b - a, bc = c - b, ca = a - c;
    const double lab = norm2(ab), lbc = norm2(bc), lca = norm2(ca);
    ASSERT_TRUE(same(t.ab, std::sqrt(lab)) && same(t.bc, std::sqrt(lbc)) && same(t.ca, std::sqrt(lca))) << trial;
    ASSERT_TRUE(same(t.twice_area, norm(cross(ab, ca)))) << trial;
    const int small = (lab <= lbc && lab <= lca) ? 2 : (lbc <= lca ? 0 : 1);
    const int large = (lab >= lbc && lab >= lca) ? 2 : (lbc >= lca ? 0 : 1);
    ASSERT_EQ(t.smallest_corner, small) << trial;
    ASSERT_EQ(t.largest_corner, large) << trial;
    if (t.ab > 0 && t.bc > 0 && t.ca > 0) {
      ASSERT_TRUE(same(t.cos_smallest, corner_cosine(ab, bc, ca, t.ab, t.bc, t.ca, small))) << trial;
      ASSERT_TRUE(same(t.cos_largest, corner_cosine(ab, bc, ca, t.ab, t.bc, t.ca, large))) << trial;
    }
  }
}

/// The positions and triangles of a jittered torus of 300 by 120 vertices.
Mesh_arrays torus_arrays(unsigned seed) {
  const Mesh m = Renka_test::jittered_torus(300, 120, 0.9, seed);
  Mesh_arrays a;
  a.pos = positions_of(m);
  for (auto f : m.faces()) {
    const auto h = m.halfedge(f);
    a.tri.push_back({Index(m.target(h).idx()), Index(m.target(m.next(h)).idx()), Index(m.source(h).idx())});
  }
  return a;
}

TEST(Measures, ScaleFiguresAreTheIterationFiguresBits) {
  // the figures a sweep reads, measured alone between two sweeps, have the
  // bits the full set gives them, on one thread and on two
  const Mesh_arrays a = torus_arrays(3);
  std::vector<double> density(a.pos.size());
  for (std::size_t i = 0; i < density.size(); ++i) density[i] = 1.0 + double(i % 7);
  auto same = [](const Mesh_figures& s, const Mesh_figures& f) {
    EXPECT_EQ(s.triangles, f.triangles);
    EXPECT_EQ(s.twice_area_max, f.twice_area_max);
    EXPECT_EQ(s.mean_edge, f.mean_edge);
    EXPECT_EQ(s.mean_diameter, f.mean_diameter);
    EXPECT_GT(f.min_angle_deg, 0.0);  // the full set has its angles
  };
  same(compute_figures(a, density.data(), Figure_set::scale), compute_figures(a, density.data()));
#ifdef CGAL_LINKED_WITH_TBB
  same(parallel_figures(a, density.data(), 2, Figure_set::scale), parallel_figures(a, density.data(), 2));
#endif
}

TEST(Measures, ChangeableAngleIsTheSeparateScansBits) {
  // the figures' largest cosine of a smallest angle over the triangles with a
  // movable corner, and their count above cos 30, are those of a scan by
  // cos_smallest_angle (what the run compared before measuring them in the
  // figures' pass), on one thread and on two; with no movable corner, none
  const Mesh_arrays a = torus_arrays(5);
  std::vector<std::uint8_t> movable(a.pos.size());
  for (std::size_t i = 0; i < movable.size(); ++i) movable[i] = i % 5 == 0;
  double max_cos = -1;
  std::size_t under_30 = 0, changeable = 0;
  for (const auto& t : a.tri)
    if (movable[t[0]] || movable[t[1]] || movable[t[2]]) {
      const double c = cos_smallest_angle(a.pos[t[0]], a.pos[t[1]], a.pos[t[2]]);
      max_cos = std::max(max_cos, c);
      under_30 += c > std::sqrt(0.75);
      ++changeable;
    }
  ASSERT_GT(changeable, 0u);
  ASSERT_LT(changeable, a.tri.size());
  ASSERT_GT(under_30, 0u);
  std::vector<Mesh_figures> figs = {compute_figures(a, nullptr, Figure_set::iteration, movable.data())};
#ifdef CGAL_LINKED_WITH_TBB
  figs.push_back(parallel_figures(a, nullptr, 2, Figure_set::iteration, movable.data()));
#endif
  for (const Mesh_figures& f : figs) {
    EXPECT_EQ(f.changeable_max_cos, max_cos);
    EXPECT_EQ(f.changeable_under_30, under_30);
  }
  const Mesh_figures none = compute_figures(a, nullptr);
  EXPECT_EQ(none.changeable_max_cos, -1.0);
  EXPECT_EQ(none.changeable_under_30, 0u);
}

TEST(SurfaceModel, ProjectionWalksToTheNearbyTriangle) {
  // a strip of two unit squares in the plane z = 0: from the first triangle the
  // walk reaches a point above the far end
  const std::vector<Vec3> pos = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
  const std::vector<std::array<Index, 3>> tri = {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}};
  const Surface_model model(pos, tri, {{0, 1}, {1, 2}});
  Index face = 1;
  const Vec3 q = model.project_to_surface(Vec3(1.9, 0.2, 0.5), face);
  EXPECT_NEAR(norm(q - Vec3(1.9, 0.2, 0)), 0.0, 1e-12);
  EXPECT_EQ(face, 2u);
  Index seg = 0;
  const Vec3 s = model.project_to_feature(Vec3(1.5, 0.3, 0.2), seg);
  EXPECT_NEAR(norm(s - Vec3(1.5, 0, 0)), 0.0, 1e-12);
  EXPECT_EQ(seg, 1u);
}

TEST(SurfaceModel, DistanceAroundLooksPastAFootInsideTheTriangle) {
  // a box's edge: the top z = 0 (x, y in [0, 10]) and the side x = 0 (z in
  // [-10, 0]). A point 0.1 off the side has its foot on the top's plane inside
  // the top, 5 away: the projection from the top stops there, the distance
  // around it must find the side (on tripod.off the shape guard measured 0.12
  // where the input was 0.0023 away, and let a tip be cut)
  const std::vector<Vec3> pos = {{0, 0, 0}, {0, 10, 0}, {10, 0, 0}, {10, 10, 0}, {0, 0, -10}, {0, 10, -10}};
  const std::vector<std::array<Index, 3>> tri = {{0, 2, 3}, {0, 3, 1}, {0, 1, 5}, {0, 5, 4}};
  const Surface_model model(pos, tri, {{0, 1}});
  const Vec3 p(0.1, 3, -5);
  Index face = 1;  // (0, 0, 0), (10, 10, 0), (0, 10, 0): the foot (0.1, 3, 0) lies inside it
  EXPECT_NEAR(norm(model.project_to_surface(p, face) - p), 5.0, 1e-12);  // stops at the foot
  for (Index top : {Index(0), Index(1)}) {
    EXPECT_NEAR(model.distance_around(p, top), 0.1, 1e-12);
    EXPECT_GE(model.distance_bound(p, top), model.distance_around(p, top));
  }
  EXPECT_EQ(model.face_at_segment(0), model.face_at(0));
}

namespace {

/// A random sphere of n vertices as flat arrays: positions and triangles.
void sphere_arrays(std::size_t n, std::uint64_t seed, std::vector<Vec3>& pos, std::vector<std::array<Index, 3>>& tri) {
  const Mesh sphere = Renka_test::random_sphere(n, seed);
  for (auto v : sphere.vertices()) pos.emplace_back(sphere.point(v).x(), sphere.point(v).y(), sphere.point(v).z());
  for (auto f : sphere.faces()) {
    std::array<Index, 3> t{};
    int k = 0;
    for (auto v : vertices_around_face(sphere.halfedge(f), sphere)) t[k++] = Index(v.idx());
    tri.push_back(t);
  }
}

/// The projection's reference, which measures every candidate (no pruning by
/// the triangles' balls), on the triangles `tri` at `pos`.
struct Reference_projection {
  const std::vector<Vec3>& pos;
  const std::vector<std::array<Index, 3>>& tri;
  std::vector<std::vector<Index>> fan;  // by vertex: its triangles
  Reference_projection(const std::vector<Vec3>& p, const std::vector<std::array<Index, 3>>& t)
      : pos(p), tri(t), fan(p.size()) {
    for (std::size_t k = 0; k < tri.size(); ++k)
      for (Index v : tri[k]) fan[v].push_back(Index(k));
  }
  Vec3 closest(Index t, const Vec3& p, Foot& where) const {
    return closest_point_on_triangle(p, pos[tri[t][0]], pos[tri[t][1]], pos[tri[t][2]], where);
  }
  /// Moves `home` to the strictly nearest triangle of the fan of v, but
  /// `home` itself, that has w for a corner (any, w = no_index); `where`
  /// becomes its nearest point's region.
  void nearest_in_fan(const Vec3& p, Index v, Index w, Index& home, Vec3& best, double& best_d, Foot& where) const {
    const Index from = home;
    for (Index t : fan[v]) {
      if (t == from || (w != no_index && tri[t][0] != w && tri[t][1] != w && tri[t][2] != w)) continue;
      Foot at;
      const Vec3 x = closest(t, p, at);
      if (norm2(x - p) < best_d) {
        best_d = norm2(x - p);
        best = x;
        home = t;
        where = at;
      }
    }
  }
  /// The walk from `home` (its nearest point `best`), over the fans at the
  /// current triangle's corners while the strictly nearest changes.
  void walk(const Vec3& p, Index& home, Vec3& best) const {
    double best_d = norm2(best - p);
    Foot where;
    for (int step = 0; step < 8; ++step) {
      const Index from = home;
      for (Index v : tri[from]) nearest_in_fan(p, v, no_index, home, best, best_d, where);
      if (home == from) break;
    }
  }
};

}  // namespace

TEST(SurfaceModel, TrianglesByVertexAreInTheComparisonSortsOrder) {
  // by_vertex sorts the triangles by (smallest vertex, corners) in linear
  // time: a model so built must project every point as one built from the
  // triangles that std::sort put in that order, to the triangle and the bit
  std::vector<Vec3> pos;
  std::vector<std::array<Index, 3>> tri;
  sphere_arrays(500, 21, pos, tri);
  Rng rng(8);
  for (std::size_t k = tri.size(); k > 1; --k) std::swap(tri[k - 1], tri[std::size_t(rng.uniform() * double(k)) % k]);
  tri.push_back(tri[3]);  // a triangle twice: equal keys
  std::vector<std::array<Index, 3>> sorted = tri;
  auto key = [](const std::array<Index, 3>& t) { return std::make_tuple(std::min({t[0], t[1], t[2]}), t[0], t[1], t[2]); };
  std::sort(sorted.begin(), sorted.end(), [&](const auto& a, const auto& b) { return key(a) < key(b); });
  const Surface_model by_vertex(pos, tri, {}, true), presorted(pos, sorted, {}, false);
  for (int trial = 0; trial < 500; ++trial) {
    const Index start = Index(rng.uniform() * double(sorted.size())) % Index(sorted.size());
    const Vec3 p = pos[sorted[start][0]] + Vec3(0.2 * rng.normal(), 0.2 * rng.normal(), 0.2 * rng.normal());
    Index f1 = start, f2 = start;
    const Vec3 q1 = by_vertex.project_to_surface(p, f1), q2 = presorted.project_to_surface(p, f2);
    ASSERT_EQ(f1, f2) << "trial " << trial;
    ASSERT_TRUE(q1.x == q2.x && q1.y == q2.y && q1.z == q2.z) << "trial " << trial;
  }
  for (Index v = 0; v < Index(pos.size()); ++v) EXPECT_EQ(by_vertex.face_at(v), presorted.face_at(v));
}

TEST(SurfaceModel, PrunedWalkEndsWhereTheFullWalkEnds) {
  // the projection passes over triangles whose ball lies farther than the
  // nearest point so far; it must end on the same triangle and the same
  // point, to the bit, as the reference below, which measures every
  // candidate: from the start, steps to the strictly nearest triangle across
  // the side, or around the corner, where the nearest point lies, until a
  // foot falls inside one (at most four steps), when the surface is flat at
  // the start and at that one; else, from the start, the walk over the fans at the corners of the
  // current triangle while the strictly nearest changes; at any scale and
  // offset of the coordinates, on a coarse sphere (no triangle flat) and a
  // fine one
  std::size_t stepped = 0, taken = 0, walked = 0;
  for (const std::size_t n : {400, 40000}) {
    std::vector<Vec3> unit;
    std::vector<std::array<Index, 3>> tri;
    sphere_arrays(n, 12, unit, tri);
    Rng rng(5);
    for (const double scale : {1e-9, 1.0, 1e7}) {
      for (const double offset : {0.0, 3e5}) {
        std::vector<Vec3> pos;
        for (const Vec3& u : unit) pos.push_back(scale * (u + Vec3(offset, -offset, 0.5 * offset)));
        const Surface_model model(pos, tri, {});
        const Reference_projection ref(pos, tri);
        const double edge = scale * std::sqrt(8.0 / double(n));  // about the mean edge on the unit sphere
        for (int trial = 0; trial < 2000; ++trial) {
          const Index start = Index(rng.uniform() * double(tri.size()));
          const Vec3& a = pos[tri[start][0]];
          // up to about two edge lengths from a corner, off the surface a little
          const double reach = 0.7 * edge * rng.uniform();
          const Vec3 p = a + Vec3(reach * rng.normal(), reach * rng.normal(), reach * rng.normal());
          Index face = start;
          const Vec3 q = model.project_to_surface(p, face);
          Foot where;
          Index home = start;
          Vec3 best = ref.closest(home, p, where);
          double best_d = norm2(best - p);
          const bool inside_start = where == Foot::inside;
          // the steps, from a triangle where the surface is flat
          for (int step = 0; model.flat(start) && step < 4 && where != Foot::inside && where != Foot::degenerate;
               ++step) {
            ++stepped;
            const int k = int(where);  // corner k, or the side opposite corner k - 3
            const Index v = k < 3 ? tri[home][std::size_t(k)] : tri[home][std::size_t((k - 2) % 3)];
            const Index w = k < 3 ? no_index : tri[home][std::size_t((k - 1) % 3)];
            const Index from = home;
            ref.nearest_in_fan(p, v, w, home, best, best_d, where);
            if (home == from) break;
          }
          if (!inside_start && where == Foot::inside && model.flat(home)) {
            ++taken;
          } else if (!inside_start) {  // the walk, from the start
            ++walked;
            home = start;
            best = ref.closest(home, p, where);
            ref.walk(p, home, best);
          }
          ASSERT_EQ(face, home) << "n " << n << " scale " << scale << " offset " << offset << " trial " << trial;
          ASSERT_TRUE(q.x == best.x && q.y == best.y && q.z == best.z) << "n " << n << " scale " << scale << " trial " << trial;
        }
      }
    }
  }
  // the steps, their feet and the walks were tried, not only feet inside the start
  EXPECT_GT(stepped, std::size_t(1000));
  EXPECT_GT(taken, std::size_t(1000));
  EXPECT_GT(walked, std::size_t(1000));
}

TEST(SurfaceModel, FlatWhereTheNormalsAgree) {
  // a fine sphere is flat nearly everywhere, a coarse one nowhere, and a
  // cube at no triangle: each has a corner at a bend of 90 degrees
  auto flat_share = [](std::size_t n) {
    std::vector<Vec3> pos;
    std::vector<std::array<Index, 3>> tri;
    sphere_arrays(n, 3, pos, tri);
    const Surface_model model(pos, tri, {});
    std::size_t flat = 0;
    for (Index t = 0; t < Index(tri.size()); ++t) flat += model.flat(t);
    return double(flat) / double(tri.size());
  };
  EXPECT_EQ(flat_share(400), 0.0);
  EXPECT_GT(flat_share(100000), 0.9);
  const std::vector<Vec3> cube = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const std::vector<std::array<Index, 3>> faces = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                                                   {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  const Surface_model box(cube, faces, {});
  for (Index t = 0; t < Index(faces.size()); ++t) EXPECT_FALSE(box.flat(t));
}

TEST(SurfaceModel, StepsToTheFootEndWhereTheWalkEndsOnASmoothSurface) {
  // a point a little off a fine sphere, moved within the tangent plane from
  // a vertex by up to a tenth of an edge (a sweep's move): where the surface
  // is flat the steps across the side or around the corner find the triangle
  // under it, the one the walk over three fans finds, to the bit, nearly
  // always, and never a point farther
  std::vector<Vec3> pos;
  std::vector<std::array<Index, 3>> tri;
  sphere_arrays(40000, 3, pos, tri);
  const Surface_model model(pos, tri, {});
  const Reference_projection ref(pos, tri);
  Rng rng(8);
  std::size_t same = 0, trials = 0, stepped = 0;
  for (Index v = 0; v < Index(pos.size()); ++v) {
    if (ref.fan[v].empty()) continue;
    const Index start = ref.fan[v][0];
    const Vec3 n = (1.0 / norm(pos[v])) * pos[v];
    Vec3 e1, e2;
    normal_basis(n, e1, e2);
    const double edge = norm(pos[tri[start][0]] - pos[tri[start][1]]);
    const double r = 0.1 * edge * rng.uniform(), phi = 6.283185307179586 * rng.uniform();
    const Vec3 p = pos[v] + r * std::cos(phi) * e1 + r * std::sin(phi) * e2;
    Index face = start;
    const Vec3 q = model.project_to_surface(p, face);
    // the walk alone
    Index home = start;
    Foot at;
    Vec3 best = ref.closest(home, p, at);
    if (at != Foot::inside) ref.walk(p, home, best);
    ++trials;
    stepped += face != start && model.flat(face);
    EXPECT_LE(norm(q - p), norm(best - p) * (1 + 1e-6) + 1e-12 * edge);  // never farther, beyond rounding
    same += face == home && q.x == best.x && q.y == best.y && q.z == best.z;
  }
  EXPECT_GT(trials, std::size_t(39000));
  EXPECT_GT(stepped, std::size_t(20000));  // the steps' feet were taken
  EXPECT_GE(double(same), 0.99 * double(trials));
}

TEST(Features, LooseShortChainsAreDropped) {
  // a closed square 0-1-2-3 (kept), a spur 3-4 (one loose edge: dropped), an
  // isolated edge 5-6 (dropped), a loose chain of three edges 0-7-8-9 (kept)
  const std::vector<std::array<Index, 2>> edges = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {3, 4}, {5, 6}, {0, 7}, {7, 8}, {8, 9}};
  const std::vector<std::uint8_t> keep = prune_loose_features(edges, 10, 2);
  const std::vector<std::uint8_t> expected = {1, 1, 1, 1, 0, 0, 1, 1, 1};
  EXPECT_EQ(keep, expected);
  // a loop of three edges 0-1-2 alone (a folded flap): fewer than 4 edges, dropped;
  // the square 3-4-5-6 with it has 4 and stays
  const std::vector<std::array<Index, 2>> loops = {{0, 1}, {1, 2}, {2, 0}, {3, 4}, {4, 5}, {5, 6}, {6, 3}};
  const std::vector<std::uint8_t> loops_kept = prune_loose_features(loops, 7, 4);
  const std::vector<std::uint8_t> loops_expected = {0, 0, 0, 1, 1, 1, 1};
  EXPECT_EQ(loops_kept, loops_expected);
}

TEST(Features, SharpSideKeepsEachEdgeOnItsSide) {
  // cosines between an edge's two face normals, before and after a move
  auto c = [](double degrees) { return std::cos(degrees * 3.14159265358979323846 / 180.0); };
  const Sharp_side side = Sharp_side::of_degrees(60, 1);
  ASSERT_TRUE(side.active());
  EXPECT_TRUE(side.keeps(c(90), c(61.5)));   // sharp, and stays 1 degree clear of the angle
  EXPECT_FALSE(side.keeps(c(90), c(60.5)));  // sharp, but into the margin
  EXPECT_FALSE(side.keeps(c(90), c(45)));    // a crease made a soft bend
  EXPECT_TRUE(side.keeps(c(60.5), c(60.7)));  // within the margin, away from the angle
  EXPECT_FALSE(side.keeps(c(60.5), c(60.3)));  // within the margin, towards it
  EXPECT_TRUE(side.keeps(c(30), c(58.5)));
  EXPECT_FALSE(side.keeps(c(45), c(62)));    // a chamfer made a fold
  EXPECT_FALSE(side.keeps(c(45), c(59.5)));  // into the margin
  EXPECT_TRUE(side.keeps(c(59.5), c(59.3)));
  EXPECT_FALSE(side.keeps(c(59.5), c(59.8)));
  EXPECT_TRUE(side.keeps(c(70), c(99.5)));   // a crease may sharpen to a right angle and some
  EXPECT_FALSE(side.keeps(c(70), c(101)));   // not fold past it
  EXPECT_FALSE(side.keeps(c(100), c(100.5)));  // nor by a little at a time
  EXPECT_TRUE(side.keeps(c(137), c(120)));   // a fold of the input may open
  EXPECT_TRUE(side.keeps(c(137), c(137)));
  EXPECT_FALSE(side.keeps(c(137), c(137.5)));  // and not close further
  EXPECT_FALSE(Sharp_side::of_degrees(180, 1).active());
  EXPECT_FALSE(Sharp_side().active());
  // an edge the input bent by 137 degrees (bound 138) wobbles up to its
  // bound, whichever way round its ends are named, and no further; the others keep 100
  const std::vector<std::pair<std::uint64_t, double>> input_folds = {{Sharp_side::edge_key(4, 9), c(138)}};
  Sharp_side bounded = side;
  bounded.input_folds = &input_folds;
  EXPECT_TRUE(bounded.keeps(c(137), c(137.9), 4, 9));
  EXPECT_TRUE(bounded.keeps(c(120), c(137.9), 9, 4));
  EXPECT_FALSE(bounded.keeps(c(137.9), c(138.5), 4, 9));
  EXPECT_FALSE(bounded.keeps(c(137), c(160), 4, 9));
  EXPECT_FALSE(bounded.keeps(c(137), c(137.9), 4, 8));
  EXPECT_FALSE(bounded.keeps(c(100), c(100.5), 9, 5));
  EXPECT_TRUE(bounded.keeps(c(70), c(99.5), 3, 9));
  EXPECT_FALSE(bounded.keeps(c(137), c(137.9)));  // an edge not named
}

// --- exact predicate --------------------------------------------------------

namespace {
CGAL::Sign double_sign(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  // the same expression in plain double arithmetic, with square roots
  const Vec3 u = a - c, v = b - c, w = a - d, z = b - d;
  const double val = dot(u, v) * norm(cross(w, z)) + dot(w, z) * norm(cross(u, v));
  return CGAL::sign(val);
}
}  // namespace

TEST(NeverWorse, ReturnedIterateIsNotDecidedByOneTriangle) {
  using Renka::internal::replaces_best;
  const double slack = 0.02, input = 1.0;
  // bull.off's case: 4.47 degrees and 2 triangles under 30 replace 4.51 and 3000
  EXPECT_TRUE(replaces_best({4.47, 2}, {4.51, 3000}, input, 4.51, slack));
  // not when the angle falls more than 2% below the largest so far
  EXPECT_FALSE(replaces_best({4.40, 2}, {4.51, 3000}, input, 4.51, slack));
  // never below the input's angle, however few triangles are under 30
  EXPECT_FALSE(replaces_best({0.99, 0}, {1.0, 50}, input, 1.0, slack));
  // among candidates, equal counts: the larger angle; no change on a full tie
  EXPECT_TRUE(replaces_best({4.50, 10}, {4.45, 10}, input, 4.51, slack));
  EXPECT_FALSE(replaces_best({4.45, 10}, {4.50, 10}, input, 4.51, slack));
  EXPECT_FALSE(replaces_best({4.50, 10}, {4.50, 10}, input, 4.51, slack));
  // a best left behind by a larger angle gives way to any candidate
  EXPECT_TRUE(replaces_best({6.0, 500}, {4.5, 0}, input, 6.0, slack));
  // more triangles under 30 do not win on a slightly larger angle
  EXPECT_FALSE(replaces_best({4.51, 11}, {4.45, 10}, input, 4.51, slack));
}

TEST(Predicate, ExactWhereDoubleFails) {
  // nearly cocircular planar quads: four points on a circle, rounded to double
  Rng rng(23);
  int double_wrong = 0, uncertain_cases = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double r = rng.uniform(0.5, 2.0), cx = rng.uniform(-1e3, 1e3), cy = rng.uniform(-1e3, 1e3);
    auto at = [&](double t) { return Vec3(cx + r * std::cos(t), cy + r * std::sin(t), 0.0); };
    const double t0 = rng.uniform(0, 1);
    const Vec3 a = at(t0), c = at(t0 + rng.uniform(0.3, 2.8)), b = at(t0 + 3.14159), d = at(t0 + rng.uniform(3.5, 6.0));
    const CGAL::Sign exact = cotangent_sum_sign<Exact_predicate_nt>(a, b, c, d);
    const CGAL::Sign filtered = cotangent_sum_sign_filtered(a, b, c, d);
    EXPECT_EQ(filtered, exact);
    if (double_sign(a, b, c, d) != exact) ++double_wrong;
    try {
      CGAL::Protect_FPU_rounding<true> g;
      (void)cotangent_sum_sign<CGAL::Interval_nt_advanced>(a, b, c, d);
    } catch (CGAL::Uncertain_conversion_exception&) {
      ++uncertain_cases;
    }
  }
  EXPECT_GT(double_wrong, 0) << "plain double arithmetic never failed: the test is too easy";
  EXPECT_GT(uncertain_cases, 0);
}

TEST(Predicate, FilterAgreesWithTheExactSignOnAnyQuad) {
  // quads in space of every shape: one opposite angle obtuse and one acute,
  // both obtuse, nearly flat triangles (an apex near the edge or on its line),
  // at scales from 1e-20 to 1e20; the filter's every stage must give the exact sign
  Rng rng(57);
  int mixed = 0, both_obtuse = 0;
  for (int trial = 0; trial < 40000; ++trial) {
    const double scale = std::pow(10.0, rng.uniform(-20, 20));
    auto point = [&](double spread) { return Vec3(spread * rng.normal(), spread * rng.normal(), spread * rng.normal()); };
    const Vec3 a = scale * Vec3(-1, 0, 0), b = scale * Vec3(1, 0, 0);
    auto apex = [&]() {
      switch (trial % 4) {
        case 0: return scale * point(1.0);
        case 1: return scale * (Vec3(rng.uniform(-1.5, 1.5), 0, 0) + point(1e-9));  // near the edge's line
        case 2: return scale * (Vec3(0, rng.uniform(0.1, 3), 0) + point(0.3));
        default: return scale * Vec3(rng.uniform(-1, 1), 1e-7 * rng.normal(), rng.uniform(0.01, 0.5));
      }
    };
    const Vec3 c = apex(), d = apex();
    const double s1 = dot(a - c, b - c), s2 = dot(a - d, b - d);
    mixed += (s1 < 0) != (s2 < 0);
    both_obtuse += s1 < 0 && s2 < 0;
    ASSERT_EQ(cotangent_sum_sign_filtered(a, b, c, d), (cotangent_sum_sign<Exact_predicate_nt>(a, b, c, d)))
        << "trial " << trial;
  }
  EXPECT_GT(mixed, 1000);
  EXPECT_GT(both_obtuse, 1000);
  // both apexes on the edge: two flat triangles, angles of 180 degrees whose
  // cotangents are not defined; the sum counts as zero, and the edge stays
  for (double scale : {1e-20, 1.0, 1e20}) {
    const Vec3 a = scale * Vec3(-1, 0, 0), b = scale * Vec3(1, 0, 0), c = scale * Vec3(0, 0, 0), d = scale * Vec3(0.5, 0, 0);
    EXPECT_EQ(cotangent_sum_sign_filtered(a, b, c, d), CGAL::ZERO);
    EXPECT_FALSE(should_flip(a, b, c, d));
  }
}

TEST(Predicate, CertainlyAcuteAnglesAreAcute) {
  // apexes near the circle over the side ab, where the angle at the apex is
  // within rounding of a right angle, at scales from 1e-20 to 1e20: an angle
  // certainly_acute() passes is acute in exact arithmetic, and some pass
  Rng rng(23);
  int passed = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double scale = std::pow(10.0, rng.uniform(-20, 20)), phi = rng.uniform(0.01, 3.13);
    const double r = 1 + std::pow(10.0, rng.uniform(-16, -8)) * (rng.uniform() < 0.5 ? -1 : 1);
    const Vec3 a = scale * Vec3(-1, 0, 0.5), b = scale * Vec3(1, 0, 0.5);
    const Vec3 c = scale * Vec3(r * std::cos(phi), r * std::sin(phi), 0.5 + 1e-3 * rng.normal());
    if (!certainly_acute(a - c, b - c)) continue;
    ++passed;
    const Vec3 u = a - c, v = b - c;
    const Exact_predicate_nt uv = Exact_predicate_nt(u.x) * v.x + Exact_predicate_nt(u.y) * v.y + Exact_predicate_nt(u.z) * v.z;
    ASSERT_EQ(CGAL::sign(uv), CGAL::POSITIVE) << "trial " << trial;
  }
  EXPECT_GT(passed, 1000);
}

TEST(Predicate, CornersCertainlyAcuteAsEachCorner) {
  // the three corners of a triangle at once (Lawson's pass) give what
  // certainly_acute() gives each corner from its own two sides, on triangles
  // near a right angle, flat, with repeated corners and at extreme scales
  Rng rng(31);
  int acute = 0, not_acute = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double scale = std::pow(10.0, rng.uniform(-60, 60));
    auto point = [&] { return scale * Vec3(rng.normal(), rng.normal(), rng.uniform() < 0.1 ? 0.0 : rng.normal()); };
    Vec3 p[3] = {point(), point(), point()};
    if (trial % 7 == 0) p[2] = p[0] + 0.5 * (p[1] - p[0]);  // on the line
    if (trial % 11 == 0) p[1] = p[0];                       // a repeated corner
    if (trial % 5 == 0) {                                   // near the circle over p0 p1: a right angle at p2
      const Vec3 m = 0.5 * (p[0] + p[1]), h = 0.5 * (p[1] - p[0]);
      const Vec3 n = cross(h, Vec3(0.3, -0.2, 1.0));
      const double l = norm(n) > 0 ? norm(h) / norm(n) : 0.0;
      p[2] = m + (1 + 1e-15 * rng.normal()) * l * n;
    }
    const std::array<bool, 3> all = corners_certainly_acute(p[0], p[1], p[2]);
    for (int k = 0; k < 3; ++k) {
      const Vec3 &o = p[k], &x = p[(k + 1) % 3], &y = p[(k + 2) % 3];
      ASSERT_EQ(all[std::size_t(k)], certainly_acute(x - o, y - o)) << "trial " << trial << " corner " << k;
      (all[std::size_t(k)] ? acute : not_acute) += 1;
    }
  }
  EXPECT_GT(acute, 10000);
  EXPECT_GT(not_acute, 10000);
}

TEST(MeshArrays, MortonOrderSortsByCodeThenIndex) {
  // the radix sort's order is std::sort's of (Morton code, index), with many
  // ties (points repeated, and points in one cell of the 2^21 grid), and
  // a far point outside the counted box clamped onto it
  Rng rng(37);
  std::vector<Vec3> pos;
  for (int i = 0; i < 70000; ++i) {
    const double x = rng.uniform(-1, 1), y = rng.uniform(-1, 1), z = rng.uniform(-1, 1);
    if (i % 10 == 3 && !pos.empty()) pos.push_back(pos[std::size_t(rng.uniform(0, double(pos.size() - 1)))]);
    else if (i % 10 == 7) pos.push_back(1e-9 * Vec3(x, y, z));  // one cell near the centre
    else pos.push_back(Vec3(x, y, z));
  }
  pos.push_back(Vec3(1e6, -1e6, 3));
  auto counts = [&](std::size_t i) { return i + 1 < pos.size(); };
  const std::vector<Index> order = morton_order(pos, counts);
  // the reference: the codes as morton_order makes them, sorted with their indices
  Box3 box;
  for (std::size_t i = 0; i + 1 < pos.size(); ++i) box.add(pos[i]);
  const double extent = std::max({box.hi.x - box.lo.x, box.hi.y - box.lo.y, box.hi.z - box.lo.z});
  const double scale = double((1 << 21) - 1) / extent;
  auto cell = [&](double t) { return spread_bits_3(std::uint64_t(std::clamp(t, 0.0, extent) * scale)); };
  std::vector<std::pair<std::uint64_t, Index>> key;
  for (std::size_t i = 0; i < pos.size(); ++i) {
    const Vec3 d = pos[i] - box.lo;
    key.push_back({cell(d.x) | cell(d.y) << 1 | cell(d.z) << 2, Index(i)});
  }
  std::sort(key.begin(), key.end());
  ASSERT_EQ(order.size(), key.size());
  std::size_t ties = 0;
  for (std::size_t k = 0; k < key.size(); ++k) {
    ASSERT_EQ(order[k], key[k].second) << "place " << k;
    ties += k > 0 && key[k].first == key[k - 1].first;
  }
  EXPECT_GT(ties, 10000u);
}

TEST(Quality, HierarchyFindsTheNearestTriangle) {
  // small random triangles with degenerate ones among them (a repeated
  // corner, three corners on a line, one point), a fan of 2000 around one
  // apex and a few triangles across the whole box: the hierarchy's answer is
  // the smallest of its squared distances over all triangles (or the bound),
  // to the bit, and that distance is CGAL::squared_distance's to rounding
  using K = CGAL::Simple_cartesian<double>;
  Rng rng(29);
  std::vector<Vec3> pos;
  std::vector<std::array<Index, 3>> tri;
  auto add = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    const Index n = Index(pos.size());
    pos.insert(pos.end(), {a, b, c});
    tri.push_back({n, n + 1, n + 2});
  };
  auto point = [&](double lo, double hi) { return Vec3(rng.uniform(lo, hi), rng.uniform(lo, hi), rng.uniform(lo, hi)); };
  for (int k = 0; k < 3000; ++k) {
    const Vec3 a = point(0, 1), b = a + 0.02 * point(-1, 1), c = a + 0.02 * point(-1, 1);
    switch (k % 10) {
      case 0: add(a, a, c); break;
      case 1: add(a, b, a + 2.0 * (b - a)); break;
      case 2: add(a, a, a); break;
      default: add(a, b, c);
    }
  }
  const Vec3 apex(0.5, 0.5, 0.5);
  for (int k = 0; k < 2000; ++k) {
    const double t = 6.283185307179586 * k / 2000, u = 6.283185307179586 * (k + 1) / 2000;
    add(apex, apex + 0.3 * Vec3(std::cos(t), std::sin(t), 0.1), apex + 0.3 * Vec3(std::cos(u), std::sin(u), 0.1));
  }
  for (int k = 0; k < 5; ++k) add(point(-1, 0), point(1, 2), point(-1, 2));
  std::vector<K::Triangle_3> triangles;
  auto as_point = [](const Vec3& p) { return K::Point_3(p.x, p.y, p.z); };
  for (const auto& t : tri) triangles.emplace_back(as_point(pos[t[0]]), as_point(pos[t[1]]), as_point(pos[t[2]]));
  const Triangle_hierarchy hierarchy(pos, tri);
  for (int trial = 0; trial < 3000; ++trial) {
    Vec3 q = trial % 3 == 0 ? point(-3, 4) : point(0, 1);
    if (trial % 7 == 0) q = pos[tri[std::size_t(rng.uniform(0, double(tri.size() - 1)))][0]];  // on a triangle
    if (trial % 11 == 0) q = apex + 1e-6 * point(-1, 1);
    const K::Point_3 kq = as_point(q);
    double exact = std::numeric_limits<double>::infinity(), cgal = exact;
    for (std::size_t f = 0; f < tri.size(); ++f) {
      exact = std::min(exact, hierarchy.squared_distance(q, f));
      cgal = std::min(cgal, CGAL::squared_distance(kq, triangles[f]));
    }
    ASSERT_NEAR(std::sqrt(exact), std::sqrt(cgal), 1e-12) << "trial " << trial;
    const double bound = trial % 2 ? std::numeric_limits<double>::infinity() : exact * rng.uniform(0.5, 2.0);
    std::size_t nearest = tri.size();
    const double got = hierarchy.squared_distance_below(q, bound, nearest);
    ASSERT_EQ(got, std::min(bound, exact)) << "trial " << trial;
    if (exact < bound) {
      ASSERT_LT(nearest, tri.size()) << "trial " << trial;
      EXPECT_EQ(hierarchy.squared_distance(q, nearest), got) << "trial " << trial;
    } else {
      EXPECT_EQ(nearest, tri.size()) << "trial " << trial;  // unchanged
    }
  }
}

TEST(Quality, DirectedDistanceIsTheLargestOverItsSamples) {
  // directed_distance passes over most samples by bounds (the last nearest
  // triangle, the corners' fans, a walk over b) and asks its hierarchy for
  // few: its figure is the largest, over the same grid of samples, of the
  // smallest distance to any triangle of b, found here by brute force.
  // Shared vertices moved by noise and a bump, and two unrelated spheres.
  using K = CGAL::Simple_cartesian<double>;
  Rng rng(41);
  std::vector<Vec3> pa, pb, pc;
  std::vector<std::array<Index, 3>> ta, tb, tc;
  mesh_arrays_of(Renka_test::random_sphere(400, 5), pa, ta);
  mesh_arrays_of(Renka_test::random_sphere(700, 6), pc, tc);
  pb = pa;
  tb = ta;
  for (std::size_t i = 0; i < pb.size(); ++i) {
    pb[i] += 0.01 * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    if (pb[i].z > 0.9) pb[i] *= 1.05;  // a bump at one pole
  }
  const double spacing = 0.02;
  const int cap = 3;
  auto brute = [&](const std::vector<Vec3>& p1, const std::vector<std::array<Index, 3>>& t1,
                   const std::vector<Vec3>& p2, const std::vector<std::array<Index, 3>>& t2) {
    auto kp = [](const Vec3& p) { return K::Point_3(p.x, p.y, p.z); };
    std::vector<K::Triangle_3> tris;
    for (const auto& t : t2) tris.emplace_back(kp(p2[t[0]]), kp(p2[t[1]]), kp(p2[t[2]]));
    double worst = 0;
    auto sample = [&](const Vec3& q) {
      double d = std::numeric_limits<double>::infinity();
      for (const auto& t : tris) d = std::min(d, CGAL::squared_distance(kp(q), t));
      worst = std::max(worst, d);
    };
    for (const Vec3& p : p1) sample(p);
    for (const auto& t : t1) {
      const Vec3 &a = p1[t[0]], &b = p1[t[1]], &c = p1[t[2]];
      const double longest = std::sqrt(std::max({norm2(b - a), norm2(c - b), norm2(a - c)}));
      const int n = std::max(1, std::min(cap, int(std::ceil(longest / spacing))));
      for (int i = 0; i <= n; ++i)
        for (int j = 0; i + j <= n; ++j)
          if (!((i == 0 && j == 0) || i == n || j == n)) sample(a + (double(i) / n) * (b - a) + (double(j) / n) * (c - a));
    }
    return std::sqrt(worst);
  };
  int cases = 0;
  for (const auto& [p1, t1, p2, t2] :
       {std::tie(pa, ta, pb, tb), std::tie(pb, tb, pa, ta), std::tie(pa, ta, pc, tc), std::tie(pc, tc, pa, ta)}) {
    const double want = brute(p1, t1, p2, t2);
    EXPECT_GT(want, 0.005);
    EXPECT_NEAR(directed_distance(p1, t1, p2, t2, spacing, cap), want, 1e-12 * want) << "case " << cases;
    ++cases;
  }
}

TEST(Predicate, ExactTiesDoNotFlip) {
  // unit square: opposite angles sum to exactly pi
  const Vec3 a(0, 0, 0), b(1, 1, 0), c(1, 0, 0), d(0, 1, 0);
  EXPECT_EQ(cotangent_sum_sign_filtered(a, b, c, d), CGAL::ZERO);
  EXPECT_FALSE(should_flip(a, b, c, d));
  // a 3-4-5 cocircular quad, off the unit grid
  const Vec3 p(5, 0, 7), q(-5, 0, 7), r(3, 4, 7), s(-4, -3, 7);
  EXPECT_EQ(cotangent_sum_sign_filtered(p, q, r, s), CGAL::ZERO);
  // clearly non-Delaunay: d close to the edge
  EXPECT_TRUE(should_flip(Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(1, 1, 0), Vec3(1, -0.1, 0)));
  EXPECT_FALSE(should_flip(Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(1, 1, 0), Vec3(1, -1.5, 0)));
}

TEST(Lawson, ASecondPassFindsNothingLeftWithTheSharpSideRule) {
  // the sharp-side rule reads the triangles across a quad's sides: a flip must
  // queue the edges whose quads it changed that way too, or a second pass
  // finds flips the first one left
  for (std::uint64_t seed : {1u, 2u}) {
    Mesh m = Renka_test::jittered_torus(160, 80, 0.95, seed);
    std::vector<Vec3> pos = positions_of(m);
    auto vi = [](Mesh::Vertex_index v) { return Index(v.idx()); };
    auto vd = [](Index i) { return Mesh::Vertex_index(i); };
    Corner_table ct;
    std::vector<std::array<Index, 3>> tri;
    build_corner_table(m, vi, pos.size(), [](auto) { return true; }, [](auto) { return true; }, false, tri, ct);
    Flip_options opt;
    opt.sharp = Sharp_side::of_degrees(20.0, 5.0);
    auto pass = [&] {
      return lawson_flips(
          ct, pos, opt, [](Index) { return true; }, [](Index, Index) { return true; },
          [&](Index c, Index d) { return CGAL::halfedge(vd(c), vd(d), m).second; },
          [&](Index a, Index b, Index) { CGAL::Euler::flip_edge(CGAL::halfedge(vd(a), vd(b), m).first, m); });
    };
    EXPECT_GT(pass(), 0u);
    EXPECT_EQ(pass(), 0u) << "seed " << seed;
  }
}

#ifdef CGAL_LINKED_WITH_TBB
TEST(Lawson, CornerTableAndRingsTheSameOnTwoThreads) {
  // 40 000 triangles and 20 000 vertices: several blocks of 2^14 each way
  Mesh m = Renka_test::jittered_torus(200, 100, 0.9, 7);
  std::vector<Vec3> pos = positions_of(m);
  auto vi = [](Mesh::Vertex_index v) { return Index(v.idx()); };
  auto flippable = [&](Mesh::Edge_index e) { return e.idx() % 7 != 0; };
  for (bool by_vertex : {false, true}) {
    Corner_table one, two;
    std::vector<std::array<Index, 3>> tri_one, tri_two;
    build_corner_table(m, vi, pos.size(), [](auto) { return true; }, flippable, by_vertex, tri_one, one, 1);
    build_corner_table(m, vi, pos.size(), [](auto) { return true; }, flippable, by_vertex, tri_two, two, 2);
    EXPECT_EQ(tri_one, tri_two);
    EXPECT_EQ(one.opp, two.opp);
    EXPECT_EQ(one.fixed, two.fixed);
    EXPECT_EQ(one.corner_of, two.corner_of);
    EXPECT_EQ(one.side, two.side);
    // a table made again over one that held another (its arrays reused, each
    // entry written anew on the threads)
    Corner_table again;
    std::vector<std::array<Index, 3>> tri_again;
    auto other = [&](Mesh::Edge_index e) { return e.idx() % 3 == 0; };
    build_corner_table(m, vi, pos.size(), [](auto) { return true; }, other, !by_vertex, tri_again, again, 2);
    build_corner_table(m, vi, pos.size(), [](auto) { return true; }, flippable, by_vertex, tri_again, again, 2);
    EXPECT_EQ(tri_one, tri_again);
    EXPECT_TRUE(one.opp == again.opp && one.fixed == again.fixed && one.corner_of == again.corner_of &&
                one.side == again.side);
    Mesh_arrays a, b;
    a.pos = b.pos = pos;
    a.with_outer = b.with_outer = true;
    auto movable = [](std::size_t i) { return i % 5 != 0; };
    rings_from_corners(one, movable, a, 1);
    rings_from_corners(one, movable, b, 2);
    EXPECT_EQ(a.ring_begin, b.ring_begin);
    EXPECT_EQ(a.ring, b.ring);
    EXPECT_EQ(a.outer, b.outer);
    EXPECT_EQ(a.max_ring, b.max_ring);
    EXPECT_GT(a.ring.size(), 4 * pos.size() * 4 / 5);  // a ring for every mover
    // and the rings from the mesh's halfedges, as the set-up makes them
    struct Some {
      bool selected(Mesh::Face_index f) const { return f.idx() % 3 != 0; }
      bool movable(std::size_t i) const { return i % 5 != 0; }
    };
    std::vector<Mesh::Vertex_index> verts(m.vertices().begin(), m.vertices().end());
    Mesh_arrays c, d;
    c.pos = d.pos = pos;
    c.with_outer = d.with_outer = true;
    build_connectivity(m, vi, verts, Some(), c, 1);
    build_connectivity(m, vi, verts, Some(), d, 2);
    EXPECT_EQ(c.tri, d.tri);
    EXPECT_EQ(c.ring_begin, d.ring_begin);
    EXPECT_EQ(c.ring, d.ring);
    EXPECT_EQ(c.outer, d.outer);
    EXPECT_EQ(c.max_ring, d.max_ring);
  }
}
#endif

TEST(Lawson, RingsOfTheTouchedVerticesAnewAreAllRingsAnew) {
  // after a Lawson pass, the rings walked only where the flips touched and
  // copied elsewhere are the rings walked everywhere, with the apexes
  // across the outer edges and without (the flips then mark no apex); then
  // the colouring of the sweeps is found broken exactly when two blocks of
  // one colour meet
  for (const bool outer : {true, false}) {
    Mesh m = Renka_test::jittered_torus(200, 100, 0.9, 11);
    std::vector<Vec3> pos = positions_of(m);
    auto vi = [](Mesh::Vertex_index v) { return Index(v.idx()); };
    auto vd = [](Index i) { return Mesh::Vertex_index(i); };
    auto movable = [](std::size_t i) { return i % 5 != 0; };
    std::vector<Index> movers;
    for (std::size_t i = 0; i < pos.size(); ++i)
      if (movable(i)) movers.push_back(Index(i));
    for (int threads : {1, 2}) {
      Corner_table ct;
      std::vector<std::array<Index, 3>> tri;
      build_corner_table(m, vi, pos.size(), [](auto) { return true; }, [](auto) { return true; }, true, tri, ct);
      Mesh_arrays kept;
      kept.pos = pos;
      kept.with_outer = outer;
      rings_from_corners(ct, movable, kept, threads);
      const Colouring col = colour_movers(kept, movers, threads);
      if (threads > 1) {  // the same colouring as one thread's
        const Colouring seq = colour_movers(kept, movers, 1);
        EXPECT_TRUE(col.order == seq.order && col.block == seq.block && col.colour == seq.colour &&
                    col.block_of == seq.block_of && col.colour_of == seq.colour_of);
      }
      Rng rng(5);
      std::size_t passes_touching_some = 0;
      for (int pass = 0; pass < 3; ++pass) {
        std::vector<std::uint8_t> touched(pos.size(), 0);
        const std::size_t flips = lawson_flips(
            ct, kept.pos, Flip_options(), [](Index) { return true; }, [](Index, Index) { return true; },
            [&](Index c, Index d) { return CGAL::halfedge(vd(c), vd(d), m).second; },
            [&](Index a, Index b, Index) { CGAL::Euler::flip_edge(CGAL::halfedge(vd(a), vd(b), m).first, m); }, threads,
            &touched, outer);
        const auto marked = std::size_t(std::count(touched.begin(), touched.end(), 1));
        EXPECT_EQ(flips == 0, marked == 0);
        passes_touching_some += marked > 0 && marked < pos.size() / 2;
        Mesh_arrays all;
        all.pos = kept.pos;
        all.with_outer = outer;
        rings_from_corners(ct, movable, all, threads);
        rings_from_corners(ct, movable, kept, threads, &touched);
        ASSERT_EQ(kept.ring_begin, all.ring_begin) << "pass " << pass;
        EXPECT_EQ(kept.ring, all.ring);
        EXPECT_EQ(kept.outer, all.outer);
        EXPECT_EQ(kept.max_ring, all.max_ring);
        // what colouring_holds says, against the reads of every mover the
        // flips touched; for the sweeps' colouring, and for one colour for all
        // blocks, which breaks wherever a touched mover reads another block
        auto holds = [&](const Colouring& c) {
          bool ok = true;
          for (Index i : movers)
            for (Index e = all.ring_begin[i]; touched[i] && e < all.ring_begin[i + 1]; ++e)
              for (Index j : {all.ring[e], outer ? all.outer[e] : no_index})
                if (j != no_index && c.block_of[j] != no_index && c.block_of[j] != c.block_of[i])
                  ok = ok && c.colour_of[c.block_of[j]] != c.colour_of[c.block_of[i]];
          return ok;
        };
        Colouring one = col;
        std::fill(one.colour_of.begin(), one.colour_of.end(), 0);
        EXPECT_EQ(colouring_holds(all, col, touched, threads), holds(col)) << "pass " << pass;
        EXPECT_EQ(colouring_holds(all, one, touched, threads), holds(one)) << "pass " << pass;
        EXPECT_NE(flips > 0, holds(one));
        // a small move after the first pass: a few flips, most rings copied
        for (Vec3& p : kept.pos) p += 0.002 * Vec3(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5);
      }
      EXPECT_GT(passes_touching_some, 0u);  // the copying path ran
    }
  }
}

TEST(Lawson, EveryFlipIsWantedWhenItIsMade) {
  // the loop flips an edge marked by the first pass without testing it again
  // while no flip has rewritten its quad or the triangles beyond: read from
  // the mesh itself at each flip, every quad flipped is one flip_wanted()
  // wants, with the dihedral guard and the sharp-side rule, which reads
  // beyond the quad; on a torus jittered again between passes
  Mesh m = Renka_test::jittered_torus(120, 60, 0.95, 3);
  std::vector<Vec3> pos = positions_of(m);
  auto vi = [](Mesh::Vertex_index v) { return Index(v.idx()); };
  auto vd = [](Index i) { return Mesh::Vertex_index(i); };
  Flip_options opt;
  opt.sharp = Sharp_side::of_degrees(20.0, 5.0);
  for (int threads : {1, 2}) {
    Mesh mesh = m;
    std::vector<Vec3> p = pos;
    Corner_table ct;
    std::vector<std::array<Index, 3>> tri;
    build_corner_table(mesh, vi, p.size(), [](auto) { return true; }, [](auto) { return true; }, true, tri, ct);
    Rng rng(9);
    std::size_t total = 0, unwanted = 0;
    for (int pass = 0; pass < 3; ++pass) {
      auto on_flip = [&](Index a, Index b, Index) {
        const auto h = CGAL::halfedge(vd(a), vd(b), mesh).first, o = mesh.opposite(h);
        auto apex_across = [&](Mesh::Halfedge_index g) -> const Vec3* {
          const auto x = mesh.opposite(g);
          return mesh.is_border(x) ? nullptr : &p[vi(mesh.target(mesh.next(x)))];
        };
        const Vec3* beyond[4] = {apex_across(mesh.next(h)), apex_across(mesh.next(mesh.next(h))),
                                 apex_across(mesh.next(o)), apex_across(mesh.next(mesh.next(o)))};
        const Vec3 &c = p[vi(mesh.target(mesh.next(h)))], &d = p[vi(mesh.target(mesh.next(o)))];
        unwanted += !flip_wanted(p[a], p[b], c, d, beyond, opt);
        CGAL::Euler::flip_edge(h, mesh);
      };
      total += lawson_flips(
          ct, p, opt, [](Index) { return true; }, [](Index, Index) { return true; },
          [&](Index c, Index d) { return CGAL::halfedge(vd(c), vd(d), mesh).second; }, on_flip, threads);
      for (Vec3& x : p) x += 0.003 * Vec3(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5);
    }
    EXPECT_GT(total, 1000u) << threads << " threads";
    EXPECT_EQ(unwanted, 0u) << threads << " threads";
  }
}

namespace {
/// Whether the corner table's triangles are the mesh's faces (as sets of
/// cycles of vertex indices).
bool table_is_mesh(const std::vector<std::array<Index, 3>>& tri, const Mesh& m) {
  std::set<std::array<Index, 3>> faces_of_mesh, faces_of_table;
  auto canonical = [](std::array<Index, 3> t) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    return t;
  };
  for (auto f : m.faces()) {
    const auto h = m.halfedge(f);
    faces_of_mesh.insert(canonical({Index(m.target(h).idx()), Index(m.target(m.next(h)).idx()), Index(m.source(h).idx())}));
  }
  for (const auto& t : tri) faces_of_table.insert(canonical(t));
  return faces_of_mesh == faces_of_table;
}

/// Lawson's flips on `ct`, made on `m` as lawson_flips calls for them (every
/// vertex free, every new edge allowed; the mesh tells whether an edge
/// exists), each recorded in `made` as (a, b, halfedge number) after checking
/// that the table names the mesh's halfedge from a to b.
std::size_t flips_on_mesh(Corner_table& ct, const std::vector<Vec3>& pos, const Flip_options& opt, Mesh& m, int threads,
                          std::vector<std::uint8_t>* touched, std::vector<std::array<Index, 3>>& made) {
  auto vd = [](Index i) { return Mesh::Vertex_index(i); };
  return lawson_flips(
      ct, pos, opt, [](Index) { return true; }, [](Index, Index) { return true; },
      [&](Index c, Index d) { return CGAL::halfedge(vd(c), vd(d), m).second; },
      [&](Index a, Index b, Index number) {
        const auto h = CGAL::halfedge(vd(a), vd(b), m).first;
        EXPECT_EQ(Mesh::Halfedge_index(number), h);
        made.push_back({a, b, number});
        CGAL::Euler::flip_edge(h, m);
      },
      threads, touched);
}
}  // namespace

TEST(Lawson, TableFlipIsTheMeshFlip) {
  // edges flipped in the corner table (Corner_table::flip) and in CGAL's mesh
  // (Euler::flip_edge on the halfedge the table keeps): the table stays one,
  // its halfedge numbers those of the mesh, its triangles the flipped mesh's faces
  Mesh m = Renka_test::jittered_torus(40, 20, 0.9, 3);
  const std::vector<Vec3> pos = positions_of(m);
  auto vi = [](Mesh::Vertex_index v) { return Index(v.idx()); };
  auto vd = [](Index i) { return Mesh::Vertex_index(i); };
  Corner_table ct;
  std::vector<std::array<Index, 3>> tri;
  build_corner_table(m, vi, pos.size(), [](auto) { return true; }, [](auto) { return true; }, true, tri, ct);
  ASSERT_FALSE(ct.side.empty());
  std::size_t flips = 0;
  for (Index c = 0; c < Index(ct.opp.size()); c += 11) {
    const Index d = ct.opp[c];
    if (!Corner_table::is_corner(d)) continue;
    const Index C = ct.vertex(c), D = ct.vertex(d);
    if (C == D || CGAL::halfedge(vd(C), vd(D), m).second) continue;  // the new edge must be new
    const Mesh::Halfedge_index h(ct.side[c]);
    ASSERT_EQ(CGAL::source(h, m), vd(ct.vertex(Corner_table::next(c))));
    CGAL::Euler::flip_edge(h, m);
    ct.flip(c);
    ++flips;
  }
  EXPECT_GT(flips, 50u);
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(m));
  for (Index k = 0; k < Index(ct.opp.size()); ++k) {
    const Index o = ct.opp[k];
    ASSERT_TRUE(Corner_table::is_corner(o));  // a closed torus
    EXPECT_EQ(ct.opp[o], k);
    // the two corners see one edge, each the other way round
    EXPECT_EQ(ct.vertex(Corner_table::next(k)), ct.vertex(Corner_table::prev(o)));
    EXPECT_EQ(ct.vertex(Corner_table::prev(k)), ct.vertex(Corner_table::next(o)));
    const Mesh::Halfedge_index h(ct.side[k]);
    EXPECT_EQ(CGAL::source(h, m), vd(ct.vertex(Corner_table::next(k))));
    EXPECT_EQ(CGAL::target(h, m), vd(ct.vertex(Corner_table::prev(k))));
  }
  for (Index v = 0; v < Index(pos.size()); ++v) EXPECT_EQ(ct.vertex(ct.corner_of[v]), v);
  EXPECT_TRUE(table_is_mesh(tri, m));
}

TEST(Lawson, MeshAskedForAnEdgeHasEveryFlipMade) {
  // a Surface_mesh's flips wait for flush(), but an edge asked of the mesh
  // (at the border of the part, where the table cannot tell) sees them: a
  // square's diagonal 0-2 flipped becomes 1-3, every corner on the border
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  for (const auto& p : {Renka_test::Point(0, 0, 0), Renka_test::Point(1, 0, 0), Renka_test::Point(1, 1, 0),
                        Renka_test::Point(0, 1, 0)})
    v.push_back(m.add_vertex(p));
  m.add_face(v[0], v[1], v[2]);
  m.add_face(v[0], v[2], v[3]);
  const Mesh::Halfedge_index h = CGAL::halfedge(v[0], v[2], m).first;
  std::vector<Mesh::Halfedge_index> log;
  Mesh_flips<Mesh> flips(m, v, &log);
  flips.add(0, 2, Index(h));
  EXPECT_TRUE(CGAL::halfedge(v[0], v[2], m).second);  // queued, not made yet
  EXPECT_TRUE(flips.has_edge(1, 3));
  EXPECT_FALSE(flips.has_edge(0, 2));
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(m));
  ASSERT_EQ(log.size(), 1u);
  EXPECT_EQ(log[0], h);
  // made once: a second flush has nothing left to make
  flips.flush();
  EXPECT_TRUE(CGAL::halfedge(v[1], v[3], m).second);
  EXPECT_EQ(log.size(), 1u);
}

TEST(Lawson, EveryEdgeEndsLocallyDelaunayOrUnflippable) {
  // the flips run on the corner table and are made on the mesh as they go:
  // both end the same, every edge locally Delaunay or unflippable, and the
  // rings from the table are the mesh's, as cycles
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    for (bool by_vertex : {false, true}) {
      Mesh m = Renka_test::jittered_torus(24, 12, 0.9, seed);
      std::vector<Vec3> pos = positions_of(m);
      auto vi = [](Mesh::Vertex_index v) { return Index(v.idx()); };
      Corner_table ct;
      std::vector<std::array<Index, 3>> tri;
      build_corner_table(m, vi, pos.size(), [](auto) { return true; }, [](auto) { return true; }, by_vertex, tri, ct);
      Flip_options opt;
      opt.guard = Renka::Flip_guard::seed;
      std::vector<std::array<Index, 3>> made;
      const std::size_t flips = flips_on_mesh(ct, pos, opt, m, 1, nullptr, made);
      EXPECT_GT(flips, 0u);
      EXPECT_EQ(made.size(), flips);
      ASSERT_TRUE(CGAL::is_valid_polygon_mesh(m));
      for (auto e : m.edges()) {
        const auto h = m.halfedge(e), o = m.opposite(h);
        const auto c = m.target(m.next(h)), d = m.target(m.next(o));
        const bool unflippable = CGAL::halfedge(c, d, m).second;
        EXPECT_TRUE(!should_flip(pos[vi(m.source(h))], pos[vi(m.target(h))], pos[vi(c)], pos[vi(d)]) || unflippable);
      }
      // the table's triangles are the mesh's faces, its rings the mesh's
      EXPECT_TRUE(table_is_mesh(tri, m));
      Mesh_arrays from_mesh, from_table;
      from_mesh.pos = from_table.pos = pos;
      from_mesh.with_outer = from_table.with_outer = true;
      struct All {
        bool selected(Mesh::Face_index) const { return true; }
        bool movable(std::size_t) const { return true; }
      };
      std::vector<Mesh::Vertex_index> verts(m.vertices().begin(), m.vertices().end());
      build_connectivity(m, vi, verts, All(), from_mesh);
      rings_from_corners(ct, [](std::size_t) { return true; }, from_table);
      for (std::size_t i = 0; i < pos.size(); ++i) {
        auto cycle = [i](const Mesh_arrays& a, const Renka::internal::Threaded_vector<Index>& what) {
          std::vector<Index> r(a.ring.begin() + a.ring_begin[i], a.ring.begin() + a.ring_begin[i + 1]);
          std::vector<Index> w(what.begin() + a.ring_begin[i], what.begin() + a.ring_begin[i + 1]);
          const auto k = std::min_element(r.begin(), r.end()) - r.begin();
          std::rotate(r.begin(), r.begin() + k, r.end());
          std::rotate(w.begin(), w.begin() + k, w.end());
          r.insert(r.end(), w.begin(), w.end());
          return r;
        };
        ASSERT_EQ(cycle(from_mesh, from_mesh.ring), cycle(from_table, from_table.ring)) << "vertex " << i;
        EXPECT_EQ(cycle(from_mesh, from_mesh.outer), cycle(from_table, from_table.outer)) << "vertex " << i;
      }
    }
  }
}

#ifdef CGAL_LINKED_WITH_TBB
TEST(Lawson, BlocksOnSeveralThreadsEndLocallyDelaunayTheSameWay) {
  // 90 000 triangles: six blocks of the parallel pass. On 2, 3 and 4 threads
  // the same flips in the same order, the same table and marks; the mesh
  // follows the table (each flip named by its halfedge, made in an order the
  // mesh can take), every edge ends locally Delaunay or unflippable, and the
  // order is not the one thread's (the blocks ran)
  const Mesh input = Renka_test::jittered_torus(300, 150, 0.9, 21);
  const std::vector<Vec3> pos = positions_of(input);
  auto vi = [](Mesh::Vertex_index v) { return Index(v.idx()); };
  struct Result {
    std::vector<std::array<Index, 3>> tri, order;
    std::vector<Index> opp, corner_of;
    std::vector<std::uint8_t> touched;
    std::size_t left = 0;
  };
  for (const bool sharp : {false, true}) {
    Flip_options opt;
    if (sharp) opt.sharp = Sharp_side::of_degrees(20.0, 5.0);
    else opt.guard = Renka::Flip_guard::seed;
    auto run = [&](int threads) {
      Mesh m = input;
      Corner_table ct;
      Result r;
      build_corner_table(m, vi, pos.size(), [](auto) { return true; }, [](auto) { return true; }, true, r.tri, ct);
      r.touched.assign(pos.size(), 0);
      const std::size_t flips = flips_on_mesh(ct, pos, opt, m, threads, &r.touched, r.order);
      EXPECT_EQ(flips, r.order.size());
      EXPECT_GT(flips, 5000u);
      EXPECT_TRUE(CGAL::is_valid_polygon_mesh(m));
      std::size_t left = 0;
      for (auto e : m.edges()) {
        const auto h = m.halfedge(e), o = m.opposite(h);
        const auto c = m.target(m.next(h)), d = m.target(m.next(o));
        if (!opt.sharp.active() && !CGAL::halfedge(c, d, m).second)
          left += should_flip(pos[vi(m.source(h))], pos[vi(m.target(h))], pos[vi(c)], pos[vi(d)]);
      }
      // Lawson's loop does not come back to an edge it left because its
      // other diagonal was an edge then, which a later flip removed: on this
      // torus two such edges in 135 000, on one thread and on several
      EXPECT_LE(left, 10u) << threads << " threads";
      r.left = left;
      EXPECT_TRUE(table_is_mesh(r.tri, m)) << threads << " threads";
      r.opp.assign(ct.opp.begin(), ct.opp.end());
      r.corner_of.assign(ct.corner_of.begin(), ct.corner_of.end());
      return r;
    };
    const Result one = run(1), two = run(2);
    EXPECT_NE(one.order, two.order);
    for (int threads : {3, 4}) {
      const Result more = run(threads);
      auto all = [](const Result& r) { return std::tie(r.order, r.tri, r.opp, r.corner_of, r.touched, r.left); };
      EXPECT_TRUE(all(more) == all(two)) << threads << " threads";
    }
  }
}
#endif

// --- named parameters ---------------------------------------------------------

TEST(NamedParameters, ChainInAnyOrderAndPassToCgal) {
  const auto a = Renka::parameters::method(Renka::Method::sodt).number_of_iterations(3).max_step(0.01);
  const auto b = Renka::parameters::number_of_iterations(3).method(Renka::Method::sodt).max_step(0.01);
  const Settings sa = read_settings(a), sb = read_settings(b);
  EXPECT_EQ(sa.method, Renka::Method::sodt);
  EXPECT_EQ(sb.method, Renka::Method::sodt);
  EXPECT_EQ(sa.number_of_iterations, 3);
  EXPECT_EQ(sb.number_of_iterations, 3);
  EXPECT_EQ(sa.max_step, 0.01);
  const Settings sc = read_settings(CGAL::parameters::number_of_iterations(4).use_Delaunay_flips(false));
  EXPECT_EQ(sc.number_of_iterations, 4);
  EXPECT_FALSE(sc.use_Delaunay_flips);
  // our pack goes through CGAL functions unchanged
  Mesh m = Renka_test::random_sphere(50, 3);
  const auto n = CGAL::Polygon_mesh_processing::compute_face_normal(
      *m.faces().begin(), m, Renka::parameters::method(Renka::Method::sodt).vertex_point_map(m.points()));
  EXPECT_NEAR(n.squared_length(), 1.0, 1e-12);
  // held in a variable, const or not: our pack is CGAL's own type, so CGAL's
  // overloads that take a range first do not take it for the mesh
  const auto held = Renka::parameters::method(Renka::Method::sodt).vertex_point_map(m.points());
  static_assert(std::is_same_v<std::decay_t<decltype(held.cgal())>, std::decay_t<decltype(held)>>);
  EXPECT_DOUBLE_EQ(CGAL::Polygon_mesh_processing::area(m, held), CGAL::Polygon_mesh_processing::area(m));
  EXPECT_EQ(read_settings(held).method, Renka::Method::sodt);
  const auto relax = Renka::parameters::number_of_iterations(2).max_step(0.01).use_safety_constraints(false);
  const Mesh before = m;
  CGAL::Polygon_mesh_processing::tangential_relaxation(m, relax);
  EXPECT_EQ(m.number_of_vertices(), before.number_of_vertices());
  bool moved = false;
  for (auto v : m.vertices()) moved = moved || m.point(v) != before.point(v);
  EXPECT_TRUE(moved);  // two iterations were run, as asked
}

TEST(NamedParameters, ConstAndNonConstVariablesWithBothOverloads) {
  Mesh m = Renka_test::random_sphere(80, 4);
  auto np = Renka::parameters::method(Renka::Method::angle_based).number_of_iterations(1).lift_iterations(0);
  const auto cnp = Renka::parameters::number_of_iterations(1).method(Renka::Method::laplacian);
  EXPECT_EQ(Renka::smooth_mesh(m, np).iterations, 1);
  EXPECT_EQ(Renka::smooth_mesh(m, cnp).iterations, 1);
  EXPECT_EQ(Renka::smooth_mesh(faces(m), m, np).iterations, 1);
  EXPECT_EQ(Renka::smooth_mesh(faces(m), m, cnp).iterations, 1);
  std::vector<Mesh::Face_index> some(m.faces().begin(), m.faces().end());
  EXPECT_EQ(Renka::smooth_mesh(some, m, np).iterations, 1);
  EXPECT_GE(Renka::smooth_mesh(some, m).iterations, 1);
  auto cgal_np = CGAL::parameters::number_of_iterations(2);
  EXPECT_LE(Renka::smooth_mesh(m, cgal_np).iterations,
            2 + default_angle_iterations(Renka::Method::hybrid) + default_lift_iterations(Renka::Method::hybrid));  // hybrid by default
}

TEST(NamedParameters, DocumentedDefaultsAreTheOnesUsed) {
  // parse CGAL's blocks, "\cgalParamNBegin{name} ... \cgalParamDefault{`value`", from the header
  std::ifstream in(std::string(RENKA_SOURCE_DIR) + "/include/Renka/smooth_mesh.h");
  ASSERT_TRUE(in);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::map<std::string, std::string> documented;
  const std::regex item(R"(\\cgalParamNBegin\{(\w+)\}(?:(?!\\cgalParamNEnd)[\s\S])*?\\cgalParamDefault\{`([^`]*)`)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), item); it != std::sregex_iterator(); ++it)
    documented[(*it)[1]] = (*it)[2];
  const Settings d = read_settings(Renka::parameters::default_values());
  auto num = [](double x) {
    std::ostringstream o;
    o << x;
    return o.str();
  };
  auto boolean = [](bool b) { return std::string(b ? "true" : "false"); };
  const std::map<std::string, std::string> used = {
      {"number_of_iterations", num(d.number_of_iterations)},
      {"sweeps_per_iteration", num(d.sweeps_per_iteration)},
      {"angle_iterations", num(default_angle_iterations(Renka::Method::hybrid))},
      {"max_step", num(d.max_step)},
      {"convergence_tolerance", num(d.convergence_tolerance)},
      {"feature_epsilon", num(d.feature_epsilon)},
      {"feature_eta", num(d.feature_eta)},
      {"preserve_volume", boolean(d.preserve_volume)},
      {"use_Delaunay_flips", boolean(d.use_Delaunay_flips)},
      {"use_safety_constraints", boolean(d.use_safety_constraints)},
      {"protect_smallest_angle", boolean(d.protect_smallest_angle)},
      {"local_step_cap", boolean(d.local_step_cap)},
      {"flip_dihedral_bound", num(d.flip_dihedral_bound)},
      {"number_of_threads", num(d.number_of_threads)},
      {"check_validity", boolean(d.check_validity)},
      {"stall_iterations", num(d.stall_iterations)},
      {"method", d.method == Renka::Method::hybrid ? "Method::hybrid" : "?"},
      {"feature_detection",
       d.feature_detection == Renka::Feature_detection::sharp_edges ? "Feature_detection::sharp_edges" : "?"},
      {"sharp_angle", num(d.sharp_angle)},
      {"do_project", boolean(d.do_project)},
      {"flip_guard", d.flip_guard == Renka::Flip_guard::dihedral ? "Flip_guard::dihedral" : "?"}};
  for (const auto& [name, value] : used) {
    ASSERT_TRUE(documented.count(name)) << name << " is not documented";
    EXPECT_EQ(documented[name], value) << name;
  }
  // angle_iterations: one default per kind of method
  std::smatch angle;
  ASSERT_TRUE(std::regex_search(text, angle, std::regex(R"(cgalParamDefault\{`(\d+)` after hybrid, `(\d+)` after a density method)")));
  EXPECT_EQ(angle[1].str(), num(default_angle_iterations(Renka::Method::hybrid)));
  EXPECT_EQ(angle[2].str(), num(default_angle_iterations(Renka::Method::curvature_density)));
  EXPECT_EQ(angle[2].str(), num(default_angle_iterations(Renka::Method::feature_size_density)));
  // lift_iterations: after the angle methods and after the others
  std::smatch lift;
  ASSERT_TRUE(std::regex_search(text, lift, std::regex(R"(cgalParamDefault\{`(\d+)` after hybrid and angle-based, `(\d+)` after the other methods)")));
  EXPECT_EQ(lift[1].str(), num(default_lift_iterations(Renka::Method::hybrid)));
  EXPECT_EQ(lift[1].str(), num(default_lift_iterations(Renka::Method::angle_based)));
  for (Renka::Method m : {Renka::Method::laplacian, Renka::Method::sodt, Renka::Method::uniform_area,
                          Renka::Method::curvature_density, Renka::Method::feature_size_density})
    EXPECT_EQ(lift[2].str(), num(default_lift_iterations(m)));
}

TEST(NamedParameters, SeedSettingsAreTheSeedsRules) {
  for (const Settings& s : {read_settings(Renka::parameters::seed_settings()),
                            read_settings(Renka::parameters::max_step(0.1).seed_settings()),
                            read_settings(Renka::parameters::seed_settings().max_step(0.1))}) {
    EXPECT_EQ(s.feature_detection, Renka::Feature_detection::structure_tensor);
    EXPECT_FALSE(s.use_safety_constraints);
    EXPECT_FALSE(s.protect_smallest_angle);
    EXPECT_FALSE(s.local_step_cap);
    EXPECT_EQ(s.flip_guard, Renka::Flip_guard::seed);
    EXPECT_FALSE(s.do_project);
    EXPECT_EQ(s.lift_iterations, 0);
    EXPECT_EQ(s.stall_iterations, 0);
  }
  EXPECT_EQ(read_settings(Renka::parameters::max_step(0.1).seed_settings()).max_step, 0.1);
  EXPECT_EQ(read_settings(Renka::parameters::seed_settings().max_step(0.1)).max_step, 0.1);
  // the schedule: hybrid is area then angle; a density method gets angle iterations only when asked
  // then the worst-triangle stage, from the best iterate
  Settings h;
  ASSERT_EQ(schedule(h).size(), 3u);
  EXPECT_EQ(schedule(h)[1].weighting, Weighting::angle);
  EXPECT_EQ(schedule(h)[1].iterations, 5);
  EXPECT_EQ(schedule(h)[2].rule, Step_rule::lift);
  EXPECT_TRUE(schedule(h)[2].from_best);
  h.lift_iterations = 0;
  EXPECT_EQ(schedule(h).size(), 2u);
  Settings d;
  d.method = Renka::Method::curvature_density;
  EXPECT_EQ(schedule(d)[0].weighting, Weighting::density);
  EXPECT_EQ(schedule(d)[1].iterations, 0);
  d.angle_iterations = 5;
  EXPECT_EQ(schedule(d)[1].iterations, 5);
}

#ifdef CGAL_LINKED_WITH_TBB
// The run's large arrays: written on the threads, of any size on either side
// of the huge-page threshold, and given back across it by a vector's reallocation.
TEST(Threads, LargeArraysKeepTheirValuesAcrossTheHugePageThreshold) {
  using Renka::internal::Threaded_vector;
  using Renka::internal::Index;
  const std::size_t big = 3 * Renka::internal::huge_page_min_bytes / sizeof(Index) + 12345;  // past it, not a multiple of 2 MiB
  Threaded_vector<Index> v;
  Renka::internal::assign_on_threads(v, big, Index(7), 2);
  ASSERT_EQ(v.size(), big);
  EXPECT_EQ(std::count(v.begin(), v.end(), Index(7)), std::ptrdiff_t(big));
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(v.data()) % Renka::internal::huge_page_bytes, 0u);  // the huge-page path taken
#endif
  for (std::size_t k = 0; k < big; k += 4099) v[k] = Index(k);
  v.push_back(Index(1));  // a reallocation from one large array to another
  v.resize(10);
  v.shrink_to_fit();  // and from a large one to a small one
  ASSERT_EQ(v.size(), 10u);
  EXPECT_EQ(v[0], Index(0));
  EXPECT_EQ(v[1], Index(7));
  Threaded_vector<Index> small;
  Renka::internal::assign_on_threads(small, 1000, Index(3), 1);
  small.resize(big, Index(5));  // small to large, the new elements written
  EXPECT_EQ(small[999], Index(3));
  EXPECT_EQ(small[big - 1], Index(5));
}

TEST(Sweep, LevelsMoveAsTheOrderDoes) {
  // the worst-triangle stage's sweep in levels on 2 and 3 threads makes the
  // moves of the sequential sweep in its order, to the bit: a random sphere's
  // vertices (three in four) in a random order, lifted, and moved by the
  // uniform-area rule too, with the apexes across the outer edges read
  const Mesh m = Renka_test::random_sphere(6000, 9);
  auto vi = [](Mesh::Vertex_index v) { return Index(v.idx()); };
  struct All {
    bool selected(Mesh::Face_index) const { return true; }
    bool movable(std::size_t) const { return true; }
  };
  const std::vector<Mesh::Vertex_index> verts(m.vertices().begin(), m.vertices().end());
  Mesh_arrays in;
  in.pos = positions_of(m);
  in.with_outer = true;
  build_connectivity(m, vi, verts, All(), in);
  Rng rng(4);
  std::vector<Index> order;
  for (Index i = 0; i < Index(in.pos.size()); ++i)
    if (rng.uniform() < 0.75) order.push_back(i);
  for (std::size_t k = order.size(); k > 1; --k) std::swap(order[k - 1], order[std::size_t(rng.uniform() * double(k))]);
  const Levels levels = level_movers(in, order);
  // every mover once; within a level, no mover reads another
  EXPECT_EQ(levels.order.size(), order.size());
  EXPECT_EQ(std::set<Index>(levels.order.begin(), levels.order.end()).size(), order.size());
  const std::size_t nlevels = levels.begin.size() - 1;
  EXPECT_GT(nlevels, 2u);
  EXPECT_LT(nlevels, order.size() / 50);  // levels of many movers: concurrent work
  std::vector<Index> level_of(in.pos.size(), no_index);
  for (std::size_t l = 0; l < nlevels; ++l)
    for (std::size_t k = levels.begin[l]; k < levels.begin[l + 1]; ++k) level_of[levels.order[k]] = Index(l);
  for (Index i : order)
    for (Index e = in.ring_begin[i]; e < in.ring_begin[i + 1]; ++e)
      for (Index j : {in.ring[e], in.outer[e]})
        if (j != no_index) {
          ASSERT_NE(level_of[i], level_of[j]) << i << " and " << j;
        }
  for (const Step_rule rule : {Step_rule::lift, Step_rule::area}) {
    Sweep_context ctx;
    ctx.rule = rule;
    ctx.tensor = false;
    ctx.step_cap_global = 1e300;  // the star's own cap only
    auto move = [&](Mesh_arrays& a, Index i, Star_entry* buf) {
      return rule == Step_rule::lift ? lift_vertex(a, i, ctx, buf) : relocate_vertex(a, i, ctx, buf);
    };
    Mesh_arrays seq = in;
    std::vector<Renka::Vertex_category> cat_seq(in.pos.size());
    std::vector<Star_entry> scratch;
    const Sweep_totals t_seq = sweep_range(
        seq, order.data(), order.data() + order.size(), [&](Index i, Star_entry* b) { return move(seq, i, b); },
        cat_seq, scratch);
    std::size_t moved = 0;
    for (std::size_t i = 0; i < in.pos.size(); ++i) moved += norm2(seq.pos[i] - in.pos[i]) > 0;
    EXPECT_GT(moved, order.size() / 2);
    for (int threads : {2, 3}) {
      Mesh_arrays par = in;
      std::vector<Renka::Vertex_category> cat_par(in.pos.size());
      const Sweep_totals t_par =
          sweep_levels(par, levels, [&](Index i, Star_entry* b) { return move(par, i, b); }, cat_par, threads);
      std::size_t differ = 0;
      for (std::size_t i = 0; i < in.pos.size(); ++i)
        differ += !(par.pos[i].x == seq.pos[i].x && par.pos[i].y == seq.pos[i].y && par.pos[i].z == seq.pos[i].z);
      EXPECT_EQ(differ, 0u) << threads << " threads";
      EXPECT_EQ(cat_par, cat_seq);
      EXPECT_EQ(t_par.rejected, t_seq.rejected);
      EXPECT_EQ(t_par.max_displacement, t_seq.max_displacement);
    }
  }
}
#endif

// --- the README's example -------------------------------------------------------

#include "../doc/example.cpp"

TEST(Documentation, ReadmeExampleIsTheTestedOne) {
  auto slurp = [](const std::string& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  const std::string code = slurp(std::string(RENKA_SOURCE_DIR) + "/doc/example.cpp");
  const std::string readme = slurp(std::string(RENKA_SOURCE_DIR) + "/README.md");
  const std::string marker = "// [example]\n";
  const auto a = code.find(marker), b = code.rfind(marker);
  ASSERT_NE(a, b);
  const std::string snippet = code.substr(a + marker.size(), b - a - marker.size());
  EXPECT_NE(readme.find(snippet), std::string::npos) << "README.md's C++ example differs from doc/example.cpp";
  const std::string out = ::testing::TempDir() + "/renka_example.off";
  EXPECT_EQ(renka_doc::smooth_file(std::string(RENKA_SOURCE_DIR) + "/test/data/sphere162.off", out), 0);
  EXPECT_EQ(renka_doc::smooth_file(std::string(RENKA_SOURCE_DIR) + "/test/data/missing.off", out), 2);
}
