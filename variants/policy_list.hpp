#pragma once
// A policy axis declared as a compile-time list of policy types (docs/design.md §2): every type
// carries its name `kName` and a one-line `kDoc`, and everything a user sees of the axis — the
// valid names, the "known: ..." of an error, the --help text, `strm variants`, the README's table —
// is derived from the list. Dispatch by name is a fold over the list, with no default branch.
#include <array>
#include <concepts>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/types.hpp"

namespace strm::variants {

/// What every policy type on every axis declares.
template <class P>
concept NamedPolicy = requires {
  { P::kName } -> std::convertible_to<std::string_view>;
  { P::kDoc } -> std::convertible_to<std::string_view>;
};

/// One axis: its policies, in the order lists show them.
template <NamedPolicy... Ps>
struct PolicyList {
  static constexpr std::size_t kSize = sizeof...(Ps);
};

/// True when no two of `L`'s policies share a name (a name must pick one policy).
template <class... Ps>
consteval bool distinctNames(PolicyList<Ps...>) {
  const std::array<std::string_view, sizeof...(Ps)> n = {Ps::kName...};
  for (std::size_t i = 0; i < n.size(); ++i)
    for (std::size_t j = i + 1; j < n.size(); ++j)
      if (n[i] == n[j]) return false;
  return true;
}

/// A policy's name and one-line doc, as lists show them.
struct PolicyInfo {
  std::string name;
  std::string doc;
  friend bool operator==(const PolicyInfo&, const PolicyInfo&) = default;
};

namespace detail {
template <class L, class P>
struct Append;
template <class... Ps, class P>
struct Append<PolicyList<Ps...>, P> {
  using type = PolicyList<Ps..., P>;
};
}  // namespace detail

/// `L` with `P` added at the end (a list extended outside variants/, e.g. by a test's policy).
template <class L, NamedPolicy P>
using Append = typename detail::Append<L, P>::type;

/// The names and docs of `L`'s policies, in order.
template <class L>
std::vector<PolicyInfo> infos() {
  return []<class... Ps>(PolicyList<Ps...>*) {
    return std::vector<PolicyInfo>{PolicyInfo{std::string(Ps::kName), std::string(Ps::kDoc)}...};
  }(static_cast<L*>(nullptr));
}

/// The names of `L`'s policies, in order.
template <class L>
std::vector<std::string> names() {
  std::vector<std::string> out;
  for (PolicyInfo& p : infos<L>()) out.push_back(std::move(p.name));
  return out;
}

/// "a, b, c": the names of `L`'s policies, as error messages list them.
template <class L>
std::string knownList() {
  std::string s;
  for (const std::string& n : names<L>()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

/// True when one of `L`'s policies is called `name`.
template <class L>
bool contains(std::string_view name) {
  return []<class... Ps>(PolicyList<Ps...>*, std::string_view n) {
    return ((n == Ps::kName) || ...);
  }(static_cast<L*>(nullptr), name);
}

/// The InputError for a name no policy of `L` has: "unknown <axis> 'x' (known: a, b, c)".
template <class L>
core::InputError unknownPolicy(std::string_view axis, std::string_view name) {
  return core::InputError("unknown " + std::string(axis) + " '" + std::string(name) +
                          "' (known: " + knownList<L>() + ")");
}

namespace detail {
template <class F, class P, class... Rest>
decltype(auto) dispatchOver(std::string_view axis, std::string_view name, F& f, const auto& all) {
  if (name == P::kName) return f(std::type_identity<P>{});
  if constexpr (sizeof...(Rest) > 0)
    return dispatchOver<F, Rest...>(axis, name, f, all);
  else
    throw unknownPolicy<std::remove_cvref_t<decltype(all)>>(axis, name);
}
}  // namespace detail

/// f(std::type_identity<P>{}) for the policy P of `L` called `name`; every branch returns the same
/// type. InputError "unknown <axis> 'name' (known: ...)" when no policy is called `name`.
template <class L, class F>
decltype(auto) dispatch(std::string_view axis, std::string_view name, F&& f) {
  return []<class... Ps>(PolicyList<Ps...> all, std::string_view a, std::string_view n,
                         F& fn) -> decltype(auto) {
    return detail::dispatchOver<F, Ps...>(a, n, fn, all);
  }(L{}, axis, name, f);
}

}  // namespace strm::variants
