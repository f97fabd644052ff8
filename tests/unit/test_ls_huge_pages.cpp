// SPDX-License-Identifier: MIT
/// @file The packer's array allocator: large arrays start on 2 MiB boundaries (the condition for
/// transparent huge pages), small ones on cache lines (the event heap's sibling groups rely on
/// it), and growing a vector through both regimes keeps its contents.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "packer/huge_page_allocator.hpp"

namespace packforge {
namespace {

template <class T>
std::uintptr_t address(const T* p) {
  return reinterpret_cast<std::uintptr_t>(p);
}

TEST(LsHugePages, LargeArraysOnHugePageBoundariesSmallOnLines) {
  using Allocator = HugePageAllocator<double>;
  for (std::size_t bytes : {std::size_t{64}, std::size_t{1000}, Allocator::huge_page_threshold - 8,
                            Allocator::huge_page_threshold, 3 * Allocator::huge_page + 8}) {
    std::vector<double, Allocator> v(bytes / sizeof(double), 1.5);
    const std::size_t alignment = bytes >= Allocator::huge_page_threshold ? Allocator::huge_page : 64;
    EXPECT_EQ(address(v.data()) % alignment, 0u) << bytes << " bytes";
    // The whole rounded mapping is writable: the last element and a write at each page.
    for (std::size_t k = 0; k < v.size(); k += 512) v[k] = static_cast<double>(k);
    v.back() = -1;
    EXPECT_EQ(v.back(), -1);
  }
}

TEST(LsHugePages, GrowingKeepsContents) {
  std::vector<std::uint32_t, HugePageAllocator<std::uint32_t>> v;
  for (std::uint32_t k = 0; k < 1'000'000; ++k) v.push_back(k * 2654435761u);  // 4 MB: both regimes
  for (std::uint32_t k = 0; k < v.size(); ++k) ASSERT_EQ(v[k], k * 2654435761u);
  v.clear();
  v.shrink_to_fit();
  EXPECT_EQ(v.capacity(), 0u);
}

}  // namespace
}  // namespace packforge
