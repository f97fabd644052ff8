// SPDX-License-Identifier: MIT
/// @file Domain geometry: volumes, minimum image, wrapping, wall clearance and periodic images.
#include <gtest/gtest.h>

#include <cstdint>
#include <numbers>
#include <vector>

#include "packer/domain.hpp"
#include "packer/errors.hpp"

namespace packforge {
namespace {

TEST(Domain, VolumesOfEachKind) {
  EXPECT_DOUBLE_EQ(Domain::periodic_box({2, 3, 4}).volume(), 24.0);
  EXPECT_DOUBLE_EQ(Domain::rigid_box({2, 3, 4}).volume(), 24.0);
  EXPECT_DOUBLE_EQ(Domain::cylinder(2, 5, CylinderEnds::rigid).volume(), std::numbers::pi * 4 * 5);
}

TEST(Domain, RejectsNonPositiveLengths) {
  EXPECT_THROW(Domain::periodic_box({1, 0, 1}), GeometryError);
  EXPECT_THROW(Domain::rigid_box({1, -1, 1}), GeometryError);
  EXPECT_THROW(Domain::cylinder(0, 1, CylinderEnds::periodic), GeometryError);
  EXPECT_THROW(Domain::cylinder(1, std::nan(""), CylinderEnds::periodic), GeometryError);
}

TEST(Domain, MinimumImageOnlyOnPeriodicAxes) {
  const Vec3 d{0.9, -0.8, 0.9};
  EXPECT_NEAR(Domain::periodic_box({1, 1, 1}).minimum_image(d).x, -0.1, 1e-15);
  EXPECT_NEAR(Domain::periodic_box({1, 1, 1}).minimum_image(d).y, 0.2, 1e-15);
  EXPECT_EQ(Domain::rigid_box({1, 1, 1}).minimum_image(d), d);
  const Vec3 c = Domain::cylinder(1, 1, CylinderEnds::periodic).minimum_image(d);
  EXPECT_EQ(c.x, 0.9);
  EXPECT_NEAR(c.z, -0.1, 1e-15);
}

TEST(Domain, WrapMapsIntoTheCell) {
  const Domain box = Domain::periodic_box({2, 2, 2});
  const Vec3 w = box.wrap({-0.5, 4.25, 2.0});
  EXPECT_DOUBLE_EQ(w.x, 1.5);
  EXPECT_DOUBLE_EQ(w.y, 0.25);
  EXPECT_DOUBLE_EQ(w.z, 0.0);
  // A coordinate a hair below zero must not wrap to exactly the period.
  EXPECT_LT(box.wrap({-1e-18, 0, 0}).x, 2.0);
}

TEST(Domain, WallClearance) {
  EXPECT_EQ(Domain::periodic_box({1, 1, 1}).wall_clearance({0.5, 0.5, 0.5}), std::numeric_limits<double>::infinity());
  EXPECT_DOUBLE_EQ(Domain::rigid_box({1, 2, 3}).wall_clearance({0.2, 1, 1.5}), 0.2);
  const Domain periodic_ends = Domain::cylinder(2, 10, CylinderEnds::periodic);
  EXPECT_DOUBLE_EQ(periodic_ends.wall_clearance({1.2, 0, 0.1}), 0.8);
  const Domain rigid_ends = Domain::cylinder(2, 10, CylinderEnds::rigid);
  EXPECT_DOUBLE_EQ(rigid_ends.wall_clearance({1.2, 0, 0.1}), 0.1);
  EXPECT_LT(rigid_ends.wall_clearance({3, 0, 5}), 0);
}

TEST(Domain, LargestAdmissibleDiameter) {
  EXPECT_DOUBLE_EQ(Domain::periodic_box({4, 2, 6}).largest_admissible_diameter(), 1.0);
  EXPECT_DOUBLE_EQ(Domain::rigid_box({4, 2, 6}).largest_admissible_diameter(), 2.0);
  EXPECT_DOUBLE_EQ(Domain::cylinder(3, 4, CylinderEnds::periodic).largest_admissible_diameter(), 2.0);
  EXPECT_DOUBLE_EQ(Domain::cylinder(3, 4, CylinderEnds::rigid).largest_admissible_diameter(), 4.0);
}

// Brute force: every shift n in [-3, 3]^3 whose ball overlaps the box with positive depth.
std::vector<Vec3> overlapping_images(const Domain& d, const Vec3& c, double reach) {
  std::vector<Vec3> out;
  const auto periodic = d.periodic_axes();
  const Vec3 w = d.wrap(c), lo = d.lower(), hi = d.upper(), L = d.edge_lengths();
  for (int x = -3; x <= 3; ++x)
    for (int y = -3; y <= 3; ++y)
      for (int z = -3; z <= 3; ++z) {
        const int n[3] = {x, y, z};
        Vec3 p = w;
        bool in = true;
        for (int a = 0; a < 3; ++a) {
          if (!periodic[a] && n[a] != 0) in = false;
          p[a] += n[a] * L[a];
          if (n[a] != 0 && !(p[a] - reach < hi[a] && p[a] + reach > lo[a])) in = false;
        }
        if (in) out.push_back(p);
      }
  return out;
}

TEST(Domain, PeriodicImagesAreThoseThatReachTheCell) {
  const Domain box = Domain::periodic_box({2, 3, 4});
  auto images = [](const Domain& d, const Vec3& c, double reach) {
    std::vector<Vec3> out;
    d.for_each_periodic_image(c, reach, [&](const Vec3& p) { out.push_back(p); });
    return out;
  };
  // Deep inside: the wrapped centre alone.
  auto one = images(box, {1 + 2, 1.5 - 3, 2}, 0.4);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_DOUBLE_EQ(one[0].x, 1.0);
  EXPECT_DOUBLE_EQ(one[0].y, 1.5);
  // Near the corner (0, 0, 0): 2^3 images, the wrapped centre first.
  auto corner = images(box, {0.1, 2.9, 0.2}, 0.3);
  ASSERT_EQ(corner.size(), 8u);
  EXPECT_EQ(corner[0], (Vec3{0.1, 2.9, 0.2}));
  // A reach over half a period (a narrow band around a large sphere) wraps to both sides.
  auto wide = images(box, {1.0, 1.5, 2.0}, 1.2);
  EXPECT_EQ(wide.size(), 3u * 1u * 1u);
  // Rigid axes never shift; a cylinder with periodic ends shifts along z only.
  EXPECT_EQ(images(Domain::rigid_box({1, 1, 1}), {0.05, 0.05, 0.05}, 0.2).size(), 1u);
  auto cyl = images(Domain::cylinder(1, 2, CylinderEnds::periodic), {0.9, 0, 1.95}, 0.1);
  ASSERT_EQ(cyl.size(), 2u);
  EXPECT_DOUBLE_EQ(cyl[1].z, 1.95 - 2);
  EXPECT_DOUBLE_EQ(cyl[1].x, 0.9);
  // Against brute force over random centres and reaches (as sets: the order is the visitor's).
  std::uint64_t s = 12345;
  auto next = [&] { return static_cast<double>(s = s * 6364136223846793005ULL + 1442695040888963407ULL) / 18446744073709551616.0; };
  for (int t = 0; t < 500; ++t) {
    const Vec3 c{6 * next() - 3, 9 * next() - 3, 12 * next() - 4};
    const double reach = 2.5 * next();
    auto got = images(box, c, reach), want = overlapping_images(box, c, reach);
    ASSERT_EQ(got.size(), want.size()) << t;
    for (const auto& p : want) {
      bool found = false;
      for (const auto& q : got) found = found || (std::abs(p.x - q.x) + std::abs(p.y - q.y) + std::abs(p.z - q.z) < 1e-12);
      EXPECT_TRUE(found) << t;
    }
  }
}

}  // namespace
}  // namespace packforge
