// SPDX-License-Identifier: MIT
/// @file Insertion and removal in the fixed-capacity neighbour lists.
#include "packer/neighbour_lists.hpp"

namespace packforge {

void NeighbourLists::reset(std::uint32_t n) {
  lists_.assign(n, List{});
}

bool NeighbourLists::add(std::uint32_t i, std::uint32_t e) {
  List& l = lists_[i];
  if (l.overflowed) return false;
  if (l.count == kCapacity) {
    l.overflowed = 1;
    return false;
  }
  l.entries[l.count++] = e;
  return true;
}

void NeighbourLists::remove(std::uint32_t i, std::uint32_t j) {
  List& l = lists_[i];
  // From the back, so that the entry moved into a gap has been checked already.
  for (int k = l.count - 1; k >= 0; --k) {
    if (id_of(l.entries[k]) == j) l.entries[k] = l.entries[--l.count];
  }
}

}  // namespace packforge
