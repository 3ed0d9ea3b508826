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
/// The tag and the (empty) value of the link that heads every pack of ours.
enum renka_pack_t { renka_pack_tag };
struct Pack_head {};
}  // namespace internal_np
}  // namespace Renka

namespace CGAL {
/// A pack of ours is CGAL's own type, `CGAL::Named_function_parameters`, with
/// a link of our tag at its head. That link's type, this specialisation, has a
/// member for each of CGAL's names and ours, and each of them returns the
/// pack with the new parameter behind a new head: chains mix CGAL's names
/// and ours in any order, and a CGAL function takes the pack as it takes its
/// own, as a temporary or held in a variable. CGAL's lookup passes over the
/// heads (their tag is asked for by nobody).
template <typename Base>
struct Named_function_parameters<Renka::internal_np::Pack_head, Renka::internal_np::renka_pack_t, Base>
    : internal_np::Named_params_impl<Renka::internal_np::Pack_head, Renka::internal_np::renka_pack_t, Base> {
  typedef internal_np::Named_params_impl<Renka::internal_np::Pack_head, Renka::internal_np::renka_pack_t, Base>
      base;                                  ///< CGAL's link type
  typedef Named_function_parameters self;  ///< this pack's type
  /// This pack with the parameter `k` of tag `Tag` added, headed anew.
  template <typename K, typename Tag>
  using with = Named_function_parameters<Renka::internal_np::Pack_head, Renka::internal_np::renka_pack_t,
                                         Named_function_parameters<K, Tag, self>>;

  /// The empty pack (only as the end of a chain).
  Named_function_parameters() : base(Renka::internal_np::Pack_head()) {}
  /// The pack `rest` headed.
  explicit Named_function_parameters(const Base& rest) : base(Renka::internal_np::Pack_head(), rest) {}
  /// The same pack (it is CGAL's type already; kept for code that called it).
  const self& cgal() const { return *this; }

#define CGAL_add_named_parameter(X, Y, Z)                                           \
  template <typename K>                                                             \
  with<K, internal_np::X> Z(const K& k) const {                                    \
    return with<K, internal_np::X>(Named_function_parameters<K, internal_np::X, self>(k, *this)); \
  }
#ifndef RENKA_DOXYGEN  // the documentation does not list CGAL's names
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#endif
#undef CGAL_add_named_parameter

#define RENKA_MEMBER(N)                                                                  \
  template <typename K>                                                                  \
  with<K, Renka::internal_np::N##_t> N(const K& k) const {                               \
    return with<K, Renka::internal_np::N##_t>(Named_function_parameters<K, Renka::internal_np::N##_t, self>(k, *this)); \
  }
  RENKA_OWN_NAMED_PARAMETERS(RENKA_MEMBER)
#undef RENKA_MEMBER

  /// This pack with the seed paper's exact rules added (see Renka::parameters::seed_settings()).
  auto seed_settings() const {
    return feature_detection(Renka::Feature_detection::structure_tensor)
        .do_project(false)
        .use_safety_constraints(false)
        .protect_smallest_angle(false)
        .local_step_cap(false)
        .flip_guard(Renka::Flip_guard::seed)
        .lift_iterations(0)
        .stall_iterations(0);
  }
};
}  // namespace CGAL

namespace Renka {

/// A pack of ours whose links behind the head are `Base` (see the specialisation above).
template <typename Base = CGAL::internal_np::No_property>
using Named_parameters = CGAL::Named_function_parameters<internal_np::Pack_head, internal_np::renka_pack_t, Base>;

namespace parameters {

using Default_named_parameters = Named_parameters<>;

/// The empty pack: every parameter takes its default.
inline Default_named_parameters default_values() { return Default_named_parameters(); }

#define CGAL_add_named_parameter(X, Y, Z) \
  template <typename K>                   \
  auto Z(const K& k) {                    \
    return default_values().Z(k);         \
  }
#ifndef RENKA_DOXYGEN  // the documentation does not list CGAL's names
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#endif
#undef CGAL_add_named_parameter

#define RENKA_FREE(N)             \
  template <typename K>           \
  auto N(const K& k) {            \
    return default_values().N(k); \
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
