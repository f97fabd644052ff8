// SPDX-License-Identifier: MIT
/// @file The neighbour lists of one-level trees (packer/neighbour_lists.hpp) against an O(N^2)
/// check at every step of dense monodisperse runs in every domain kind: every particle inside its
/// bounding sphere, the lists symmetric, and every pair of overlapping bounding spheres (through
/// every periodic image) listed, with the image that counts. A list missing one pair lets the
/// pair's particles pass through each other unseen; the oracle tests see that only when such a
/// pair happens to collide first.
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <string>
#include <vector>

#include "test_ls_scenes.hpp"
#include "packer/ls_engine.hpp"
#include "packer/ls_initial_state.hpp"

namespace packforge {
namespace {

using test::Box;

bool listed(const NeighbourLists::List& list, std::uint32_t j, int image) {
  const std::uint32_t e = NeighbourLists::entry(j, image);
  return std::find(list.entries, list.entries + list.count, e) != list.entries + list.count;
}

/// The three checks of the file comment, from the engine's state now. Adds the number of
/// overlapping pairs found to @p overlapping (so that the caller can tell the check was not empty).
void check_lists(const LsEngine& engine, const Domain& domain, std::size_t step, std::size_t& overlapping) {
  const std::uint32_t n = engine.size();
  const NeighbourLists& lists = engine.neighbour_lists();
  const std::vector<Vec3> now = engine.positions_now();  // caller's order, wrapped
  const auto periodic = domain.periodic_axes();
  for (std::uint32_t i = 0; i < n; ++i) {
    const LsEngine::BoundingSphere bi = engine.bounding_sphere(i);
    const double r = engine.rate(i) * engine.growth_scale();
    // Inside: |x - c| + r <= R, x taken through the image nearest the centre.
    const Vec3 offset = domain.minimum_image(now[engine.external_id(i)] - bi.centre);
    ASSERT_LE(norm(offset) + r, bi.radius * (1 + 1e-9)) << "step " << step << ": particle " << i << " left its sphere";
    const NeighbourLists::List& li = lists.list(i);
    ASSERT_LE(li.count, NeighbourLists::kCapacity);
    for (int k = 0; k < li.count; ++k) {
      const std::uint32_t j = NeighbourLists::id_of(li.entries[k]);
      const int image = NeighbourLists::image_of(li.entries[k]);
      ASSERT_NE(j, i);
      if (!lists.list(j).overflowed) {
        ASSERT_TRUE(listed(lists.list(j), i, NeighbourLists::opposite(image)))
            << "step " << step << ": " << j << " in " << i << "'s list, not the other way round";
      }
    }
    for (std::uint32_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const LsEngine::BoundingSphere bj = engine.bounding_sphere(j);
      for (int image = 0; image < 27; ++image) {
        const int s[3] = {image % 3 - 1, image / 3 % 3 - 1, image / 9 - 1};
        if ((s[0] != 0 && !periodic[0]) || (s[1] != 0 && !periodic[1]) || (s[2] != 0 && !periodic[2])) continue;
        const double gap = norm(bj.centre + engine.image_shift(image) - bi.centre) - (bi.radius + bj.radius);
        if (gap >= -1e-12 * bi.radius) continue;  // apart, or touching to rounding
        ++overlapping;
        if (li.overflowed) continue;  // its owner searches the cells
        ASSERT_TRUE(listed(li, j, image)) << "step " << step << ": spheres of " << i << " and " << j << " (image "
                                          << image << ") overlap by " << -gap << ", not listed";
      }
    }
  }
}

class LsNeighbourLists : public testing::TestWithParam<Box> {};

TEST_P(LsNeighbourLists, ListsHoldEveryOverlapAtEveryStep) {
  const std::size_t n = 120;
  PackOptions o = test::make_options(GetParam(), test::monodisperse(n), 0.45);
  o.initial_temperature = 100.0;
  LsModel model = make_model(o);
  model.neighbour_lists_from_start = true;  // small packs, walled boxes: lists from the start
  const PackCheckpoint start = make_initial_state(o, model);
  LsEngine engine(model, start.growth_scale, start.positions, start.velocities);
  while (engine.collisions() < 3 * n && !engine.size_limit_reached()) engine.step();
  ASSERT_TRUE(engine.uses_neighbour_lists());
  const std::uint64_t escapes_before = engine.escapes();
  std::size_t overlapping = 0;
  for (std::size_t k = 0; k < 3000 && !engine.size_limit_reached(); ++k) {
    check_lists(engine, o.domain, k, overlapping);
    if (testing::Test::HasFatalFailure()) return;
    engine.step();
    if (k == 1500) engine.resynchronise();  // the lists built afresh too
  }
  // The window held escapes (lists renewed one particle at a time) and overlapping spheres.
  EXPECT_GT(engine.escapes(), escapes_before);
  EXPECT_GT(overlapping, 3000 * n);
}

INSTANTIATE_TEST_SUITE_P(Fast, LsNeighbourLists,
                         testing::Values(Box::periodic, Box::rigid, Box::cylinder_periodic, Box::cylinder_rigid),
                         [](const testing::TestParamInfo<Box>& p) { return test::box_name(p.param); });

/// 200 spheres of one size in a periodic box at their start (T0 = 100), far below phi 0.45.
struct FreshPack {
  static constexpr std::size_t n = 200;
  PackOptions options = temperate(test::make_options(Box::periodic, test::monodisperse(n), 0.45));
  LsModel model = make_model(options);
  PackCheckpoint start = make_initial_state(options, model);
  LsEngine engine{model, start.growth_scale, start.positions, start.velocities};
  static PackOptions temperate(PackOptions o) {
    o.initial_temperature = 100.0;
    return o;
  }
  /// The packing fraction now.
  double fraction() const {
    const double r = engine.rate(0) * engine.growth_scale();
    return static_cast<double>(n) * 4.0 / 3.0 * std::numbers::pi * r * r * r / options.domain.volume();
  }
};

// Below phi 0.45 the cells are searched (spheres there would be left after short flights); a
// rebuild at or above it switches to the lists.
TEST(LsNeighbourLists, FromTheRebuildWhereTheSpheresSizeTheCells) {
  FreshPack pack;
  LsEngine& engine = pack.engine;
  const std::size_t n = FreshPack::n;
  const auto fraction = [&] { return pack.fraction(); };
  EXPECT_FALSE(engine.uses_neighbour_lists());
  double before = 0;
  for (int round = 0; round < 2000 && !engine.uses_neighbour_lists(); ++round) {
    before = fraction();
    for (std::size_t k = 0; k < n; ++k) engine.step();
    engine.resynchronise();
  }
  ASSERT_TRUE(engine.uses_neighbour_lists());
  EXPECT_LT(before, 0.45);
  EXPECT_GE(fraction(), 0.45);
  EXPECT_LT(fraction(), 0.50);
}

// Nor does the switch wait for a rebuild that happens to come: the first event that ends at or
// past phi 0.45 rebuilds the engine with lists (a run of 1e5 particles otherwise searched the
// cells up to phi 0.495, its next scheduled resynchronisation, where lists are ~1.4 times faster).
TEST(LsNeighbourLists, SwitchOnAtTheFirstEventPastTheFraction) {
  FreshPack pack;
  LsEngine& engine = pack.engine;
  const auto fraction = [&] { return pack.fraction(); };
  // The fraction at the start of the last step.
  double before = fraction();
  std::size_t steps = 0;
  while (!engine.uses_neighbour_lists() && steps < 20'000'000) {
    before = fraction();
    engine.step();
    ++steps;
  }
  ASSERT_TRUE(engine.uses_neighbour_lists()) << "no switch in " << steps << " events";
  // The step that switched ended past the fraction and began before it (to rounding: the
  // engine compares growth scales, this test fractions).
  EXPECT_GE(fraction(), 0.45 * (1 - 1e-12));
  EXPECT_LT(before, 0.45 * (1 + 1e-12));
}

// Lists off (margin 0) and multi-level trees search the cells.
TEST(LsNeighbourLists, OnlyForOneLevelTrees) {
  PackOptions o = test::make_options(Box::periodic, test::monodisperse(100), 0.45);
  o.neighbour_list_margin = 0;
  LsModel model = make_model(o);
  PackCheckpoint start = make_initial_state(o, model);
  EXPECT_FALSE(LsEngine(model, start.growth_scale, start.positions, start.velocities).uses_neighbour_lists());
  o = test::make_options(Box::periodic, test::bidisperse(20, 180, 10.0), 0.3);
  model = make_model(o);
  start = make_initial_state(o, model);
  const LsEngine poly(model, start.growth_scale, start.positions, start.velocities);
  EXPECT_GT(poly.tree().levels(), 1);
  EXPECT_FALSE(poly.uses_neighbour_lists());
}

}  // namespace
}  // namespace packforge
