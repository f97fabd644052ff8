// SPDX-License-Identifier: MIT
/// @file Fixed-capacity neighbour lists of bounding spheres, after Donev, Torquato and
/// Stillinger, J. Comput. Phys. 202 (2005) 737 and 765 ("near-neighbour lists" with bounding
/// spheres), for packs whose cell tree has one level.
///
/// Particle i owns a bounding sphere (centre c_i, radius R_i) that contains it until its escape
/// event; j is a neighbour of i when the spheres overlap, |c_j + shift - c_i| < R_i + R_j, for
/// the periodic image shift that counts. Particles inside disjoint spheres cannot touch, so i's
/// prediction tests only its list. The lists are symmetric: (j, shift) is in i's list exactly
/// when (i, -shift) is in j's.
///
/// Each list holds at most kCapacity entries in one 128-byte block with its owner's bounding
/// sphere, a count and an overflow flag, so that a prediction reads its own escape data and its
/// candidates from two cache lines (the sphere in a separate array was a cache miss of its own). A list that
/// would grow past it is marked overflowed instead: its owner then searches the cells (a
/// superset of the list), until the list is built afresh at the owner's next escape or rebuild.
#pragma once

#include <cstdint>
#include <vector>

#include "packer/huge_page_allocator.hpp"
#include "packer/vec3.hpp"

namespace packforge {

class NeighbourLists {
 public:
  /// Entries per list.
  static constexpr int kCapacity = 23;
  /// An entry is a particle id in the low kIdBits bits and an image code in the high bits.
  static constexpr int kIdBits = 27;
  /// Particles the lists can number.
  static constexpr std::uint32_t kMaxParticles = 1u << kIdBits;

  /// The image code of a periodic shift of -1, 0 or +1 box edges on each axis: 0..26, 13 for none.
  static int image_code(int sx, int sy, int sz) { return (sx + 1) + 3 * (sy + 1) + 9 * (sz + 1); }
  /// The code of the opposite shift (-shift).
  static int opposite(int image) { return 26 - image; }
  /// Packs particle @p id (< kMaxParticles) seen through image @p image into one entry.
  static std::uint32_t entry(std::uint32_t id, int image) {
    return id | (static_cast<std::uint32_t>(image) << kIdBits);
  }
  static std::uint32_t id_of(std::uint32_t entry) { return entry & (kMaxParticles - 1); }
  static int image_of(std::uint32_t entry) { return static_cast<int>(entry >> kIdBits); }

  struct alignas(64) List {
    Vec3 centre;        ///< of the owner's bounding sphere, in the box (wrapped), world units
    double radius = 0;  ///< of the owner's bounding sphere, world units
    std::uint16_t count = 0;
    std::uint16_t overflowed = 0;  ///< 1: entries are missing, the owner searches the cells
    std::uint32_t entries[kCapacity];
  };

  /// Empties all lists for @p n particles.
  void reset(std::uint32_t n);
  /// Particle @p i's list.
  const List& list(std::uint32_t i) const { return lists_[i]; }
  /// Gives @p i the bounding sphere (@p centre, @p radius).
  void set_sphere(std::uint32_t i, const Vec3& centre, double radius) {
    lists_[i].centre = centre;
    lists_[i].radius = radius;
  }
  /// Where @p i's list lies in memory (for prefetching).
  const void* pointer(std::uint32_t i) const { return &lists_[i]; }
  /// Appends @p e to @p i's list; a full list is marked overflowed instead (returns false then,
  /// or when it already was).
  bool add(std::uint32_t i, std::uint32_t e);
  /// Removes every entry of particle @p j from @p i's list (the last entries fill the gaps).
  void remove(std::uint32_t i, std::uint32_t j);
  /// Empties @p i's list and clears its overflow mark.
  void clear(std::uint32_t i) {
    lists_[i].count = 0;
    lists_[i].overflowed = 0;
  }
  /// Bytes held.
  std::size_t memory_bytes() const { return lists_.capacity() * sizeof(List); }

 private:
  std::vector<List, HugePageAllocator<List>> lists_;
};

static_assert(sizeof(NeighbourLists::List) == 128, "a list is two cache lines");

}  // namespace packforge
