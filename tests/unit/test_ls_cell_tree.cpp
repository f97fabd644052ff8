// SPDX-License-Identifier: MIT
/// @file The cell tree's membership bookkeeping (three members in a cell's record, the rest in an
/// overflow chain) keeps every cell's own list, in the order of the linked list it replaced
/// (newest first: the packer's event sequence depends on it), and subtree count equal to a plain
/// reference through random inserts, removals and moves, with cells crowded far past three.
#include <gtest/gtest.h>

#include <algorithm>
#include <list>
#include <map>
#include <vector>

#include "packer/cell_tree.hpp"
#include "packer/random.hpp"

namespace packforge {
namespace {

// Three levels over a 4 x 4 x 4 top grid (64 + 512 + 4096 cells).
CellTree three_level_tree(std::uint32_t particles) {
  CellTree::Layout layout;
  layout.lower = {0, 0, 0};
  layout.edges = {4, 4, 4};
  layout.periodic = {true, true, false};
  layout.top_cell_size = 1;
  layout.smallest_diameter = 0.25;
  layout.max_cells = 100000;
  layout.particles = particles;
  return CellTree(layout);
}

CellAddress random_cell(const CellTree& tree, Random& random, int cells_per_axis) {
  CellAddress c;
  c.level = static_cast<int>(random.next() % static_cast<std::uint64_t>(tree.levels()));
  // Only the first cells_per_axis^3 cells of a level (scaled to its grid): crowded cells.
  for (int a = 0; a < 3; ++a) {
    const int n = std::min(cells_per_axis, tree.level(c.level).cells[a]);
    c.index[a] = static_cast<int>(random.next() % static_cast<std::uint64_t>(n));
  }
  return c;
}

/// The reference: each cell's members, newest first.
using Lists = std::map<std::size_t, std::list<std::uint32_t>>;

// Every cell's own list (in order) and subtree count against the reference placement.
void expect_matches(const CellTree& tree, const std::vector<int>& where, const std::vector<CellAddress>& cell_of,
                    const Lists& lists) {
  std::map<std::size_t, std::vector<std::uint32_t>> own;
  for (const auto& [f, list] : lists) own[f].assign(list.begin(), list.end());
  std::map<std::size_t, std::uint32_t> subtree;
  for (std::uint32_t id = 0; id < where.size(); ++id) {
    if (where[id] < 0) {
      ASSERT_FALSE(tree.contains(id));
      continue;
    }
    ASSERT_TRUE(tree.contains(id));
    CellAddress up = cell_of[id];
    for (;;) {
      ++subtree[tree.flat(up)];
      if (up.level == 0) break;
      --up.level;
      for (int a = 0; a < 3; ++a) up.index[a] >>= 1;
    }
  }
  for (std::size_t f = 0; f < tree.cell_count(); ++f) {
    std::vector<std::uint32_t> seen;
    tree.for_each_member(f, [&](std::uint32_t id) { seen.push_back(id); });
    const auto it = own.find(f);
    const std::vector<std::uint32_t> expected = it == own.end() ? std::vector<std::uint32_t>{} : it->second;
    ASSERT_EQ(seen, expected) << "cell " << f;
    ASSERT_EQ(tree.own_count(f), expected.size()) << "cell " << f;
    const auto s = subtree.find(f);
    ASSERT_EQ(tree.subtree_count(f), s == subtree.end() ? 0u : s->second) << "cell " << f;
    // Unused inline slots hold none, so that a search copying all three reads valid ids or none.
    const CellTree::Members& m = tree.members(f);
    for (std::uint32_t slot = m.own; slot < CellTree::Members::kInline; ++slot) ASSERT_EQ(m.id[slot], CellTree::none);
  }
}

TEST(LsCellTree, MembershipMatchesReferenceThroughRandomMoves) {
  constexpr std::uint32_t n = 300;
  CellTree tree = three_level_tree(n);
  ASSERT_EQ(tree.levels(), 3);
  Random random(11);
  std::vector<int> where(n, -1);  // 1 while in the tree
  std::vector<CellAddress> cell_of(n);
  Lists lists;
  std::size_t crowded = 0;
  for (int step = 0; step < 6000; ++step) {
    const auto id = static_cast<std::uint32_t>(random.next() % n);
    // Two cells per axis on each level: ~40 particles share 24 cells, so that most lists overflow.
    const CellAddress c = random_cell(tree, random, 2);
    const auto action = random.next() % 3;
    if (where[id] < 0) {
      tree.insert(id, c);
      where[id] = 1;
      cell_of[id] = c;
      lists[tree.flat(c)].push_front(id);
    } else if (action == 0) {
      tree.remove(id);
      where[id] = -1;
      lists[tree.flat(cell_of[id])].remove(id);
    } else {
      tree.move(id, c);
      lists[tree.flat(cell_of[id])].remove(id);
      lists[tree.flat(c)].push_front(id);
      cell_of[id] = c;
      ASSERT_EQ(tree.address(id).level, c.level);
      ASSERT_EQ(tree.address(id).index, c.index);
    }
    if (step % 97 == 0) {
      expect_matches(tree, where, cell_of, lists);
      for (std::size_t f = 0; f < tree.cell_count(); ++f) crowded += tree.own_count(f) > CellTree::Members::kInline;
    }
  }
  expect_matches(tree, where, cell_of, lists);
  EXPECT_GT(crowded, 100u);  // the overflow chain was exercised
}

TEST(LsCellTree, RemovingEveryMemberInAnyOrderEmptiesTheCell) {
  // All particles in one cell, removed from the front, the back and the middle of the record and
  // of the chain.
  constexpr std::uint32_t n = 9;
  for (std::uint32_t first : {0u, 2u, 4u, 8u}) {
    CellTree tree = three_level_tree(n);
    const CellAddress c{2, {1, 2, 3}};
    Lists lists;
    for (std::uint32_t id = 0; id < n; ++id) {
      tree.insert(id, c);
      lists[tree.flat(c)].push_front(id);
    }
    std::vector<int> where(n, 1);
    std::vector<CellAddress> cell_of(n, c);
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t id = (first + 5 * k) % n;  // 5 is coprime to 9: each id once
      tree.remove(id);
      where[id] = -1;
      lists[tree.flat(c)].remove(id);
      expect_matches(tree, where, cell_of, lists);
    }
    EXPECT_EQ(tree.subtree_count(0), 0u);
  }
}

}  // namespace
}  // namespace packforge
