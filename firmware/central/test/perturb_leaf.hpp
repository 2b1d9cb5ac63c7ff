#pragma once
// Test helper: changes one configuration leaf (see config_image/field_walk.hpp)
// to a different value of its own type, so a test can check that a change in
// any single member is carried by the image or caught by the comparison.
#include <type_traits>

namespace wbc::central::testing {

template <class Leaf>
void PerturbLeaf(Leaf& leaf) {
  using L = std::remove_cvref_t<Leaf>;
  if constexpr (std::is_same_v<L, bool>) {
    leaf = !leaf;
  } else if constexpr (std::is_enum_v<L>) {
    leaf = static_cast<L>(static_cast<int>(leaf) + 1);
  } else {
    leaf = static_cast<L>(leaf + 1);
  }
}

}  // namespace wbc::central::testing
