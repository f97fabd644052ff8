// SPDX-License-Identifier: MIT
/// @file The allocator of the packer's per-particle and per-cell arrays: large arrays on
/// transparent huge pages (2 MiB), the others on cache lines.
///
/// Each event of the packer reads the states, cells and heap nodes of a few dozen particles
/// anywhere in the pack. With 4 KiB pages the arrays of 10^5 particles span ~3 000 pages, more
/// than the data TLB holds, and on a virtual machine each TLB miss is a two-dimensional page
/// walk; with 2 MiB pages the same arrays are a handful of entries.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <new>

namespace packforge {

/// A std::allocator replacement. Arrays of at least huge_page_threshold bytes are anonymous
/// mappings aligned to and rounded up to 2 MiB, advised MADV_HUGEPAGE (honoured when
/// /sys/kernel/mm/transparent_hugepage/enabled is "madvise" or "always"; otherwise they are
/// ordinary pages); smaller arrays come from operator new aligned to a 64-byte cache line.
template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t huge_page = std::size_t{2} << 20;            ///< bytes
  static constexpr std::size_t huge_page_threshold = std::size_t{1} << 20;  ///< bytes
  static constexpr std::size_t line = alignof(T) > 64 ? alignof(T) : 64;    ///< bytes

  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < huge_page_threshold) return static_cast<T*>(::operator new(bytes, std::align_val_t{line}));
    const std::size_t size = rounded(bytes);
    // Map one huge page more than needed and unmap the ends, so that the array starts on a
    // 2 MiB boundary (the kernel backs only aligned 2 MiB ranges with huge pages).
    void* p = mmap(nullptr, size + huge_page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    const auto start = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t aligned = (start + huge_page - 1) & ~(huge_page - 1);
    if (aligned > start) munmap(p, aligned - start);
    const std::uintptr_t end = start + size + huge_page;
    if (end > aligned + size) munmap(reinterpret_cast<void*>(aligned + size), end - (aligned + size));
    madvise(reinterpret_cast<void*>(aligned), size, MADV_HUGEPAGE);  // advice only: failure leaves ordinary pages
    return reinterpret_cast<T*>(aligned);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < huge_page_threshold) {
      ::operator delete(p, std::align_val_t{line});
    } else {
      munmap(p, rounded(bytes));
    }
  }
  friend bool operator==(const HugePageAllocator&, const HugePageAllocator&) { return true; }

 private:
  static std::size_t rounded(std::size_t bytes) { return (bytes + huge_page - 1) & ~(huge_page - 1); }
};

}  // namespace packforge
