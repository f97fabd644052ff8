// SPDX-License-Identifier: MIT
/// @file InterfaceGrading against the brute-force minimum over every sphere (minimum image), in
/// periodic boxes with many and with fewer than three grid cells per axis, and in a rigid box.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mesh/interface_grading.hpp"
#include "packer/random.hpp"
#include "test_mesh_packs.hpp"

namespace packforge::mesh {
namespace {

// The pack's spheres as meshed, unchanged (wrapped centres, as the gap policy leaves them).
GapDecision as_meshed(const Pack& pack) {
  GapDecision d;
  d.radii = pack.radii;
  for (const auto& c : pack.centres) d.centres.push_back(pack.domain.wrap(c));
  return d;
}

double brute_force(const Pack& pack, const GapDecision& d, double h, double n, double grading, const Vec3& x) {
  double size = h;
  for (std::size_t i = 0; i < pack.size(); ++i) {
    const double s = std::min(h, 2 * std::numbers::pi * d.radii[i] / n);
    const double distance = std::abs(norm(pack.domain.minimum_image(pack.domain.wrap(x) - d.centres[i])) - d.radii[i]);
    size = std::min(size, s + grading * distance);
  }
  return size;
}

void expect_exact(const Domain& domain, std::size_t count, double r_min, double r_max, double h, double grading) {
  const Pack pack = testing::random_pack(domain, 5, count, r_min, r_max, 0.05);
  ASSERT_GE(pack.size(), count / 2);
  const GapDecision d = as_meshed(pack);
  const double n = 16;
  const InterfaceGrading grading_function(pack, d, h, n, grading);
  Random random(9);
  const Vec3 lo = domain.lower(), up = domain.upper();
  double smallest = h;
  for (int k = 0; k < 4000; ++k) {
    // Points inside and a little outside the box (the callback's points may lie on or past a face).
    const Vec3 x{random.uniform(lo.x - 0.1, up.x + 0.1), random.uniform(lo.y - 0.1, up.y + 0.1),
                 random.uniform(lo.z - 0.1, up.z + 0.1)};
    const double expected = brute_force(pack, d, h, n, grading, x);
    ASSERT_NEAR(grading_function.size_at(x), expected, 1e-12 * h) << "at (" << x.x << " " << x.y << " " << x.z << ")";
    smallest = std::min(smallest, expected);
  }
  EXPECT_LT(smallest, h);  // the points did reach the graded zone
  // On a sphere's surface, away from the others: its own curvature size.
  const double s0 = std::min(h, 2 * std::numbers::pi * d.radii[0] / n);
  EXPECT_LE(grading_function.size_at(d.centres[0] + Vec3{d.radii[0], 0, 0}), s0 + 1e-12);
}

TEST(InterfaceGrading, EqualsTheMinimumOverEverySphereInAPeriodicBox) {
  expect_exact(Domain::periodic_box({12, 10, 11}), 40, 0.6, 1.2, 1.5, 0.3);
}

TEST(InterfaceGrading, EqualsTheMinimumWithFewerThanThreeCellsPerAxis) {
  // Reach r_max + (h - s_min) / grading is about 4: one or two cells per axis, each visited once.
  expect_exact(Domain::periodic_box({5, 6, 9}), 12, 0.5, 0.8, 1.5, 0.3);
}

TEST(InterfaceGrading, EqualsTheMinimumInARigidBox) {
  expect_exact(Domain::rigid_box({12, 12, 12}), 40, 0.6, 1.2, 1.5, 0.5);
}

}  // namespace
}  // namespace packforge::mesh
