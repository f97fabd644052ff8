// SPDX-License-Identifier: MIT
/// @file Convex surface patches on spheres (Lawson flips) and the nudge of spheres off periodic
/// faces, edges and corners: the two rules that keep slivers out of gmsh meshes of packs.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "mesh/gap_policy.hpp"
#include "mesh/periodic_nudge.hpp"
#include "mesh/sphere_surface_flips.hpp"
#include "sphere_patch_lawson.hpp"
#include "packer/random.hpp"
#include "test_mesh_packs.hpp"

namespace packforge::mesh {
namespace {

using Triangles = std::vector<std::array<std::uint32_t, 3>>;

Vec3 cross3(const Vec3& a, const Vec3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

// Oracle: interior edges whose fourth vertex lies outside the plane of the other triangle.
std::size_t reflex_edges(const std::vector<Vec3>& nodes, const Triangles& triangles) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> edges;
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) edges[std::minmax(triangles[t][k], triangles[t][(k + 1) % 3])].push_back(t);
  std::size_t reflex = 0;
  for (const auto& [edge, tris] : edges) {
    if (tris.size() != 2) continue;
    const auto& f = triangles[tris[0]];
    std::uint32_t d = 0;
    for (auto x : triangles[tris[1]]) if (x != edge.first && x != edge.second) d = x;
    const Vec3 n = cross3(nodes[f[1]] - nodes[f[0]], nodes[f[2]] - nodes[f[0]]);
    if (dot(n, nodes[d] - nodes[f[0]]) > 1e-9 * norm(n)) ++reflex;
  }
  return reflex;
}

std::set<std::pair<std::uint32_t, std::uint32_t>> boundary_edges(const Triangles& triangles) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> count;
  for (const auto& t : triangles) for (int k = 0; k < 3; ++k) ++count[std::minmax(t[k], t[(k + 1) % 3])];
  std::set<std::pair<std::uint32_t, std::uint32_t>> out;
  for (const auto& [e, c] : count) if (c == 1) out.insert(e);
  return out;
}

TEST(SphereSurfaceFlips, TheValleyDiagonalOfAQuadIsFlipped) {
  // a, b low on the cap, c, d higher: the diagonal ab is a valley, cd a ridge.
  const double s = 0.3, t = 0.2;
  const std::vector<Vec3> nodes = {{-s, 0, std::sqrt(1 - s * s)}, {s, 0, std::sqrt(1 - s * s)},
                                   {0, -t, std::sqrt(1 - t * t)}, {0, t, std::sqrt(1 - t * t)}};
  Triangles triangles = {{0, 1, 3}, {1, 0, 2}};
  ASSERT_EQ(reflex_edges(nodes, triangles), 1u);
  EXPECT_EQ(testing::make_sphere_patch_convex(nodes, triangles, {0, 0, 0}), 1u);
  EXPECT_EQ(reflex_edges(nodes, triangles), 0u);
  for (const auto& f : triangles) {
    EXPECT_GT(dot(cross3(nodes[f[1]] - nodes[f[0]], nodes[f[2]] - nodes[f[0]]), nodes[f[0]]), 0);  // still outward
  }
  // Convex already: nothing to do.
  EXPECT_EQ(testing::make_sphere_patch_convex(nodes, triangles, {0, 0, 0}), 0u);
}

TEST(SphereSurfaceFlips, AJitteredLatitudeLongitudePatchEndsConvexWithItsBoundaryKept) {
  // A 12 x 12 patch of a sphere of radius 2 about (1, 2, 3), nodes jittered on the sphere, each
  // quad split along an arbitrary diagonal: many valleys.
  const Vec3 centre{1, 2, 3};
  const double radius = 2;
  Random random(5);
  const int n = 12;
  std::vector<Vec3> nodes;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double theta = 0.4 + 1.2 * (i + random.uniform(-0.3, 0.3) * (i > 0 && i < n)) / n;
      const double phi = 1.5 * (j + random.uniform(-0.3, 0.3) * (j > 0 && j < n)) / n;
      nodes.push_back(centre + Vec3{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)} * radius);
    }
  Triangles triangles;
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(i * (n + 1) + j); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const auto a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (random.uniform(0, 1) < 0.5) {
        triangles.push_back({a, b, c});
        triangles.push_back({a, c, d});
      } else {
        triangles.push_back({a, b, d});
        triangles.push_back({b, c, d});
      }
    }
  for (auto& f : triangles) {
    if (dot(cross3(nodes[f[1]] - nodes[f[0]], nodes[f[2]] - nodes[f[0]]), nodes[f[0]] - centre) < 0) std::swap(f[1], f[2]);
  }
  const auto boundary = boundary_edges(triangles);
  ASSERT_GT(reflex_edges(nodes, triangles), 20u);
  const std::size_t size = triangles.size();
  EXPECT_GT(testing::make_sphere_patch_convex(nodes, triangles, centre), 20u);
  EXPECT_EQ(reflex_edges(nodes, triangles), 0u);
  EXPECT_EQ(triangles.size(), size);
  EXPECT_EQ(boundary_edges(triangles), boundary);
  for (const auto& f : triangles) {
    EXPECT_GT(dot(cross3(nodes[f[1]] - nodes[f[0]], nodes[f[2]] - nodes[f[0]]), nodes[f[0]] - centre), 0);
  }
}

// Oracle: is any periodic face, edge or corner of the box in the band of sphere (c, r)?
bool grazes_a_feature(const Domain& domain, const Vec3& c, double r, double surface_size) {
  const TangencyBand band;
  const Vec3 e = domain.edge_lengths();
  bool bad = false;
  for (int x = 0; x <= 1; ++x)
    for (int y = 0; y <= 1; ++y)
      for (int z = 0; z <= 1; ++z) {
        const Vec3 corner{x * e.x, y * e.y, z * e.z};
        const Vec3 d = c - corner;
        // The three faces, three edges and the corner through this corner.
        for (double dist : {std::abs(d.x), std::abs(d.y), std::abs(d.z), std::hypot(d.x, d.y), std::hypot(d.y, d.z),
                            std::hypot(d.x, d.z), norm(d)}) {
          bad = bad || (dist > r * std::cos(band.crossing_angle) && dist < r + band.clearance_fraction * surface_size);
        }
      }
  return bad;
}

TEST(PeriodicNudge, GrazingSpheresAreMovedOffFacesEdgesAndCornersAtTheirRadius) {
  Pack pack = testing::empty_pack(Domain::periodic_box({10, 10, 10}));
  pack.add({1.02, 5, 5}, 1.0, 0);        // misses the face x = 0 by 0.02
  pack.add({5, 0.99, 5}, 1.0, 0);        // cuts y = 0 at 8 degrees
  pack.add({0.72, 5, 9.28}, 1.0, 1);     // 1.018 from the edge x = 0, z = 10
  pack.add({9.4, 9.4, 9.4}, 1.05, 0);    // 1.039 from the corner
  const MeshOptions options{.element_size = 1.0, .min_gap = 0.0};
  const double size = 2 * std::numbers::pi * 1.0 / options.elements_per_circle;
  for (std::size_t i = 0; i < pack.size(); ++i) ASSERT_TRUE(grazes_a_feature(pack.domain, pack.centres[i], pack.radii[i], size)) << i;
  const GapDecision d = apply_gap_policy(pack, options);
  EXPECT_EQ(d.nudged, 4u);
  EXPECT_EQ(d.stuck, 0u);
  EXPECT_EQ(d.shrunk, 0u);
  EXPECT_DOUBLE_EQ(d.largest_relative_change, 0.0);
  for (std::size_t i = 0; i < pack.size(); ++i) {
    EXPECT_EQ(d.radii[i], pack.radii[i]);
    const double surface = std::min(1.0, 2 * std::numbers::pi * pack.radii[i] / options.elements_per_circle);
    EXPECT_FALSE(grazes_a_feature(pack.domain, d.centres[i], d.radii[i], surface)) << i;
    // No farther than the band is wide.
    EXPECT_LE(norm(pack.domain.minimum_image(d.centres[i] - pack.centres[i])),
              pack.radii[i] * (1 - std::cos(TangencyBand{}.crossing_angle)) + 0.3 * surface + 1e-12);
  }
}

TEST(PeriodicNudge, MovesNeverCloseAGapAndKeepVolumesExact) {
  const Domain domain = Domain::periodic_box({8, 8, 8});
  const Pack pack = testing::random_pack(domain, 13, 60, 0.5, 1.0, 0.0);
  const MeshOptions options{.element_size = 0.8};
  const GapDecision d = apply_gap_policy(pack, options);
  EXPECT_GT(d.nudged, 0u);
  const double g_cap = options.default_gap_fraction * options.element_size;
  for (std::size_t i = 0; i < pack.size(); ++i)
    for (std::size_t j = i + 1; j < pack.size(); ++j) {
      const double before = norm(domain.minimum_image(pack.centres[j] - pack.centres[i]));
      const double after = norm(domain.minimum_image(d.centres[j] - d.centres[i]));
      EXPECT_GE(after, std::min(before, pack.radii[i] + pack.radii[j] + g_cap) - 1e-12) << i << " " << j;
    }
  EXPECT_LE(d.largest_relative_change, options.max_fraction_change + 1e-12);
}

}  // namespace
}  // namespace packforge::mesh
