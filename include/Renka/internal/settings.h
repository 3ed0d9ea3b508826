// The options of a run, read once from the named parameters, and the
// schedule of phases they make: the one place that knows what each method runs.
#ifndef RENKA_INTERNAL_SETTINGS_H
#define RENKA_INTERNAL_SETTINGS_H

#include <Renka/internal/densities.h>
#include <Renka/internal/relocation.h>
#include <Renka/parameters.h>
#include <Renka/types.h>

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace Renka {
namespace internal {

/// Angle-based iterations after the main phase when `angle_iterations` is not
/// given: 5 after hybrid's area phase, none after a density method.
inline int default_angle_iterations(Method m) { return m == Method::hybrid ? 5 : 0; }

/// Iterations of the worst-triangle stage when `lift_iterations` is not given:
/// 10 after the methods that aim at angles (hybrid, angle-based), none after
/// the others, whose aims (equal areas, a grading, the seed's baselines) a
/// max-min move would not serve.
inline int default_lift_iterations(Method m) { return m == Method::hybrid || m == Method::angle_based ? 10 : 0; }

/// Every option of smooth_mesh, with its default. The defaults here are the
/// ones documented at smooth_mesh() and are checked against it by a test;
/// the command-line tool takes its defaults from here too.
struct Settings {
  Method method = Method::hybrid;
  int number_of_iterations = 30;
  int sweeps_per_iteration = 2;
  std::optional<int> angle_iterations;  // none: default_angle_iterations(method)
  double max_step = 0.05;
  double convergence_tolerance = 0.005;
  double feature_epsilon = 2.0;
  double feature_eta = 2.0;
  Feature_detection feature_detection = Feature_detection::sharp_edges;
  double sharp_angle = 60.0;  // degrees between the normals of an edge's faces
  bool do_project = true;
  bool preserve_volume = false;
  bool use_Delaunay_flips = true;
  bool use_safety_constraints = true;
  bool protect_smallest_angle = true;
  bool local_step_cap = true;
  Flip_guard flip_guard = Flip_guard::dihedral;
  double flip_dihedral_bound = 28.0;
  int number_of_threads = 1;
  std::optional<int> lift_iterations;  // none: default_lift_iterations(method)
  int stall_iterations = 8;  // a phase ends after this many iterations without progress (0: never)
  bool check_validity = false;
  std::optional<std::pair<double, double>> density_bounds;  // none: per method, see density.h

  /// Vertices move on the input surface: do_project, unless preserve_volume,
  /// whose exact volume property a projection would break.
  bool projects() const { return do_project && !preserve_volume; }

  bool density_method() const {
    return method == Method::curvature_density || method == Method::feature_size_density;
  }
};

/// `x`, the value of the int parameter `name`, as an int: std::invalid_argument
/// for a number that is not whole or lies beyond int (number_of_iterations(1e10)
/// overflowed into "must be >= 0", and 2.9 ran 2 iterations); a bool does not
/// compile (number_of_iterations(true) ran one iteration).
template <typename V>
int whole_number(const V& x, const char* name) {
  static_assert(!std::is_same_v<V, bool>,
                "Renka::smooth_mesh: a count parameter (number_of_iterations, sweeps_per_iteration, ...) given a bool");
  bool whole = true;
  if constexpr (std::is_floating_point_v<V>)  // against 2^31 exactly: float(INT_MAX) rounds up to it
    whole = double(x) >= -2147483648.0 && double(x) < 2147483648.0 && x == std::trunc(x);
  else if constexpr (std::is_integral_v<V> && !std::is_same_v<V, bool>) {
    if constexpr (std::is_signed_v<V> && sizeof(V) > sizeof(int))
      whole = x >= V(std::numeric_limits<int>::min()) && x <= V(std::numeric_limits<int>::max());
    else if constexpr (!std::is_signed_v<V> && sizeof(V) >= sizeof(int))
      whole = x <= V(std::numeric_limits<int>::max());
  }
  if (!whole) {
    std::ostringstream text;
    text.precision(17);
    text << "Renka::smooth_mesh: " << name << " must be a whole number within int's range, not " << x;
    throw std::invalid_argument(text.str());
  }
  return int(x);
}

/// `value` = the parameter `tag` of `np` (`name`) when given, converted to T
/// (checked by whole_number for an int).
template <typename NP, typename Tag, typename T>
void read_parameter(const NP& np, Tag tag, T& value, const char* name) {
  const auto given = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, tag), value);
  if constexpr (std::is_same_v<T, int>) value = whole_number(given, name);
  else value = T(given);
}

template <typename NP>
Settings read_settings(const NP& np) {
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  Settings s;
  read_parameter(np, CGAL::internal_np::number_of_iterations, s.number_of_iterations, "number_of_iterations");
  read_parameter(np, CGAL::internal_np::use_Delaunay_flips, s.use_Delaunay_flips, "use_Delaunay_flips");
  read_parameter(np, CGAL::internal_np::use_safety_constraints, s.use_safety_constraints, "use_safety_constraints");
  read_parameter(np, CGAL::internal_np::do_project, s.do_project, "do_project");
#define RENKA_READ_SETTING(N) read_parameter(np, internal_np::N##_tag, s.N, #N);
  RENKA_SETTING_PARAMETERS(RENKA_READ_SETTING)
#undef RENKA_READ_SETTING
  // the optional ones: their defaults depend on the method
  if constexpr (!is_default_parameter<NP, internal_np::angle_iterations_t>::value)
    s.angle_iterations = whole_number(get_parameter(np, internal_np::angle_iterations_tag), "angle_iterations");
  if constexpr (!is_default_parameter<NP, internal_np::lift_iterations_t>::value)
    s.lift_iterations = whole_number(get_parameter(np, internal_np::lift_iterations_tag), "lift_iterations");
  if constexpr (!is_default_parameter<NP, internal_np::density_bounds_t>::value) {
    const auto b = get_parameter(np, internal_np::density_bounds_tag);
    s.density_bounds = std::make_pair(double(b.first), double(b.second));
  }
  return s;
}

/// Refuses options out of range, whatever the method.
inline void check_settings(const Settings& s) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("Renka::smooth_mesh: " + what); };
  if (s.number_of_iterations < 0) fail("number_of_iterations must be >= 0");
  if (s.sweeps_per_iteration < 1) fail("sweeps_per_iteration must be >= 1");
  if (s.angle_iterations && *s.angle_iterations < 0) fail("angle_iterations must be >= 0");
  if (!(s.max_step > 0) || !std::isfinite(s.max_step)) fail("max_step must be positive and finite");
  if (!(s.convergence_tolerance >= 0)) fail("convergence_tolerance must be >= 0");
  if (!(s.feature_epsilon >= 0) || !(s.feature_eta >= 0)) fail("feature_epsilon and feature_eta must be >= 0");
  if (!(s.flip_dihedral_bound >= 0)) fail("flip_dihedral_bound must be >= 0");
  if (!(s.sharp_angle >= 0 && s.sharp_angle <= 180)) fail("sharp_angle must be in [0, 180]");
  if (s.number_of_threads < 0) fail("number_of_threads must be >= 0");
  if (s.lift_iterations && *s.lift_iterations < 0) fail("lift_iterations must be >= 0");
  if (s.stall_iterations < 0) fail("stall_iterations must be >= 0");
  // an enum holds any value of its underlying type (a cast, memory from elsewhere)
  if (int(s.method) < int(Method::laplacian) || int(s.method) > int(Method::feature_size_density))
    fail("method is not a Renka::Method (" + std::to_string(int(s.method)) + ")");
  if (int(s.feature_detection) < int(Feature_detection::sharp_edges) ||
      int(s.feature_detection) > int(Feature_detection::shape_weighted))
    fail("feature_detection is not a Renka::Feature_detection (" + std::to_string(int(s.feature_detection)) + ")");
  if (int(s.flip_guard) < int(Flip_guard::seed) || int(s.flip_guard) > int(Flip_guard::dihedral))
    fail("flip_guard is not a Renka::Flip_guard (" + std::to_string(int(s.flip_guard)) + ")");
#ifndef CGAL_LINKED_WITH_TBB
  if (s.number_of_threads != 1)
    fail("number_of_threads other than 1 needs TBB (link CGAL::TBB_support, which defines CGAL_LINKED_WITH_TBB)");
#endif
  if (s.density_bounds) {
    const auto [lo, hi] = *s.density_bounds;
    if (!valid_density_bounds(lo, hi)) fail("density_bounds must satisfy 0 < min <= max, min finite");
  }
}

/// The name of a phase in Smoothing_report::stop_reason.
inline const char* phase_name(Step_rule r, Weighting w) {
  switch (r) {
    case Step_rule::laplacian: return "Laplacian";
    case Step_rule::sodt: return "S-ODT";
    case Step_rule::lift: return "worst-triangle stage";
    default: return w == Weighting::uniform ? "uniform area" : (w == Weighting::angle ? "angle-based" : "density");
  }
}

/// One phase of a run: `iterations` outer iterations of one step rule and
/// weighting; with `from_best` (and protect_smallest_angle) it starts from
/// the best iterate so far rather than the last.
struct Phase {
  Step_rule rule = Step_rule::area;
  Weighting weighting = Weighting::uniform;
  int iterations = 0;
  bool from_best = false;
};

/// The phases of a method (seed sections 2.4 and 3): hybrid is uniform area,
/// then angle-based iterations; a density method may be followed by
/// angle-based iterations too (the seed's "Var. density", Table 5), which
/// grade on from the density phase's best iterate: late density iterates can
/// be far worse (fandisk: smallest angle 19 degrees after one iteration, 8 after 30).
inline std::vector<Phase> method_phases(const Settings& s) {
  const int n = s.number_of_iterations;
  const int angle = s.angle_iterations.value_or(default_angle_iterations(s.method));
  switch (s.method) {
    case Method::laplacian: return {{Step_rule::laplacian, Weighting::uniform, n}};
    case Method::sodt: return {{Step_rule::sodt, Weighting::uniform, n}};
    case Method::angle_based: return {{Step_rule::area, Weighting::angle, n}};
    case Method::uniform_area: return {{Step_rule::area, Weighting::uniform, n}};
    case Method::hybrid: return {{Step_rule::area, Weighting::uniform, n}, {Step_rule::area, Weighting::angle, angle}};
    default: return {{Step_rule::area, Weighting::density, n}, {Step_rule::area, Weighting::angle, angle, true}};
  }
}

/// The method's phases, then the worst-triangle stage (lift_iterations, from
/// the best iterate so far) when it has iterations; none at all when
/// number_of_iterations is 0.
inline std::vector<Phase> schedule(const Settings& s) {
  if (s.number_of_iterations == 0) return {};  // the later phases start from the main one's result
  std::vector<Phase> phases = method_phases(s);
  const int lift = s.lift_iterations.value_or(default_lift_iterations(s.method));
  if (lift > 0) phases.push_back({Step_rule::lift, Weighting::uniform, lift, true});
  return phases;
}

}  // namespace internal
}  // namespace Renka

#endif
