// SPDX-License-Identifier: MIT
/// @file The search after a transfer that reads one layer of cells (one-level trees searched by
/// cells), checked against the brute force and the queue-bound invariant; and the prompt switch
/// to neighbour lists at phi 0.45: every collision across it, a target fraction just past it,
/// (From the session-10 review; its resumes from the cell phase are in test_ls_checkpoint.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "test_ls_scenes.hpp"
#include "packer/ls_checkpoint.hpp"
#include "packer/ls_engine.hpp"
#include "packer/ls_initial_state.hpp"
#include "packer/packing.hpp"

namespace packforge {
namespace {

using test::Box;

double fraction_of(const LsModel& m, double s) {
  double cubes = 0;
  for (double a : m.rates) cubes += a * a * a;
  return 4.0 / 3.0 * std::numbers::pi * cubes * s * s * s / m.domain.volume();
}

/// Steps @p engine, checking every collision against the brute force, for @p events events.
/// @return collisions checked
std::size_t check(LsEngine& engine, std::size_t events, const char* what) {
  std::size_t checked = 0;
  for (std::size_t k = 0; k < events && !engine.size_limit_reached(); ++k) {
    const LsEvent next = engine.peek();
    EXPECT_NE(next.kind, EventKind::none);
    if (next.kind == EventKind::none) return checked;
    if (next.is_collision()) {
      const double horizon = (next.time - engine.now()) * (1 + 1e-6) + 1e-9 * engine.growth_scale();
      const LsEvent truth = engine.brute_force_next_collision(horizon);
      EXPECT_NE(truth.kind, EventKind::none) << what << " event " << k;
      EXPECT_NEAR(truth.time, next.time, 1e-9 * engine.growth_scale())
          << what << " event " << k << ": engine " << next.i << "-" << next.j << " (kind " << int(next.kind)
          << ") at " << next.time << ", brute force " << truth.i << "-" << truth.j << " (kind "
          << int(truth.kind) << ") at " << truth.time;
      if (testing::Test::HasFailure()) return checked;
      ++checked;
    }
    engine.step();
  }
  return checked;
}

/// @p n spheres (one size, or two halves of size ratio @p ratio) at their start (T0 = @p t0),
/// searched by the cells alone (neighbour lists off).
struct CellsPack {
  PackOptions options;
  LsModel model;
  PackCheckpoint start;
  LsEngine engine;
  CellsPack(Box box, std::size_t n, double ratio, double t0)
      : options(cells_options(box, n, ratio, t0)),
        model(make_model(options)),
        start(make_initial_state(options, model)),
        engine(model, start.growth_scale, start.positions, start.velocities) {}
  static PackOptions cells_options(Box box, std::size_t n, double ratio, double t0) {
    const std::vector<double> d = ratio == 1 ? test::monodisperse(n) : test::bidisperse(n / 2, n - n / 2, ratio);
    PackOptions o = test::make_options(box, d, 0.45);
    o.initial_temperature = t0;
    o.neighbour_list_margin = 0;
    return o;
  }
};

// The cells alone (mu = 0) on small periodic boxes down to 3 cells an axis, rigid boxes and
// cylinders, one size and two sizes below 2:1, from the warm-up on.
struct CellsCase {
  Box box;
  std::size_t n;
  double ratio;
  double t0;
};

class LsLayerSearch : public testing::TestWithParam<CellsCase> {};

TEST_P(LsLayerSearch, EveryCollisionAgreesWithTheBruteForce) {
  const CellsCase c = GetParam();
  CellsPack pack(c.box, c.n, c.ratio, c.t0);
  const LsModel& model = pack.model;
  LsEngine& engine = pack.engine;
  while (engine.collisions() < 2 * c.n && !engine.size_limit_reached()) engine.step();
  std::size_t checked = 0;
  for (int round = 0; round < 4 && !engine.size_limit_reached() && !testing::Test::HasFailure(); ++round) {
    const std::uint64_t layers = engine.layer_searches();
    checked += check(engine, 6000, "cells");
    std::printf("round %d: levels %d cells %d %d %d, layer searches %llu, phi %.4f, checked %zu\n", round,
                engine.tree().levels(), engine.tree().level(0).cells[0], engine.tree().level(0).cells[1],
                engine.tree().level(0).cells[2], static_cast<unsigned long long>(engine.layer_searches() - layers),
                fraction_of(model, engine.growth_scale()), checked);
    engine.resynchronise();
  }
  EXPECT_GT(checked, 100u);
}

INSTANTIATE_TEST_SUITE_P(Fast, LsLayerSearch,
                         testing::Values(CellsCase{Box::periodic, 30, 1, 100}, CellsCase{Box::periodic, 40, 1, 100},
                                         CellsCase{Box::periodic, 70, 1, 100}, CellsCase{Box::periodic, 300, 1, 1e4},
                                         CellsCase{Box::rigid, 200, 1, 100}, CellsCase{Box::cylinder_rigid, 200, 1, 100},
                                         CellsCase{Box::cylinder_periodic, 200, 1, 100},
                                         CellsCase{Box::periodic, 200, 1.5, 100}, CellsCase{Box::periodic, 200, 1.9, 100},
                                         CellsCase{Box::rigid, 200, 1.3, 100}));

// Across the prompt switch (mu 0.25, not from the start): every step processes the event that
// peek() showed just before it, the switching step included (a driver decides on that event: a
// target fraction). The switch once came at the start of the next step, whose rebuild dropped
// invalid and transfer events and went on to a later one: 6 of 12 seeds failed. Ids and times are
// compared as step() returns them, in the numbering and on the clock from before any rebuild.
class LsSwitch : public testing::TestWithParam<int> {};

TEST_P(LsSwitch, StepProcessesWhatPeekShowed) {
  PackOptions o = test::make_options(Box::periodic, test::monodisperse(200), 0.45);
  o.initial_temperature = 100.0;
  o.seed = static_cast<std::uint64_t>(GetParam());
  const LsModel model = make_model(o);
  const PackCheckpoint start = make_initial_state(o, model);
  LsEngine engine(model, start.growth_scale, start.positions, start.velocities);
  std::size_t steps = 0, mismatches = 0;
  for (; steps < 20'000'000 && !engine.uses_neighbour_lists(); ++steps) {
    const LsEvent next = engine.peek();
    const LsEvent done = engine.step();
    if (done.kind != next.kind || done.i != next.i || done.time != next.time) {
      ++mismatches;
      ADD_FAILURE() << "step " << steps << ": peek showed kind " << int(next.kind) << " of " << next.i << " at "
                    << next.time << ", step processed kind " << int(done.kind) << " of " << done.i << " at "
                    << done.time << " (phi " << fraction_of(model, engine.growth_scale()) << ")";
    }
  }
  ASSERT_TRUE(engine.uses_neighbour_lists()) << "no switch in " << steps << " events";
  EXPECT_EQ(mismatches, 0u);
}

INSTANTIATE_TEST_SUITE_P(Fast, LsSwitch, testing::Range(1, 13));


}  // namespace
}  // namespace packforge

namespace packforge {
namespace {

// The queue invariant (tests/unit/test_ls_queue_bound.cpp) on the cells alone (mu = 0), where
// searches after transfers read one layer: for every pair the smaller key bounds its contact.
struct BoundCase {
  Box box;
  std::size_t n;
  double ratio;
  double t0 = 100.0;
  double warm = 3;
};

class LsLayerSearchBound : public testing::TestWithParam<BoundCase> {};

TEST_P(LsLayerSearchBound, KeysBoundEveryPairOnTheCells) {
  const BoundCase c = GetParam();
  CellsPack pack(c.box, c.n, c.ratio, c.t0);
  LsEngine& engine = pack.engine;
  while (engine.collisions() < c.warm * c.n && !engine.size_limit_reached()) engine.step();
  const std::uint64_t layers = engine.layer_searches();
  for (std::size_t k = 0; k < 3000 && !engine.size_limit_reached(); ++k) {
    const double tolerance = 1e-9 * engine.growth_scale();
    for (std::uint32_t i = 0; i < engine.size(); ++i) {
      ASSERT_GE(engine.predicted_time(i), engine.now() - tolerance) << "step " << k;
      for (std::uint32_t j = i + 1; j < engine.size(); ++j) {
        const double contact = engine.now() + engine.brute_force_pair_time(i, j);
        const double key = std::min(engine.predicted_time(i), engine.predicted_time(j));
        ASSERT_LE(key, contact + tolerance) << "step " << k << ", pair " << i << "-" << j;
      }
    }
    engine.step();
    if (k == 1500) engine.resynchronise();
  }
  std::printf("levels %d, cells %d %d %d, layer searches %llu\n", engine.tree().levels(), engine.tree().level(0).cells[0],
              engine.tree().level(0).cells[1], engine.tree().level(0).cells[2],
              static_cast<unsigned long long>(engine.layer_searches() - layers));
}

INSTANTIATE_TEST_SUITE_P(Fast, LsLayerSearchBound,
                         testing::Values(BoundCase{Box::periodic, 30, 1}, BoundCase{Box::periodic, 50, 1},
                                         BoundCase{Box::periodic, 100, 1}, BoundCase{Box::rigid, 100, 1},
                                         BoundCase{Box::cylinder_periodic, 100, 1}, BoundCase{Box::cylinder_rigid, 100, 1},
                                         BoundCase{Box::periodic, 100, 1.5}, BoundCase{Box::rigid, 100, 1.9},
                                         BoundCase{Box::periodic, 250, 1, 1e4, 0.3}, BoundCase{Box::rigid, 250, 1, 1e4, 0.3},
                                         BoundCase{Box::cylinder_periodic, 250, 1, 1e4, 0.3}));

}  // namespace
}  // namespace packforge
