// SPDX-License-Identifier: MIT
/// @file The brute-force oracle run shared by the fast and the long oracle tests: steps the
/// engine and checks every binary or wall collision against an O(N^2) search.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "test_ls_scenes.hpp"
#include "packer/ls_engine.hpp"
#include "packer/ls_initial_state.hpp"

namespace packforge::test {

struct OracleCase {
  Box box;
  bool polydisperse;
  std::size_t events;
  bool cells = false;  ///< one size searched by the cells throughout (neighbour lists off)
};

inline std::string case_name(const testing::TestParamInfo<OracleCase>& info) {
  return box_name(info.param.box) + (info.param.polydisperse ? "Ratio10" : "Mono") +
         (info.param.cells ? "Cells" : "") + std::to_string(info.param.events);
}

/// Steps the engine and checks every binary or wall collision against the brute force.
/// @param lists_from_start one-size packs predict from neighbour lists from the start, instead of
///   from the rebuild at which the bounding spheres size the cells (LsModel)
inline void run_oracle(const OracleCase& c, std::size_t n, double initial_temperature, bool lists_from_start = true) {
  const std::vector<double> d =
      c.polydisperse ? bidisperse(n / 10, n - n / 10, 10.0) : monodisperse(n);
  PackOptions o = make_options(c.box, d, c.polydisperse ? 0.2 : 0.45);
  o.initial_temperature = initial_temperature;
  if (c.cells) o.neighbour_list_margin = 0;
  LsModel model = make_model(o);
  model.neighbour_lists_from_start = lists_from_start;
  const PackCheckpoint start = make_initial_state(o, model);
  LsEngine engine(model, start.growth_scale, start.positions, start.velocities);
  // Warm up unchecked until the pack is dense enough for collisions to dominate.
  while (engine.collisions() < 3 * n && !engine.size_limit_reached()) engine.step();
  // One-level trees predict from neighbour lists, deeper ones search the cells.
  const bool lists = !c.polydisperse && !c.cells;
  if (lists_from_start) {
    EXPECT_EQ(engine.uses_neighbour_lists(), lists);
  }
  const std::uint64_t layer_searches = engine.layer_searches();
  std::size_t checked = 0;
  for (std::size_t k = 0; k < c.events && !engine.size_limit_reached(); ++k) {
    const LsEvent next = engine.peek();
    ASSERT_NE(next.kind, EventKind::none);
    if (next.is_collision()) {
      // The brute force looks a little beyond the tree's event: whatever it finds first there is
      // the truth (the tree's own event, if nothing comes before it).
      const double horizon = (next.time - engine.now()) * (1 + 1e-6) + 1e-9 * engine.growth_scale();
      const LsEvent truth = engine.brute_force_next_collision(horizon);
      ASSERT_NE(truth.kind, EventKind::none);
      const double tolerance = 1e-9 * engine.growth_scale();
      // The event the tree found happens then (the brute force agrees on its time) ...
      double own_time = truth.time;
      if (next.kind == EventKind::pair) {
        own_time = engine.now() + engine.brute_force_pair_time(next.i, next.j);
      } else if (truth.kind != EventKind::wall || truth.i != next.i) {
        own_time = next.time;  // a wall event the brute force did not pick: only the time is compared
      }
      ASSERT_NEAR(own_time, next.time, tolerance) << "event " << k;
      // ... and nothing happens before it.
      ASSERT_NEAR(truth.time, next.time, tolerance)
          << "event " << k << ": tree says " << next.i << "-" << next.j << " (kind " << int(next.kind)
          << ") at " << next.time << ", brute force " << truth.i << "-" << truth.j << " (kind "
          << int(truth.kind) << ") at " << truth.time;
      ++checked;
    }
    engine.step();
    if (k % 2500 == 2499) engine.resynchronise();  // the rebuilt tree must agree too
  }
  EXPECT_GT(checked, c.events / 20);
  EXPECT_EQ(engine.uses_neighbour_lists(), lists);
  // One size on the cells: the searches after transfers that read one layer were checked too.
  if (c.cells) {
    EXPECT_GT(engine.layer_searches(), layer_searches + c.events / 50) << "from " << layer_searches;
  }
}

}  // namespace packforge::test
