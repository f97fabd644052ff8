// SPDX-License-Identifier: MIT
/// @file The batched candidate test gives, bit for bit, the contact times of pair_contact_time()
/// with the vector kernel and with the scalar one, for every batch size (so every padding), on
/// random, touching, overlapping, receding, grazing and periodic-image candidates.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <limits>
#include <vector>

#include "packer/ls_candidate_batch.hpp"
#include "packer/ls_collision_time.hpp"
#include "packer/random.hpp"

namespace packforge {
namespace {

struct Scene {
  std::vector<LsBody> bodies;
  PairQuery query;
};

/// A query particle at the origin among @p n candidates whose gaps range from overlapping to a
/// few diameters, some moving exactly along the line of centres (grazing and head-on cases),
/// some at rest relative to the query, some touching to the last bit.
Scene make_scene(std::uint64_t seed, int n) {
  Random random(seed);
  Scene s;
  s.query.scale = random.uniform(0.1, 2.0);
  s.query.rate = random.uniform(0.01, 1.0);
  s.query.now = random.uniform(0, 5);
  s.query.centre = {random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)};
  s.query.velocity = {random.normal(), random.normal(), random.normal()};
  s.bodies.resize(n + 1);
  s.bodies[n] = LsBody{s.query.centre, s.query.now, s.query.velocity, s.query.rate};  // the query itself
  for (int k = 0; k < n; ++k) {
    LsBody& b = s.bodies[k];
    b.a = random.uniform(0.001, 3.0);
    const double contact = (s.query.rate + b.a) * s.query.scale;
    const Vec3 direction{random.normal(), random.normal(), random.normal()};
    const Vec3 unit = direction * (1 / norm(direction));
    double distance = contact * random.uniform(0.9, 4.0);
    switch (k % 6) {
      case 0: distance = contact; break;                          // touching
      case 1: distance = contact * (1 - 1e-12); break;            // overlapping by rounding
      case 2: distance = contact * (1 + 1e-12); break;            // touching to 1e-12
      default: break;
    }
    b.t = s.query.now - random.uniform(0, 1);
    b.v = Vec3{random.normal(), random.normal(), random.normal()} * random.uniform(0, 3);
    if (k % 7 == 3) b.v = s.query.velocity - unit * random.uniform(0, 2);  // along the line of centres
    if (k % 11 == 5) b.v = s.query.velocity;                               // at rest relative to the query
    // Position at b.t such that the centre is at `distance` along `unit` at the query's time.
    b.x = s.query.centre + unit * distance - b.v * (s.query.now - b.t);
  }
  return s;
}

/// pair_contact_time() from the same d and v as the kernels form them.
double reference_time(const Scene& s, std::uint32_t id, const Vec3& shift) {
  const LsBody& c = s.bodies[id];
  const Vec3 d = c.x + c.v * (s.query.now - c.t) + shift - s.query.centre;
  const Vec3 v = c.v - s.query.velocity;
  const double rates = s.query.rate + c.a;
  return pair_contact_time(d, v, rates * s.query.scale, rates);
}

void expect_reference_times(bool scalar) {
  force_scalar_contact_kernel(scalar);
  std::size_t finite = 0, touching_now = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const int n = 40;
    const Scene s = make_scene(seed, n);
    Random random(seed + 1000);
    for (int count = 1; count <= CandidateBatch::capacity; ++count) {
      CandidateBatch batch;
      std::vector<Vec3> shifts(count);
      for (int k = 0; k < count; ++k) {
        batch.id[k] = static_cast<std::uint32_t>((seed * 7 + k * 13 + count) % n);
        // Every third candidate through a periodic image on a random axis.
        if (k % 3 == 2) {
          shifts[k][static_cast<int>(random.next() % 3)] = random.uniform() < 0.5 ? -0.75 : 0.75;
        }
        batch.shift_x[k] = shifts[k].x;
        batch.shift_y[k] = shifts[k].y;
        batch.shift_z[k] = shifts[k].z;
      }
      batch.count = count;
      double times[CandidateBatch::capacity + CandidateBatch::lanes - 1];
      contact_times(s.bodies.data(), static_cast<std::uint32_t>(n), batch, s.query, times);
      for (int k = 0; k < count; ++k) {
        const double expected = reference_time(s, batch.id[k], shifts[k]);
        ASSERT_EQ(std::bit_cast<std::uint64_t>(times[k]), std::bit_cast<std::uint64_t>(expected))
            << "seed " << seed << ", batch of " << count << ", candidate " << k << ": " << times[k] << " vs "
            << expected << " (" << contact_kernel() << " kernel)";
        finite += expected < std::numeric_limits<double>::infinity();
        touching_now += expected == 0;
      }
    }
  }
  force_scalar_contact_kernel(false);
  // The scenes exercise both the finite roots and the touching-and-closing case.
  EXPECT_GT(finite, 2000u);
  EXPECT_GT(touching_now, 100u);
}

TEST(LsCandidateBatch, FastestKernelGivesTheBitsOfPairContactTime) { expect_reference_times(false); }

TEST(LsCandidateBatch, ScalarKernelGivesTheBitsOfPairContactTime) { expect_reference_times(true); }

}  // namespace
}  // namespace packforge
