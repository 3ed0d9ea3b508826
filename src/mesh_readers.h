// The tool's mesh readers: OFF, OBJ, PLY (ASCII and binary), STL (ASCII and
// binary) and GOCAD TSurf, from bytes in memory into a triangle soup.
//
// Each reader checks every count against the bytes actually present before it
// allocates, reads what it cannot represent as an error naming the fault
// (Bad_input), and accepts only triangles. Plain C++17: no CGAL, so that the
// fuzzers of scripts/fuzz.sh build in seconds.
#ifndef RENKA_SRC_MESH_READERS_H
#define RENKA_SRC_MESH_READERS_H

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <string_view>
#include <set>
#include <unordered_map>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace renka_io {

/// A fault of the input file; the message names it (the caller adds the file name).
struct Bad_input : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Points and triangles (indices into `points`), as read.
struct Soup {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  // TS: the GOCAD_ORIGINAL_COORDINATE_SYSTEM block (its lines, the words of
  // each one space apart), for a TS written back: empty when there is none
  std::string ts_coordinate_system;
};

/// The most a pipe (a FIFO, a process substitution) may deliver.
constexpr std::size_t max_pipe_bytes = std::size_t(1) << 31;

/// The whole content of `path`, read once: a regular file, or a pipe up to
/// max_pipe_bytes. Directories and devices are refused.
inline std::string read_bytes(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw Bad_input(std::string("cannot open the file for reading (") + std::strerror(errno) + ")");
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw Bad_input(std::string("cannot read the file (") + std::strerror(errno) + ")");
  if (S_ISDIR(st.st_mode)) throw Bad_input("is a directory, not a mesh file");
  const bool regular = S_ISREG(st.st_mode);
  if (!regular && !S_ISFIFO(st.st_mode)) throw Bad_input("is a device or socket, not a mesh file");
  // read straight into the string: a regular file at its size, more in
  // blocks (a pipe, a file that grows), each block its own string, joined
  // once at the end, so that growing the text never holds two copies of it
  // (a doubling string held 4 GB for a pipe of 2 GiB)
  const std::size_t limit = regular ? std::size_t(st.st_size) + (1 << 20) : max_pipe_bytes;
  constexpr std::size_t block = std::size_t(1) << 20;
  std::vector<std::string> blocks;
  blocks.emplace_back(regular ? std::size_t(st.st_size) : block, '\0');
  std::size_t used = 0, in_last = 0;  // bytes in all, and in the last block
  for (;;) {
    std::string& b = blocks.back();
    if (in_last == b.size()) {
      blocks.emplace_back(block, '\0');
      in_last = 0;
      continue;
    }
    const ssize_t n = ::read(fd, &b[in_last], b.size() - in_last);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Bad_input(std::string("cannot read the file (") + std::strerror(errno) + ")");
    if (n == 0) break;
    used += std::size_t(n);
    in_last += std::size_t(n);
    if (used > limit) throw Bad_input(regular ? "the file grows while it is read" : "the pipe delivers more than 2 GiB");
  }
  if (in_last == 0 && blocks.size() > 1) blocks.pop_back();  // the one that found the end (the others are full)
  else blocks.back().resize(in_last);
  if (used == 0) throw Bad_input("the file is empty");
  if (blocks.size() == 1) return std::move(blocks.front());
  std::string bytes;
  bytes.reserve(used);
  for (std::string& b : blocks) {
    bytes += b;
    std::string().swap(b);
  }
  return bytes;
}

namespace detail {

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

/// Lines of a text, '\r' and comments stripped, split into tokens.
class Lines {
 public:
  /// With `continued`, a line whose last character (before any comment and
  /// trailing blanks) is a backslash goes on on the next line (OBJ).
  explicit Lines(std::string_view text, char comment = '#', bool continued = false)
      : text_(text), comment_(comment), continued_(continued) {}
  /// The next line with at least one token; false at the end of the text.
  bool next() {
    tokens.clear();
    truncated = false;
    while (pos_ < text_.size()) {
      const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
      std::string_view line = text_.substr(pos_, end - pos_);
      pos_ = end + 1;
      ++number_;
      if (comment_) line = line.substr(0, std::min(line.find(comment_), line.size()));
      bool goes_on = false;
      if (continued_) {
        while (!line.empty() && is_space(line.back())) line.remove_suffix(1);
        goes_on = !line.empty() && line.back() == '\\';
        if (goes_on) line.remove_suffix(1);
      }
      split(line);
      if (!goes_on && !tokens.empty()) return true;
    }
    return !tokens.empty();
  }
  std::string where() const { return " (line " + std::to_string(number_) + ")"; }
  std::vector<std::string_view> tokens;  // at most max_tokens
  bool truncated = false;                // the line had more tokens than max_tokens
  static constexpr std::size_t max_tokens = 32;

 private:
  /// Appends the tokens of `line` (a line and those it goes on on).
  void split(std::string_view line) {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && is_space(line[i])) ++i;
      const std::size_t b = i;
      while (i < line.size() && !is_space(line[i])) ++i;
      if (i == b) break;
      if (tokens.size() == max_tokens) {
        truncated = true;
        break;
      }
      tokens.push_back(line.substr(b, i - b));
    }
  }
  std::string_view text_;
  char comment_;
  bool continued_;
  std::size_t pos_ = 0, number_ = 0;
};

/// A token for a message: at most 20 characters, unprintable ones as '?'.
inline std::string shown(std::string_view t) {
  std::string s(t.substr(0, 20));
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  return s;
}

/// Drops the '+' a number may start with (from_chars takes none), not the
/// first of "+-1" or "++1": those stay, and are not numbers.
inline void strip_plus(std::string_view& t) {
  if (t.size() > 1 && t[0] == '+' && t[1] != '-' && t[1] != '+') t.remove_prefix(1);
}

/// The number and the integer of token `t`; `source.where()` (a line) is
/// asked only for a message, so that a file's millions of tokens build no
/// strings.
template <typename Source>
double number(std::string_view t, const Source& source) {
  strip_plus(t);
  double v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  // out of range: from_chars leaves v alone, and only strtod tells an
  // overflow (refused below as non-finite) from an underflow (0 or a
  // subnormal), whatever the digits and the exponent's sign (1 and 500 zeros e-10)
  if (r.ec == std::errc::result_out_of_range && r.ptr == t.data() + t.size()) {
    const std::string copy(t);
    return std::strtod(copy.c_str(), nullptr);
  }
  if (r.ec != std::errc() || r.ptr != t.data() + t.size() || t.empty())
    throw Bad_input("'" + shown(t) + "' is not a number" + source.where());
  return v;
}

template <typename Source>
long long integer(std::string_view t, const char* what, const Source& source) {
  strip_plus(t);
  long long v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (r.ec == std::errc::result_out_of_range && r.ptr == t.data() + t.size())
    throw Bad_input(std::string("the ") + what + " '" + shown(t) + "' is beyond the 64-bit integers" + source.where());
  if (r.ec != std::errc() || r.ptr != t.data() + t.size() || t.empty())
    throw Bad_input(std::string("the ") + what + " '" + shown(t) + "' is not an integer" + source.where());
  return v;
}

/// A count that must fit in `bytes` when each entry takes `entry_bytes`.
template <typename Source>
std::size_t count(std::string_view t, const char* what, std::size_t bytes, std::size_t entry_bytes, const Source& source) {
  const long long v = integer(t, what, source);
  if (v < 0) throw Bad_input(std::string("the ") + what + " " + shown(t) + " is negative" + source.where());
  if (entry_bytes > 0 && std::size_t(v) > bytes / entry_bytes)
    throw Bad_input(std::string("the ") + what + " (" + shown(t) + ") cannot fit in a file of " +
                    std::to_string(bytes) + " bytes");
  return std::size_t(v);
}

/// " (its lines end in CR alone ...)" when the first 4 KiB of `text` hold a
/// CR and no LF, else "": a reader that finds one long line names the cause.
inline std::string cr_alone_hint(std::string_view text) {
  const std::string_view start = text.substr(0, 4096);
  const bool cr_alone = start.find('\r') != std::string_view::npos && start.find('\n') == std::string_view::npos;
  return cr_alone ? " (its lines end in CR alone, as on classic Mac OS: LF or CR LF is read)" : "";
}

/// `counted`: the format's header counts the vertices (OFF, PLY), and a face
/// of fewer than 3 is most often a vertex read as a face, that count short.
inline void not_a_triangle(std::size_t face, long long corners, bool counted = false) {
  throw Bad_input("face " + std::to_string(face) + " has " + std::to_string(corners) + " vertices " +
                  (corners >= 3 ? std::string("(only triangle meshes are accepted)")
                   : corners < 1 ? std::string("(a face has at least 3: the count is corrupt)")
                   : counted    ? std::string("(a face has at least 3: does the header count fewer vertices than the file lists?)")
                                : std::string("(a face has at least 3)")));
}

inline std::size_t vertex_index(long long v, std::size_t face, std::size_t vertices) {
  if (v < 0 || std::size_t(v) >= vertices)
    throw Bad_input("face " + std::to_string(face) + " refers to vertex " + std::to_string(v) + " of " +
                    std::to_string(vertices));
  return std::size_t(v);
}

/// The values of the line after its first `used` (an OFF line's normal,
/// colour or texture) are numbers, though not read: a word there ("1 2 3
/// abc") is a fault of the file, not a colour.
template <typename Source>
void extra_values_are_numbers(const Source& in, std::size_t used) {
  for (std::size_t k = used; k < in.tokens.size(); ++k) number(in.tokens[k], in);
}

}  // namespace detail

/// ASCII OFF (OFF, COFF, NOFF, CNOFF): a vertex line may carry up to 9 values
/// after its coordinates (normal, colour, texture), a face line up to 4
/// (colour), numbers all; anything after the last face is an error.
inline Soup parse_off(std::string_view text) {
  using namespace detail;
  Lines in(text);
  if (!in.next()) throw Bad_input("the file holds no OFF header");
  const std::string_view head = in.tokens[0];
  if (head != "OFF" && head != "COFF" && head != "NOFF" && head != "CNOFF")
    throw Bad_input("the header is '" + shown(head) + "', not OFF (binary and other variants are not read)");
  if (in.tokens.size() > 1 && in.tokens[1] == "BINARY") throw Bad_input("binary OFF is not read");
  std::vector<std::string_view> counts(in.tokens.begin() + 1, in.tokens.end());
  // "OFF 999" then the counts: which line holds them is a guess
  if (counts.size() == 1)
    throw Bad_input("the OFF header line holds one value after '" + shown(head) +
                    "', not the vertex and face counts" + in.where());
  if (counts.empty()) {
    if (!in.next()) throw Bad_input("the OFF header has no counts");
    counts = in.tokens;
  }
  if (counts.size() < 2 || counts.size() > 3) throw Bad_input("the OFF header needs vertex and face counts" + in.where());
  // an entry takes at least 6 bytes ("0 0 0\n"), a face 8 ("3 0 1 2\n")
  const std::size_t nv = count(counts[0], "vertex count", text.size(), 6, in);
  const std::size_t nf = count(counts[1], "face count", text.size(), 8, in);
  if (counts.size() == 3) count(counts[2], "edge count", text.size(), 0, in);
  Soup s;
  s.points.reserve(nv);
  s.triangles.reserve(nf);
  // where a count that lies shows: the file ends early, or the first face is a vertex line
  const std::string counts_said = " (the header's counts: " + std::to_string(nv) + " vertices, " + std::to_string(nf) + " faces)";
  for (std::size_t i = 0; i < nv; ++i) {
    if (!in.next()) throw Bad_input("the file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices" + counts_said);
    if (in.tokens.size() < 3) throw Bad_input("vertex " + std::to_string(i) + " has fewer than 3 coordinates" + in.where());
    if (in.tokens.size() > 12 || in.truncated)
      throw Bad_input("vertex " + std::to_string(i) + " has " +
                      (in.truncated ? std::string("over 32") : std::to_string(in.tokens.size())) +
                      " values (at most 12: coordinates, normal, colour, texture)" + in.where());
    s.points.push_back({number(in.tokens[0], in), number(in.tokens[1], in), number(in.tokens[2], in)});
    extra_values_are_numbers(in, 3);
  }
  for (std::size_t f = 0; f < nf; ++f) {
    if (!in.next()) throw Bad_input("the file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces" + counts_said);
    if (f == 0 && in.tokens[0].find_first_of(".eE") != std::string_view::npos)
      throw Bad_input("face 0 starts with '" + shown(in.tokens[0]) + "', not a vertex count: a vertex line?" + counts_said + in.where());
    const long long k = integer(in.tokens[0], "vertex count of a face", in);
    if (k != 3 && f == 0 && in.tokens.size() == 3)
      throw Bad_input("face 0 has 3 values, as a vertex line has" + counts_said + in.where());
    if (k != 3) not_a_triangle(f, k, true);
    if (in.tokens.size() < 4) throw Bad_input("face " + std::to_string(f) + " lists fewer than 3 vertices" + in.where());
    if (in.tokens.size() > 8 || in.truncated)
      throw Bad_input("face " + std::to_string(f) + " has " +
                      (in.truncated ? std::string("over 28") : std::to_string(in.tokens.size() - 4)) +
                      " values after its vertices (at most 4: a colour)" + in.where());
    std::array<std::size_t, 3> t{};
    for (int j = 0; j < 3; ++j) t[j] = vertex_index(integer(in.tokens[j + 1], "vertex index", in), f, nv);
    extra_values_are_numbers(in, 4);
    s.triangles.push_back(t);
  }
  if (in.next())
    throw Bad_input("the file goes on after the " + std::to_string(nf) + " faces its header announces" + in.where());
  return s;
}

/// Whether `key` is a statement of the OBJ format other than `v` and `f`
/// (Wavefront's specification, appendix B1 of the Advanced Visualizer manual):
/// read over. Any other word is an error, since a misspelt `v` or `f` (`F`,
/// or a byte-order mark before `v`) dropped silently loses part of the mesh.
inline bool other_obj_statement(std::string_view key) {
  static constexpr std::string_view known[] = {
      "vt",    "vn",   "vp",    "l",        "p",         "g",         "o",         "s",      "mg",    "usemtl",
      "mtllib", "usemap", "maplib", "cstype", "deg",   "bmat",      "step",      "curv",   "curv2", "surf",
      "parm",  "trim", "hole",  "scrv",     "sp",        "end",       "con",       "bevel",  "c_interp",
      "d_interp", "lod", "shadow_obj", "trace_obj", "ctech", "stech", "call", "csh",
      "bsp",   "bzp",  "cdc",   "cdp",      "res"};  // the last five: superseded forms
  return std::find(std::begin(known), std::end(known), key) != std::end(known);
}

/// The texture and normal indices of an OBJ face corner, after its vertex
/// index (v, v/vt, v//vn or v/vt/vn): integers, read but not used.
template <typename Source>
void obj_corner_tail(std::string_view corner, const Source& in) {
  std::size_t slash = corner.find('/');
  for (int part = 1; slash != std::string_view::npos; ++part) {
    const std::size_t end = corner.find('/', slash + 1);
    const std::string_view index = corner.substr(slash + 1, end == std::string_view::npos ? end : end - slash - 1);
    // only the texture index of v//vn may be left out
    const bool may_be_empty = part == 1 && end != std::string_view::npos;
    if (part > 2 || (index.empty() && !may_be_empty))
      throw Bad_input("the face corner '" + detail::shown(corner) + "' is not v, v/vt, v//vn or v/vt/vn" + in.where());
    if (!index.empty()) detail::integer(index, part == 1 ? "texture index" : "normal index", in);
    slash = end;
  }
}

/// Wavefront OBJ: `v x y z [w]` (colours after them ignored) and `f` (or the
/// old `fo`) lines of three corners `i`, `i/t`, `i//n` or `i/t/n`, indices
/// from 1 or negative (relative to the last vertex read); the format's other
/// statements are read over, and any other word is an error.
inline Soup parse_obj(std::string_view text) {
  using namespace detail;
  Lines in(text, '#', true);
  Soup s;
  std::vector<std::pair<std::array<long long, 3>, std::size_t>> faces;  // raw indices, vertices read before
  while (in.next()) {
    const std::string_view key = in.tokens[0];
    if (key == "v") {
      if (in.truncated)
        throw Bad_input("vertex " + std::to_string(s.points.size()) + " has over 31 values (3, 4, 6 or 7: x y z [w] [r g b])" + in.where());
      const std::size_t values = in.tokens.size() - 1;
      if (values < 3) throw Bad_input("vertex " + std::to_string(s.points.size()) + " has fewer than 3 coordinates" + in.where());
      // x y z, then a weight w, a colour r g b, or both: numbers all (two
      // vertices on one line would otherwise make one, silently)
      if (values != 3 && values != 4 && values != 6 && values != 7)
        throw Bad_input("vertex " + std::to_string(s.points.size()) + " has " + std::to_string(values) +
                        " values (3, 4, 6 or 7: x y z [w] [r g b])" + in.where());
      for (std::size_t k = 4; k < in.tokens.size(); ++k) number(in.tokens[k], in);
      s.points.push_back({number(in.tokens[1], in), number(in.tokens[2], in), number(in.tokens[3], in)});
    } else if (key == "f" || key == "fo") {
      const std::size_t f = faces.size();
      if (in.truncated) throw Bad_input("face " + std::to_string(f) + " has over 31 vertices (only triangle meshes are accepted)" + in.where());
      if (in.tokens.size() != 4) not_a_triangle(f, (long long)in.tokens.size() - 1);
      std::array<long long, 3> t{};
      for (int j = 0; j < 3; ++j) {
        const std::string_view corner = in.tokens[j + 1];
        t[j] = integer(corner.substr(0, corner.find('/')), "vertex index", in);
        obj_corner_tail(corner, in);
        if (t[j] == 0) throw Bad_input("face " + std::to_string(f) + " refers to vertex 0 (OBJ counts from 1)" + in.where());
      }
      faces.push_back({t, s.points.size()});
    } else if (!other_obj_statement(key)) {
      throw Bad_input("'" + shown(key) + "' is not an OBJ statement" + in.where());
    }
  }
  if (s.points.empty() && faces.empty()) throw Bad_input("the file holds no OBJ vertex or face");
  s.triangles.reserve(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    std::array<std::size_t, 3> t{};
    for (int j = 0; j < 3; ++j) {
      const long long raw = faces[f].first[j];
      const long long before = (long long)faces[f].second;
      const long long v = raw > 0 ? raw - 1 : before + raw;  // -1: the last vertex read before the face
      if (v < 0 || v >= (long long)s.points.size())
        throw Bad_input("face " + std::to_string(f) + " refers to vertex " + std::to_string(raw) + ", beyond the " +
                        std::to_string(raw > 0 ? s.points.size() : faces[f].second) + " vertices read" +
                        (raw > 0 ? "" : " before it"));
      t[j] = std::size_t(v);
    }
    s.triangles.push_back(t);
  }
  return s;
}

namespace detail {

/// A PLY scalar type: its size in bytes, whether integer, whether signed.
struct Ply_type {
  int bytes = 0;
  bool integer = false, is_signed = false;
};

template <typename Source>
Ply_type ply_type(std::string_view name, const Source& source) {
  if (name == "char" || name == "int8") return {1, true, true};
  if (name == "uchar" || name == "uint8") return {1, true, false};
  if (name == "short" || name == "int16") return {2, true, true};
  if (name == "ushort" || name == "uint16") return {2, true, false};
  if (name == "int" || name == "int32") return {4, true, true};
  if (name == "uint" || name == "uint32") return {4, true, false};
  if (name == "float" || name == "float32") return {4, false, true};
  if (name == "double" || name == "float64") return {8, false, true};
  throw Bad_input("'" + shown(name) + "' is not a PLY type" + source.where());
}

struct Ply_property {
  std::string name;
  Ply_type type;        // of the value, or of a list's items
  bool list = false;
  Ply_type count_type;  // of a list's count
};

struct Ply_element {
  std::string name;
  std::size_t count = 0;
  std::vector<Ply_property> properties;
};

/// Reads PLY values, ASCII or binary, from the body of the file.
class Ply_body {
 public:
  Ply_body(std::string_view body, int format, std::size_t first_line)
      : body_(body), format_(format), line_(first_line) {}
  std::size_t left() const { return body_.size() - pos_; }
  bool ascii() const { return format_ == 0; }
  /// The next value as a double (integers exactly up to 2^53).
  double value(const Ply_type& t) {
    if (ascii()) {
      const std::string_view tok = token();
      if (t.integer) {
        const long long v = integer(tok, "PLY integer", *this);
        // within the declared type, as a binary file would have it
        const int bits = 8 * t.bytes;
        const long long lo = t.is_signed ? -(1LL << (bits - 1)) : 0;
        const long long hi = t.is_signed ? (1LL << (bits - 1)) - 1 : (1LL << bits) - 1;
        if (v < lo || v > hi)
          throw Bad_input("the PLY value " + shown(tok) + " does not fit its type (" + (t.is_signed ? "" : "un") +
                          "signed, " + std::to_string(bits) + " bits)" + where());
        return double(v);
      }
      if (t.bytes == 4) {  // a float property: what a binary file would hold
        const double v = number(tok, *this);
        if (std::isfinite(v) && !std::isfinite(float(v)))
          throw Bad_input("the PLY value " + shown(tok) + " does not fit its type (float)" + where());
        return v;
      }
      return number(tok, *this);
    }
    if (left() < std::size_t(t.bytes)) throw Bad_input("the file ends inside the PLY data");
    if (format_ == 1 && little_endian_host) {  // the machine's order: each type read as itself
      const char* at = body_.data() + pos_;
      pos_ += std::size_t(t.bytes);
      if (!t.integer) return t.bytes == 4 ? double(load<float>(at)) : load<double>(at);
      switch (t.bytes) {
        case 1: return t.is_signed ? double(load<std::int8_t>(at)) : double(load<std::uint8_t>(at));
        case 2: return t.is_signed ? double(load<std::int16_t>(at)) : double(load<std::uint16_t>(at));
        default: return t.is_signed ? double(load<std::int32_t>(at)) : double(load<std::uint32_t>(at));
      }
    }
    unsigned char b[8];
    std::memcpy(b, body_.data() + pos_, std::size_t(t.bytes));
    pos_ += std::size_t(t.bytes);
    if (format_ == 2) std::reverse(b, b + t.bytes);  // big endian: to the little-endian order below
    std::uint64_t u = 0;
    for (int k = t.bytes - 1; k >= 0; --k) u = (u << 8) | b[k];
    if (!t.integer) {
      if (t.bytes == 4) {
        float f;
        const std::uint32_t u32 = std::uint32_t(u);
        std::memcpy(&f, &u32, 4);
        return double(f);
      }
      double d;
      std::memcpy(&d, &u, 8);
      return d;
    }
    if (t.is_signed && (u >> (8 * t.bytes - 1)) & 1u) return double(std::int64_t(u | (~std::uint64_t(0) << (8 * t.bytes))));
    return double(u);
  }
  /// Whether only white space is left.
  bool at_end() const {
    for (std::size_t i = pos_; i < body_.size(); ++i)
      if (!is_space(body_[i]) && body_[i] != '\n' && body_[i] != '\0') return false;
    return true;
  }
  std::string where() const { return ascii() ? " (line " + std::to_string(line_) + ")" : ""; }
  /// ASCII: an element's instance is one line (blank lines between them are
  /// passed over): its values may not run on into the next line, nor leave
  /// values on it (a line of two values and one of four would otherwise make
  /// two points of three, silently).
  void begin_instance() {
    if (!ascii()) return;
    while (pos_ < body_.size() && (is_space(body_[pos_]) || body_[pos_] == '\n')) {
      if (body_[pos_] == '\n') ++line_;
      ++pos_;
    }
    in_instance_ = true;
  }
  void end_instance(const std::string& element, std::size_t i) {
    if (!ascii()) return;
    in_instance_ = false;
    while (pos_ < body_.size() && is_space(body_[pos_])) ++pos_;
    if (pos_ < body_.size() && body_[pos_] != '\n' && body_[pos_] != '\0')
      throw Bad_input("the PLY line of " + shown(element) + " " + std::to_string(i) +
                      " holds more values than its properties" + where());
  }

 private:
#if defined(__BYTE_ORDER__) && defined(__ORDER_LITTLE_ENDIAN__)
  static constexpr bool little_endian_host = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__;
#else
  static constexpr bool little_endian_host = false;  // not known: byte by byte
#endif
  /// A value of type T from the bytes at `at`, in this machine's order.
  template <typename T>
  static T load(const char* at) {
    T v;
    std::memcpy(&v, at, sizeof v);
    return v;
  }
  std::string_view token() {
    while (pos_ < body_.size() && (is_space(body_[pos_]) || body_[pos_] == '\n')) {
      if (body_[pos_] == '\n') {
        if (in_instance_) throw Bad_input("a PLY line ends before the values of its element's properties" + where());
        ++line_;
      }
      ++pos_;
    }
    const std::size_t b = pos_;
    while (pos_ < body_.size() && !is_space(body_[pos_]) && body_[pos_] != '\n') ++pos_;
    if (pos_ == b) throw Bad_input("the file ends inside the PLY data");
    return body_.substr(b, pos_ - b);
  }
  std::string_view body_;
  int format_;  // 0 ascii, 1 binary little endian, 2 binary big endian
  std::size_t line_, pos_ = 0;
  bool in_instance_ = false;  // ASCII: between begin_instance() and end_instance()
};

/// The fewest bytes an instance of `e` takes.
inline std::size_t least_bytes(const Ply_element& e, bool ascii) {
  std::size_t n = 0;
  for (const auto& p : e.properties) n += ascii ? 2 : std::size_t(p.list ? p.count_type.bytes : p.type.bytes);
  return n;
}

}  // namespace detail

/// PLY, ASCII or binary (either byte order): a `vertex` element with `x`, `y`,
/// `z` of any numeric type, a `face` element with a list `vertex_indices` (or
/// `vertex_index`) of an integer type; other elements and properties are read
/// over. Every element count must fit in the bytes after the header.
inline Soup parse_ply(std::string_view text) {
  using namespace detail;
  // the line "end_header" (not the words in a comment before it)
  std::size_t header_end = text.find("end_header");
  auto is_the_line = [&](std::size_t at) {
    if (at == 0 || (text[at - 1] != '\n' && text[at - 1] != '\r')) return false;
    for (std::size_t k = at + 10; k < text.size() && text[k] != '\n'; ++k)
      if (!is_space(text[k])) return false;
    return true;
  };
  while (header_end != std::string_view::npos && !is_the_line(header_end)) header_end = text.find("end_header", header_end + 1);
  if (text.substr(0, 3) != "ply") throw Bad_input("the file does not start with 'ply'");
  if (header_end == std::string_view::npos) {
    throw Bad_input(std::string("the PLY header has no end_header line") + cr_alone_hint(text));
  }
  std::size_t body_begin = text.find('\n', header_end);
  body_begin = body_begin == std::string_view::npos ? text.size() : body_begin + 1;
  Lines head(text.substr(0, header_end), 0);
  int format = -1;
  std::vector<Ply_element> elements;
  std::vector<std::set<std::string>> property_names;  // by element (a header may list many)
  head.next();  // "ply"
  if (head.tokens.size() != 1 || head.tokens[0] != "ply") throw Bad_input("the first line is not 'ply'");
  const std::size_t body_bytes = text.size() - body_begin;
  while (head.next()) {
    const auto& t = head.tokens;
    if (t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "format") {
      if (t.size() < 2) throw Bad_input("the PLY format line names no format" + head.where());
      if (format >= 0) throw Bad_input("the PLY header has a second format line" + head.where());
      format = t[1] == "ascii" ? 0 : t[1] == "binary_little_endian" ? 1 : t[1] == "binary_big_endian" ? 2 : -2;
      if (format == -2) throw Bad_input("'" + shown(t[1]) + "' is not a PLY format" + head.where());
      // 1.0 is the only version there is: another is a file this reader cannot know
      if (t.size() != 3 || t[2] != "1.0")
        throw Bad_input((t.size() < 3 ? std::string("the PLY format line names no version")
                                      : "PLY version '" + shown(t[2]) + "' is not 1.0, the only one there is") +
                        head.where());
    } else if (t[0] == "element") {
      if (t.size() != 3) throw Bad_input("a PLY element line needs a name and a count" + head.where());
      // a second vertex or face element: which one is the mesh would be a guess
      if ((t[1] == "vertex" || t[1] == "face") &&
          std::any_of(elements.begin(), elements.end(), [&](const Ply_element& e) { return e.name == t[1]; }))
        throw Bad_input("the PLY header declares a second '" + std::string(t[1]) + "' element" + head.where());
      elements.push_back({std::string(t[1]), count(t[2], "element count", body_bytes, 0, head), {}});
      property_names.emplace_back();
    } else if (t[0] == "property") {
      if (elements.empty()) throw Bad_input("a PLY property comes before any element" + head.where());
      Ply_property p;
      if (t.size() == 5 && t[1] == "list") {
        p.list = true;
        p.count_type = ply_type(t[2], head);
        p.type = ply_type(t[3], head);
        p.name = std::string(t[4]);
        if (!p.count_type.integer) throw Bad_input("a PLY list count of type " + shown(t[2]) + head.where());
      } else if (t.size() == 3) {
        p.type = ply_type(t[1], head);
        p.name = std::string(t[2]);
      } else {
        throw Bad_input("a PLY property line needs a type and a name" + head.where());
      }
      // a second property of one name in an element: which one is meant would be a guess
      if (!property_names.back().insert(p.name).second)
        throw Bad_input("the PLY element '" + shown(elements.back().name) + "' has a second property '" +
                        shown(p.name) + "'" + head.where());
      elements.back().properties.push_back(p);
    } else {
      throw Bad_input("'" + shown(t[0]) + "' is not a PLY header keyword" + head.where());
    }
  }
  if (format < 0) throw Bad_input("the PLY header has no format line");
  Ply_body body(text.substr(body_begin), format,
                std::size_t(std::count(text.begin(), text.begin() + std::ptrdiff_t(body_begin), '\n')) + 1);
  // every count against what is left (a bound for the whole file, checked before anything is allocated)
  std::size_t need = 0;
  for (const auto& e : elements) {
    const std::size_t least = least_bytes(e, body.ascii());
    if (least > 0 && e.count > (body.left() - std::min(need, body.left())) / least)
      throw Bad_input("the PLY element '" + shown(e.name) + "' (" + std::to_string(e.count) +
                      ") cannot fit in the " + std::to_string(body.left()) + " bytes after the header");
    need += least * e.count;
  }
  Soup s;
  bool have_vertices = false, have_faces = false;
  for (const auto& e : elements) {
    const bool vertex = e.name == "vertex", face = e.name == "face";
    int xyz[3] = {-1, -1, -1}, indices = -1;
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      const auto& p = e.properties[k];
      for (int c = 0; c < 3 && vertex; ++c)
        if (!p.list && p.name == std::string(1, char('x' + c))) xyz[c] = int(k);
      if (face && p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) {
        if (indices >= 0) throw Bad_input("the PLY face element has both vertex_indices and vertex_index");
        indices = int(k);
      }
    }
    if (vertex)
      for (int c = 0; c < 3; ++c)
        if (xyz[c] < 0) throw Bad_input(std::string("the PLY vertex element has no ") + char('x' + c) + " property");
    if (face && indices < 0) throw Bad_input("the PLY face element has no list vertex_indices");
    if (face && !e.properties[std::size_t(indices)].type.integer)
      throw Bad_input("the PLY face indices are not of an integer type");
    if (face && !have_vertices) throw Bad_input("the PLY face element comes before the vertex element");
    if (e.properties.empty()) continue;  // takes no bytes
    if (vertex) s.points.reserve(e.count);
    if (face) s.triangles.reserve(e.count);
    for (std::size_t i = 0; i < e.count; ++i) {
      std::array<double, 3> point{};
      body.begin_instance();
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const auto& p = e.properties[k];
        if (!p.list) {
          const double v = body.value(p.type);
          for (int c = 0; c < 3; ++c)
            if (vertex && xyz[c] == int(k)) point[std::size_t(c)] = v;
          continue;
        }
        const double n = body.value(p.count_type);
        if (face && int(k) == indices) {
          if (n != 3) not_a_triangle(i, (long long)n, true);
          std::array<std::size_t, 3> t{};
          for (int j = 0; j < 3; ++j) {
            const double v = body.value(p.type);
            t[std::size_t(j)] = vertex_index(std::abs(v) < 9e18 ? (long long)v : -1, i, s.points.size());
          }
          s.triangles.push_back(t);
          continue;
        }
        const std::size_t item = body.ascii() ? 2 : std::size_t(p.type.bytes);
        if (n < 0 || n > double(body.left() / item))
          throw Bad_input("a PLY list of " + std::to_string((long long)n) + " items cannot fit in the file" + body.where());
        for (long long j = 0; j < (long long)n; ++j) body.value(p.type);
      }
      body.end_instance(e.name, i);
      if (vertex) s.points.push_back(point);
    }
    have_vertices = have_vertices || vertex;
    have_faces = have_faces || face;
  }
  if (!have_vertices) throw Bad_input("the PLY file has no vertex element");
  if (!have_faces) throw Bad_input("the PLY file has no face element");
  if (!body.at_end()) throw Bad_input("the file goes on after the elements its PLY header announces" + body.where());
  return s;
}

namespace detail {

/// A key of the readers' hash maps, mixed with a seed drawn once a process:
/// what the maps hold, and so the mesh read, does not depend on the seed, but
/// no file can be made to put its keys in one bucket (1.6 MB of STL points
/// made for the fixed hash before took 14 s to read, and TS vertex ids that
/// are multiples of a table's size 23 s for 5 MB).
inline std::uint64_t mixed(std::uint64_t x) {
  static const std::uint64_t seed = [] {
    std::uint64_t v = std::uint64_t(reinterpret_cast<std::uintptr_t>(&v));  // if no random device answers
    try {
      std::random_device rd;
      v ^= std::uint64_t(rd()) << 32 ^ std::uint64_t(rd());
    } catch (const std::exception&) {
    }
    return v;
  }();
  x ^= seed;  // the finaliser of splitmix64 (S. Vigna): each bit of x moves every bit of the result
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// Hashes an integer vertex id (TS) by mixed().
struct Id_hash {
  std::size_t operator()(long long k) const { return std::size_t(mixed(std::uint64_t(k))); }
};

/// Merges points given by value (STL) into indexed vertices; -0 and +0 are one.
class Point_merger {
 public:
  std::size_t index(const std::array<double, 3>& p, Soup& s) {
    Key k{};
    for (int c = 0; c < 3; ++c) {
      const double v = p[std::size_t(c)] == 0 ? 0.0 : p[std::size_t(c)];
      std::memcpy(&k[std::size_t(c)], &v, 8);
    }
    const auto ins = map_.emplace(k, s.points.size());
    if (ins.second) s.points.push_back(p);
    return ins.first->second;
  }

 private:
  using Key = std::array<std::uint64_t, 3>;
  struct Hash {
    std::size_t operator()(const Key& k) const { return std::size_t(mixed(mixed(mixed(k[0]) ^ k[1]) ^ k[2])); }
  };
  std::unordered_map<Key, std::size_t, Hash> map_;
};

/// Whether `word` is the lower-case `keyword` in any case: some exporters
/// write ASCII STL's keywords in capitals (SOLID, FACET NORMAL).
inline bool is_keyword(std::string_view word, std::string_view keyword) {
  if (word.size() != keyword.size()) return false;
  for (std::size_t k = 0; k < word.size(); ++k)
    if (char(std::tolower(static_cast<unsigned char>(word[k]))) != keyword[k]) return false;
  return true;
}

inline Soup parse_ascii_stl(std::string_view text) {
  Lines in(text, 0);
  Soup s;
  Point_merger merge;
  std::array<std::size_t, 3> t{};
  int corners = -1;  // corners read of the current facet; -1 outside a facet
  bool solid = false;
  while (in.next()) {
    const std::string_view key = in.tokens[0];
    const std::size_t f = s.triangles.size();
    if (is_keyword(key, "solid")) {
      if (solid) throw Bad_input("'solid' inside a solid" + in.where());
      solid = true;
    } else if (is_keyword(key, "endsolid")) {
      if (!solid || corners >= 0) throw Bad_input("'endsolid' outside a solid or inside a facet" + in.where());
      solid = false;
    } else if (is_keyword(key, "facet")) {
      if (!solid || corners >= 0) throw Bad_input("'facet' outside a solid or inside a facet" + in.where());
      corners = 0;
    } else if (is_keyword(key, "vertex")) {
      if (corners < 0) throw Bad_input("'vertex' outside a facet" + in.where());
      if (in.tokens.size() != 4) throw Bad_input("an STL vertex needs 3 coordinates" + in.where());
      if (corners == 3) not_a_triangle(f, 4);
      t[std::size_t(corners++)] = merge.index({number(in.tokens[1], in), number(in.tokens[2], in),
                                               number(in.tokens[3], in)}, s);
    } else if (is_keyword(key, "endfacet")) {
      if (corners != 3) not_a_triangle(f, corners < 0 ? 0 : corners);
      s.triangles.push_back(t);
      corners = -1;
    } else if (!is_keyword(key, "outer") && !is_keyword(key, "endloop")) {
      throw Bad_input("'" + shown(key) + "' is not an STL keyword" + in.where());
    }
  }
  if (corners >= 0) throw Bad_input("the file ends inside a facet");
  if (solid) throw Bad_input("the file ends inside its solid, with no 'endsolid' (cut short?)");
  return s;
}

}  // namespace detail

/// The triangle count in a binary STL's header (bytes 80 to 83, little
/// endian), 0 when the file is shorter.
inline std::uint32_t stl_header_count(std::string_view text) {
  std::uint32_t n = 0;
  if (text.size() >= 84)
    for (int k = 3; k >= 0; --k) n = (n << 8) | static_cast<unsigned char>(text[80 + std::size_t(k)]);
  return n;
}

/// STL: binary when the file is exactly 84 + 50 n bytes for the n triangles
/// its header announces, else ASCII (starting with `solid`); equal points are
/// one vertex.
inline Soup parse_stl(std::string_view text) {
  using namespace detail;
  std::size_t first = 0;
  while (first < text.size() && (is_space(text[first]) || text[first] == '\n')) ++first;
  const bool ascii_start = detail::is_keyword(text.substr(first, 5), "solid") && (first + 5 == text.size() || is_space(text[first + 5]) || text[first + 5] == '\n');
  const std::uint32_t n = stl_header_count(text);
  if (text.size() >= 84 && text.size() == 84 + 50 * std::size_t(n)) {
    Soup s;
    Point_merger merge;
    s.triangles.reserve(n);
    for (std::size_t f = 0; f < n; ++f) {
      const char* rec = text.data() + 84 + 50 * f;
      std::array<std::size_t, 3> t{};
      for (int j = 0; j < 3; ++j) {
        std::array<double, 3> p{};
        for (int c = 0; c < 3; ++c) {
          float v;  // little endian, as the format says
          unsigned char b[4];
          std::memcpy(b, rec + 12 + 12 * j + 4 * c, 4);
          const std::uint32_t u = std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
          std::memcpy(&v, &u, 4);
          p[std::size_t(c)] = double(v);
        }
        t[std::size_t(j)] = merge.index(p, s);
      }
      s.triangles.push_back(t);
    }
    return s;
  }
  const std::string binary_fault = "the header announces " + std::to_string(n) + " triangles, " +
                                   std::to_string(84 + 50 * std::size_t(n)) + " bytes, but the file has " +
                                   std::to_string(text.size());
  if (ascii_start) {
    try {
      return parse_ascii_stl(text);
    } catch (const Bad_input& e) {
      // a binary file whose 80-byte header starts with "solid", as many
      // exporters write it, cut short or padded: say both
      if (text.size() >= 84 && text.find('\0') != std::string_view::npos)
        throw Bad_input(std::string("neither ASCII STL (") + e.what() + ") nor binary STL (" + binary_fault + ")");
      throw;
    }
  }
  if (text.size() >= 84) throw Bad_input("binary STL: " + binary_fault);
  throw Bad_input("neither ASCII STL (no 'solid') nor binary STL (shorter than 84 bytes)");
}

/// Whether a word that is none of TSurf's vertex and face records looks like
/// one misspelt: one of them in another case, or one with letters after it
/// (trgl, TRGLE, VRTX2).
inline bool looks_like_ts_record(std::string_view key) {
  for (std::string_view r : {"vrtx", "pvrtx", "atom", "patom", "trgl"})
    if (key.size() >= r.size() && detail::is_keyword(key.substr(0, r.size()), r)) return true;
  return false;
}

/// GOCAD TSurf (.ts): VRTX / PVRTX id x y z, ATOM / PATOM id id-of-vertex,
/// TRGL a b c by vertex id; ids are any distinct integers. The coordinate
/// system block is kept (Soup::ts_coordinate_system: its z may count depth,
/// downwards); other lines (HEADER blocks, properties, TFACE, END) are read
/// over. One object a file: a second GOCAD line is refused (its surface, or a
/// PLine's points, would have been merged in or read over).
inline Soup parse_ts(std::string_view text) {
  using namespace detail;
  Lines in(text, 0);
  if (!in.next() || in.tokens[0] != "GOCAD" || in.tokens.size() < 2 || in.tokens[1] != "TSurf")
    throw Bad_input("the file does not start with 'GOCAD TSurf'");
  Soup s;
  std::unordered_map<long long, std::size_t, Id_hash> id;
  bool in_header = false, ended = false;  // ended: the last line read is END
  std::string header_at;                  // where the last HEADER block opened
  while (in.next()) {
    const std::string_view key = in.tokens[0];
    ended = key == "END" && !in_header;
    if (in_header) {
      // closed by a '}' anywhere on the line ("name: a }" too), as on the line that opens it
      in_header = std::none_of(in.tokens.begin(), in.tokens.end(),
                               [](std::string_view t) { return t.find('}') != std::string_view::npos; });
      continue;
    }
    if (key == "GOCAD")
      throw Bad_input("a second GOCAD object ('GOCAD" + (in.tokens.size() > 1 ? " " + shown(in.tokens[1]) : std::string()) +
                      "')" + in.where() + ": one TSurf a file is read (split the file, one object each)");
    if (key.substr(0, 7) == "HEADER{" || (key == "HEADER" && in.tokens.size() > 1 && in.tokens[1].substr(0, 1) == "{")) {
      in_header = in.tokens.back().find('}') == std::string_view::npos;
      header_at = in.where();
    } else if (key == "GOCAD_ORIGINAL_COORDINATE_SYSTEM") {
      if (!s.ts_coordinate_system.empty()) throw Bad_input("a second coordinate system block" + in.where());
      std::string block = "GOCAD_ORIGINAL_COORDINATE_SYSTEM";
      for (;;) {
        if (!in.next()) throw Bad_input("the file ends inside its coordinate system block");
        block += '\n';
        for (std::size_t k = 0; k < in.tokens.size(); ++k) (block += k ? " " : "") += in.tokens[k];
        if (in.tokens[0] == "END_ORIGINAL_COORDINATE_SYSTEM") break;
        if (block.size() > 65536) throw Bad_input("a coordinate system block of more than 64 KB" + in.where());
      }
      s.ts_coordinate_system = block;
    } else if (key == "VRTX" || key == "PVRTX") {
      if (in.tokens.size() < 5) throw Bad_input("a " + std::string(key) + " line needs an id and 3 coordinates" + in.where());
      const long long k = integer(in.tokens[1], "vertex id", in);
      if (!id.emplace(k, s.points.size()).second) throw Bad_input("vertex id " + std::to_string(k) + " is defined twice" + in.where());
      s.points.push_back({number(in.tokens[2], in), number(in.tokens[3], in), number(in.tokens[4], in)});
    } else if (key == "ATOM" || key == "PATOM") {
      if (in.tokens.size() < 3) throw Bad_input("an ATOM line needs two vertex ids" + in.where());
      const long long k = integer(in.tokens[1], "vertex id", in), ref = integer(in.tokens[2], "vertex id", in);
      const auto it = id.find(ref);
      if (it == id.end()) throw Bad_input("ATOM " + std::to_string(k) + " refers to vertex id " + std::to_string(ref) + ", not defined before" + in.where());
      if (!id.emplace(k, it->second).second) throw Bad_input("vertex id " + std::to_string(k) + " is defined twice" + in.where());
    } else if (key == "TRGL") {
      const std::size_t f = s.triangles.size();
      // a comment after the ids, as a VRTX line may have one after its coordinates
      std::size_t values = 0;
      while (values + 1 < in.tokens.size() && in.tokens[values + 1][0] != '#') ++values;
      if (values != 3) not_a_triangle(f, (long long)values);
      std::array<std::size_t, 3> t{};
      for (int j = 0; j < 3; ++j) {
        const long long k = integer(in.tokens[std::size_t(j) + 1], "vertex id", in);
        const auto it = id.find(k);
        if (it == id.end()) throw Bad_input("face " + std::to_string(f) + " refers to vertex id " + std::to_string(k) + ", not defined before it" + in.where());
        t[std::size_t(j)] = it->second;
      }
      s.triangles.push_back(t);
    } else if (looks_like_ts_record(key)) {
      // the other lines are read over: a misspelt record would leave a hole or a lost vertex
      throw Bad_input("'" + shown(key) + "' is not a TSurf keyword (VRTX, PVRTX, ATOM, PATOM, TRGL)" + in.where());
    }
  }
  if (in_header) throw Bad_input("the HEADER block" + header_at + " is never closed (no '}')");
  if (!ended) throw Bad_input("the file does not end with END (cut short?)");
  return s;
}

/// The corner c = 3 f + k of a soup is triangle f's directed edge from its
/// vertex k to its vertex k + 1 (mod 3); its twin is the corner of the same
/// edge the other way, or no_twin on the border.
constexpr std::uint32_t no_twin = std::numeric_limits<std::uint32_t>::max();

/// Checks that a triangle soup is an oriented 2-manifold mesh, with a message
/// naming the first fault found; returns the twin of every corner, which a
/// mesh is built from (build_mesh).
inline std::vector<std::uint32_t> check_soup(const Soup& soup) {
  const auto& points = soup.points;
  const auto& polys = soup.triangles;
  if (polys.empty()) throw Bad_input("the mesh has no faces");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw Bad_input("vertex " + std::to_string(i) +
                      " has a coordinate that is not a finite double (NaN, infinity, or beyond 1.8e308)");
  }
  const std::size_t np = points.size();
  for (std::size_t f = 0; f < polys.size(); ++f) {
    const auto& p = polys[f];
    for (std::size_t v : p)
      if (v >= np)
        throw Bad_input("face " + std::to_string(f) + " refers to vertex " + std::to_string(v) + " of " +
                        std::to_string(np));
    if (p[0] == p[1] || p[1] == p[2] || p[2] == p[0])
      throw Bad_input("face " + std::to_string(f) + " repeats a vertex");
  }
  if (np >= std::size_t(no_twin)) throw Bad_input("the mesh has 2^32 vertices or more");
  if (polys.size() >= std::size_t(no_twin / 3)) throw Bad_input("the mesh has 2^32 / 3 faces or more");
  // the corners at each vertex v, in CSR: for each face (v, b, c), its
  // directed edge v -> b (corner id) and the link edge b -> c. Each vertex's
  // corners are sorted by b, so that a directed edge twice is two neighbours,
  // and a twin and the link are found by search: linear in the soup for
  // bounded valence, k log k at a vertex of valence k (a cone's apex), with no
  // hash table.
  struct Corner {
    std::uint32_t from, to;  // the link edge b -> c
    std::uint32_t id;        // 3 f + k
  };
  const std::uint32_t nc = std::uint32_t(3 * polys.size());
  std::vector<std::uint32_t> begin(np + 1, 0);
  for (const auto& p : polys)
    for (std::size_t v : p) ++begin[v + 1];
  for (std::size_t i = 0; i < np; ++i) begin[i + 1] += begin[i];
  // every entry written once below: no zeroing pass over the largest array
  const std::unique_ptr<Corner[]> corner(new Corner[nc]);
  {
    std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1);
    const std::size_t nf = polys.size();
    for (std::size_t f = 0; f < nf; ++f) {
      // in a file of random order every write below misses the caches: the
      // counters and the slots of faces ahead are asked of memory early (a
      // slot's address may be off by the corners filled meanwhile: only advice)
#if defined(__GNUC__)
      if (f + 16 < nf)
        for (std::size_t v : polys[f + 16]) __builtin_prefetch(&fill[v]);
      if (f + 8 < nf)
        for (std::size_t v : polys[f + 8]) __builtin_prefetch(&corner[fill[v]], 1);
#endif
      const auto& p = polys[f];
      for (std::uint32_t k = 0; k < 3; ++k)
        corner[fill[p[k]]++] = {std::uint32_t(p[(k + 1) % 3]), std::uint32_t(p[(k + 2) % 3]), std::uint32_t(3 * f + k)};
    }
  }
  // a vertex of at most this many corners searches them one by one
  constexpr std::size_t small = 16;
  auto find_from = [](const Corner* first, const Corner* last, std::uint32_t u) -> const Corner* {
    if (std::size_t(last - first) <= small) {
      for (const Corner* c = first; c != last; ++c)
        if (c->from == u) return c;
      return nullptr;
    }
    const Corner* c = std::lower_bound(first, last, u, [](const Corner& x, std::uint32_t w) { return x.from < w; });
    return c != last && c->from == u ? c : nullptr;
  };
  // The twin of corner v -> b is found at v too, where the memory is at hand:
  // the face with edge b -> v has its corner at v with link edge x -> b, and
  // in that face the corner before v's is b's (the edge b -> v).
  auto corner_before = [](std::uint32_t c) { return c % 3 == 0 ? c + 2 : c - 1; };
  std::vector<std::uint32_t> twin(nc);  // each corner's entry written once
  std::vector<std::pair<std::uint32_t, std::uint32_t>> tos;  // (to, id), sorted, at a vertex of many corners
  std::vector<const Corner*> before;  // at the vertex, by corner
  constexpr std::size_t ahead = 16;  // corners: a twin's entry asked of memory this early
  for (std::size_t v = 0; v < np; ++v) {
    Corner* const first = corner.get() + begin[v];
    Corner* const last = corner.get() + begin[v + 1];
    const std::size_t n = std::size_t(last - first);
    if (n == 0) continue;  // isolated vertex: kept, never moved
    // by b, ties by face (one corner per face at v: by id)
    auto by_from = [](const Corner& x, const Corner& y) { return x.from != y.from ? x.from < y.from : x.id < y.id; };
    if (n <= small) {
      for (Corner* c = first + 1; c != last; ++c)
        for (Corner* d = c; d != first && by_from(*d, d[-1]); --d) std::swap(*d, d[-1]);
    } else {
      std::sort(first, last, by_from);
    }
    for (const Corner* c = first; c + 1 < last; ++c)
      if (c->from == c[1].from)
        throw Bad_input("faces " + std::to_string(c->id / 3) + " and " + std::to_string(c[1].id / 3) +
                        " both run along edge " + std::to_string(v) + "-" + std::to_string(c->from) +
                        " in the same direction (inconsistent orientation, a duplicate face, or a "
                        "non-manifold edge)");
    // the corner at v whose link edge ends at u, or null
    auto find_to = [&](std::uint32_t u) -> const Corner* {
      if (n <= small) {
        for (const Corner* d = first; d != last; ++d)
          if (d->to == u) return d;
        return nullptr;
      }
      const auto it = std::lower_bound(tos.begin(), tos.end(), std::make_pair(u, std::uint32_t(0)));
      return it != tos.end() && it->first == u ? first + it->second : nullptr;
    };
    if (n > small) {
      tos.clear();
      for (const Corner* c = first; c != last; ++c) tos.emplace_back(c->to, std::uint32_t(c - first));
      std::sort(tos.begin(), tos.end());
    }
    // each corner's predecessor in the fan: the corner whose link edge ends
    // where its own starts, or null; the first without one (an open fan's
    // start) starts the walk, else any
    before.resize(n);
    std::uint32_t start = first->from;
    bool open = false;
    for (std::size_t i = 0; i < n; ++i) {
      before[i] = find_to(first[i].from);
      if (!before[i] && !open) {
        start = first[i].from;
        open = true;
      }
    }
    std::size_t walked = 0;
    std::uint32_t cur = start;
    while (walked <= n) {
      const Corner* c = find_from(first, last, cur);
      if (!c) break;
      cur = c->to;
      ++walked;
      if (cur == start) break;
    }
    if (walked != n) {
      // two faces whose edges into v come from one vertex u run along u -> v
      // in the same direction: a fault of orientation (a Moebius strip), not
      // of the fan, which vertex u would report as such (found in the sorted
      // `tos` at a vertex of many corners: a hostile file's fan of 10^5 stays linear)
      auto same_direction = [&](const Corner* c, const Corner* d) {
        throw Bad_input("faces " + std::to_string(c->id / 3) + " and " + std::to_string(d->id / 3) +
                        " both run along edge " + std::to_string(c->to) + "-" + std::to_string(v) +
                        " in the same direction (inconsistent orientation, a duplicate face, or a "
                        "non-manifold edge)");
      };
      if (n <= small) {
        for (const Corner* c = first; c != last; ++c)
          for (const Corner* d = c + 1; d != last; ++d)
            if (c->to == d->to) same_direction(c, d);
      } else {
        for (std::size_t i = 0; i + 1 < tos.size(); ++i)
          if (tos[i].first == tos[i + 1].first) same_direction(first + tos[i].second, first + tos[i + 1].second);
      }
      throw Bad_input("vertex " + std::to_string(v) + " is non-manifold (its faces form " +
                      "more than one fan)");
    }
    for (std::size_t i = 0; i < n; ++i) {
#if defined(__GNUC__)
      if (begin[v] + i + ahead < nc) __builtin_prefetch(&twin[first[i + ahead].id], 1);
#endif
      twin[first[i].id] = before[i] ? corner_before(before[i]->id) : no_twin;
    }
  }
  return twin;
}

/// The formats read (and written), by lower-case file extension.
inline bool supported_extension(const std::string& e) {
  return e == "off" || e == "obj" || e == "ply" || e == "stl" || e == "ts";
}

/// Parses `bytes` as the format of extension `ext` (one of supported_extension).
/// A text file that starts with a UTF-8 byte-order mark is refused by name (a
/// binary STL's free header may start with those bytes).
inline Soup parse(const std::string& ext, std::string_view bytes) {
  const bool bom = bytes.substr(0, 3) == "\xEF\xBB\xBF";
  if (bom && !(ext == "stl" && bytes.size() >= 84 && bytes.size() == 84 + 50 * std::size_t(stl_header_count(bytes))))
    throw Bad_input("the file starts with a UTF-8 byte-order mark (bytes EF BB BF), which the format does not allow; "
                    "save it without one");
  if (ext == "ply") return parse_ply(bytes);  // names CR line ends itself, in its header only
  try {
    if (ext == "off") return parse_off(bytes);
    if (ext == "obj") return parse_obj(bytes);
    if (ext == "stl") return parse_stl(bytes);
    if (ext == "ts") return parse_ts(bytes);
  } catch (const Bad_input& e) {
    // a text read as one long line fails somewhere: the cause, not only the symptom
    const std::string hint = ext == "stl" && bytes.size() >= 84 && bytes.size() == 84 + 50 * std::size_t(stl_header_count(bytes))
                                 ? std::string()  // a binary STL's bytes say nothing of lines
                                 : detail::cr_alone_hint(bytes);
    if (hint.empty()) throw;
    throw Bad_input(e.what() + hint);
  }
  throw Bad_input("unknown mesh format '." + ext + "' (reads .off .obj .ply .stl .ts)");
}

}  // namespace renka_io

#endif
