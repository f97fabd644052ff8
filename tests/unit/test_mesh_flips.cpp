// SPDX-License-Identifier: MIT
/// @file The sliver removal after the backend (mesh/tet_flips): 2-3 and 3-2 flips on hand-built
/// bipyramids, the constraints (triangle edges, regions) that forbid a flip, and the invariants on
/// a gmsh mesh of a pack with shallow caps (conformity, volumes, surfaces, periodic pairs); the
/// surface flips that make sphere patches convex in the tetrahedral mesh, on a hand-built fold and
/// on gmsh meshes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <cstdio>
#include <numbers>
#include <set>
#include <string>

#include "mesh/gap_policy.hpp"
#include "mesh/gmsh_backend.hpp"
#include "mesh/mesh_pack.hpp"
#include "mesh/periodic_pairs.hpp"
#include "mesh/sphere_surface_flips.hpp"
#include "sphere_patch_lawson.hpp"
#include "mesh/tet_flips.hpp"
#include "packer/random.hpp"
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

Vec3 cross3(const Vec3& a, const Vec3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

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

// A fold on the unit sphere: a = (t, 0, .), b = (-t, 0, .), c = (0, s, .), d = (0, -s, .) with
// t > s, so the surface triangles (a, b, c) and (b, a, d) meet in a valley along ab (c and d lie
// higher). The particle fills the two tetrahedra from the centre O to the triangles, the binder
// the two from the apex P = (0, 0, 2); the other faces are boundary triangles.
TetMesh fold_on_a_sphere() {
  TetMesh mesh;
  const double t = 0.5, s = 0.3;
  const double zt = std::sqrt(1 - t * t), zs = std::sqrt(1 - s * s);
  mesh.nodes = {{t, 0, zt}, {-t, 0, zt}, {0, s, zs}, {0, -s, zs}, {0, 0, 0}, {0, 0, 2}};
  auto add = [&](std::array<std::uint32_t, 4> v, bool particle) {
    mesh.tets.push_back(v);
    if (tet_volume(mesh, mesh.tets.size() - 1) < 0) std::swap(mesh.tets.back()[2], mesh.tets.back()[3]);
    mesh.tet_material.push_back(particle ? 1 : 0);
    mesh.tet_particle.push_back(particle ? 0 : -1);
  };
  add({4, 0, 1, 2}, true);
  add({4, 1, 0, 3}, true);
  add({5, 0, 1, 2}, false);
  add({5, 1, 0, 3}, false);
  auto triangle = [&](std::array<std::uint32_t, 3> f, std::int32_t tag, std::int32_t particle) {
    mesh.triangles.push_back(f);
    mesh.triangle_tag.push_back(tag);
    mesh.triangle_particle.push_back(particle);
  };
  triangle({1, 0, 2}, kInterfaceTagBase + 1, 0);  // (b, a, c) and (a, b, d): outward normals
  triangle({0, 1, 3}, kInterfaceTagBase + 1, 0);
  for (std::uint32_t apex : {4u, 5u}) {
    for (auto [x, y] : {std::pair{1u, 2u}, {2u, 0u}, {0u, 3u}, {3u, 1u}}) triangle({apex, x, y}, 1, -1);
  }
  return mesh;
}

// Volume of the particle (region 1) and of the binder.
std::array<double, 2> region_volumes(const TetMesh& mesh) {
  std::array<double, 2> v{0, 0};
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) v[mesh.tet_particle[t] >= 0 ? 0 : 1] += tet_volume(mesh, t);
  return v;
}

// Every face of a tetrahedron has one owner (then it is a boundary triangle) or two, of two
// regions exactly where it is an interface triangle; every tetrahedron is positively oriented.
void expect_conformal(const TetMesh& mesh) {
  std::map<Face, std::int32_t> triangle_tag;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) triangle_tag[sorted(mesh.triangles[f])] = mesh.triangle_tag[f];
  std::size_t owned_triangles = 0;
  for (const auto& [face, owners] : face_owners(mesh)) {
    ASSERT_LE(owners.size(), 2u);
    const auto tag = triangle_tag.find(face);
    if (owners.size() == 1) {
      ASSERT_NE(tag, triangle_tag.end());
      EXPECT_FALSE(is_interface_tag(tag->second));
    } else {
      const bool two_regions = mesh.tet_particle[owners[0]] != mesh.tet_particle[owners[1]] ||
                               mesh.tet_material[owners[0]] != mesh.tet_material[owners[1]];
      EXPECT_EQ(two_regions, tag != triangle_tag.end());
    }
    owned_triangles += tag != triangle_tag.end();
  }
  EXPECT_EQ(owned_triangles, mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) EXPECT_GT(tet_volume(mesh, t), 0.0) << t;
}

TEST(SpherePatchesInTheMesh, AValleyEdgeIsFlippedWithTheTetrahedraOnBothSides) {
  TetMesh mesh = fold_on_a_sphere();
  const TetMesh before = mesh;
  ASSERT_TRUE(is_reflex_edge(mesh.nodes[1], mesh.nodes[0], mesh.nodes[2], mesh.nodes[3]));
  const std::vector<std::int32_t> patch = {0, 0, -1, -1, -1, -1, -1, -1, -1, -1};
  const ConvexPatchReport report = make_sphere_patches_convex(mesh, patch, {Vec3{0, 0, 0}});
  EXPECT_EQ(report.reflex_before, 1u);
  EXPECT_EQ(report.flips, 1u);
  EXPECT_EQ(report.reflex_after, 0u);
  // The interface is now (b, d, c) and (d, a, c): the ridge cd, outward, same tags; the boundary
  // triangles and every node as they were.
  EXPECT_EQ(mesh.triangles[0], (std::array<std::uint32_t, 3>{1, 3, 2}));
  EXPECT_EQ(mesh.triangles[1], (std::array<std::uint32_t, 3>{3, 0, 2}));
  EXPECT_FALSE(is_reflex_edge(mesh.nodes[3], mesh.nodes[2], mesh.nodes[1], mesh.nodes[0]));
  EXPECT_TRUE(std::equal(mesh.triangles.begin() + 2, mesh.triangles.end(), before.triangles.begin() + 2));
  EXPECT_EQ(mesh.triangle_tag, before.triangle_tag);
  EXPECT_EQ(mesh.triangle_particle, before.triangle_particle);
  EXPECT_EQ(mesh.nodes, before.nodes);
  // No tetrahedron has edge ab any more; the fold's volume passed from the binder to the particle.
  for (const auto& t : mesh.tets) EXPECT_FALSE(std::count(t.begin(), t.end(), 0u) && std::count(t.begin(), t.end(), 1u));
  const double fold = std::abs(dot(mesh.nodes[1] - mesh.nodes[0], cross3(mesh.nodes[2] - mesh.nodes[0], mesh.nodes[3] - mesh.nodes[0]))) / 6;
  const auto v0 = region_volumes(before), v1 = region_volumes(mesh);
  EXPECT_NEAR(v1[0], v0[0] + fold, 1e-14);
  EXPECT_NEAR(v1[1], v0[1] - fold, 1e-14);
  expect_conformal(mesh);
}

TEST(SpherePatchesInTheMesh, EdgesBetweenTwoPatchesOrOffPatchesAreNeverFlipped) {
  for (const std::vector<std::int32_t>& patch :
       {std::vector<std::int32_t>{0, 1, -1, -1, -1, -1, -1, -1, -1, -1}, std::vector<std::int32_t>(10, -1)}) {
    TetMesh mesh = fold_on_a_sphere();
    const TetMesh before = mesh;
    const ConvexPatchReport report = make_sphere_patches_convex(mesh, patch, {Vec3{0, 0, 0}, Vec3{0, 0, 0}});
    EXPECT_EQ(report.flips, 0u);
    EXPECT_EQ(mesh.tets, before.tets);
    EXPECT_EQ(mesh.triangles, before.triangles);
  }
}

// A jittered latitude-longitude patch of a sphere (radius 2 about (1, 2, 3)), each quad split
// along a random diagonal (many valleys), as the interface between two cones of tetrahedra: the
// particle's from the centre, the binder's from an apex 3 radii out; the cones' sides are
// boundary triangles. The flips in the mesh give exactly the triangles of the surface-only
// Lawson flips (make_sphere_patch_convex), the form that ran on gmsh's surface mesh before: the
// convex triangulation of points on a sphere with a fixed boundary is unique.
TEST(SpherePatchesInTheMesh, AJitteredPatchGetsTheTrianglesOfTheSurfaceFlips) {
  const Vec3 centre{1, 2, 3};
  const double radius = 2;
  Random random(5);
  const int n = 8;
  TetMesh mesh;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double theta = 0.3 * (i - n / 2 + random.uniform(-0.3, 0.3) * (i > 0 && i < n)) / (n / 2);
      const double phi = 0.3 * (j - n / 2 + random.uniform(-0.3, 0.3) * (j > 0 && j < n)) / (n / 2);
      mesh.nodes.push_back(centre + Vec3{std::sin(theta), std::cos(theta) * std::sin(phi), std::cos(theta) * std::cos(phi)} * radius);
    }
  const auto inner = static_cast<std::uint32_t>(mesh.nodes.size()), outer = inner + 1;
  mesh.nodes.push_back(centre);
  mesh.nodes.push_back(centre + Vec3{0, 0, 3 * radius});
  std::vector<std::array<std::uint32_t, 3>> surface;
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(i * (n + 1) + j); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const auto a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (random.uniform(0, 1) < 0.5) {
        surface.push_back({a, b, c});
        surface.push_back({a, c, d});
      } else {
        surface.push_back({a, b, d});
        surface.push_back({b, c, d});
      }
    }
  for (auto& f : surface) {
    if (dot(cross3(mesh.nodes[f[1]] - mesh.nodes[f[0]], mesh.nodes[f[2]] - mesh.nodes[f[0]]), mesh.nodes[f[0]] - centre) < 0) {
      std::swap(f[1], f[2]);
    }
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const auto& f : surface) {
    for (std::uint32_t apex : {inner, outer}) {
      mesh.tets.push_back({apex, f[0], f[1], f[2]});
      if (tet_volume(mesh, mesh.tets.size() - 1) < 0) std::swap(mesh.tets.back()[2], mesh.tets.back()[3]);
      mesh.tet_material.push_back(apex == inner ? 1 : 0);
      mesh.tet_particle.push_back(apex == inner ? 0 : -1);
    }
    mesh.triangles.push_back(f);
    mesh.triangle_tag.push_back(kInterfaceTagBase + 1);
    mesh.triangle_particle.push_back(0);
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(f[k], f[(k + 1) % 3])];
  }
  std::vector<std::int32_t> patch(mesh.triangles.size(), 0);
  for (const auto& [edge, count] : uses) {
    if (count != 1) continue;
    for (std::uint32_t apex : {inner, outer}) {
      mesh.triangles.push_back({apex, edge.first, edge.second});
      mesh.triangle_tag.push_back(1);
      mesh.triangle_particle.push_back(-1);
      patch.push_back(-1);
    }
  }
  const TetMesh before = mesh;
  const double volume = total_volume(mesh);

  std::vector<Vec3> surface_nodes(mesh.nodes.begin(), mesh.nodes.begin() + inner);
  auto reference = surface;
  const std::size_t surface_flips = testing::make_sphere_patch_convex(surface_nodes, reference, centre);
  ASSERT_GT(surface_flips, 10u);
  const ConvexPatchReport report = make_sphere_patches_convex(mesh, patch, {centre});
  EXPECT_GT(report.reflex_before, 10u);
  EXPECT_EQ(report.reflex_after, 0u);
  auto as_set = [](const auto& triangles, std::size_t count) {
    std::set<Face> out;
    for (std::size_t k = 0; k < count; ++k) out.insert(sorted(triangles[k]));
    return out;
  };
  EXPECT_EQ(as_set(mesh.triangles, surface.size()), as_set(reference, reference.size()));
  EXPECT_TRUE(std::equal(mesh.triangles.begin() + static_cast<std::ptrdiff_t>(surface.size()), mesh.triangles.end(),
                         before.triangles.begin() + static_cast<std::ptrdiff_t>(surface.size())));
  EXPECT_EQ(mesh.triangle_tag, before.triangle_tag);
  EXPECT_EQ(mesh.nodes, before.nodes);
  EXPECT_NEAR(total_volume(mesh), volume, 1e-12 * volume);
  expect_conformal(mesh);
}

// Reflex edges between two interface triangles of one particle whose four nodes lie on its
// sphere (an image's, across periodic faces): what the backend's flips must leave none of.
std::size_t reflex_sphere_edges(const TetMesh& mesh, const Pack& pack, const GapDecision& gaps) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> edges;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (!is_interface_tag(mesh.triangle_tag[t]) || is_contact_tag(mesh.triangle_tag[t])) continue;
    const auto& f = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) edges[std::minmax(f[k], f[(k + 1) % 3])].push_back(t);
  }
  std::size_t reflex = 0;
  for (const auto& [edge, tris] : edges) {
    if (tris.size() != 2 || mesh.triangle_particle[tris[0]] != mesh.triangle_particle[tris[1]]) continue;
    const auto i = static_cast<std::size_t>(mesh.triangle_particle[tris[0]]);
    const auto& f = mesh.triangles[tris[0]];
    std::uint32_t d = 0;
    for (auto x : mesh.triangles[tris[1]]) if (x != edge.first && x != edge.second) d = x;
    bool on_sphere = true;
    for (auto v : {f[0], f[1], f[2], d}) {
      on_sphere = on_sphere && std::abs(norm(pack.domain.minimum_image(mesh.nodes[v] - gaps.centres[i])) - gaps.radii[i]) < 1e-6;
    }
    reflex += on_sphere && is_reflex_edge(mesh.nodes[f[0]], mesh.nodes[f[1]], mesh.nodes[f[2]], mesh.nodes[d]);
  }
  return reflex;
}

// The backend makes the sphere patches convex in its finished mesh, and says so in its progress
// ("F reflex surface edges flipped, L left of R"): on these packs (periodic with shallow caps, and
// random packs in a periodic box and a rigid cylinder) the reflex patch edges found by the oracle
// above are the L it reports (a ring with no valid triangulation), at most 1 % of the R it
// started from or one (the caps pack: 1 of 12), and the mesh is conformal with an interface triangle between every two regions.
TEST(SpherePatchesInTheMesh, TheGmshBackendLeavesConvexPatchesAndAConformalMesh) {
  Pack caps = testing::empty_pack(Domain::periodic_box({7, 7, 7}));
  for (int k = 0; k < 5; ++k) {
    const double d = std::cos((31 + 2 * k) * std::numbers::pi / 180);
    caps.add(k % 2 == 0 ? Vec3{d, 1.3 + 1.4 * k, 1.2 + 1.1 * k} : Vec3{1.3 + 1.4 * k, 7 - d, 5.8 - 1.1 * k}, 1.0,
             static_cast<std::uint32_t>(k % 2));
  }
  const std::vector<Pack> packs = {caps, testing::random_pack(testing::test_domain("periodic_box"), 7, 8, 1.2, 2.0),
                                   testing::random_pack(testing::test_domain("cylinder_rigid"), 7, 8, 1.2, 2.0)};
  struct Report final : Progress {
    std::size_t flipped = 0, left = 0, from = 0;
    bool seen = false;
    void update(double, std::string_view status) override {
      seen = seen || std::sscanf(std::string(status).c_str(), "%zu reflex surface edges flipped, %zu left of %zu", &flipped,
                                 &left, &from) == 3;
    }
  };
  for (const Pack& pack : packs) {
    SCOPED_TRACE(&pack - packs.data());
    const MeshOptions options{.element_size = 1.5, .elements_per_circle = 12};
    const GapDecision gaps = apply_gap_policy(pack, options);
    Pack meshed = pack;
    meshed.centres = gaps.centres;
    Report report;
    const TetMesh mesh = detail::mesh_with_gmsh(meshed, gaps, options, report);
    ASSERT_TRUE(report.seen);
    EXPECT_GT(report.from, 0u);
    EXPECT_GE(report.flipped, report.from - report.left);
    EXPECT_LE(report.left, std::max<std::size_t>(1, report.from / 100));
    EXPECT_EQ(reflex_sphere_edges(mesh, meshed, gaps), report.left);
    expect_conformal(mesh);
  }
}

}  // namespace
}  // namespace packforge::mesh
