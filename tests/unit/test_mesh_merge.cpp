// SPDX-License-Identifier: MIT
/// @file The merge gap policy: the choice of necks, their exact volumes against quadrature, the
/// merged bodies, and meshes of touching particles with both backends (one body, volumes, tags,
/// the AP/Al contact interface, a chain across a periodic face).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include <gmsh.h>

#include "mesh/gap_policy.hpp"
#include "mesh/gmsh_backend.hpp"
#include "mesh/gmsh_geometry.hpp"
#include "mesh/gmsh_necks.hpp"
#include "mesh/mesh_pack.hpp"
#include "mesh/mesh_quality.hpp"
#include "mesh/tet_flips.hpp"
#include "packer/errors.hpp"
#include "packer/pack_measures.hpp"
#include "test_mesh_packs.hpp"

namespace packforge::mesh {
namespace {

// Independent reference for a neck's volume: the midpoint rule over rho of 2 pi rho L(rho), L the
// length of the axis-parallel chord at distance rho from the axis outside both spheres.
double neck_volume_by_quadrature(double ri, double rj, double d, double a) {
  const int steps = 200000;
  double v = 0;
  for (int k = 0; k < steps; ++k) {
    const double rho = (k + 0.5) * a / steps;
    const double length = d - std::sqrt(ri * ri - rho * rho) - std::sqrt(rj * rj - rho * rho);
    v += 2 * std::numbers::pi * rho * std::max(length, 0.0) * (a / steps);
  }
  return v;
}

/// Every tetrahedron face (sorted node triple) and the particle tags (-1: binder) of the
/// tetrahedra that share it.
std::map<std::array<std::uint32_t, 3>, std::set<std::int32_t>> particles_per_face(const TetMesh& mesh) {
  std::map<std::array<std::uint32_t, 3>, std::set<std::int32_t>> faces;
  static constexpr int local[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (const auto& l : local) {
      std::array<std::uint32_t, 3> key{mesh.tets[t][l[0]], mesh.tets[t][l[1]], mesh.tets[t][l[2]]};
      std::sort(key.begin(), key.end());
      faces[key].insert(mesh.tet_particle[t]);
    }
  return faces;
}

TEST(GapMerge, NeckVolumeMatchesQuadrature) {
  for (const auto& [ri, rj, gap, a] : std::vector<std::array<double, 4>>{
           {1.0, 1.0, 0.0, 0.3}, {1.0, 0.6, 1e-6, 0.18}, {2.0, 0.5, 0.05, 0.25}, {1.0, 1.0, 0.0, 0.6}}) {
    const double d = ri + rj + gap;
    EXPECT_NEAR(neck_volume(ri, rj, d, a), neck_volume_by_quadrature(ri, rj, d, a), 1e-9 * a * a * a) << ri << " " << rj;
  }
  // Small necks: pi a^2 g + pi a^4 / (4 r_red), to leading order.
  EXPECT_NEAR(neck_volume(1, 1, 2, 0.05) / (std::numbers::pi * std::pow(0.05, 4) / 2), 1.0, 1e-2);
}

TEST(GapMerge, TouchingPairsAreJoinedIntoBodiesAndTheirVolumeIsReported) {
  Pack pack = testing::empty_pack(Domain::periodic_box({12, 12, 12}));
  pack.add({3, 6, 6}, 1.0, 0);
  pack.add({5, 6, 6}, 1.0, 0);          // touches 0
  pack.add({6.6 + 1e-6, 6, 6}, 0.6, 1); // Al, 1e-6 from 1
  pack.add({9, 9, 9}, 1.0, 0);          // alone
  const GapDecision d = apply_gap_policy(pack, {.element_size = 1.0, .min_gap = 0.1, .gap_policy = GapPolicy::merge});
  EXPECT_EQ(d.policy, GapPolicy::merge);
  ASSERT_EQ(d.necks.size(), 2u);
  EXPECT_EQ(d.unmerged, 0u);
  EXPECT_EQ(d.shrunk, 0u);
  EXPECT_EQ(d.bodies, 1u);
  EXPECT_EQ(d.largest_body, 3u);
  EXPECT_EQ(d.body, (std::vector<std::int32_t>{0, 0, 0, -1}));
  EXPECT_DOUBLE_EQ(d.neck_fraction, 0.3);  // an explicit min_gap: no budget bisection
  // The larger particle owns each neck (the lower index on a tie).
  EXPECT_EQ(d.necks[0].owner, 0u);
  EXPECT_EQ(d.necks[0].other, 1u);
  EXPECT_EQ(d.necks[1].owner, 1u);
  EXPECT_EQ(d.necks[1].other, 2u);
  EXPECT_NEAR(d.necks[1].radius, 0.3 * 0.6, 1e-15);
  // Both necks belong to AP: its meshed fraction grows by their volume, Al's is unchanged.
  const double v_ap = 3 * sphere_volume(1.0), volume = pack.domain.volume();
  const double necks = neck_volume_by_quadrature(1, 1, 2, 0.3) + neck_volume_by_quadrature(1, 0.6, 1.6 + 1e-6, 0.18);
  EXPECT_NEAR(d.fractions[1].necks * volume, necks, 1e-8);
  EXPECT_NEAR(d.fractions[1].meshed * volume, v_ap + necks, 1e-8);
  EXPECT_NEAR(d.fractions[1].relative_change, necks / v_ap, 1e-8);
  EXPECT_DOUBLE_EQ(d.fractions[2].relative_change, 0.0);
  EXPECT_NEAR(d.largest_relative_change, necks / v_ap, 1e-8);
}

TEST(GapMerge, ANeckThatWouldCutAThirdSphereIsRefusedAndThePairShrunk) {
  // A small sphere touching both unit spheres next to their contact: the unit pair's neck
  // (radius 0.3) would pass 0.458 from its centre, less than 0.1 + 0.3 + g.
  Pack pack = testing::empty_pack(Domain::rigid_box({8, 8, 8}));
  pack.add({3, 4, 4}, 1.0, 0);
  pack.add({5, 4, 4}, 1.0, 0);
  pack.add({4, 4 + std::sqrt(1.1 * 1.1 - 1.0) + 1e-9, 4}, 0.1, 1);
  const double g = 0.1;
  const GapDecision d = apply_gap_policy(pack, {.element_size = 1.0, .min_gap = g, .gap_policy = GapPolicy::merge});
  EXPECT_EQ(d.unmerged, 1u);
  ASSERT_EQ(d.necks.size(), 2u);
  for (const auto& n : d.necks) EXPECT_EQ(n.other, 2u);  // the small sphere's two contacts keep necks
  // The refused pair is shrunk apart to g_min, as under the shrink policy.
  const double gap01 = norm(d.centres[1] - d.centres[0]) - d.radii[0] - d.radii[1];
  EXPECT_GE(gap01, g - 1e-12);
  EXPECT_EQ(d.shrunk, 2u);

  // With the default g_min the refused pair's shrink (about 1.5 g of AP's volume) exceeds the
  // 1 % budget: the gap it is shrunk to is bisected as under shrink, the necks keep their width
  // and the pairs closer than the unreduced g are still joined.
  const GapDecision by_default = apply_gap_policy(pack, {.element_size = 1.0, .gap_policy = GapPolicy::merge});
  EXPECT_DOUBLE_EQ(by_default.merge_gap, 0.1);
  EXPECT_DOUBLE_EQ(by_default.neck_fraction, 0.3);
  EXPECT_EQ(by_default.necks.size(), 2u);
  EXPECT_EQ(by_default.unmerged, 1u);
  EXPECT_LT(by_default.min_gap, 0.01);
  EXPECT_GT(by_default.min_gap, 0.003);
  EXPECT_LE(by_default.largest_relative_change, 0.01 + 1e-9);
  EXPECT_GE(norm(by_default.centres[1] - by_default.centres[0]) - by_default.radii[0] - by_default.radii[1],
            by_default.min_gap - 1e-12);
}

TEST(GapMerge, ANeckAlongAPeriodicFaceIsRefused) {
  // Two touching spheres whose axis runs 0.25 from the face y = 0, parallel to it: the face would
  // graze the neck's wall. The same pair away from the face keeps its neck.
  for (const double y : {0.25, 5.0}) {
    Pack pack = testing::empty_pack(Domain::periodic_box({10, 10, 10}));
    pack.add({3, y, 5}, 1.0, 0);
    pack.add({5, y, 5}, 1.0, 0);
    const GapDecision d = apply_gap_policy(pack, {.element_size = 1.0, .min_gap = 0.1, .gap_policy = GapPolicy::merge});
    EXPECT_EQ(d.necks.size(), y < 1 ? 0u : 1u) << y;
    EXPECT_EQ(d.unmerged, y < 1 ? 1u : 0u) << y;
  }
}

TEST(GapMerge, TheDefaultBudgetThinsTheNecks) {
  // A dense square lattice of touching unit spheres: every sphere has four necks, which at
  // f = 0.3 add 4 / 2 * 3 f^4 / 8 = 0.61 % of its volume; a 0.2 % budget needs thinner necks.
  Pack pack = testing::empty_pack(Domain::periodic_box({8, 8, 4}));
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 4; ++y) pack.add({1.5 + 2 * x, 1.5 + 2 * y, 2.0}, 1.0, 0);
  const GapDecision wide = apply_gap_policy(pack, {.element_size = 1.0, .gap_policy = GapPolicy::merge});
  EXPECT_DOUBLE_EQ(wide.neck_fraction, 0.3);
  EXPECT_DOUBLE_EQ(wide.merge_gap, 0.1);
  EXPECT_EQ(wide.necks.size(), 32u);
  EXPECT_EQ(wide.largest_body, 16u);  // the body spans the periodic box in x and y
  EXPECT_NEAR(wide.largest_relative_change, 2 * neck_volume(1, 1, 2, 0.3) / sphere_volume(1), 1e-9);
  const GapDecision thin =
      apply_gap_policy(pack, {.element_size = 1.0, .gap_policy = GapPolicy::merge, .max_fraction_change = 0.002});
  EXPECT_LT(thin.neck_fraction, 0.3);
  EXPECT_GT(thin.neck_fraction, kSmallestNeckFraction);
  EXPECT_LE(thin.largest_relative_change, 0.002 + 1e-9);
  EXPECT_GT(thin.largest_relative_change, 0.0019);
  const GapDecision floor =
      apply_gap_policy(pack, {.element_size = 1.0, .gap_policy = GapPolicy::merge, .max_fraction_change = 1e-5});
  EXPECT_DOUBLE_EQ(floor.neck_fraction, kSmallestNeckFraction);  // reported, not met
  EXPECT_GT(floor.largest_relative_change, 1e-5);
}

// --- meshes -------------------------------------------------------------------------------------

struct MeshCase {
  std::string backend;
  double gap;  // of the touching pair, in units of the smaller radius
};

class TouchingPair : public ::testing::TestWithParam<MeshCase> {};

// Two AP spheres (unit radius) touching or 1e-6 apart in a rigid box, the neck at f = 0.5.
TEST_P(TouchingPair, MeshesIntoOneBodyWithTheNeckVolume) {
  const auto [backend, gap] = GetParam();
  Pack pack = testing::empty_pack(Domain::rigid_box({6, 4, 4}));
  pack.add({2, 2, 2}, 1.0, 0);
  pack.add({4 + gap, 2, 2}, 1.0, 0);
  NullProgress progress;
  const MeshOptions options{.backend = parse_backend(backend), .element_size = 0.5, .min_gap = 0.2,
                            .gap_policy = GapPolicy::merge, .neck_fraction = 0.5, .elements_per_circle = 24};
  const MeshResult result = mesh_pack(pack, options, progress);
  const TetMesh& mesh = result.mesh;
  ASSERT_EQ(result.gaps.necks.size(), 1u);
  EXPECT_EQ(result.gaps.shrunk, 0u);
  EXPECT_EQ(result.quality.inverted, 0u);
  RecordProperty("min_dihedral_deg", std::to_string(result.quality.min_dihedral_deg));
  EXPECT_GT(result.quality.min_dihedral_deg, 4.0);

  // The exact target: two spheres and the neck (quadrature), the binder the rest.
  const double neck = neck_volume_by_quadrature(1, 1, 2 + gap, 0.5);
  EXPECT_NEAR(result.exact_volumes[1], 2 * sphere_volume(1) + neck, 1e-6);
  EXPECT_NEAR(result.mesh_volumes[0] + result.mesh_volumes[1], 96.0, 1e-6);
  EXPECT_NEAR(result.mesh_volumes[1] / result.exact_volumes[1], 1.0, 0.03);
  // The volume-conserving step leaves merged particles as they are (they share nodes).
  EXPECT_EQ(result.conservation.left_with_necks, 2u);
  EXPECT_EQ(result.conservation.moved_nodes, 0u);
  EXPECT_EQ(result.mesh_volumes[1], result.mesh_volumes_before_conservation[1]);

  // Both particle ids, the neck in its owner (particle 0): the ratio of the two particles' mesh
  // volumes is (V + neck) / V = 1.0245 with the sphere's polygonal error cancelling.
  std::map<std::int32_t, double> particle_volume;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) particle_volume[mesh.tet_particle[t]] += tet_volume(mesh, t);
  ASSERT_EQ(particle_volume.size(), 3u);
  EXPECT_NEAR(particle_volume[0] / particle_volume[1], 1.0 + neck / sphere_volume(1), 0.006);

  // One material: no contact interface, only the sides and the binder interface; and the two
  // particles' tetrahedra do touch (one body, conformal across the cap).
  EXPECT_EQ(triangle_tags(mesh), (std::vector<std::int32_t>{1, 2, 3, 4, 5, 6, kInterfaceTagBase + 1}));
  const auto faces = particles_per_face(mesh);
  std::size_t shared = 0;
  for (const auto& [key, particles] : faces) shared += particles == std::set<std::int32_t>{0, 1} ? 1 : 0;
  EXPECT_GT(shared, 10u);
  // The binder interface encloses the body: its area is the union's surface, two spheres less
  // their caps inside the neck, plus the neck wall (polygonal, hence a little smaller).
  const double cap = 2 * std::numbers::pi * (1 - std::sqrt(1 - 0.25));
  const double wall = 2 * std::numbers::pi * 0.5 * (2 + gap - 2 * std::sqrt(1 - 0.25));
  EXPECT_NEAR(tagged_area(mesh, kInterfaceTagBase + 1) / (2 * (4 * std::numbers::pi - cap) + wall), 1.0, 0.02);
}

INSTANTIATE_TEST_SUITE_P(Backends, TouchingPair,
                         ::testing::Values(MeshCase{"gmsh", 0.0}, MeshCase{"gmsh", 1e-6}, MeshCase{"cgal", 0.0},
                                           MeshCase{"cgal", 1e-6}),
                         [](const auto& p) { return p.param.backend + (p.param.gap == 0 ? "_touching" : "_gap_1e_6"); });

class ApAlContact : public ::testing::TestWithParam<std::string> {};

// An AP sphere (r 1) touching an Al sphere (r 0.6): the neck is AP's, and the Al sphere's cap
// inside it is the AP/Al interface, its area 2 pi r (r - sqrt(r^2 - a^2)) for a = 0.5 * 0.6.
TEST_P(ApAlContact, HasTheContactInterfaceOfTheNeck) {
  Pack pack = testing::empty_pack(Domain::rigid_box({6, 4, 4}));
  pack.add({2.2, 2, 2}, 1.0, 0);
  pack.add({3.8, 2, 2}, 0.6, 1);
  NullProgress progress;
  const MeshOptions options{.backend = parse_backend(GetParam()), .element_size = 0.5, .min_gap = 0.2,
                            .gap_policy = GapPolicy::merge, .neck_fraction = 0.5, .elements_per_circle = 24};
  const MeshResult result = mesh_pack(pack, options, progress);
  const TetMesh& mesh = result.mesh;
  ASSERT_EQ(result.gaps.necks.size(), 1u);
  EXPECT_EQ(result.quality.inverted, 0u);
  const std::int32_t contact = contact_tag(1, 2);
  EXPECT_EQ(contact, 1102);
  EXPECT_EQ(triangle_tag_name(mesh, contact), "interface_AP_Al");
  const auto tags = triangle_tags(mesh);
  ASSERT_TRUE(std::find(tags.begin(), tags.end(), contact) != tags.end());
  const double a = 0.3, r = 0.6;
  const double cap = 2 * std::numbers::pi * r * (r - std::sqrt(r * r - a * a));
  EXPECT_NEAR(tagged_area(mesh, contact) / cap, 1.0, 0.05);  // (7 % above the cross-section pi a^2)
  // Named by the Al particle (higher material index), normals out of it, on its sphere; the
  // faces between the two particles' tetrahedra are exactly the contact triangles.
  std::size_t count = 0;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    if (mesh.triangle_tag[f] != contact) continue;
    ++count;
    EXPECT_EQ(mesh.triangle_particle[f], 1);
    const auto& v = mesh.triangles[f];
    const Vec3 p0 = mesh.nodes[v[0]], u = mesh.nodes[v[1]] - p0, w = mesh.nodes[v[2]] - p0;
    const Vec3 n{u.y * w.z - u.z * w.y, u.z * w.x - u.x * w.z, u.x * w.y - u.y * w.x};
    EXPECT_GT(dot(n, p0 - Vec3{3.8, 2, 2}), 0.0);
    for (auto k : v) EXPECT_NEAR(norm(mesh.nodes[k] - Vec3{3.8, 2, 2}), r, 1e-3);
  }
  std::size_t between = 0;
  const auto faces = particles_per_face(mesh);
  for (const auto& [key, particles] : faces) between += particles == std::set<std::int32_t>{0, 1} ? 1 : 0;
  EXPECT_EQ(between, count);
  // AP holds the neck: its exact volume is the sphere and the neck.
  EXPECT_NEAR(result.exact_volumes[1], sphere_volume(1) + neck_volume_by_quadrature(1, r, 1.6, a), 1e-6);
  EXPECT_NEAR(result.exact_volumes[2], sphere_volume(r), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Backends, ApAlContact, ::testing::Values("gmsh", "cgal"));

// A chain of three touching spheres, the last two crossing the periodic face x = 8 (at 46
// degrees): the body is cut by the face and its images, necks included, fill the other side.
// (No neck comes near a periodic face: gap_merge.hpp.)
TEST(GmshMerge, ChainAcrossAPeriodicFaceGivesAPeriodicMesh) {
  const Domain domain = Domain::periodic_box({8, 6, 5});
  Pack pack = testing::empty_pack(domain);
  pack.add({5.3, 2.5, 2.5}, 1.0, 0);
  pack.add({7.3, 2.5, 2.5}, 1.0, 0);
  pack.add({7.3, 4.5, 2.5}, 1.0, 1);
  NullProgress progress;
  const MeshResult result =
      mesh_pack(pack, {.element_size = 0.5, .min_gap = 0.05, .gap_policy = GapPolicy::merge}, progress);
  const TetMesh& mesh = result.mesh;
  EXPECT_EQ(result.gaps.necks.size(), 2u);
  EXPECT_EQ(result.gaps.bodies, 1u);
  EXPECT_EQ(result.gaps.nudged, 0u);
  EXPECT_EQ(result.quality.inverted, 0u);
  RecordProperty("min_dihedral_deg", std::to_string(result.quality.min_dihedral_deg));
  std::set<std::int32_t> particles(mesh.tet_particle.begin(), mesh.tet_particle.end());
  EXPECT_EQ(particles, (std::set<std::int32_t>{-1, 0, 1, 2}));
  double total = 0;
  for (double v : result.mesh_volumes) total += v;
  EXPECT_NEAR(total, domain.volume(), 1e-6 * domain.volume());
  for (std::size_t k = 1; k < 3; ++k) EXPECT_NEAR(result.mesh_volumes[k] / result.exact_volumes[k], 1.0, 0.07) << k;
  // The AP/Al contact is there, the body's caps on both faces, and the periodic nodes match one
  // to one.
  std::set<std::int32_t> on_lower_face;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (auto v : mesh.tets[t])
      if (mesh.nodes[v].x < 1e-9 && mesh.tet_particle[t] >= 0) on_lower_face.insert(mesh.tet_particle[t]);
  EXPECT_EQ(on_lower_face, (std::set<std::int32_t>{1, 2}));
  const auto tags = triangle_tags(mesh);
  EXPECT_TRUE(std::find(tags.begin(), tags.end(), contact_tag(1, 2)) != tags.end());
  for (int a = 0; a < 3; ++a) {
    std::size_t on_upper = 0, pairs = 0;
    for (const auto& p : mesh.nodes) on_upper += std::abs(p[a] - domain.upper()[a]) < 1e-9 ? 1 : 0;
    for (const auto& p : mesh.periodic_pairs) pairs += p.axis == a ? 1 : 0;
    EXPECT_EQ(pairs, on_upper) << a;
    EXPECT_GT(pairs, 10u);
  }
  for (const auto& p : mesh.periodic_pairs) {
    Vec3 shift{};
    shift[p.axis] = domain.edge_lengths()[p.axis];
    EXPECT_LT(norm(mesh.nodes[p.slave] - mesh.nodes[p.master] - shift), 1e-6);
  }
}

// The 500-sphere benchmark pack's failure, alone: a sphere 0.027 from the periodic face x = 8
// (its poles best placed on the x axis, away from the face planes) and a neck whose circle on it
// passes 0.1 deg from its +x pole. OpenCASCADE's cut of the owner's cylinder by that sphere then
// left the cylinder's end whole, without an error, and the 3-D fragment lost the sphere's cap
// (0.3 % of the domain missing). The poles now keep clear of neck circles too.
TEST(GmshMerge, ANeckCircleNearASpherePoleIsCutExactly) {
  const double edge = 8, r_small = 0.87, r_large = 1.2;
  const Domain domain = Domain::periodic_box({edge, edge, edge});
  Pack pack = testing::empty_pack(domain);
  const Vec3 small{edge - 0.027, 4, 4};
  const double theta = std::asin(0.3) + 0.1 * std::numbers::pi / 180;  // a / r_small = 0.3
  const Vec3 large = small + Vec3{std::cos(theta), 0, std::sin(theta)} * (r_small + r_large) - Vec3{edge, 0, 0};
  pack.add(large, r_large, 0);
  pack.add(small, r_small, 0);
  NullProgress progress;
  const MeshResult result = mesh_pack(
      pack, {.element_size = 0.6, .min_gap = 0.1, .gap_policy = GapPolicy::merge, .elements_per_circle = 16}, progress);
  ASSERT_EQ(result.gaps.necks.size(), 1u);
  ASSERT_EQ(result.gaps.nudged, 0u);
  EXPECT_EQ(result.gaps.necks[0].owner, 0u);
  EXPECT_EQ(result.quality.inverted, 0u);
  // Nothing lost: the pieces fill the box, and each particle (both of the small one's copies
  // together) has its exact volume less the polygonal error of a sphere at 16 el./circle (up to
  // 4 %; the lost cap was 48 % of the small particle).
  double total = 0;
  for (double v : result.mesh_volumes) total += v;
  EXPECT_NEAR(total, domain.volume(), 1e-6 * domain.volume());
  std::map<std::int32_t, double> particle_volume;
  for (std::size_t t = 0; t < result.mesh.tets.size(); ++t) {
    particle_volume[result.mesh.tet_particle[t]] += tet_volume(result.mesh, t);
  }
  const double neck = neck_volume_by_quadrature(r_large, r_small, r_large + r_small, 0.3 * r_small);
  EXPECT_NEAR(particle_volume[0] / (sphere_volume(r_large) + neck), 1.0, 0.05);
  EXPECT_NEAR(particle_volume[1] / sphere_volume(r_small), 1.0, 0.05);
  // The small sphere's copy across the face x = 0 is there: particle 1 has nodes on both faces.
  bool low = false, high = false;
  for (std::size_t t = 0; t < result.mesh.tets.size(); ++t) {
    if (result.mesh.tet_particle[t] != 1) continue;
    for (auto v : result.mesh.tets[t]) {
      low = low || result.mesh.nodes[v].x < 1e-9;
      high = high || result.mesh.nodes[v].x > edge - 1e-9;
    }
  }
  EXPECT_TRUE(low && high);
}

// The shortest curve of the OpenCASCADE model that gmsh_backend builds for @p pack under
// @p options, lines (a short neck's wall seam) and degenerate curves (sphere poles) left out,
// world units.
double shortest_curved_curve(const Pack& pack, const MeshOptions& options) {
  const GapDecision decision = apply_gap_policy(pack, options);
  Pack meshed = pack;
  meshed.centres = decision.centres;
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::model::add("pack");
  const double tol = 1e-7 * pack.domain.edge_lengths().x;
  gmsh::option::setNumber("Geometry.Tolerance", tol);
  NullProgress progress;
  detail::build_pack_geometry(meshed, decision, 100 * tol, progress);
  gmsh::vectorpair curves;
  gmsh::model::getEntities(curves, 1);
  double shortest = 1e300;
  for (const auto& [dim, tag] : curves) {
    std::string type;
    gmsh::model::getType(1, tag, type);
    double length = 0;
    gmsh::model::occ::getMass(1, tag, length);
    if (type != "Line" && length > 1e-9) shortest = std::min(shortest, length);
  }
  gmsh::finalize();
  return shortest;
}

TEST(GmshMerge, ANeckCylinderSeamKeepsClearOfTheSphereSeams) {
  // OpenCASCADE splits a neck's circle where the cylinder's seam line meets it and where the
  // sphere's seam meridian crosses it. The cylinder's seam direction follows from its axis alone
  // (perpendicular to it, in the coordinate plane across its smallest component), and a sphere
  // whose pole is z has its seam in the plane y = c_y on the side +x. The owner here keeps pole z
  // (x and y walls 1.5 from its centre) and its neck axis runs 7e-5 rad off the plane y = c_y,
  // almost along +x: both seams met its neck circle within 1e-4 of each other (on the jammed
  // 250-sphere pack, 0.0016 apart on a circle of radius 7.1: 0.63 deg tetrahedra).
  const MeshOptions options{.element_size = 0.5, .min_gap = 0.05, .gap_policy = GapPolicy::merge,
                            .neck_fraction = 0.3, .elements_per_circle = 12};
  for (const double tilt : {0.05, -0.05}) {
    const Vec3 u = Vec3{std::cos(tilt), 7e-5, std::sin(tilt)} * (1.0 / std::hypot(1.0, 7e-5));
    Pack pack = testing::empty_pack(Domain::rigid_box({8, 8, 8}));
    pack.add({1.5, 1.5, 4}, 1.0, 0);
    pack.add(Vec3{1.5, 1.5, 4} + u * 2.0, 1.0, 0);
    EXPECT_GT(shortest_curved_curve(pack, options), 0.1 * 0.3) << "tilt " << tilt;
  }
}

TEST(GmshMerge, NeckCirclesGetTwoThirdsOfTheSpheresElementsPerCircle) {
  // gmsh's curvature rule would divide a neck's circle (radius a = 0.5 here) into N = 12 segments
  // like a great circle of the unit sphere, and mesh the groove round it that finely; the merge
  // caps give it max(8, 2 N / 3) = 8 (the gap size there, 2 a^2 / 2 = 0.5, is h). Both circles:
  // on the owner's sphere at x = 2 + sqrt(1 - a^2), on the other's at 4 - sqrt(1 - a^2).
  Pack pack = testing::empty_pack(Domain::rigid_box({6, 4, 4}));
  pack.add({2, 2, 2}, 1.0, 0);
  pack.add({4, 2, 2}, 1.0, 0);
  NullProgress progress;
  const MeshOptions options{.element_size = 0.5, .min_gap = 0.2, .gap_policy = GapPolicy::merge,
                            .neck_fraction = 0.5, .elements_per_circle = 12};
  const MeshResult result = mesh_pack(pack, options, progress);
  ASSERT_EQ(result.gaps.necks.size(), 1u);
  EXPECT_EQ(result.quality.inverted, 0u);
  EXPECT_EQ(detail::NeckAwareCurvatureSizes::neck_circle_segments(12), 8.0);
  const double a = 0.5, along = std::sqrt(1 - a * a);
  for (const double x : {2 + along, 4 - along}) {
    std::size_t on_circle = 0;
    for (const Vec3& p : result.mesh.nodes) {
      on_circle += std::abs(p.x - x) < 1e-6 && std::abs(std::hypot(p.y - 2, p.z - 2) - a) < 1e-6 ? 1 : 0;
    }
    // 8 segments, and the circle's vertices (where the seams meet it) may split one or two.
    EXPECT_GE(on_circle, 8u) << "circle at x = " << x;
    EXPECT_LE(on_circle, 10u) << "circle at x = " << x;
  }
}

// The sliver removal after the backend (tet_flips) on a merged mesh. Between two particles of one
// material the contact cap has no triangles (it is no interface), so only the region rule (same
// material and same particle) keeps a flip from crossing it; the neck circles are edges of
// interface triangles. Pushed far (target 30 deg, so that it works on most tetrahedra), the flips
// must leave every face between two regions, every triangle and each particle's volume as they were.
TEST(GmshMerge, SliverRemovalKeepsContactCapsNeckCirclesAndParticleVolumes) {
  Pack pack = testing::empty_pack(Domain::rigid_box({7, 4, 4}));
  pack.add({1.8, 2, 2}, 1.0, 0);
  pack.add({3.8, 2, 2}, 1.0, 0);  // touches 0: one material, a cap without triangles
  pack.add({5.4, 2, 2}, 0.6, 1);  // touches 1: the AP/Al contact
  // Coarse (8 el./circle), so that many tetrahedra at the caps are worth a flip: with the region
  // rule on materials alone, flips there moved 0.3 % of a particle's volume to its neighbour.
  const MeshOptions options{.element_size = 1.0, .min_gap = 0.2, .gap_policy = GapPolicy::merge,
                            .neck_fraction = 0.4, .elements_per_circle = 8};
  const GapDecision gaps = apply_gap_policy(pack, options);
  ASSERT_EQ(gaps.necks.size(), 2u);
  Pack meshed = pack;
  meshed.centres = gaps.centres;
  NullProgress progress;
  const TetMesh before = detail::mesh_with_gmsh(meshed, gaps, options, progress);
  TetMesh after = before;
  const FlipReport report = improve_by_flips(after, 30);
  RecordProperty("flips", std::to_string(report.edge_removals + report.face_flips + report.nodes_inserted));
  ASSERT_GT(report.edge_removals + report.face_flips, 200u);
  EXPECT_EQ(measure_quality(after).inverted, 0u);
  EXPECT_EQ(after.triangles, before.triangles);
  EXPECT_EQ(after.triangle_tag, before.triangle_tag);

  // Faces between two regions, by their node triples (nodes keep their indices; new nodes lie
  // inside a region, so on no such face).
  auto region_faces = [](const TetMesh& mesh) {
    std::set<std::array<std::uint32_t, 3>> out;
    for (const auto& [face, particles] : particles_per_face(mesh)) {
      if (particles.size() == 2) out.insert(face);
    }
    return out;
  };
  const auto faces_before = region_faces(before);
  EXPECT_EQ(region_faces(after), faces_before);
  std::size_t caps = 0;
  for (const auto& [face, particles] : particles_per_face(before)) caps += particles == std::set<std::int32_t>{0, 1} ? 1 : 0;
  EXPECT_GT(caps, 10u);
  std::map<std::int32_t, double> v0, v1;
  for (std::size_t t = 0; t < before.tets.size(); ++t) v0[before.tet_particle[t]] += tet_volume(before, t);
  for (std::size_t t = 0; t < after.tets.size(); ++t) v1[after.tet_particle[t]] += tet_volume(after, t);
  ASSERT_EQ(v1.size(), v0.size());
  for (const auto& [particle, volume] : v0) EXPECT_NEAR(v1[particle] / volume, 1.0, 1e-10) << particle;
  for (std::size_t t = 0; t < after.tets.size(); ++t) {
    const std::int32_t p = after.tet_particle[t];
    EXPECT_EQ(after.tet_material[t], p < 0 ? 0 : gaps.material[static_cast<std::size_t>(p)]);
  }
}

}  // namespace
}  // namespace packforge::mesh
