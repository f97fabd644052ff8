// SPDX-License-Identifier: MIT
/// @file The sliver removal after the backend (mesh/tet_flips): 2-3 and 3-2 flips on hand-built
/// bipyramids, the constraints (triangle edges, regions) that forbid a flip, and the invariants on
/// a gmsh mesh of a pack with shallow caps (conformity, volumes, surfaces, periodic pairs).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "mesh/gap_policy.hpp"
#include "mesh/gmsh_backend.hpp"
#include "mesh/mesh_pack.hpp"
#include "mesh/periodic_pairs.hpp"
#include "mesh/tet_flips.hpp"
#include "test_mesh_packs.hpp"

namespace packforge::mesh {
namespace {

using Face = std::array<std::uint32_t, 3>;

Face sorted(Face f) {
  std::sort(f.begin(), f.end());
  return f;
}

// Each face of a tetrahedron, sorted, to the tetrahedra that own it.
std::map<Face, std::vector<std::size_t>> face_owners(const TetMesh& mesh) {
  std::map<Face, std::vector<std::size_t>> owners;
  static constexpr int faces[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    for (const auto& f : faces) owners[sorted({mesh.tets[t][f[0]], mesh.tets[t][f[1]], mesh.tets[t][f[2]]})].push_back(t);
  }
  return owners;
}

double smallest_angle_deg(const TetMesh& mesh) { return measure_quality(mesh).min_dihedral_deg; }

double total_volume(const TetMesh& mesh) {
  double v = 0;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) v += tet_volume(mesh, t);
  return v;
}

// A triangular bipyramid: ring a, b, c (nodes 0-2) in the plane z = 0 on a circle about the
// origin, apexes d = axis + (0, 0, height) (3) and e = axis - (0, 0, height) (4) for a point axis
// of that plane, its six faces as boundary triangles; either as the two tetrahedra on face abc or
// the three around edge de.
TetMesh bipyramid(double ring_radius, double height, bool around_axis, Vec3 axis = {}) {
  TetMesh mesh;
  for (int k = 0; k < 3; ++k) {
    const double angle = 2 * std::numbers::pi * k / 3;
    mesh.nodes.push_back({ring_radius * std::cos(angle), ring_radius * std::sin(angle), 0});
  }
  mesh.nodes.push_back(axis + Vec3{0, 0, height});
  mesh.nodes.push_back(axis - Vec3{0, 0, height});
  auto add = [&](std::array<std::uint32_t, 4> t) {
    mesh.tets.push_back(t);
    if (tet_volume(mesh, mesh.tets.size() - 1) < 0) std::swap(mesh.tets.back()[2], mesh.tets.back()[3]);
    mesh.tet_material.push_back(0);
    mesh.tet_particle.push_back(-1);
  };
  if (around_axis) {
    add({3, 4, 0, 1});
    add({3, 4, 1, 2});
    add({3, 4, 2, 0});
  } else {
    add({0, 1, 2, 3});
    add({0, 1, 2, 4});
  }
  for (std::uint32_t apex : {3u, 4u}) {
    for (std::uint32_t k = 0; k < 3; ++k) {
      mesh.triangles.push_back({k, (k + 1) % 3, apex});
      mesh.triangle_tag.push_back(1);
      mesh.triangle_particle.push_back(-1);
    }
  }
  return mesh;
}

TEST(TetFlips, TwoThreeFlipMendsAFlatPair) {
  // Squashed: the two tetrahedra on abc have base angles atan(0.1 / 0.5) = 11.3 deg; the three
  // around de are better.
  TetMesh mesh = bipyramid(1.0, 0.1, false);
  const double before = smallest_angle_deg(mesh), volume = total_volume(mesh);
  ASSERT_LT(before, 12.0);
  const FlipReport report = improve_by_flips(mesh, 12);
  EXPECT_EQ(report.face_flips, 1u);
  ASSERT_EQ(mesh.tets.size(), 3u);
  for (const auto& t : mesh.tets) {
    EXPECT_TRUE(std::count(t.begin(), t.end(), 3u) == 1 && std::count(t.begin(), t.end(), 4u) == 1);
  }
  EXPECT_GT(smallest_angle_deg(mesh), before + 5);
  EXPECT_NEAR(total_volume(mesh), volume, 1e-12);
  EXPECT_EQ(measure_quality(mesh).inverted, 0u);
  EXPECT_NEAR(report.min_dihedral_after_deg, smallest_angle_deg(mesh), 1e-9);
}

TEST(TetFlips, EdgeRemovalMendsASliverInARing) {
  // The axis de crosses the ring plane 0.05 from edge ab: the tetrahedron (d, e, a, b) is a
  // sliver (its four nodes nearly coplanar); the two tetrahedra on abc are not.
  TetMesh mesh = bipyramid(1.0, 1.0, true, Vec3{0.225, 0.3897, 0});
  const double before = smallest_angle_deg(mesh), volume = total_volume(mesh);
  ASSERT_LT(before, 12.0);
  const FlipReport report = improve_by_flips(mesh, 12);
  EXPECT_EQ(report.edge_removals, 1u);
  ASSERT_EQ(mesh.tets.size(), 2u);
  EXPECT_GT(smallest_angle_deg(mesh), before);
  EXPECT_NEAR(total_volume(mesh), volume, 1e-12);
  // The boundary is unchanged: each of its triangles is a face of exactly one tetrahedron.
  const auto owners = face_owners(mesh);
  for (const auto& f : mesh.triangles) EXPECT_EQ(owners.at(sorted(f)).size(), 1u);
}

TEST(TetFlips, AnEdgeOfATriangleIsNeverRemoved) {
  TetMesh mesh = bipyramid(1.0, 1.0, true, Vec3{0.225, 0.3897, 0});
  // Edge de on an interface triangle (d, e, a) inside the bipyramid.
  mesh.triangles.push_back({3, 4, 0});
  mesh.triangle_tag.push_back(kInterfaceTagBase + 1);
  mesh.triangle_particle.push_back(0);
  const auto tets = mesh.tets;
  const FlipReport report = improve_by_flips(mesh, 12);
  EXPECT_EQ(report.edge_removals + report.face_flips + report.nodes_inserted, 0u);
  EXPECT_EQ(mesh.tets, tets);
}

TEST(TetFlips, TetrahedraOfTwoRegionsAreNeverJoined) {
  TetMesh flat = bipyramid(1.0, 0.1, false);
  flat.tet_material[0] = 1;
  flat.tet_particle[0] = 0;
  TetMesh needle = bipyramid(1.0, 1.0, true, Vec3{0.225, 0.3897, 0});
  needle.tet_material[1] = 1;
  needle.tet_particle[1] = 0;
  for (TetMesh* mesh : {&flat, &needle}) {
    const auto tets = mesh->tets;
    improve_by_flips(*mesh, 12);
    EXPECT_EQ(mesh->tets, tets);
  }
}

// Spheres crossing periodic faces at 31 to 39 degrees (just outside the nudge band): caps about
// one element thick, where gmsh leaves slivers with four surface nodes. On the backend's mesh
// the sliver removal keeps every node, surface triangle, material volume and periodic pair,
// leaves the mesh conformal, and raises the smallest angle.
TEST(TetFlips, OnAGmshMeshKeepTheSurfacesVolumesAndPeriodicPairs) {
  Pack pack = testing::empty_pack(Domain::periodic_box({7, 7, 7}));
  const double degrees[] = {31, 33, 35, 37, 39};
  for (int k = 0; k < 5; ++k) {
    const double d = std::cos(degrees[k] * std::numbers::pi / 180);
    const Vec3 c = k % 2 == 0 ? Vec3{d, 1.3 + 1.4 * k, 1.2 + 1.1 * k} : Vec3{1.3 + 1.4 * k, 7 - d, 5.8 - 1.1 * k};
    pack.add(c, 1.0, static_cast<std::uint32_t>(k % 2));
  }
  const MeshOptions options{.element_size = 1.5, .elements_per_circle = 16};
  const GapDecision gaps = apply_gap_policy(pack, options);
  Pack meshed = pack;
  meshed.centres = gaps.centres;
  NullProgress progress;
  const TetMesh before = detail::mesh_with_gmsh(meshed, gaps, options, progress);
  TetMesh after = before;
  const FlipReport report = improve_by_flips(after, 12);
  ASSERT_GT(report.candidates, 0u);
  EXPECT_LT(report.remaining, report.candidates);
  EXPECT_GE(report.min_dihedral_after_deg, report.min_dihedral_before_deg);
  const QualityReport quality = measure_quality(after);
  EXPECT_EQ(quality.inverted, 0u);
  EXPECT_NEAR(quality.min_dihedral_deg, report.min_dihedral_after_deg, 1e-9);

  // Nodes: the old ones in place, the new ones strictly inside the box.
  ASSERT_EQ(after.nodes.size(), before.nodes.size() + report.nodes_inserted);
  EXPECT_TRUE(std::equal(before.nodes.begin(), before.nodes.end(), after.nodes.begin()));
  for (std::size_t k = before.nodes.size(); k < after.nodes.size(); ++k) {
    for (int a = 0; a < 3; ++a) {
      EXPECT_GT(after.nodes[k][a], 1e-9);
      EXPECT_LT(after.nodes[k][a], 7 - 1e-9);
    }
  }
  // Surfaces: the same triangles; conformity: every face of a tetrahedron has one owner (then it
  // is a boundary triangle) or two, of two regions exactly where it is an interface triangle.
  EXPECT_EQ(after.triangles, before.triangles);
  std::map<Face, std::int32_t> triangle_tag;
  for (std::size_t f = 0; f < after.triangles.size(); ++f) triangle_tag[sorted(after.triangles[f])] = after.triangle_tag[f];
  std::size_t boundary_faces = 0;
  for (const auto& [face, owners] : face_owners(after)) {
    ASSERT_LE(owners.size(), 2u);
    const auto tag = triangle_tag.find(face);
    if (owners.size() == 1) {
      ASSERT_NE(tag, triangle_tag.end());
      EXPECT_FALSE(is_interface_tag(tag->second));
      ++boundary_faces;
    } else {
      const bool two_regions = after.tet_particle[owners[0]] != after.tet_particle[owners[1]];
      EXPECT_EQ(two_regions, tag != triangle_tag.end());
    }
  }
  EXPECT_EQ(boundary_faces, static_cast<std::size_t>(std::count_if(after.triangle_tag.begin(), after.triangle_tag.end(),
                                                                    [](std::int32_t t) { return !is_interface_tag(t); })));
  // Volumes per material, and the periodic pairs, as before.
  const auto v0 = material_volumes(before), v1 = material_volumes(after);
  for (std::size_t k = 0; k < v0.size(); ++k) EXPECT_NEAR(v1[k] / v0[k], 1.0, 1e-10) << k;
  EXPECT_EQ(match_periodic_nodes(after, 1e-6 * 7), match_periodic_nodes(before, 1e-6 * 7));
}

}  // namespace
}  // namespace packforge::mesh
