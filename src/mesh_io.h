// Reading with a clear diagnosis of bad input, and atomic writing, for the CLI.
#ifndef RENKA_SRC_MESH_IO_H
#define RENKA_SRC_MESH_IO_H

#include "mesh_readers.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh/IO/PLY.h>
#include <CGAL/boost/graph/IO/OBJ.h>
#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/boost/graph/IO/STL.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <type_traits>
#include <cmath>
#include <cstdio>
#include <cctype>
#include <cerrno>
#include <sstream>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>
#include <climits>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <streambuf>
#include <sys/stat.h>
#include <unistd.h>

namespace renka_cli {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

using renka_io::Bad_input;

/// An output (the mesh or the report) that cannot be written; the message
/// gives the system's reason.
struct Write_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Reads feature edges for --features: one pair of vertex indices (0-based,
/// in the order of the mesh file) per line, '#' to the end of a line is a
/// comment. Bad_input names the line of a pair that is not an edge of `mesh`.
template <typename Mesh, typename EdgeMap>
void read_feature_edges(const std::string& path, const Mesh& mesh, EdgeMap& constrained) {
  // a directory or a device is no list of edges (/dev/zero: one endless line)
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISFIFO(st.st_mode))
    throw Bad_input("the features file " + path + " is " + (S_ISDIR(st.st_mode) ? "a directory" : "a device or socket") +
                    ", not a list of edges");
  std::ifstream in(path);
  if (!in) throw Bad_input("cannot read the features file " + path + ": " + std::strerror(errno));
  // bounded, since a pipe can be endless: a line of a pair and its comment
  // within max_line bytes, and at most a few lines per edge of the mesh
  constexpr std::size_t max_line = std::size_t(1) << 16;
  const std::size_t max_lines = 4 * std::size_t(mesh.number_of_edges()) + (std::size_t(1) << 20);
  std::streambuf& buf = *in.rdbuf();
  std::string line;
  auto next_line = [&](std::size_t n) {
    line.clear();
    for (int c = buf.sbumpc(); c != std::char_traits<char>::eof(); c = buf.sbumpc()) {
      if (c == '\n') return true;
      if (line.size() == max_line)
        throw Bad_input(path + " line " + std::to_string(n) + ": longer than " + std::to_string(max_line) +
                        " bytes, not a pair of vertex indices");
      line.push_back(char(c));
    }
    return !line.empty();
  };
  for (std::size_t n = 1; next_line(n); ++n) {
    if (n > max_lines)
      throw Bad_input("the features file " + path + " has more than " + std::to_string(max_lines) +
                      " lines, more than the mesh has edges");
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

using renka_io::supported_extension;

using renka_io::check_soup;

/// Builds `mesh` from a triangle soup that check_soup accepted (oriented,
/// manifold) and the twins it returned, in time linear in its size: CGAL's
/// add_face searches the halfedges around a vertex, which costs O(valence)
/// per face (a cone's apex of 40 000 triangles: seconds), and adding the
/// elements one by one grows every property array once per element. The
/// elements are numbered as CGAL::Euler::add_face numbers them, face by face:
/// the vertices in the soup's order, an edge when its first corner comes, its
/// first halfedge along that corner; a face's halfedge is its last, a
/// vertex's the last halfedge into it (for a border vertex, its incoming
/// border halfedge).
inline void build_mesh(const renka_io::Soup& soup, std::vector<std::uint32_t> twin, Mesh& mesh) {
  using V = Mesh::Vertex_index;
  using H = Mesh::Halfedge_index;
  using F = Mesh::Face_index;
  using size_type = Mesh::size_type;
  const auto& tris = soup.triangles;
  const std::size_t nv = soup.points.size(), nc = 3 * tris.size();
  auto new_edge = [&](std::size_t c) { return twin[c] == renka_io::no_twin || twin[c] > c; };
  size_type ne = 0;
  for (std::size_t c = 0; c < nc; ++c) ne += new_edge(c);
  if (ne >= renka_io::no_twin / 2) throw Bad_input("the mesh has 2^31 edges or more");
  mesh.clear();
  mesh.resize(size_type(nv), ne, size_type(tris.size()));
  for (std::size_t i = 0; i < nv; ++i) {
    const auto& p = soup.points[i];
    mesh.point(V(size_type(i))) = Point(p[0], p[1], p[2]);
  }
  // corner c's halfedge runs along it: a new edge's first (2 e), or its twin's
  // opposite; `half` takes the place of `twin`, read at c before it is overwritten
  std::vector<std::uint32_t>& half = twin;
  std::vector<H> border;  // the border halfedges, in increasing order
  size_type e = 0;
  constexpr std::size_t ahead = 48;  // corners: the twin's halfedge asked of memory this early (a file in random order)
  for (std::size_t f = 0; f < tris.size(); ++f) {
#if defined(__GNUC__)
    for (std::size_t c = 3 * f + ahead; c < 3 * f + ahead + 3 && c < nc; ++c)
      if (twin[c] < c) __builtin_prefetch(&half[twin[c]]);
#endif
    for (std::size_t k = 0, c = 3 * f; k < 3; ++k, ++c) {
      const std::uint32_t t = twin[c];
      const H h(new_edge(c) ? 2 * e++ : half[t] ^ 1);
      half[c] = std::uint32_t(h);
      if (t == renka_io::no_twin) {  // the border halfedge beside it
        mesh.set_target(mesh.opposite(h), V(size_type(tris[f][k])));
        mesh.set_face(mesh.opposite(h), Mesh::null_face());
        border.push_back(mesh.opposite(h));
      }
      mesh.set_target(h, V(size_type(tris[f][(k + 1) % 3])));
      mesh.set_face(h, F(size_type(f)));
    }
    for (std::size_t k = 0; k < 3; ++k) {
      const H h(half[3 * f + k]);
      mesh.set_next(h, H(half[3 * f + (k + 1) % 3]));
      mesh.set_halfedge(mesh.target(h), h);
    }
    mesh.set_halfedge(F(size_type(f)), H(half[3 * f + 2]));
  }
  // each border vertex has one incoming and one outgoing border halfedge
  std::vector<H> out_border(nv, Mesh::null_halfedge());
  for (H h : border) out_border[std::size_t(mesh.source(h))] = h;
  for (H h : border) {
    mesh.set_next(h, out_border[std::size_t(mesh.target(h))]);
    mesh.set_halfedge(mesh.target(h), h);
  }
}

/// Builds `mesh` from `soup` (emptied) once check_soup accepts it; throws
/// Bad_input naming the fault. What check_soup accepts build_mesh makes a
/// valid halfedge mesh, with no second check at run time (CGAL's validity
/// test took a sixth of reading a 1M-vertex file): the tests run CGAL's test
/// on what it builds from every file of test/data/accepted and from four
/// meshes of libcgal-demo, and the fuzzer (fuzz_smooth) on every soup it
/// finds accepted.
inline void mesh_from_soup(renka_io::Soup& soup, Mesh& mesh) {
  build_mesh(soup, renka_io::check_soup(soup), mesh);
  soup = {};
}

/// Reads `path` into `mesh` with the tool's own readers (src/mesh_readers.h);
/// throws Bad_input naming the fault.
/// With `ts_coordinate_system`, a TS file's coordinate system block goes
/// there (Soup::ts_coordinate_system), for write_mesh.
inline void read_mesh(const std::string& path, Mesh& mesh, std::string* ts_coordinate_system = nullptr) {
  const std::string ext = lower_extension(path);
  if (ext.empty())
    throw Bad_input("'" + path + "' has no extension to tell its format (reads .off .obj .ply .stl .ts" +
                    (path == "-" ? ", from files only: not from standard input)" : ")"));
  if (!supported_extension(ext))
    throw Bad_input("unknown mesh format '." + ext + "' (reads .off .obj .ply .stl .ts)");
  renka_io::Soup soup;
  {
    const std::string bytes = renka_io::read_bytes(path);
    soup = renka_io::parse(ext, bytes);
  }
  if (ts_coordinate_system) *ts_coordinate_system = std::move(soup.ts_coordinate_system);
  mesh_from_soup(soup, mesh);  // which empties the soup
}

/// The temporaries being written, for the signal handler to remove (fixed
/// buffers: a handler may only make async-signal-safe calls).
inline char (&pending_temporaries())[2][PATH_MAX + 1] {
  static char paths[2][PATH_MAX + 1] = {{0}};
  return paths;
}

/// Removes the pending temporaries; async-signal-safe.
inline void remove_pending_temporaries() {
  for (auto& p : pending_temporaries())
    if (p[0]) ::unlink(p);
}

// while the outputs are renamed into place: an asynchronous signal waits
// (on_signal keeps it) until all are, so that none is left without the other
// (lock-free atomics: safe in a handler, and seen by a handler on another thread)
inline std::atomic<int> committing{0}, signal_held{0};

/// A helper process the tool waits for (renka-render's rsvg-convert), or 0:
/// a signal that ends the tool ends it too, so that it does not run on,
/// writing into an output already removed.
inline std::atomic<pid_t> running_child{0};

/// A signal that ends the process first removes the pending temporaries, so
/// that a run killed leaves no partial output (the input is never written).
extern "C" inline void on_signal(int sig) {
  const bool asynchronous = sig != SIGSEGV && sig != SIGBUS && sig != SIGFPE && sig != SIGILL && sig != SIGABRT &&
                            sig != SIGTRAP && sig != SIGSYS;
  if (committing && asynchronous) {
    signal_held = sig;
    return;
  }
  if (const pid_t child = running_child.load()) ::kill(child, SIGTERM);
  remove_pending_temporaries();
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

/// The signals whose default ends the process, which on_signal handles
/// (install_cleanup); SIGPIPE too (stderr may be a closed pipe).
inline constexpr int cleanup_signals[] = {SIGINT,  SIGTERM, SIGHUP,  SIGQUIT,   SIGPIPE, SIGALRM, SIGUSR1,
                                          SIGUSR2, SIGXCPU, SIGXFSZ, SIGVTALRM, SIGPROF, SIGSEGV, SIGBUS,
                                          SIGFPE,  SIGILL,  SIGABRT, SIGTRAP,   SIGSYS};

/// on_signal for each of cleanup_signals.
inline void install_cleanup() {
  for (int sig : cleanup_signals) std::signal(sig, on_signal);
}

/// While it lives, on_signal keeps an asynchronous signal rather than acting
/// on it; it acts on the last one kept when it ends.
struct Signals_held {
  Signals_held() { committing = 1; }
  ~Signals_held() {
    committing = 0;
    if (signal_held) on_signal(signal_held);
  }
  Signals_held(const Signals_held&) = delete;
  Signals_held& operator=(const Signals_held&) = delete;
};

/// The file a path names once its symbolic links are followed, or, for a file
/// that does not exist yet, the canonical folder and its name. Two paths
/// with the same target name the same file.
inline std::string target_of(const std::string& path) {
  char buf[PATH_MAX + 1];
  if (::realpath(path.c_str(), buf)) return buf;
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) {
    // a link to what has no path: /dev/stdout on a pipe
    if (::stat(path.c_str(), &st) == 0)
      throw Write_error(path + " leads to a pipe or socket, not a file (a report to standard output: --report -)");
    throw Write_error(path + " is a symbolic link to a missing file or folder");
  }
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  if (base.empty() || base == "." || base == "..") throw Write_error(path + " names a folder, not a file");
  if (!::realpath(dir.c_str(), buf)) throw Write_error("cannot write " + path + ": " + std::strerror(errno));
  const std::string d = buf;
  return (d == "/" ? d : d + "/") + base;
}

/// Whether the paths `a` and `b` (as target_of makes them) name one file:
/// the same target, or two names of one file (a hard link), which a rename
/// over one of them would part, the file named replaced.
inline bool same_file(const std::string& a, const std::string& b) {
  if (a == b) return true;
  struct stat sa {}, sb {};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

/// The name of a temporary before its extension (mkstemps fills the X's).
inline const std::string& temporary_prefix() {
  static const std::string prefix = ".renka-XXXXXX";
  return prefix;
}

/// Refuses a file the run could not put in place at the end: one that exists
/// and is write-protected (as the shell's `>` and cp refuse it, though a
/// rename could replace it) or is no regular file (a folder, a device, a
/// pipe), or a name longer than its folder takes, or an extension too long
/// for the temporary (the rename, or the temporary, would fail after the
/// run, or after the other file was in place). `target` is target_of(path).
inline void check_writable(const std::string& path, const std::string& target) {
  const std::size_t slash = target.find_last_of('/');
  const std::string dir = target.substr(0, slash + 1), base = target.substr(slash + 1);
  const long most = ::pathconf(dir.c_str(), _PC_NAME_MAX);
  if (most > 0 && base.size() > std::size_t(most))
    throw Write_error("cannot write " + path + ": its name is longer than " + std::to_string(most) + " bytes");
  // the temporary written first (Atomic_file) keeps the extension
  const std::string ext = lower_extension(target);
  if (most > 0 && temporary_prefix().size() + 1 + ext.size() > std::size_t(most))
    throw Write_error("cannot write " + path + ": its extension is too long for the temporary file written first");
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0) {
    // renamed into place, the file would replace a folder's entry, a device or a pipe
    if (!S_ISREG(st.st_mode))
      throw Write_error("cannot write " + path + ": it exists and is " +
                        (S_ISDIR(st.st_mode) ? "a folder" : "not a regular file (a device, a pipe or a socket)"));
    if (::access(target.c_str(), W_OK) != 0)
      throw Write_error("cannot write " + path + ": " + std::strerror(errno) + " (it exists and is write-protected)");
  }
}

/// A stream buffer writing to a file descriptor, keeping the first error.
class Fd_buffer : public std::streambuf {
 public:
  explicit Fd_buffer(int fd) : fd_(fd) { setp(buf_, buf_ + sizeof buf_); }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    for (char* p = pbase(); p < pptr();) {
      const ssize_t n = ::write(fd_, p, std::size_t(pptr() - p));
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        if (!error_) error_ = errno;
        return false;
      }
      p += n;
    }
    setp(buf_, buf_ + sizeof buf_);
    return true;
  }
  int fd_;
  int error_ = 0;
  char buf_[1 << 16];
};

/// A file written beside its target through an exclusively created temporary
/// (mkstemp: a fresh name, never a planted file or link), renamed over the
/// target by commit() and removed otherwise. The target's symbolic links are
/// followed: the file they point to is replaced, the links stay.
class Atomic_file {
 public:
  /// `slot` (0 or 1) is the signal handler's entry for this temporary.
  Atomic_file(const std::string& path, int slot) : path_(path), target_(target_of(path)), slot_(slot) {
    struct stat st {};
    if (::stat(target_.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
      throw Write_error("cannot write " + path + ": it exists and is not a regular file");
    check_writable(path, target_);
    mode_ = ::stat(target_.c_str(), &st) == 0 ? (st.st_mode & 07777) : default_mode();
    const std::string dir = target_.substr(0, target_.find_last_of('/') + 1);
    const std::string ext = lower_extension(target_);
    std::string name = dir + temporary_prefix() + (ext.empty() ? "" : "." + ext);
    if (name.size() > PATH_MAX) throw Write_error("cannot write " + path + ": the folder's path is too long");
    std::vector<char> buf(name.begin(), name.end());
    buf.push_back(0);
    fd_ = ::mkstemps(buf.data(), ext.empty() ? 0 : int(ext.size() + 1));
    if (fd_ < 0) throw Write_error("cannot write " + path + ": " + std::strerror(errno));
    temp_ = buf.data();
    std::snprintf(pending_temporaries()[slot_], PATH_MAX + 1, "%s", temp_.c_str());
    buffer_ = std::make_unique<Fd_buffer>(fd_);
    stream_ = std::make_unique<std::ostream>(buffer_.get());
  }
  Atomic_file(const Atomic_file&) = delete;
  Atomic_file& operator=(const Atomic_file&) = delete;
  ~Atomic_file() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_ && !temp_.empty()) ::unlink(temp_.c_str());
    pending_temporaries()[slot_][0] = 0;
  }
  std::ostream& stream() { return *stream_; }
  /// The temporary's descriptor, for a child process to write into (its
  /// standard output) rather than stream().
  int descriptor() const { return fd_; }
  /// The temporary's name.
  const std::string& temporary() const { return temp_; }
  /// Flushes and closes the temporary; throws Write_error with the reason.
  void finish(bool written) {
    stream_->flush();
    int err = buffer_->error();
    if (!err && !written) err = EIO;
    if (::fchmod(fd_, mode_) != 0 && !err) err = errno;
    if (::close(fd_) != 0 && !err) err = errno;
    fd_ = -1;
    if (err) throw Write_error("cannot write " + path_ + ": " + std::strerror(err));
  }
  /// Renames the finished temporary over the target.
  void commit() {
    if (std::rename(temp_.c_str(), target_.c_str()) != 0)
      throw Write_error("cannot write " + path_ + ": " + std::strerror(errno));
    committed_ = true;
  }

 private:
  static mode_t default_mode() {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return 0666 & ~mask;
  }
  std::string path_, target_, temp_;
  int slot_, fd_ = -1;
  mode_t mode_ = 0644;
  bool committed_ = false;
  std::unique_ptr<Fd_buffer> buffer_;
  std::unique_ptr<std::ostream> stream_;
};

/// Writes `mesh` (no removed elements) as ASCII OFF, the same bytes as
/// CGAL::IO::write_OFF with 17 digits writes (its layout, and std::to_chars
/// with 17 significant digits prints what a stream of precision 17 prints),
/// in blocks through a buffer: CGAL's writer looks up every corner's vertex
/// number in a flat_map and formats through the stream (on the 1M-vertex
/// Hilbert sphere about 0.8 s of `perf` samples, against 0.25 s for this).
inline bool write_off(std::ostream& os, const Mesh& mesh) {
  std::string buf;
  constexpr std::size_t block = std::size_t(1) << 20;
  buf.reserve(block + 256);
  auto flush = [&](bool always) {
    if (always || buf.size() >= block) {
      os.write(buf.data(), std::streamsize(buf.size()));
      buf.clear();
    }
    return bool(os);
  };
  auto put_number = [&](auto x) {
    char tmp[32];
    std::to_chars_result r;
    if constexpr (std::is_floating_point_v<decltype(x)>) r = std::to_chars(tmp, tmp + sizeof tmp, x, std::chars_format::general, 17);
    else r = std::to_chars(tmp, tmp + sizeof tmp, x);
    buf.append(tmp, r.ptr);
  };
  buf += "OFF\n";
  put_number(std::size_t(mesh.number_of_vertices()));
  buf += ' ';
  put_number(std::size_t(mesh.number_of_faces()));
  buf += " 0\n";
  for (auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    for (int k = 0; k < 3; ++k) {
      buf += k == 0 ? '\n' : ' ';
      put_number(double(p[k]));
    }
    if (!flush(false)) return false;
  }
  buf += '\n';
  for (auto f : mesh.faces()) {
    put_number(std::size_t(CGAL::halfedges_around_face(mesh.halfedge(f), mesh).size()));
    buf += ' ';
    for (auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      buf += ' ';
      put_number(std::size_t(mesh.target(h)));
    }
    buf += '\n';
    if (!flush(false)) return false;
  }
  buf += '\n';
  return flush(true) && bool(os.flush());
}

/// Binary STL keeps each corner in single precision, and a reader merges
/// equal corners: throws Write_error unless every vertex of a face stays
/// finite there and apart from the vertices it is apart from in double
/// precision (a mesh at 1e300, or of size 0.1 at 1e7, would come back as
/// another mesh or none). Vertices that share a point, as along a seam, share
/// it in the file too, and come back as one vertex: allowed where the mesh
/// read back is one the reader accepts (a seam closes), refused where it is
/// none (a triangle on top of its double: a non-manifold edge).
inline void check_single_precision(const Mesh& mesh) {
  std::vector<std::pair<std::array<float, 3>, std::uint32_t>> corners;
  corners.reserve(mesh.number_of_vertices());
  for (const auto v : mesh.vertices()) {
    if (mesh.is_isolated(v)) continue;
    const Point& p = mesh.point(v);
    const std::array<float, 3> f{float(p.x()), float(p.y()), float(p.z())};
    if (!std::isfinite(f[0]) || !std::isfinite(f[1]) || !std::isfinite(f[2]))
      throw Write_error("binary STL keeps single-precision coordinates, and vertex " + std::to_string(std::uint32_t(v)) +
                        " lies beyond 3.4e38; write .off, .ply or .obj");
    corners.push_back({f, std::uint32_t(v)});
  }
  std::sort(corners.begin(), corners.end());
  for (std::size_t k = 1; k < corners.size(); ++k)
    if (corners[k].first == corners[k - 1].first &&
        mesh.point(Mesh::Vertex_index(corners[k].second)) != mesh.point(Mesh::Vertex_index(corners[k - 1].second)))
      throw Write_error("binary STL keeps single-precision coordinates, and vertices " +
                        std::to_string(std::min(corners[k - 1].second, corners[k].second)) + " and " +
                        std::to_string(std::max(corners[k - 1].second, corners[k].second)) +
                        " become one point there; write .off, .ply or .obj");
  // the mesh a reader makes of the file: one vertex a point
  renka_io::Soup back;
  std::vector<std::size_t> joined(mesh.num_vertices(), 0);  // by index, removed ones too
  for (std::size_t k = 0; k < corners.size(); ++k) {
    if (k == 0 || corners[k].first != corners[k - 1].first)
      back.points.push_back({double(corners[k].first[0]), double(corners[k].first[1]), double(corners[k].first[2])});
    joined[corners[k].second] = back.points.size() - 1;
  }
  if (back.points.size() == corners.size()) return;  // no two vertices share a point
  back.triangles.reserve(mesh.number_of_faces());
  for (const auto f : mesh.faces()) {
    std::array<std::size_t, 3> t{};
    int j = 0;
    for (const auto v : vertices_around_face(mesh.halfedge(f), mesh)) t[std::size_t(j++)] = joined[std::uint32_t(v)];
    back.triangles.push_back(t);
  }
  try {
    renka_io::check_soup(back);
  } catch (const renka_io::Bad_input& e) {
    throw Write_error("STL keeps no vertex ids, and the vertices that share a point become one there: the file would "
                      "read back as no valid mesh (" + std::string(e.what()) + "); write .off, .ply or .obj");
  }
}

/// GOCAD TSurf: the vertices numbered from 1 in the mesh's order, and the
/// coordinate system block read from a TS input when there was one (else
/// none: GOCAD's default, z upwards, which CGAL's writer states whatever the
/// input said, and so turned a depth into an elevation).
inline bool write_ts(std::ostream& os, const Mesh& mesh, const std::string& coordinate_system) {
  os << "GOCAD TSurf 1\nHEADER {\nname: renka-smooth\n}\n";
  if (!coordinate_system.empty()) os << coordinate_system << "\n";
  os << "TFACE\n";
  std::vector<std::size_t> number(mesh.num_vertices(), 0);  // by index, removed ones included
  std::size_t next = 0;
  for (auto v : mesh.vertices()) {
    number[std::size_t(v)] = ++next;
    const auto& p = mesh.point(v);
    os << "VRTX " << next << ' ' << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  }
  for (auto f : mesh.faces()) {
    os << "TRGL";
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) os << ' ' << number[std::size_t(v)];
    os << '\n';
  }
  os << "END\n";
  return bool(os);
}

/// Writes `mesh` to `file` in the format of its extension (ASCII with 17
/// digits; PLY and STL binary, as CGAL writes them by default). With
/// `with_properties` (PLY only) the mesh's simple vertex properties are
/// written too, in ASCII. `ts_coordinate_system`: see write_ts. Throws
/// Write_error.
inline void write_mesh(Atomic_file& file, const std::string& ext, const Mesh& mesh, bool with_properties = false,
                       const std::string& ts_coordinate_system = std::string()) {
  std::ostream& os = file.stream();
  os.precision(17);
  const auto np = CGAL::parameters::stream_precision(17);
  bool ok = false;
  try {
    if (ext == "ply" && with_properties) {
      CGAL::IO::set_mode(os, CGAL::IO::ASCII);
      ok = CGAL::IO::write_PLY(os, mesh);
    } else if (ext == "ply") {
      CGAL::IO::set_mode(os, CGAL::IO::BINARY);
      ok = CGAL::IO::write_PLY(os, mesh, np);
    } else if (ext == "stl") {
      check_single_precision(mesh);
      CGAL::IO::set_mode(os, CGAL::IO::BINARY);
      ok = CGAL::IO::write_STL(os, mesh, np);
    } else if (ext == "off") {
      ok = mesh.has_garbage() ? CGAL::IO::write_OFF(os, mesh, np) : write_off(os, mesh);
    } else if (ext == "obj") {
      ok = CGAL::IO::write_OBJ(os, mesh, np);
    } else if (ext == "ts") {
      ok = write_ts(os, mesh, ts_coordinate_system);
    }
  } catch (const Write_error&) {
    throw;
  } catch (const std::exception&) {
    ok = false;
  }
  file.finish(ok && os.good());
}

/// A command line that cannot be run (exit 1).
struct Usage_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The finite number that the whole of `s` spells, the value of `flag`.
inline double parse_double(const std::string& flag, const char* s) {
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  if (end == s || *end != '\0' || !std::isfinite(v)) throw Usage_error(flag + " needs a number, got '" + s + "'");
  return v;
}

/// The integer from `lo` to `most` that the whole of `s` spells, the value of `flag`.
inline int parse_int(const std::string& flag, const char* s, int lo, int most = 1000000000) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(s, &end, 10);
  if (end == s || *end != '\0' || errno == ERANGE || v < lo || v > most)
    throw Usage_error(flag + " needs an integer from " + std::to_string(lo) + " to " + std::to_string(most) + ", got '" + s +
                      "'");
  return int(v);
}

/// The arguments, with each `--option=value` split into `--option` and `value`
/// (up to a `--`, after which every argument is a name as it is);
/// `attached[k]` says that argument k is a value split off that way.
inline std::vector<std::string> split_arguments(int argc, char** argv, std::vector<bool>* attached = nullptr) {
  std::vector<std::string> args;
  std::vector<bool> split;
  bool names = false;  // after `--`
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const std::size_t eq = a.find('=');
    names = names || a == "--";
    if (!names && a.size() > 2 && a.compare(0, 2, "--") == 0 && eq != std::string::npos) {
      args.push_back(a.substr(0, eq));
      args.push_back(a.substr(eq + 1));
      split.insert(split.end(), {false, true});
    } else {
      args.push_back(a);
      split.push_back(false);
    }
  }
  if (attached) *attached = split;
  return args;
}

}  // namespace renka_cli

#endif
