// SPDX-License-Identifier: MIT
/// @file The runner-up of a prediction (LsEngine::step after an invalid event): taken when it
/// still holds, not taken when its partner changed course too, and in every domain kind the
/// queue stays a lower bound on every pair's next contact while runner-ups are taken.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "test_ls_scenes.hpp"
#include "packer/ls_engine.hpp"
#include "packer/ls_initial_state.hpp"

namespace packforge {
namespace {

using test::Box;

/// The queue invariant the event loop rests on: for every pair, one of the two keys is at or
/// before the pair's next contact (from the current trajectories, over all periodic images).
/// A runner-up taken when it was not the particle's next event breaks it for some pair.
void expect_keys_bound_every_pair(const LsEngine& engine, std::size_t step) {
  const double tolerance = 1e-9 * engine.growth_scale();
  for (std::uint32_t i = 0; i < engine.size(); ++i) {
    ASSERT_GE(engine.predicted_time(i), engine.now()) << "step " << step;
    for (std::uint32_t j = i + 1; j < engine.size(); ++j) {
      const double contact = engine.now() + engine.brute_force_pair_time(i, j);
      const double key = std::min(engine.predicted_time(i), engine.predicted_time(j));
      ASSERT_LE(key, contact + tolerance) << "step " << step << ", pair " << i << "-" << j;
    }
  }
}

// Four or five spheres of diameter 1 in a rigid box 20 x 20 x 60, growing slowly (a = 1e-3 at
// s = 500). A at rest; B comes at A along x and would touch it at t ~ 1, C from the other side at
// t ~ 4: A's search predicts B, with C the runner-up. E knocks B upward at t ~ 0.5 (B's course
// changes, A's event becomes invalid) and B is gone for ~10 time units. With @p deflect_c, F
// nudges C upward (0.1 along z) at t ~ 0.8, before A's invalid event: C still meets A, a little
// later and higher, but the runner-up is stale and A must search afresh.
struct Scene {
  LsModel model;
  std::vector<Vec3> positions, velocities;
};

Scene knock_scene(bool deflect_c) {
  Scene s;
  s.model.domain = Domain::rigid_box({20, 20, 60});
  s.positions = {{10, 10, 10}, {12, 10, 10}, {7, 10, 10}, {11.5, 10, 4}};
  s.velocities = {{0, 0, 0}, {-1, 0, 0}, {0.5, 0, 0}, {0, 0, 10}};
  if (deflect_c) {
    s.positions.push_back({7.4, 10, 8.92});
    s.velocities.push_back({0, 0, 0.1});
  }
  s.model.rates.assign(s.positions.size(), 1e-3);
  s.model.fastest_rate = 1e-3;
  s.model.final_scale_bound = std::numeric_limits<double>::infinity();
  return s;
}

std::uint32_t internal_id(const LsEngine& engine, std::uint32_t external) {
  for (std::uint32_t i = 0; i < engine.size(); ++i) {
    if (engine.external_id(i) == external) return i;
  }
  return engine.size();
}

/// Steps the scene to A's invalid event and returns how many runner-ups that event took (0 or
/// 1); A's next pair event afterwards is returned in @p next_partner (external id) at @p next_time,
/// and the brute force's contact time of A and C from the invalid event in @p contact_with_c.
void run_to_the_invalid_event(bool deflect_c, std::uint64_t& taken, std::uint32_t& next_partner, double& next_time,
                              double& contact_with_c) {
  Scene s = knock_scene(deflect_c);
  LsEngine engine(s.model, 500, s.positions, s.velocities);
  const std::uint32_t a = internal_id(engine, 0), b = internal_id(engine, 1), c = internal_id(engine, 2);
  taken = 2;
  next_partner = engine.size();
  next_time = -1;
  bool seen = false;
  for (std::size_t k = 0; k < 200 && engine.now() < 8; ++k) {
    expect_keys_bound_every_pair(engine, k);
    const std::uint64_t before = engine.runner_up_events();
    const LsEvent e = engine.step();
    ASSERT_NE(e.kind, EventKind::none);
    if (e.kind == EventKind::pair && (e.i == a || e.j == a)) {
      if (!seen) {
        // The first event of A is the invalid one with B, at about t = 1.
        ASSERT_EQ(e.i, a);
        ASSERT_EQ(e.j, b);
        ASSERT_FALSE(e.valid);
        EXPECT_NEAR(e.time, 0.997, 2e-3);
        taken = engine.runner_up_events() - before;
        seen = true;
        // A's true next contact with C from here, on C's course now.
        contact_with_c = engine.now() + engine.brute_force_pair_time(a, c);
      } else if (e.valid) {
        next_partner = engine.external_id(e.i == a ? e.j : e.i);
        next_time = e.time;
        break;
      }
    }
  }
  EXPECT_TRUE(seen);
}

TEST(LsRunnerUp, TakenWhenItsPartnerKeptItsCourse) {
  std::uint64_t taken = 0;
  std::uint32_t partner = 0;
  double time = 0, with_c = 0;
  run_to_the_invalid_event(false, taken, partner, time, with_c);
  EXPECT_EQ(taken, 1u);
  // A's next event is C's, at the contact time the brute force gives.
  EXPECT_EQ(partner, 2u);
  EXPECT_NEAR(with_c, 3.98, 1e-2);
  EXPECT_NEAR(time, with_c, 1e-12 * 500);
}

TEST(LsRunnerUp, NotTakenWhenItsPartnerChangedCourseToo) {
  std::uint64_t taken = 0;
  std::uint32_t partner = 0;
  double time = 0, with_c = 0;
  run_to_the_invalid_event(true, taken, partner, time, with_c);
  EXPECT_EQ(taken, 0u);
  // A searched afresh and found C on its new course (E and F rest 1.8 and 2.8 from A).
  EXPECT_EQ(partner, 2u);
  EXPECT_GT(with_c, 3.98 + 1e-3);
  EXPECT_NEAR(time, with_c, 1e-12 * 500);
}

struct InvariantCase {
  Box box;
  bool polydisperse;
};

class LsRunnerUpInvariant : public testing::TestWithParam<InvariantCase> {};

// Every domain kind, and a size ratio of 10 whose searches rule subtrees out (where a runner-up
// is only kept up to the smallest bound used): at every step of a dense run, the keys bound
// every pair's next contact, and runner-ups are taken.
TEST_P(LsRunnerUpInvariant, KeysBoundEveryPairWhileRunnerUpsAreTaken) {
  const InvariantCase c = GetParam();
  const std::size_t n = c.polydisperse ? 100 : 50;
  const std::vector<double> d = c.polydisperse ? test::bidisperse(n / 10, n - n / 10, 10.0) : test::monodisperse(n);
  PackOptions o = test::make_options(c.box, d, c.polydisperse ? 0.2 : 0.45);
  o.initial_temperature = c.polydisperse ? 0.01 : 100.0;
  const LsModel model = make_model(o);
  const PackCheckpoint start = make_initial_state(o, model);
  LsEngine engine(model, start.growth_scale, start.positions, start.velocities);
  while (engine.collisions() < 3 * n && !engine.size_limit_reached()) engine.step();
  const std::uint64_t taken_before = engine.runner_up_events();
  for (std::size_t k = 0; k < 1500 && !engine.size_limit_reached(); ++k) {
    expect_keys_bound_every_pair(engine, k);
    if (testing::Test::HasFatalFailure()) return;
    engine.step();
  }
  EXPECT_GT(engine.runner_up_events(), taken_before);
}

std::string invariant_case_name(const testing::TestParamInfo<InvariantCase>& p) {
  return test::box_name(p.param.box) + (p.param.polydisperse ? "Ratio10" : "Mono");
}

INSTANTIATE_TEST_SUITE_P(
    Fast, LsRunnerUpInvariant,
    testing::Values(InvariantCase{Box::periodic, false}, InvariantCase{Box::rigid, false},
                    InvariantCase{Box::cylinder_periodic, false}, InvariantCase{Box::cylinder_rigid, false},
                    InvariantCase{Box::periodic, true}, InvariantCase{Box::rigid, true}, InvariantCase{Box::cylinder_rigid, true}),
    invariant_case_name);

}  // namespace
}  // namespace packforge
