// Named parameters: CGAL's and ours, chainable in any order.
//
//   Renka::parameters::method(Renka::Method::hybrid).number_of_iterations(10)
//   Renka::parameters::vertex_is_constrained_map(m).max_step(0.02)
//
// A plain CGAL::parameters:: chain is accepted by every function too.
#ifndef RENKA_PARAMETERS_H
#define RENKA_PARAMETERS_H

#include <Renka/types.h>

#include <CGAL/Named_function_parameters.h>

#include <type_traits>

// Our own parameters, by name N: tag type N_t, tag value N_tag, member and
// free function N. Those of RENKA_SETTING_PARAMETERS are read as they are into
// the member N of Renka::internal::Settings (internal/settings.h).
#define RENKA_SETTING_PARAMETERS(X)                                            \
  X(method) X(sweeps_per_iteration) X(max_step) X(convergence_tolerance)       \
  X(feature_epsilon) X(feature_eta) X(feature_detection) X(sharp_angle)        \
  X(preserve_volume) X(protect_smallest_angle) X(local_step_cap)               \
  X(flip_guard) X(flip_dihedral_bound) X(number_of_threads) X(check_validity)  \
  X(stall_iterations)

#define RENKA_OWN_NAMED_PARAMETERS(X)                                          \
  RENKA_SETTING_PARAMETERS(X)                                                  \
  X(angle_iterations) X(lift_iterations) X(density_bounds) X(iteration_visitor)                   \
  X(vertex_category_map) X(vertex_density_map)

namespace Renka {
namespace internal_np {
#define RENKA_DECLARE_TAG(N) enum N##_t { N##_tag };
RENKA_OWN_NAMED_PARAMETERS(RENKA_DECLARE_TAG)
#undef RENKA_DECLARE_TAG
}  // namespace internal_np

/// A CGAL named-parameter pack whose members also start our parameters, so
/// that chains mix CGAL's names and ours in any order. It is a
/// CGAL::Named_function_parameters, so a CGAL function takes it as a temporary;
/// a pack held in a variable is a better match, for CGAL's overloads that take a
/// range first, as the mesh argument than as the pack: pass `np.cgal()` then.
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_parameters : CGAL::Named_function_parameters<T, Tag, Base> {
  using cgal_base = CGAL::Named_function_parameters<T, Tag, Base>;  ///< CGAL's pack this one is
  using self = Named_parameters<T, Tag, Base>;                       ///< this pack's type

  Named_parameters() = default;
  /// This pack as CGAL's own type, for CGAL's functions (see above).
  cgal_base cgal() const { return *this; }
  /// A pack of one parameter.
  explicit Named_parameters(const T& value) : cgal_base(value) {}
  /// The parameter `value` in front of the pack `base_pack`.
  Named_parameters(const T& value, const Base& base_pack) : cgal_base(value, base_pack) {}

#define CGAL_add_named_parameter(X, Y, Z)                      \
  template <typename K>                                        \
  Named_parameters<K, CGAL::internal_np::X, self> Z(const K& k) const { \
    return Named_parameters<K, CGAL::internal_np::X, self>(k, *this); \
  }
#ifndef RENKA_DOXYGEN  // the documentation does not list CGAL's names
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#endif
#undef CGAL_add_named_parameter

#define RENKA_MEMBER(N)                                              \
  template <typename K>                                              \
  Named_parameters<K, internal_np::N##_t, self> N(const K& k) const { \
    return Named_parameters<K, internal_np::N##_t, self>(k, *this);   \
  }
  RENKA_OWN_NAMED_PARAMETERS(RENKA_MEMBER)
#undef RENKA_MEMBER

  /// This pack with the seed paper's exact rules added (see parameters::seed_settings()).
  auto seed_settings() const {
    return feature_detection(Feature_detection::structure_tensor)
        .do_project(false)
        .use_safety_constraints(false)
        .protect_smallest_angle(false)
        .local_step_cap(false)
        .flip_guard(Flip_guard::seed)
        .lift_iterations(0)
        .stall_iterations(0);
  }
};

namespace parameters {

using Default_named_parameters = Named_parameters<bool, CGAL::internal_np::all_default_t>;

/// The empty pack: every parameter takes its default.
inline Default_named_parameters default_values() { return Default_named_parameters(); }

#define CGAL_add_named_parameter(X, Y, Z)                      \
  template <typename K>                                        \
  Named_parameters<K, CGAL::internal_np::X> Z(const K& k) {    \
    return Named_parameters<K, CGAL::internal_np::X>(k);       \
  }
#ifndef RENKA_DOXYGEN  // the documentation does not list CGAL's names
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#endif
#undef CGAL_add_named_parameter

#define RENKA_FREE(N)                                        \
  template <typename K>                                      \
  Named_parameters<K, internal_np::N##_t> N(const K& k) {    \
    return Named_parameters<K, internal_np::N##_t>(k);       \
  }
RENKA_OWN_NAMED_PARAMETERS(RENKA_FREE)
#undef RENKA_FREE

/// The seed paper's exact rules, where the defaults depart from it: the plain
/// structure tensor, no projection onto the input, no safety constraints, the
/// last iterate returned, the global step cap only, the seed's flip bypass,
/// no worst-triangle stage, and no stopping on a stall.
/// Chains like any pack.
inline auto seed_settings() { return default_values().seed_settings(); }

using CGAL::parameters::choose_parameter;
using CGAL::parameters::get_parameter;
using CGAL::parameters::is_default_parameter;

}  // namespace parameters

namespace internal {
/// True for every CGAL named-parameter pack (ours derive from CGAL's).
template <typename T>
struct is_named_parameters {
 private:
  template <typename A, typename B, typename C>
  static std::true_type test(const CGAL::Named_function_parameters<A, B, C>*);
  static std::false_type test(...);

 public:
  static constexpr bool value = decltype(test(std::declval<const T*>()))::value;
};
}  // namespace internal

}  // namespace Renka

#endif
