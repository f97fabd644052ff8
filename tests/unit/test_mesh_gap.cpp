// SPDX-License-Identifier: MIT
/// @file The gap policy (every gap >= g_min after shrinking, the default within the volume budget,
/// cutoff and blended binder) and the element quality measures, without a meshing library.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mesh/gap_policy.hpp"
#include "mesh/gap_sizing.hpp"
#include "mesh/mesh_options.hpp"
#include "mesh/mesh_quality.hpp"
#include "packer/errors.hpp"
#include "test_mesh_packs.hpp"

namespace packforge::mesh {
namespace {

// The report names each setting as the scene does, so a report's line pasted into a scene
// selects the same setting: every name parses back to its value, and the names are distinct.
TEST(MeshOptionNames, ParseBackToTheirValues) {
  for (MeshBackend b : {MeshBackend::gmsh, MeshBackend::cgal}) EXPECT_EQ(parse_backend(backend_name(b)), b);
  for (GapPolicy p : {GapPolicy::shrink, GapPolicy::merge}) EXPECT_EQ(parse_gap_policy(gap_policy_name(p)), p);
  for (VolumeMesher m : {VolumeMesher::delaunay, VolumeMesher::hxt}) {
    EXPECT_EQ(parse_volume_mesher(volume_mesher_name(m)), m);
  }
  EXPECT_STRNE(backend_name(MeshBackend::gmsh), backend_name(MeshBackend::cgal));
  EXPECT_THROW(parse_backend("netgen"), ScenarioError);
  EXPECT_THROW(parse_gap_policy("grow"), ScenarioError);
}

// O(N^2) oracle: the smallest surface gap under the minimum image among meshed particles.
double smallest_gap(const Pack& pack, const std::vector<Vec3>& centres, const std::vector<double>& radii) {
  double smallest = 1e300;
  for (std::size_t i = 0; i < pack.size(); ++i)
    for (std::size_t j = i + 1; j < pack.size(); ++j) {
      if (radii[i] <= 0 || radii[j] <= 0) continue;
      smallest = std::min(smallest, norm(pack.domain.minimum_image(centres[j] - centres[i])) - radii[i] - radii[j]);
    }
  return smallest;
}

class GapDomains : public ::testing::TestWithParam<std::string> {};

TEST_P(GapDomains, ExplicitMinGapIsReachedEverywhere) {
  const Pack pack = testing::random_pack(testing::test_domain(GetParam()), 5, 40, 0.6, 1.2);
  const GapDecision d = apply_gap_policy(pack, {.element_size = 1.0, .min_gap = 0.2});
  EXPECT_DOUBLE_EQ(d.min_gap, 0.2);
  EXPECT_GE(smallest_gap(pack, d.centres, d.radii), 0.2 - 1e-12);
  for (std::size_t i = 0; i < pack.size(); ++i) {
    EXPECT_LE(d.radii[i], pack.radii[i]);
    const double clearance = pack.domain.wall_clearance(d.centres[i]);
    if (std::isfinite(clearance) && d.radii[i] > 0) {
      EXPECT_GE(clearance - d.radii[i], 0.2 - 1e-12);
    }
  }
  EXPECT_GT(d.shrunk, 0u);
}

TEST_P(GapDomains, DefaultGapKeepsEveryMaterialWithinOnePercent) {
  const Pack pack = testing::random_pack(testing::test_domain(GetParam()), 9, 40, 0.6, 1.2);
  const GapDecision d = apply_gap_policy(pack, {.element_size = 1.0});
  EXPECT_LE(d.min_gap, 0.1 + 1e-12);
  EXPECT_GT(d.min_gap, 0.0);
  EXPECT_LE(d.largest_relative_change, 0.01 + 1e-9);
  EXPECT_GE(smallest_gap(pack, d.centres, d.radii), d.min_gap - 1e-12);
  for (std::size_t k = 1; k < d.fractions.size(); ++k) EXPECT_LE(std::abs(d.fractions[k].relative_change), 0.01 + 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Domains, GapDomains,
                         ::testing::Values("periodic_box", "rigid_box", "cylinder_periodic", "cylinder_rigid"));

TEST(GapPolicy, SmallParticlesAreCutOffIntoABlendedBinder) {
  Pack pack = testing::empty_pack(Domain::periodic_box({10, 10, 10}));
  pack.add({5, 5, 5}, 2.0, 0);
  pack.add({1, 1, 1}, 0.2, 1);  // Al, below the cutoff
  const GapDecision d = apply_gap_policy(pack, {.element_size = 1.0, .cutoff_diameter = 1.0});
  EXPECT_EQ(d.cut_off, 1u);
  EXPECT_EQ(d.radii[1], 0.0);
  EXPECT_EQ(d.radii[0], 2.0);
  EXPECT_GT(d.materials[0].properties.conductivity, pack.binder.properties.conductivity);
  EXPECT_GT(d.materials[0].properties.density, pack.binder.properties.density);
}

TEST(GapPolicy, BlendIsExactAtTheLimits) {
  const MaterialProperties m{1000, 0.2, 2000}, p{2000, 10, 1000};
  const MaterialProperties none = blend_properties(m, {p}, {0.0});
  EXPECT_DOUBLE_EQ(none.conductivity, m.conductivity);
  EXPECT_DOUBLE_EQ(none.density, m.density);
  const MaterialProperties half = blend_properties(m, {p}, {0.5});
  EXPECT_DOUBLE_EQ(half.density, 1500);
  EXPECT_NEAR(half.heat_capacity, (0.5 * 1000 * 2000 + 0.5 * 2000 * 1000) / 1500.0, 1e-9);
  // Maxwell-Garnett lies above the series and below the parallel bound.
  EXPECT_GT(half.conductivity, 1 / (0.5 / 0.2 + 0.5 / 10));
  EXPECT_LT(half.conductivity, 0.5 * 0.2 + 0.5 * 10);
}

TEST(GapPolicy, InvalidOptionsAreRefused) {
  const Pack pack = testing::empty_pack(Domain::periodic_box({1, 1, 1}));
  EXPECT_THROW(apply_gap_policy(pack, {.element_size = 0.0}), ScenarioError);
  for (double f : {0.0, -0.1, 0.7}) {
    EXPECT_THROW(apply_gap_policy(pack, {.element_size = 1.0, .gap_policy = GapPolicy::merge, .neck_fraction = f}),
                 ScenarioError);
  }
  EXPECT_NO_THROW(apply_gap_policy(pack, {.element_size = 1.0, .gap_policy = GapPolicy::merge}));
}

TEST(GapSizing, HoldsTwiceTheGapAtAGapAndGradesAway) {
  Pack pack = testing::empty_pack(Domain::periodic_box({10, 10, 10}));
  pack.add({4, 5, 5}, 1.0, 0);
  pack.add({6.2, 5, 5}, 1.0, 0);  // gap 0.2, centre (5.1, 5, 5)
  const GapDecision d = apply_gap_policy(pack, {.element_size = 1.0, .min_gap = 0.0});
  const GapSizing sizing(pack, d, 1.0);
  EXPECT_EQ(sizing.sites(), 1u);
  EXPECT_NEAR(sizing.size_at({5.1, 5, 5}), 0.4, 1e-9);
  EXPECT_NEAR(sizing.size_at({5.1, 5.5, 5}), 2 * (0.2 + 0.25 / (2 * 0.5)), 1e-9);
  EXPECT_DOUBLE_EQ(sizing.size_at({5.1, 8, 5}), 1.0);
}

TEST(GapSizing, SeesGapsAcrossPeriodicFacesFromBothSides) {
  Pack pack = testing::empty_pack(Domain::periodic_box({10, 10, 10}));
  // 0.15 from the face x = 0: a face site, outside the nudge band at 16 elements per circle
  // (0.3 surface elements of 2 pi / 16 = 0.118; at 12 the band, 0.157, would take it).
  pack.add({1.15, 5, 5}, 1.0, 0);
  const GapDecision d = apply_gap_policy(pack, {.element_size = 1.0, .min_gap = 0.0, .elements_per_circle = 16});
  ASSERT_EQ(d.nudged, 0u);
  const GapSizing sizing(pack, d, 1.0);
  EXPECT_EQ(sizing.sites(), 1u);
  EXPECT_NEAR(sizing.size_at({0.0, 5, 5}), 0.3, 1e-9);  // twice the gap
  EXPECT_NEAR(sizing.size_at({10.0, 5, 5}), 0.3, 1e-9);
  EXPECT_DOUBLE_EQ(sizing.size_at({5, 5, 5}), 1.0);
}

TEST(GapSizing, FloorsPairGapsAtSevenGapsUpToAQuarterOfH) {
  Pack pack = testing::empty_pack(Domain::periodic_box({10, 10, 10}));
  pack.add({4, 5, 5}, 1.0, 0);
  pack.add({6.02, 5, 5}, 1.0, 0);  // gap 0.02, centre (5.01, 5, 5)
  // An explicit g_min of 0.02: floor min(0.25 h, 7 g) = 0.14, above twice the gap.
  const GapDecision thin = apply_gap_policy(pack, {.element_size = 1.0, .min_gap = 0.02});
  ASSERT_NEAR(thin.min_gap, 0.02, 1e-12);
  EXPECT_NEAR(GapSizing(pack, thin, 1.0).size_at({5.01, 5, 5}), 7 * 0.02, 1e-9);
  // A g_min of 0.05 puts 7 g above h / 4: the floor is h / 4 (the shrink opened the gap to 0.05).
  const GapDecision wide = apply_gap_policy(pack, {.element_size = 1.0, .min_gap = 0.05});
  EXPECT_NEAR(GapSizing(pack, wide, 1.0).size_at({5.01, 5, 5}), 0.25, 1e-9);
}

TEST(GapSizing, RefinesAtAPeriodicEdgeASphereNearlyTouches) {
  Pack pack = testing::empty_pack(Domain::periodic_box({10, 10, 10}));
  // 1.05 from the edge x = y = 0 (gap 0.05 to it), crossing both faces at 42 deg (gap 0.2575).
  const double c = 1.05 / std::sqrt(2.0);
  pack.add({c, c, 5}, 1.0, 0);
  const GapDecision d = apply_gap_policy(pack, {.element_size = 1.0, .min_gap = 0.0});
  const GapSizing sizing(pack, d, 1.0);
  EXPECT_EQ(sizing.sites(), 3u);  // the two faces and the edge
  // Twice the gap on the edge, no floor, and at its periodic images.
  for (const Vec3& x : {Vec3{0, 0, 5}, Vec3{10, 0, 5}, Vec3{10, 10, 5}}) EXPECT_NEAR(sizing.size_at(x), 0.1, 1e-9);
  EXPECT_NEAR(sizing.size_at({0, 0, 5.3}), 2 * (0.05 + 0.09 / 2), 1e-9);
}

// O(N^2) oracle of GapSizing: the size rule of gap_sizing.hpp over every pair gap and every
// sphere's periodic faces, edges and corners, with no grid.
double gap_size_brute_force(const Pack& pack, const GapDecision& d, double h, const Vec3& x) {
  const Domain& domain = pack.domain;
  double floor = 0.25 * h;
  if (d.min_gap > 0) floor = std::min(floor, GapSizing::kFloorGaps * d.min_gap);
  double size = h;
  auto site = [&](const Vec3& centre, double gap, double r_red, double site_floor) {
    const double rho2 = norm2(domain.minimum_image(domain.wrap(x) - centre));
    size = std::min(size, std::max(site_floor, 2 * (gap + rho2 / (2 * r_red))));
  };
  for (std::size_t i = 0; i < pack.size(); ++i) {
    if (d.radii[i] <= 0) continue;
    for (std::size_t j = i + 1; j < pack.size(); ++j) {
      if (d.radii[j] <= 0) continue;
      const Vec3 between = domain.minimum_image(pack.centres[j] - pack.centres[i]);
      const double distance = norm(between), gap = distance - d.radii[i] - d.radii[j];
      if (gap >= 0.5 * h) continue;
      site(domain.wrap(pack.centres[i] + between * ((d.radii[i] + 0.5 * gap) / distance)), gap,
           d.radii[i] * d.radii[j] / (d.radii[i] + d.radii[j]), floor);
    }
    const auto periodic = domain.periodic_axes();
    const Vec3 c = domain.wrap(pack.centres[i]), lo = domain.lower(), up = domain.upper();
    for (int mask = 1; mask < 8; ++mask)
      for (int ends = 0; ends < 8; ++ends) {
        bool usable = (ends & ~mask) == 0;
        Vec3 foot = c;
        for (int a = 0; a < 3; ++a) {
          if (!(mask >> a & 1)) continue;
          usable = usable && periodic[a];
          foot[a] = (ends >> a & 1) ? up[a] : lo[a];
        }
        const double gap = std::abs(norm(c - foot) - d.radii[i]);
        if (usable && gap < 0.5 * h) site(domain.wrap(foot), gap, d.radii[i], 0.0);
      }
  }
  return size;
}

class GapSizingDomains : public ::testing::TestWithParam<std::string> {};

// The grid sees every site that can lower the size: the same sizes as the oracle at random
// points, across periodic faces too, with gaps between pairs and to faces of every width.
TEST_P(GapSizingDomains, GridGivesTheBruteForceSizes) {
  const Pack pack = testing::random_pack(testing::test_domain(GetParam()), 17, 60, 0.5, 1.3);
  const double h = 1.5;
  const GapDecision d = apply_gap_policy(pack, {.element_size = h, .min_gap = 0.0});
  const GapSizing sizing(pack, d, h);
  ASSERT_GT(sizing.sites(), 20u);
  Random random(5);
  const Vec3 lo = pack.domain.lower(), up = pack.domain.upper();
  std::size_t refined = 0;
  for (int k = 0; k < 4000; ++k) {
    const Vec3 x{random.uniform(lo.x, up.x), random.uniform(lo.y, up.y), random.uniform(lo.z, up.z)};
    const double expected = gap_size_brute_force(pack, d, h, x);
    ASSERT_NEAR(sizing.size_at(x), expected, 1e-12) << "at (" << x.x << ", " << x.y << ", " << x.z << ")";
    refined += expected < h;
  }
  EXPECT_GT(refined, 100u);  // the points probe the gaps, not only the bulk at h
}

INSTANTIATE_TEST_SUITE_P(Domains, GapSizingDomains,
                         ::testing::Values("periodic_box", "rigid_box", "cylinder_periodic", "cylinder_rigid"));

// One acos of the largest cosine is the smallest of the six angles, bit for bit (the sliver
// removal and the volume step compare these values, so the meshes stay the same), on random
// tetrahedra from regular to nearly flat, and on a degenerate one.
TEST(Quality, SmallestDihedralAngleIsTheMinimumOfTheSix) {
  Random random(11);
  for (int k = 0; k < 20000; ++k) {
    const double flat = k % 2 == 0 ? 1.0 : std::pow(10.0, -random.uniform(0, 8));
    auto point = [&] { return Vec3{random.uniform(-1, 1), random.uniform(-1, 1), flat * random.uniform(-1, 1)}; };
    const Vec3 a = point(), b = point(), c = point(), d = point();
    const auto angles = dihedral_angles(a, b, c, d);
    ASSERT_EQ(smallest_dihedral_angle(a, b, c, d), *std::min_element(angles.begin(), angles.end()));
  }
  const Vec3 o{0, 0, 0};
  EXPECT_EQ(smallest_dihedral_angle(o, o, {1, 0, 0}, {0, 1, 0}), 0.0);
}

TEST(Quality, RegularTetrahedron) {
  const Vec3 a{1, 1, 1}, b{1, -1, -1}, c{-1, 1, -1}, d{-1, -1, 1};
  for (double angle : dihedral_angles(a, b, c, d)) EXPECT_NEAR(angle, std::acos(1.0 / 3.0), 1e-12);
  EXPECT_NEAR(radius_ratio(a, b, d, c), 1.0, 1e-12);  // positively oriented order
  EXPECT_EQ(radius_ratio(a, b, c, d), 0.0);         // inverted: no quality
}

TEST(Quality, SliverHasSmallAnglesAndRatio) {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0.5, 1, 0.01}, d{0.5, 0, 1};
  const Vec3 flat{0.5, 0.5, 0.001};
  const auto angles = dihedral_angles(a, b, flat, c);
  EXPECT_LT(*std::min_element(angles.begin(), angles.end()), 5 * std::numbers::pi / 180);
  EXPECT_LT(radius_ratio(a, b, flat, c), 0.1);
  EXPECT_GT(radius_ratio(a, b, c, d), 0.3);
}

}  // namespace
}  // namespace packforge::mesh
