// Synthetic test meshes: the seed's random sphere and random square, a
// jittered torus and a box with sharp edges. Deterministic for a given seed.
#ifndef RENKA_TEST_GENERATORS_H
#define RENKA_TEST_GENERATORS_H

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <tuple>
#include <vector>

namespace Renka_test {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Vertex = Mesh::Vertex_index;

// Uniform doubles from a fixed engine (libstdc++'s distributions are not
// specified bit for bit across library versions; this is).
struct Rng {
  std::mt19937_64 engine;
  explicit Rng(std::uint64_t seed) : engine(seed) {}
  double uniform() { return double(engine() >> 11) * (1.0 / 9007199254740992.0); }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  double normal() {  // Box-Muller
    const double u = 1.0 - uniform(), v = uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * v);
  }
};

/// Random points on the unit sphere, triangulated by their convex hull (seed Table 2).
inline Mesh random_sphere(std::size_t n, std::uint64_t seed, double radius = 1.0) {
  Rng rng(seed);
  std::vector<Point> pts;
  pts.reserve(n);
  while (pts.size() < n) {
    const double x = rng.normal(), y = rng.normal(), z = rng.normal();
    const double l = std::sqrt(x * x + y * y + z * z);
    if (l < 1e-9) continue;
    pts.emplace_back(radius * x / l, radius * y / l, radius * z / l);
  }
  Mesh hull;
  CGAL::convex_hull_3(pts.begin(), pts.end(), hull);
  // the hull's vertex and face order follow heap addresses (the hull goes through
  // hash maps keyed by handles): rebuild it in the order of the points, faces sorted
  std::map<std::tuple<double, double, double>, std::size_t> index;
  for (std::size_t i = 0; i < pts.size(); ++i) index.emplace(std::make_tuple(pts[i].x(), pts[i].y(), pts[i].z()), i);
  std::vector<std::array<std::size_t, 3>> tris;
  for (auto f : hull.faces()) {
    std::array<std::size_t, 3> t;
    int k = 0;
    for (Vertex v : vertices_around_face(hull.halfedge(f), hull)) {
      const Point& p = hull.point(v);
      t[k++] = index.at(std::make_tuple(p.x(), p.y(), p.z()));
    }
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    tris.push_back(t);
  }
  std::sort(tris.begin(), tris.end());
  std::vector<std::uint8_t> used(pts.size(), 0);
  for (const auto& t : tris)
    for (std::size_t i : t) used[i] = 1;
  Mesh m;  // the hull's vertices in point order
  std::vector<Vertex> vertex(pts.size(), Mesh::null_vertex());
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (used[i]) vertex[i] = m.add_vertex(pts[i]);
  for (const auto& t : tris) m.add_face(vertex[t[0]], vertex[t[1]], vertex[t[2]]);
  return m;
}

/// Random points in the unit square with `border` evenly spaced border points
/// (seed Table 1: 580 vertices, 80 on the border), Delaunay-triangulated.
inline Mesh random_square(std::size_t n, std::size_t border, std::uint64_t seed) {
  using K2 = K;
  using DT = CGAL::Delaunay_triangulation_2<K2>;
  Rng rng(seed);
  std::vector<K2::Point_2> pts;
  const std::size_t per_side = border / 4;
  for (std::size_t i = 0; i < per_side; ++i) {
    const double t = double(i) / double(per_side);
    pts.emplace_back(t, 0.0);
    pts.emplace_back(1.0, t);
    pts.emplace_back(1.0 - t, 1.0);
    pts.emplace_back(0.0, 1.0 - t);
  }
  while (pts.size() < n) pts.emplace_back(rng.uniform(0.001, 0.999), rng.uniform(0.001, 0.999));
  DT dt(pts.begin(), pts.end());
  Mesh m;
  std::map<DT::Vertex_handle, Vertex> vmap;
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v)
    vmap[v] = m.add_vertex(Point(v->point().x(), v->point().y(), 0.0));
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f)
    m.add_face(vmap[f->vertex(0)], vmap[f->vertex(1)], vmap[f->vertex(2)]);
  return m;
}

/// Torus (radii 1 and 0.4) from a jittered nu x nv parameter grid, quads cut
/// along random diagonals.
inline Mesh jittered_torus(int nu, int nv, double jitter, std::uint64_t seed) {
  Rng rng(seed);
  Mesh m;
  std::vector<Vertex> id(std::size_t(nu) * nv);
  const double R = 1.0, r = 0.4, two_pi = 6.283185307179586;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = two_pi * (i + jitter * rng.uniform(-0.5, 0.5)) / nu;
      const double v = two_pi * (j + jitter * rng.uniform(-0.5, 0.5)) / nv;
      id[std::size_t(i) * nv + j] =
          m.add_vertex(Point((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)));
    }
  auto at = [&](int i, int j) { return id[std::size_t((i + nu) % nu) * nv + (j + nv) % nv]; };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const Vertex a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (rng.uniform() < 0.5) {
        m.add_face(a, b, c);
        m.add_face(a, c, d);
      } else {
        m.add_face(a, b, d);
        m.add_face(b, c, d);
      }
    }
  return m;
}

/// Surface of the cube [0, 1]^3 with an n x n grid on each face; points inside
/// a face are jittered within their face (so the surface stays a cube).
inline Mesh jittered_box(int n, double jitter, std::uint64_t seed) {
  Rng rng(seed);
  Mesh m;
  std::map<std::tuple<int, int, int>, Vertex> ids;
  auto vertex = [&](int i, int j, int k) {
    const auto key = std::make_tuple(i, j, k);
    auto it = ids.find(key);
    if (it != ids.end()) return it->second;
    double c[3] = {double(i), double(j), double(k)};
    const int on_face = (i == 0 || i == n) + (j == 0 || j == n) + (k == 0 || k == n);
    if (on_face == 1)  // strictly inside a face: move within it
      for (int a = 0; a < 3; ++a) {
        const int g = a == 0 ? i : a == 1 ? j : k;
        if (g != 0 && g != n) c[a] += jitter * rng.uniform(-0.5, 0.5);
      }
    const Vertex v = m.add_vertex(Point(c[0] / n, c[1] / n, c[2] / n));
    ids.emplace(key, v);
    return v;
  };
  // each face: fixed axis `ax` at level 0 or n, outward orientation
  for (int ax = 0; ax < 3; ++ax)
    for (int side = 0; side < 2; ++side) {
      const int u = (ax + 1) % 3, w = (ax + 2) % 3;
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
          auto P = [&](int da, int db) {
            int g[3];
            g[ax] = side ? n : 0;
            g[u] = a + da;
            g[w] = b + db;
            return vertex(g[0], g[1], g[2]);
          };
          const Vertex p00 = P(0, 0), p10 = P(1, 0), p11 = P(1, 1), p01 = P(0, 1);
          const bool diag = rng.uniform() < 0.5;
          if (side) {
            if (diag) { m.add_face(p00, p10, p11); m.add_face(p00, p11, p01); }
            else { m.add_face(p00, p10, p01); m.add_face(p10, p11, p01); }
          } else {
            if (diag) { m.add_face(p00, p11, p10); m.add_face(p00, p01, p11); }
            else { m.add_face(p00, p01, p10); m.add_face(p10, p01, p11); }
          }
        }
    }
  return m;
}

/// Random points on the ellipsoid with semi-axes (a, b, c): random sphere
/// points scaled, triangulated by their convex hull.
inline Mesh random_ellipsoid(std::size_t n, double a, double b, double c, std::uint64_t seed) {
  Mesh m = random_sphere(n, seed);
  for (Vertex v : m.vertices()) {
    const Point& p = m.point(v);
    m.point(v) = Point(a * p.x(), b * p.y(), c * p.z());
  }
  return m;
}

/// Open tube of radius r and length h along z: a jittered nu x nv grid.
inline Mesh cylinder(int nu, int nv, double r, double h, double jitter, std::uint64_t seed) {
  Rng rng(seed);
  Mesh m;
  std::vector<Vertex> id(std::size_t(nu) * (nv + 1));
  const double two_pi = 6.283185307179586;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j <= nv; ++j) {
      const double t = two_pi * (i + jitter * rng.uniform(-0.5, 0.5)) / nu;
      const double z = h * (j + (j > 0 && j < nv ? jitter * rng.uniform(-0.5, 0.5) : 0.0)) / nv;
      id[std::size_t(i) * (nv + 1) + j] = m.add_vertex(Point(r * std::cos(t), r * std::sin(t), z));
    }
  auto at = [&](int i, int j) { return id[std::size_t((i + nu) % nu) * (nv + 1) + j]; };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

}  // namespace Renka_test

#endif
