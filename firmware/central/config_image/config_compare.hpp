#pragma once
// Field-by-field comparison of two configuration structs with the same walk
// as the image (field_walk.hpp): every member of every struct is compared,
// so a member a generated configuration lost cannot pass. The answer names
// the first difference by its path of member indices (declaration order)
// under each struct's type name, e.g.
// "{wbc::central::DefaultRobotConfig}.1{wbc::central::WholeBodyRobotSetup<...>}.8{wbc::behaviour::WalkingConfig}.21 (double): 200.000000 != 0.000000".
// Floating-point members compare bit for bit (the image carries the bits:
// NaN equals the same NaN, 0.0 differs from -0.0). Host and tests (strings).
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>

#include "firmware/central/config_image/config_image.hpp"

namespace wbc::central::config_image {

namespace detail {

template <class T>
std::string_view TypeName() {
  // "... [with T = wbc::x::Y; ...]" (GCC) or "... [T = wbc::x::Y]" (Clang).
  std::string_view s = __PRETTY_FUNCTION__;
  const auto start = s.find("T = ");
  if (start == std::string_view::npos) return "?";
  s.remove_prefix(start + 4);
  const auto stop = s.find_first_of(";]");
  return s.substr(0, stop);
}

template <class T>
std::string ValueText(const T& v) {
  if constexpr (std::is_same_v<T, bool>) {
    return v ? "true" : "false";
  } else if constexpr (std::is_enum_v<T>) {
    return std::to_string(static_cast<long long>(v));
  } else if constexpr (std::is_same_v<T, char>) {
    return std::to_string(static_cast<int>(v));
  } else {
    return std::to_string(v);
  }
}

/// True at the first difference, with `out` its path from this value down
/// (segments are prepended while unwinding: no strings unless one differs).
template <class T>
bool FindDifference(const T& a, const T& b, std::string& out) {
  if constexpr (std::is_floating_point_v<T>) {
    if (std::memcmp(&a, &b, sizeof(T)) == 0) return false;
    out = " (" + std::string(TypeName<T>()) + "): " + ValueText(a) + " != " + ValueText(b);
    return true;
  } else if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
    if (a == b) return false;
    out = " (" + std::string(TypeName<T>()) + "): " + ValueText(a) + " != " + ValueText(b);
    return true;
  } else if constexpr (std::is_array_v<T> || IsStdArray<T>::value) {
    for (std::size_t i = 0; i < std::size(a); ++i) {
      if (FindDifference(a[i], b[i], out)) {
        out = "[" + std::to_string(i) + "]" + out;
        return true;
      }
    }
    return false;
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (a == b) return false;
    out = " (string): '" + a + "' != '" + b + "'";
    return true;
  } else if constexpr (IsStdVector<T>::value) {
    if (a.size() != b.size()) {
      out = " (vector): " + std::to_string(a.size()) + " != " + std::to_string(b.size()) + " elements";
      return true;
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (FindDifference(a[i], b[i], out)) {
        out = "[" + std::to_string(i) + "]" + out;
        return true;
      }
    }
    return false;
  } else if constexpr (IsEigenMatrix<T>::value) {
    for (Eigen::Index i = 0; i < a.size(); ++i) {
      if (FindDifference(a.data()[i], b.data()[i], out)) {
        out = "(" + std::to_string(i) + ")" + out;
        return true;
      }
    }
    return false;
  } else {
    // The members of b, by index, beside those of a.
    constexpr std::size_t kCount = FieldCount<T>();
    const void* members_b[kCount > 0 ? kCount : 1] = {};
    std::size_t k = 0;
    ForEachField(b, [&](const auto& member) { members_b[k++] = &member; });
    k = 0;
    bool found = false;
    ForEachField(a, [&](const auto& member) {
      using M = std::remove_cvref_t<decltype(member)>;
      const std::size_t index = k++;
      if (found) return;
      if (FindDifference(member, *static_cast<const M*>(members_b[index]), out)) {
        found = true;
        out = "{" + std::string(TypeName<T>()) + "}." + std::to_string(index) + out;
      }
    });
    return found;
  }
}

}  // namespace detail

/// Empty when `a` and `b` are equal in every member; else the first difference.
template <class T>
std::string FirstDifference(const T& a, const T& b) {
  std::string out;
  detail::FindDifference(a, b, out);
  return out;
}

/// Calls visit(leaf) for every arithmetic or enum leaf of `value` (elements
/// of strings and vectors included), in image order: the tests perturb each.
template <class T, class Visit>
void ForEachLeaf(T& value, Visit&& visit) {
  using U = std::remove_const_t<T>;
  if constexpr (std::is_arithmetic_v<U> || std::is_enum_v<U>) {
    visit(value);
  } else if constexpr (std::is_array_v<U> || detail::IsStdArray<U>::value || detail::IsStdVector<U>::value ||
                       std::is_same_v<U, std::string>) {
    for (auto& element : value) ForEachLeaf(element, visit);
  } else if constexpr (detail::IsEigenMatrix<U>::value) {
    for (Eigen::Index i = 0; i < value.size(); ++i) ForEachLeaf(value.data()[i], visit);
  } else {
    ForEachField(value, [&](auto& member) { ForEachLeaf(member, visit); });
  }
}

}  // namespace wbc::central::config_image
