// renka-render: draws a mesh file as a flat-shaded picture with its edges,
// without display or GPU: orthographic projection, painter's algorithm, SVG;
// PNG through rsvg-convert (Debian's librsvg2-bin), run without a shell.
//
//   renka-render INPUT OUTPUT.svg|OUTPUT.png [--view AZ EL] [--color none|category|quality|density]
//                [--size W] [--title TEXT] [--no-edges] [--up x|y|z]
#include "mesh_io.h"

#include <Renka/density.h>
#include <Renka/categorize_vertices.h>
#include <Renka/internal/measures.h>
#include <Renka/version.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>
#include <csignal>
#include <sys/wait.h>
#include <unistd.h>
#if defined(__linux__)
#include <sys/prctl.h>
#endif

namespace {

using renka_cli::Mesh;
using Renka::internal::Vec3;
using V = Mesh::Vertex_index;

struct Options {
  std::string input, output, color = "none", title;
  double az = 30, el = 20;
  int size = 800;
  bool edges = true;
  char up = 'z';
};

struct Rgb {
  double r, g, b;
};

Rgb ramp(double t) {  // 0 red, 0.5 yellow, 1 green
  t = std::clamp(t, 0.0, 1.0);
  return t < 0.5 ? Rgb{0.85, 0.2 + 1.3 * t, 0.15} : Rgb{0.85 - 1.4 * (t - 0.5), 0.85, 0.15 + 0.3 * (t - 0.5)};
}

Rgb heat(double t) {  // 0 blue, 1 red
  t = std::clamp(t, 0.0, 1.0);
  return {0.15 + 0.75 * t, 0.3 + 0.4 * (1 - std::abs(2 * t - 1)), 0.9 - 0.75 * t};
}

std::string hex(const Rgb& c, double shade) {
  char buf[8];
  auto u = [&](double x) { return int(std::clamp(x * shade, 0.0, 1.0) * 255.0 + 0.5); };
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", u(c.r), u(c.g), u(c.b));
  return buf;
}

std::string xml_escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

/// The legend under the picture: what the colours of --color mean.
std::string legend(const Options& o, double top, double log_dmin, double log_dmax) {
  std::ostringstream s;
  s.precision(2);
  s << std::fixed;
  const double font = 0.025 * o.size, y = top + 0.035 * o.size, x0 = 0.05 * o.size;
  auto text = [&](double x, const std::string& t) {
    s << "<text x=\"" << x << "\" y=\"" << y << "\" font-family=\"sans-serif\" font-size=\"" << font << "\">" << t
      << "</text>\n";
  };
  if (o.color == "category") {
    const double r = std::max(1.5, 2.5 * o.size / 800.0);
    double x = x0;
    for (const auto& [label, fill, radius] : {std::tuple{"smooth (unmarked)", "#c7ccd6", 2.0 * r}, {"crease", "#20a040", r},
                                              {"corner", "#e02020", 1.6 * r}}) {
      s << "<circle cx=\"" << x << "\" cy=\"" << y - 0.35 * font << "\" r=\"" << radius << "\" fill=\"" << fill
        << "\" stroke=\"#303030\" stroke-width=\"0.3\"/>\n";
      text(x + 2.5 * r + 0.3 * font, label);
      x += 0.22 * o.size;
    }
    return s.str();
  }
  // a colour bar of 20 steps with its two ends labelled
  const bool quality = o.color == "quality";
  auto number = [](double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", x);
    return std::string(b);
  };
  text(x0, quality ? "smallest angle 0" : "curvature density " + number(std::exp(log_dmin)));
  const double bar0 = x0 + (quality ? 0.22 : 0.34) * o.size, w = 0.4 * o.size / 20, h = 0.6 * font;
  for (int k = 0; k < 20; ++k) {
    const double t = (k + 0.5) / 20;
    s << "<rect x=\"" << bar0 + k * w << "\" y=\"" << y - h << "\" width=\"" << w + 0.5 << "\" height=\"" << h
      << "\" fill=\"" << hex(quality ? ramp(t) : heat(t), 1.0) << "\"/>\n";
  }
  text(bar0 + 20 * w + 0.3 * font, quality ? "60 degrees" : number(std::exp(log_dmax)) + " (log scale)");
  return s.str();
}

const char* const usage_text =
    "usage: renka-render INPUT OUTPUT.svg|OUTPUT.png [options]\n"
    "  --view AZ EL      azimuth and elevation of the view, degrees (default 30 20)\n"
    "  --color C         none | category | quality | density (default none); a legend says what the colours mean\n"
    "  --size W          width in pixels (default 800; 100 to 10000)\n"
    "  --title TEXT      a title above the picture\n"
    "  --no-edges        faces only\n"
    "  --up x|y|z        the axis drawn upwards (default z)\n"
    "  --help, --version\n"
    "an option's value may also follow '=': --size=400\n"
    "exit status: 0 success, 1 usage error, 2 bad input, 3 the picture cannot be written\n";

/// A picture's width: at least this, so that the title and legend fit; at
/// most that, so that the PNG's pixels (4 bytes each) stay within some
/// hundreds of megabytes.
constexpr int min_size = 100, max_size = 10000;

/// Runs rsvg-convert on the SVG file `svg`, its PNG written to the descriptor
/// `png` (its standard output), without a shell, so that no name can be read
/// as a command; "" on success, else why not. A signal that ends the
/// renderer meanwhile ends rsvg-convert too (renka_cli::running_child): the
/// signals wait while the child starts, and the child takes their default
/// actions back before it runs, so that no signal finds it halfway, with the
/// renderer's handler, which would remove the renderer's temporaries.
std::string convert_to_png(const std::string& svg, int png) {
  sigset_t all, before;
  ::sigfillset(&all);
  ::sigprocmask(SIG_BLOCK, &all, &before);
  [[maybe_unused]] const pid_t parent = ::getpid();
  const pid_t child = ::fork();
  if (child == 0) {
    for (int sig : renka_cli::cleanup_signals) ::signal(sig, SIG_DFL);
#if defined(__linux__)
    // and a renderer killed outright (SIGKILL, which no handler sees) ends it too
    if (::prctl(PR_SET_PDEATHSIG, SIGTERM) != 0 || ::getppid() != parent) ::_exit(126);
#endif
    ::sigprocmask(SIG_SETMASK, &before, nullptr);
    if (::dup2(png, STDOUT_FILENO) < 0) ::_exit(126);
    const char* argv[] = {"rsvg-convert", svg.c_str(), nullptr};
    ::execvp(argv[0], const_cast<char* const*>(argv));
    ::_exit(errno == ENOENT ? 127 : 126);
  }
  const int fork_error = errno;
  if (child > 0) renka_cli::running_child = child;
  ::sigprocmask(SIG_SETMASK, &before, nullptr);
  if (child < 0) return std::string("cannot start rsvg-convert: ") + std::strerror(fork_error);
  int status = 0, wait_error = 0;
  while (!wait_error && ::waitpid(child, &status, 0) < 0)
    if (errno != EINTR) wait_error = errno;
  renka_cli::running_child = 0;
  if (wait_error) return std::string("cannot wait for rsvg-convert: ") + std::strerror(wait_error);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) return "rsvg-convert is not installed (Debian's librsvg2-bin)";
  if (WIFSIGNALED(status)) return "rsvg-convert was killed by signal " + std::to_string(WTERMSIG(status));
  return "rsvg-convert failed (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
}

int usage(const std::string& why) {
  std::cerr << "renka-render: " << why << " (renka-render --help lists the options)\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  std::vector<std::string> pos;
  const std::vector<std::string> args = renka_cli::split_arguments(argc, argv);
  const int n = int(args.size());
  try {  // the values parse_double and parse_int refuse
    for (int i = 0; i < n; ++i) {
      const std::string& a = args[i];
      auto need = [&](int k) { return i + k < n; };
      if (a == "--help" || a == "-h") { std::cout << usage_text; return 0; }
      else if (a == "--version") { std::cout << "renka-render " << RENKA_VERSION << "\n"; return 0; }
      else if (a == "--view" && need(2)) {
        o.az = renka_cli::parse_double(a, args[++i].c_str());
        o.el = renka_cli::parse_double(a, args[++i].c_str());
      } else if (a == "--color" && need(1)) o.color = args[++i];
      else if (a == "--size" && need(1)) o.size = renka_cli::parse_int(a, args[++i].c_str(), min_size, max_size);
      else if (a == "--title" && need(1)) {
        o.title = args[++i];
        // XML 1.0 admits no control character but tab, line feed and carriage return
        for (unsigned char c : o.title)
          if ((c < 32 && c != '\t' && c != '\n' && c != '\r') || c == 127) return usage("--title holds a control character");
      } else if (a == "--no-edges") o.edges = false;
      else if (a == "--up" && need(1)) {
        const std::string& u = args[++i];
        if (u != "x" && u != "y" && u != "z") return usage("--up needs x, y or z, got '" + u + "'");
        o.up = u[0];
      } else if (!a.empty() && a[0] == '-') return usage("unknown or incomplete option '" + a + "'");
      else pos.push_back(a);
    }
  } catch (const renka_cli::Usage_error& e) {
    return usage(e.what());
  }
  if (pos.size() != 2) return usage("expected INPUT and OUTPUT");
  o.input = pos[0];
  o.output = pos[1];
  const std::string ext = renka_cli::lower_extension(o.output);
  if (ext != "svg" && ext != "png") return usage("OUTPUT must end in .svg or .png");
  if (o.color != "none" && o.color != "category" && o.color != "quality" && o.color != "density")
    return usage("unknown colouring '" + o.color + "'");
  Mesh mesh;
  try {
    renka_cli::read_mesh(o.input, mesh);
  } catch (const renka_cli::Bad_input& e) {
    std::cerr << "renka-render: " << o.input << ": " << e.what() << "\n";
    return 2;
  }

  // per-vertex colours: the categories smooth_mesh starts from, densities from
  // the curvature estimate
  std::vector<int> category(mesh.number_of_vertices(), 0);
  std::vector<double> density(mesh.number_of_vertices(), 1.0);
  if (o.color == "category") {
    auto cat = mesh.add_property_map<V, Renka::Vertex_category>("v:cat", Renka::Vertex_category::fixed).first;
    Renka::categorize_vertices(mesh, cat);
    for (V v : mesh.vertices()) category[v.idx()] = int(cat[v]);
    mesh.remove_property_map(cat);
  } else if (o.color == "density") {
    auto d = mesh.add_property_map<V, double>("v:d", 1.0).first;
    Renka::curvature_density(mesh, d);
    for (V v : mesh.vertices()) density[v.idx()] = d[v];
  }

  // camera: direction from azimuth and elevation (z up), orthographic
  const double deg = 3.14159265358979323846 / 180.0;
  const Vec3 dir(std::cos(o.el * deg) * std::cos(o.az * deg), std::cos(o.el * deg) * std::sin(o.az * deg),
                 std::sin(o.el * deg));
  const Vec3 right = Renka::internal::norm(Renka::internal::cross(Vec3(0, 0, 1), dir)) > 1e-9
                         ? (1.0 / Renka::internal::norm(Renka::internal::cross(Vec3(0, 0, 1), dir))) *
                               Renka::internal::cross(Vec3(0, 0, 1), dir)
                         : Vec3(1, 0, 0);
  const Vec3 up = Renka::internal::cross(dir, right);
  // the picture is made of the points centred on their box and divided by
  // its largest half side, each step without overflow (the readers refuse a
  // coordinate that is not finite): at 1e308 the sides and normals became
  // infinite and the picture NaN; at 1e-308 the normals rounded to zero
  Renka::internal::Box3 box;
  for (V v : mesh.vertices()) box.add(Vec3(mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z()));
  const Vec3 mid = 0.5 * box.lo + 0.5 * box.hi, halves = 0.5 * box.hi - 0.5 * box.lo;
  double half = std::fmax(halves.x, std::fmax(halves.y, halves.z));
  if (!(half > 0)) half = 1;  // a single point, or none
  auto framed = [&](const Mesh::Point& p) {
    return Vec3((p.x() - mid.x) / half, (p.y() - mid.y) / half, (p.z() - mid.z) / half);
  };
  std::vector<Vec3> P(mesh.number_of_vertices());
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (V v : mesh.vertices()) {
    const Vec3 p = framed(mesh.point(v));
    // the model's up axis becomes z: a rotation, so normals and lighting stay right
    const Vec3 q = o.up == 'y' ? Vec3(p.x, -p.z, p.y) : o.up == 'x' ? Vec3(p.y, p.z, p.x) : p;
    P[v.idx()] = Vec3(Renka::internal::dot(q, right), -Renka::internal::dot(q, up), Renka::internal::dot(q, dir));
    xmin = std::min(xmin, P[v.idx()].x); xmax = std::max(xmax, P[v.idx()].x);
    ymin = std::min(ymin, P[v.idx()].y); ymax = std::max(ymax, P[v.idx()].y);
  }
  const double margin = 0.04, title_h = o.title.empty() ? 0.0 : 0.06, legend_h = o.color == "none" ? 0.0 : 0.06;
  const double span = std::max(xmax - xmin, ymax - ymin);
  const double scale = span > 0 ? o.size * (1 - 2 * margin) / span : 1.0;
  const double picture_h = (ymax - ymin) * scale + 2 * margin * o.size + title_h * o.size;
  const double height = picture_h + legend_h * o.size;
  auto X = [&](const Vec3& q) { return margin * o.size + (q.x - xmin) * scale + 0.5 * (o.size * (1 - 2 * margin) - (xmax - xmin) * scale); };
  auto Y = [&](const Vec3& q) { return (margin + title_h) * o.size + (q.y - ymin) * scale; };

  double dmin = 1e300, dmax = -1e300;
  for (double d : density) { dmin = std::min(dmin, std::log(d)); dmax = std::max(dmax, std::log(d)); }

  struct Item {
    double depth;
    std::string svg;
  };
  std::vector<Item> items;
  const double stroke = std::max(0.2, 0.6 * o.size / 800.0 * std::min(1.0, 40.0 / std::sqrt(double(mesh.number_of_faces()) + 1)));
  for (auto f : mesh.faces()) {
    V vs[3];
    int k = 0;
    for (V v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) vs[k++] = v;
    const Vec3 &a = P[vs[0].idx()], &b = P[vs[1].idx()], &c = P[vs[2].idx()];
    const Vec3 A = framed(mesh.point(vs[0])), B = framed(mesh.point(vs[1])), C = framed(mesh.point(vs[2]));
    // lighting from the camera in the rotated frame: rotate the normal alike
    auto rot = [&](const Vec3& q) {
      return o.up == 'y' ? Vec3(q.x, -q.z, q.y) : o.up == 'x' ? Vec3(q.y, q.z, q.x) : q;
    };
    const Vec3 normal = rot(Renka::internal::cross(B - A, C - A));
    const double ln = Renka::internal::norm(normal);
    const double lambert = ln > 0 ? std::abs(Renka::internal::dot(normal, dir)) / ln : 0.0;
    const double shade = 0.35 + 0.65 * lambert;
    Rgb base{0.78, 0.80, 0.84};
    if (o.color == "quality") {
      const auto t = Renka::internal::measure_triangle(A, B, C);
      base = ramp(Renka::internal::corner_angle_degrees(A, B, C, t.smallest_corner) / 60.0);
    } else if (o.color == "density") {
      const double t = dmax > dmin ? ((std::log(density[vs[0].idx()]) + std::log(density[vs[1].idx()]) +
                                       std::log(density[vs[2].idx()])) / 3 - dmin) / (dmax - dmin)
                                   : 0.5;
      base = heat(t);
    }
    std::ostringstream s;
    s.precision(2);
    s << std::fixed << "<polygon points=\"" << X(a) << "," << Y(a) << " " << X(b) << "," << Y(b) << " " << X(c) << ","
      << Y(c) << "\" fill=\"" << hex(base, shade) << "\"";
    if (o.edges) s << " stroke=\"#303030\" stroke-width=\"" << stroke << "\" stroke-linejoin=\"round\"";
    s << "/>\n";
    // painter's algorithm: larger depth along dir is nearer the camera
    items.push_back({(a.z + b.z + c.z) / 3.0, s.str()});
  }
  if (o.color == "category") {
    const double r = std::max(1.5, 2.5 * o.size / 800.0);
    for (V v : mesh.vertices()) {
      const int c = category[v.idx()];
      if (c != 1 && c != 2) continue;
      std::ostringstream s;
      s.precision(2);
      s << std::fixed << "<circle cx=\"" << X(P[v.idx()]) << "\" cy=\"" << Y(P[v.idx()]) << "\" r=\"" << (c == 2 ? 1.6 * r : r)
        << "\" fill=\"" << (c == 2 ? "#e02020" : "#20a040") << "\"/>\n";
      items.push_back({P[v.idx()].z + 1e-6 * span, s.str()});
    }
  }
  std::stable_sort(items.begin(), items.end(), [](const Item& x, const Item& y) { return x.depth < y.depth; });

  // the picture through exclusively created temporaries beside OUTPUT,
  // renamed into place (renka_cli::Atomic_file): a planted file or link is
  // never written through, and a run that fails or is killed leaves none
  auto write_svg = [&](std::ostream& out) {
    out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << o.size << "\" height=\"" << int(height)
        << "\" viewBox=\"0 0 " << o.size << " " << int(height) << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    if (!o.title.empty())
      out << "<text x=\"" << o.size / 2 << "\" y=\"" << 0.055 * o.size
          << "\" font-family=\"sans-serif\" font-size=\"" << 0.035 * o.size << "\" text-anchor=\"middle\">"
          << xml_escaped(o.title) << "</text>\n";
    for (const auto& it : items) out << it.svg;
    if (legend_h > 0) out << legend(o, picture_h, dmin, dmax);
    out << "</svg>\n";
    return bool(out);
  };
  renka_cli::install_cleanup();
  try {
    renka_cli::Atomic_file picture(o.output, 0);
    if (ext == "svg") {
      picture.finish(write_svg(picture.stream()));
    } else {
      // the SVG beside it, under a name of the PNG's temporary and ".svg"
      renka_cli::Atomic_file svg(picture.temporary() + ".svg", 1);
      svg.finish(write_svg(svg.stream()));
      const std::string why = convert_to_png(svg.temporary(), picture.descriptor());
      if (!why.empty()) {
        std::cerr << "renka-render: cannot write " << o.output << ": " << why << "\n";
        return 3;
      }
      picture.finish(true);
    }
    const renka_cli::Signals_held held;
    picture.commit();
  } catch (const renka_cli::Write_error& e) {
    std::cerr << "renka-render: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
