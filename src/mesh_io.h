// Reading with a clear diagnosis of bad input, and atomic writing, for the CLI.
#ifndef RENKA_SRC_MESH_IO_H
#define RENKA_SRC_MESH_IO_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh/IO/PLY.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cctype>
#include <cerrno>
#include <sstream>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>
#include <unistd.h>

namespace renka_cli {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

/// A fault of the input file; the message names it (the caller adds the file name).
struct Bad_input : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Reads feature edges for --features: one pair of vertex indices (0-based,
/// in the order of the mesh file) per line, '#' to the end of a line is a
/// comment. Bad_input names the line of a pair that is not an edge of `mesh`.
template <typename Mesh, typename EdgeMap>
void read_feature_edges(const std::string& path, const Mesh& mesh, EdgeMap& constrained) {
  std::ifstream in(path);
  if (!in) throw Bad_input("cannot read the features file " + path);
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    line = line.substr(0, line.find('#'));
    std::istringstream ls(line);
    long long a = 0, b = 0;
    std::string rest;
    if (!(ls >> a)) {
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank
      throw Bad_input(path + " line " + std::to_string(n) + ": not a pair of vertex indices");
    }
    if (!(ls >> b) || (ls >> rest))
      throw Bad_input(path + " line " + std::to_string(n) + ": not a pair of vertex indices");
    const long long nv = static_cast<long long>(mesh.number_of_vertices());
    if (a < 0 || b < 0 || a >= nv || b >= nv)
      throw Bad_input(path + " line " + std::to_string(n) + ": vertex index out of range (the mesh has " +
                      std::to_string(nv) + " vertices)");
    const auto h = mesh.halfedge(typename Mesh::Vertex_index(std::uint32_t(a)), typename Mesh::Vertex_index(std::uint32_t(b)));
    if (h == Mesh::null_halfedge())
      throw Bad_input(path + " line " + std::to_string(n) + ": " + std::to_string(a) + " " + std::to_string(b) +
                      " is not an edge of the mesh");
    constrained[mesh.edge(h)] = true;
  }
}

inline std::string lower_extension(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

/// The formats read and written (the same list both ways).
inline bool supported_extension(const std::string& e) {
  return e == "off" || e == "obj" || e == "ply" || e == "stl" || e == "ts";
}

/// Checks that a polygon soup is an oriented 2-manifold triangle mesh, with
/// a message naming the first fault found.
inline void check_soup(const std::vector<Point>& points, const std::vector<std::vector<std::size_t>>& polys) {
  if (polys.empty()) throw Bad_input("the mesh has no faces");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point& p = points[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      throw Bad_input("vertex " + std::to_string(i) + " has a non-finite coordinate");
    if (std::max({std::abs(p.x()), std::abs(p.y()), std::abs(p.z())}) > 1e100)
      throw Bad_input("vertex " + std::to_string(i) + " has a coordinate beyond 1e100 (squared areas would overflow; rescale)");
  }
  const std::size_t np = points.size();
  for (std::size_t f = 0; f < polys.size(); ++f) {
    const auto& p = polys[f];
    if (p.size() != 3)
      throw Bad_input("face " + std::to_string(f) + " has " + std::to_string(p.size()) +
                      " vertices (only triangle meshes are accepted)");
    for (std::size_t v : p)
      if (v >= np)
        throw Bad_input("face " + std::to_string(f) + " refers to vertex " + std::to_string(v) + " of " +
                        std::to_string(np));
    if (p[0] == p[1] || p[1] == p[2] || p[2] == p[0])
      throw Bad_input("face " + std::to_string(f) + " repeats a vertex");
  }
  // directed edges: each at most once; an undirected edge at most twice
  std::unordered_map<unsigned long long, std::size_t> directed;
  directed.reserve(polys.size() * 3);
  auto key = [](std::size_t a, std::size_t b) { return (static_cast<unsigned long long>(a) << 32) | b; };
  for (std::size_t f = 0; f < polys.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const std::size_t a = polys[f][k], b = polys[f][(k + 1) % 3];
      auto ins = directed.emplace(key(a, b), f);
      if (!ins.second) {
        throw Bad_input("faces " + std::to_string(ins.first->second) + " and " + std::to_string(f) +
                        " both run along edge " + std::to_string(a) + "-" + std::to_string(b) +
                        " in the same direction (inconsistent orientation, a duplicate face, or a "
                        "non-manifold edge)");
      }
    }
  // each vertex: its link (b -> c for every face (v, b, c)) must be one path or one cycle
  std::vector<std::size_t> begin(np + 1, 0);
  for (const auto& p : polys)
    for (std::size_t v : p) ++begin[v + 1];
  for (std::size_t i = 0; i < np; ++i) begin[i + 1] += begin[i];
  std::vector<std::pair<std::size_t, std::size_t>> link(begin[np]);
  std::vector<std::size_t> fill(begin.begin(), begin.end() - 1);
  for (const auto& p : polys)
    for (int k = 0; k < 3; ++k) link[fill[p[k]]++] = {p[(k + 1) % 3], p[(k + 2) % 3]};
  std::unordered_map<std::size_t, std::size_t> next;
  std::unordered_map<std::size_t, int> indeg;
  for (std::size_t v = 0; v < np; ++v) {
    const std::size_t n = begin[v + 1] - begin[v];
    if (n == 0) continue;  // isolated vertex: kept, never moved
    next.clear();
    indeg.clear();
    for (std::size_t j = begin[v]; j < begin[v + 1]; ++j) {
      next[link[j].first] = link[j].second;
      ++indeg[link[j].second];
    }
    // start at the link vertex without predecessor (open fan), else anywhere
    std::size_t start = link[begin[v]].first;
    for (std::size_t j = begin[v]; j < begin[v + 1]; ++j)
      if (!indeg.count(link[j].first)) { start = link[j].first; break; }
    std::size_t walked = 0, cur = start;
    while (walked <= n) {
      auto it = next.find(cur);
      if (it == next.end()) break;
      cur = it->second;
      ++walked;
      if (cur == start) break;
    }
    if (walked != n)
      throw Bad_input("vertex " + std::to_string(v) + " is non-manifold (its faces form " +
                      "more than one fan)");
  }
}

/// Reads an ASCII OFF file (OFF, COFF, NOFF, CNOFF: extra values on a line
/// are ignored) into a polygon soup, line by line. Our own reader rather than
/// CGAL 5.5.1's, whose scanner reads out of bounds on malformed COFF and casts
/// negative indices (both found by fuzzing), and which sizes its arrays from
/// counts in the file: here every count must fit in the file (an entry takes at
/// least two bytes), so no claim of billions is allocated for.
inline void read_off_soup(std::istream& in, std::size_t bytes, std::vector<Point>& points,
                          std::vector<std::vector<std::size_t>>& polys) {
  std::string line;
  std::size_t line_no = 0;
  std::vector<std::string> tok;
  auto next_line = [&]() {  // the next line with tokens, comments stripped
    while (std::getline(in, line)) {
      ++line_no;
      const auto hash = line.find('#');
      if (hash != std::string::npos) line.resize(hash);
      tok.clear();
      std::istringstream ls(line);
      std::string t;
      while (ls >> t) tok.push_back(t);
      if (!tok.empty()) return true;
    }
    return false;
  };
  auto where = [&]() { return " (line " + std::to_string(line_no) + ")"; };
  auto count = [&](const std::string& t, const char* what) {
    char* end = nullptr;
    errno = 0;
    const unsigned long long v = std::strtoull(t.c_str(), &end, 10);
    if (t.empty() || *end != '\0' || t[0] == '-' || errno != 0)
      throw Bad_input(std::string("the ") + what + " '" + t.substr(0, 20) + "' is not a count" + where());
    if (v > bytes / 2)
      throw Bad_input(std::string("the ") + what + " (" + t.substr(0, 20) + ") cannot fit in a file of " +
                      std::to_string(bytes) + " bytes");
    return std::size_t(v);
  };
  auto number = [&](const std::string& t) {
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end != '\0') throw Bad_input("'" + t.substr(0, 20) + "' is not a number" + where());
    return v;
  };
  if (!next_line()) throw Bad_input("the file holds no OFF header");
  const std::string head = tok[0];
  if (head != "OFF" && head != "COFF" && head != "NOFF" && head != "CNOFF")
  {
    std::string shown = head.substr(0, 16);
    for (char& c : shown)
      if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
    throw Bad_input("the header is '" + shown + "', not OFF (binary and other variants are not read)");
  }
  if (tok.size() > 1 && tok[1] == "BINARY") throw Bad_input("binary OFF is not read");
  std::vector<std::string> counts(tok.begin() + 1, tok.end());
  if (counts.size() < 2) {
    if (!next_line()) throw Bad_input("the OFF header has no counts");
    counts = tok;
  }
  if (counts.size() < 2) throw Bad_input("the OFF header needs vertex and face counts" + where());
  const std::size_t nv = count(counts[0], "vertex count"), nf = count(counts[1], "face count");
  points.clear();
  polys.clear();
  points.reserve(nv);
  polys.reserve(nf);
  for (std::size_t i = 0; i < nv; ++i) {
    if (!next_line()) throw Bad_input("the file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices");
    if (tok.size() < 3) throw Bad_input("vertex " + std::to_string(i) + " has fewer than 3 coordinates" + where());
    points.emplace_back(number(tok[0]), number(tok[1]), number(tok[2]));
  }
  for (std::size_t f = 0; f < nf; ++f) {
    if (!next_line()) throw Bad_input("the file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
    const std::size_t k = count(tok[0], "vertex count of a face");
    if (tok.size() < k + 1) throw Bad_input("face " + std::to_string(f) + " lists fewer than " + tok[0] + " vertices" + where());
    std::vector<std::size_t> poly(k);
    for (std::size_t j = 0; j < k; ++j) {
      poly[j] = count(tok[j + 1], "vertex index");
      if (poly[j] >= nv)
        throw Bad_input("face " + std::to_string(f) + " refers to vertex " + tok[j + 1] + " of " + std::to_string(nv));
    }
    polys.push_back(std::move(poly));
  }
}

/// Reads `path` into `mesh`; throws Bad_input naming the fault.
inline void read_mesh(const std::string& path, Mesh& mesh) {
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw Bad_input("cannot open the file for reading");
    if (probe.peek() == std::ifstream::traits_type::eof()) throw Bad_input("the file is empty");
  }
  const std::string ext = lower_extension(path);
  if (!supported_extension(ext))
    throw Bad_input("unknown mesh format '." + ext + "' (reads .off .obj .ply .stl .ts)");
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polys;
  bool ok = false;
  if (ext == "off") {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    const std::size_t bytes = std::size_t(in.tellg());
    in.seekg(0);
    read_off_soup(in, bytes, points, polys);
    ok = true;
  }
  try {
    if (!ok) ok = CGAL::IO::read_polygon_soup(path, points, polys);
  } catch (const std::exception& e) {
    throw Bad_input(std::string("the file cannot be parsed (") + e.what() + ")");
  }
  if (!ok) throw Bad_input("the file cannot be parsed as ." + ext);
  check_soup(points, polys);
  mesh.clear();
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polys, mesh);
  // CGAL's validity test also rejects isolated vertices, which are kept (and never moved)
  bool isolated = false;
  for (auto v : mesh.vertices()) isolated = isolated || mesh.is_isolated(v);
  if (!isolated && !CGAL::is_valid_polygon_mesh(mesh))
    throw Bad_input("the faces do not form a valid halfedge mesh");
}

/// The temporary file being written, for the signal handler to remove (a
/// fixed buffer: the handler may only make async-signal-safe calls).
inline char* pending_temporary() {
  static char path[4096] = {0};
  return path;
}

/// Writes `mesh` to `path` through a temporary file in the same folder,
/// renamed over `path` only when the write succeeded. With `with_properties`
/// (PLY only) the mesh's simple vertex properties are written too.
inline void write_mesh_atomically(const std::string& path, const Mesh& mesh, bool with_properties = false) {
  const std::string ext = lower_extension(path);
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::string tmp = dir + "." + base + ".tmp" + std::to_string(::getpid()) + "." + ext;
  bool ok = false;
  std::snprintf(pending_temporary(), 4096, "%s", tmp.c_str());
  try {
    if (with_properties) {
      std::ofstream os(tmp);
      os.precision(17);
      ok = os && CGAL::IO::write_PLY(os, mesh);
      os.close();
      ok = ok && !os.fail();
    } else {
      ok = CGAL::IO::write_polygon_mesh(tmp, mesh, CGAL::parameters::stream_precision(17));
    }
  } catch (const std::exception&) {
    ok = false;
  }
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    pending_temporary()[0] = 0;
    throw std::runtime_error("cannot write " + path);
  }
  pending_temporary()[0] = 0;
}

}  // namespace renka_cli

#endif
