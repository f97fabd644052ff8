// SPDX-License-Identifier: MIT
/// @file The gmsh backend on small packs in every domain kind, and the CGAL backend on the bounded ones: volumes, interfaces, orientation,
/// quality, periodic node matching, tags.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "mesh/mesh_pack.hpp"
#include "packer/errors.hpp"
#include "test_mesh_packs.hpp"

namespace packforge::mesh {
namespace {

using testing::random_pack;
using testing::test_domain;

// Each triangle of a tetrahedron, sorted, to the tetrahedra that own it.
std::map<std::array<std::uint32_t, 3>, std::vector<std::size_t>> face_owners(const TetMesh& mesh) {
  std::map<std::array<std::uint32_t, 3>, std::vector<std::size_t>> owners;
  static constexpr int faces[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    for (const auto& f : faces) {
      std::array<std::uint32_t, 3> key{mesh.tets[t][f[0]], mesh.tets[t][f[1]], mesh.tets[t][f[2]]};
      std::sort(key.begin(), key.end());
      owners[key].push_back(t);
    }
  }
  return owners;
}

// Each material's mesh volume within 7 % of its exact volume (inscribed polyhedra), the phases
// filling the domain to 1e-6, and the periodic faces paired.
void expect_volumes_and_periodic_pairs(const MeshResult& result, const Domain& domain) {
  double total = 0;
  for (std::size_t k = 0; k < result.mesh_volumes.size(); ++k) {
    total += result.mesh_volumes[k];
    if (result.exact_volumes[k] > 0) {
      EXPECT_NEAR(result.mesh_volumes[k] / result.exact_volumes[k], 1.0, 0.07) << k;
    }
  }
  EXPECT_NEAR(total / domain.volume(), 1.0, 1e-6);
  EXPECT_GT(result.mesh.periodic_pairs.size(), 30u);
}

// Parameter: "BACKEND:DOMAIN".
class BackendDomains : public ::testing::TestWithParam<std::string> {};

TEST_P(BackendDomains, MeshInvariantsHold) {
  const std::string param = GetParam();
  const auto colon = param.find(':');
  const MeshBackend backend = parse_backend(param.substr(0, colon));
  const Domain domain = test_domain(param.substr(colon + 1));
  const Pack pack = random_pack(domain, 7, 8, 1.2, 2.0, 0.0);
  ASSERT_GE(pack.size(), 5u);
  NullProgress progress;
  const MeshResult result = mesh_pack(pack, {.backend = backend, .element_size = 1.5}, progress);
  const TetMesh& mesh = result.mesh;
  ASSERT_GT(mesh.tets.size(), 100u);

  // Volumes per material within 7 % of the exact volume after the gap policy; total within 0.5 %
  // (curved rigid walls are polygonal too, hence not exact).
  double total = 0;
  for (std::size_t k = 0; k < mesh.materials.size(); ++k) {
    total += result.mesh_volumes[k];
    if (result.exact_volumes[k] <= 0) continue;
    EXPECT_NEAR(result.mesh_volumes[k] / result.exact_volumes[k], 1.0, 0.07) << mesh.materials[k].name;
  }
  EXPECT_NEAR(total / domain.volume(), 1.0, domain.kind() == DomainKind::cylinder ? 0.02 : 1e-6);

  // No inverted elements, a usable minimum dihedral angle.
  EXPECT_EQ(result.quality.inverted, 0u);
  // Measured with gmsh 5.1 to 12.2 degrees on these packs (gap sizing, turned sphere poles, nudges,
  // convex sphere patches; 4.6 before the last two), with CGAL 6.3 and 7.1 (4.4 with a radius-edge
  // bound of 3 instead of 2): the bounds leave margin.
  EXPECT_GT(result.quality.min_dihedral_deg, backend == MeshBackend::gmsh ? 4.5 : 5.0);
  RecordProperty("min_dihedral_deg", std::to_string(result.quality.min_dihedral_deg));
  RecordProperty("tets", std::to_string(mesh.tets.size()));

  // Every tetrahedron face is shared by two tetrahedra or is a boundary triangle; interface
  // triangles separate two different labels, and a face between different labels is an
  // interface triangle.
  const auto owners = face_owners(mesh);
  std::map<std::array<std::uint32_t, 3>, std::size_t> tagged;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    auto key = mesh.triangles[f];
    std::sort(key.begin(), key.end());
    tagged[key] = f;
  }
  std::size_t boundary_faces = 0, interface_faces = 0;
  for (const auto& [key, tets] : owners) {
    ASSERT_LE(tets.size(), 2u);
    auto it = tagged.find(key);
    if (tets.size() == 1) {
      ++boundary_faces;
      ASSERT_NE(it, tagged.end()) << "an untagged boundary face";
      EXPECT_FALSE(is_interface_tag(mesh.triangle_tag[it->second]));
    } else {
      const bool different = mesh.tet_particle[tets[0]] != mesh.tet_particle[tets[1]];
      if (different) {
        ++interface_faces;
        ASSERT_NE(it, tagged.end()) << "an untagged face between two labels";
        const std::size_t f = it->second;
        EXPECT_TRUE(is_interface_tag(mesh.triangle_tag[f]));
        const std::size_t particle_tet = mesh.tet_particle[tets[0]] >= 0 ? tets[0] : tets[1];
        EXPECT_EQ(mesh.triangle_particle[f], mesh.tet_particle[particle_tet]);
        EXPECT_EQ(mesh.triangle_tag[f], kInterfaceTagBase + mesh.tet_material[particle_tet]);
      } else {
        EXPECT_EQ(it, tagged.end()) << "a tagged face inside one label";
      }
    }
  }
  EXPECT_EQ(boundary_faces + interface_faces, mesh.triangles.size());

  // Interface area of each particle close to its sphere's area (polygonal, hence smaller).
  double exact_area = 0;
  for (std::size_t i = 0; i < pack.size(); ++i) exact_area += 4 * std::numbers::pi * std::pow(result.gaps.radii[i], 2);
  double area = 0;
  for (std::int32_t tag : triangle_tags(mesh)) if (is_interface_tag(tag)) area += tagged_area(mesh, tag);
  EXPECT_NEAR(area / exact_area, 1.0, 0.05);

  // Periodic nodes: one to one on each periodic axis (match_periodic_nodes throws otherwise).
  const auto periodic = domain.periodic_axes();
  for (int a = 0; a < 3; ++a) {
    std::size_t on_upper = 0, pairs = 0;
    for (const auto& p : mesh.nodes) on_upper += std::abs(p[a] - domain.upper()[a]) < 1e-9 ? 1 : 0;
    for (const auto& p : mesh.periodic_pairs) pairs += p.axis == a ? 1 : 0;
    if (periodic[a]) {
      EXPECT_EQ(pairs, on_upper);
      EXPECT_GT(pairs, 10u);
    } else {
      EXPECT_EQ(pairs, 0u);
    }
  }
  for (const auto& p : mesh.periodic_pairs) {
    Vec3 shift{};
    shift[p.axis] = domain.edge_lengths()[p.axis];
    EXPECT_LT(norm(mesh.nodes[p.slave] - mesh.nodes[p.master] - shift), 1e-6);
  }
}

INSTANTIATE_TEST_SUITE_P(Domains, BackendDomains,
                         ::testing::Values("gmsh:periodic_box", "gmsh:rigid_box", "gmsh:cylinder_periodic",
                                           "gmsh:cylinder_rigid", "cgal:rigid_box", "cgal:cylinder_rigid"),
                         [](const auto& test_param) {
                           std::string name = test_param.param;
                           std::replace(name.begin(), name.end(), ':', '_');
                           return name;
                         });

TEST(CgalBackend, RefusesPeriodicDomains) {
  Pack pack = testing::empty_pack(Domain::periodic_box({1, 1, 1}));
  pack.add({0.5, 0.5, 0.5}, 0.24, 0);
  NullProgress progress;
  EXPECT_THROW(mesh_pack(pack, {.backend = MeshBackend::cgal, .element_size = 0.2}, progress), ScenarioError);
}

TEST(GmshBackend, OneSphereInAPeriodicCubeHasEveryTag) {
  Pack pack = testing::empty_pack(Domain::periodic_box({1, 1, 1}));
  pack.add({0.5, 0.5, 0.5}, 0.24, 0);
  NullProgress progress;
  const MeshResult result = mesh_pack(pack, {.element_size = 0.15}, progress);
  EXPECT_EQ(result.gaps.shrunk, 0u);
  const auto tags = triangle_tags(result.mesh);
  EXPECT_EQ(tags, (std::vector<std::int32_t>{1, 2, 3, 4, 5, 6, kInterfaceTagBase + 1}));
  EXPECT_NEAR(result.mesh_volumes[1] / result.exact_volumes[1], 1.0, 0.07);
}

TEST(GmshBackend, SphereAcrossACornerIsMeshedFromItsImages) {
  Pack pack = testing::empty_pack(Domain::periodic_box({1, 1, 1}));
  pack.add({0.05, 0.95, 0.1}, 0.24, 1);
  NullProgress progress;
  const MeshResult result = mesh_pack(pack, {.element_size = 0.15}, progress);
  std::set<std::int32_t> particles(result.mesh.tet_particle.begin(), result.mesh.tet_particle.end());
  EXPECT_EQ(particles, (std::set<std::int32_t>{-1, 0}));
  EXPECT_NEAR(result.mesh_volumes[2] / result.exact_volumes[2], 1.0, 0.07);
}

TEST(GmshBackend, SpheresGrazingPeriodicFacesEdgesAndCornersGiveNoSlivers) {
  // Without the nudge (gap_policy.hpp) and the convex surface patches (sphere_surface_flips.hpp)
  // such spheres gave minimum dihedral angles of 1 to 2 degrees.
  Pack pack = testing::empty_pack(Domain::periodic_box({6, 6, 6}));
  pack.add({1.01, 3, 3}, 1.0, 0);       // misses the face x = 0 by 0.01
  pack.add({3, 0.995, 4.5}, 1.0, 1);    // cuts y = 0 at 6 degrees
  pack.add({0.72, 4.5, 5.28}, 1.0, 0);  // 1.018 from the edge x = 0, z = 6
  pack.add({5.4, 5.4, 0.6}, 1.02, 0);   // 1.039 from a corner
  NullProgress progress;
  const MeshResult result = mesh_pack(pack, {.element_size = 0.8}, progress);
  EXPECT_EQ(result.gaps.nudged, 4u);
  EXPECT_EQ(result.quality.inverted, 0u);
  EXPECT_GE(result.quality.min_dihedral_deg, 5.0);
  RecordProperty("min_dihedral_deg", std::to_string(result.quality.min_dihedral_deg));
  // Inscribed polyhedra at 16 elements per circle miss 4.5 to 5.3 % of a sphere's volume.
  for (std::size_t k = 1; k < result.exact_volumes.size(); ++k) {
    EXPECT_NEAR(result.mesh_volumes[k] / result.exact_volumes[k], 1.0, 0.07) << k;
  }
}

// Spheres that cross a periodic face at 21 to 29 degrees leave shallow caps on the other side
// (thickness / cap radius = tan(angle / 2), 0.19 to 0.26), the last one also near an edge. At 16
// elements per circle the 500-sphere benchmark had 2.5 deg slivers in such a cap at 20.5 deg, and
// this pack 3.3 deg (with the 3-D fragment of the domain), when the nudge band was 20 deg; the
// band is 30 deg now.
class ShallowCaps : public ::testing::TestWithParam<double> {};

TEST_P(ShallowCaps, GiveNoSlivers) {
  Pack pack = testing::empty_pack(Domain::periodic_box({7, 7, 7}));
  const double degrees[] = {21, 23, 25, 27, 29};
  for (int k = 0; k < 5; ++k) {
    const double d = std::cos(degrees[k] * std::numbers::pi / 180);  // centre to face, r = 1
    // Alternating faces, spread out so that the spheres do not see each other.
    const Vec3 c = k % 2 == 0 ? Vec3{d, 1.3 + 1.4 * k, 1.2 + 1.1 * k} : Vec3{1.3 + 1.4 * k, 7 - d, 5.8 - 1.1 * k};
    pack.add(c, 1.0, static_cast<std::uint32_t>(k % 2));
  }
  NullProgress progress;
  const MeshResult result = mesh_pack(pack, {.element_size = 1.5, .elements_per_circle = GetParam()}, progress);
  EXPECT_EQ(result.quality.inverted, 0u);
  EXPECT_GE(result.quality.min_dihedral_deg, 5.0);
  RecordProperty("min_dihedral_deg", std::to_string(result.quality.min_dihedral_deg));
  RecordProperty("nudged", std::to_string(result.gaps.nudged));
}

INSTANTIATE_TEST_SUITE_P(ElementsPerCircle, ShallowCaps, ::testing::Values(12.0, 16.0),
                         [](const auto& p) { return std::to_string(static_cast<int>(p.param)); });

// A pack whose gaps are not opened (min_gap 0) takes the 3-D fragment of the domain with every
// sphere instead of the surface construction: the same invariants hold.
TEST(GmshBackend, WithoutAGapTheDomainIsFragmentedWholeAndStaysConformal) {
  const Domain domain = test_domain("periodic_box");
  const Pack pack = random_pack(domain, 5, 8, 1.2, 2.0, 0.3);
  NullProgress progress;
  const MeshResult result = mesh_pack(pack, {.element_size = 1.5, .min_gap = 0.0}, progress);
  EXPECT_EQ(result.gaps.min_gap, 0.0);
  EXPECT_EQ(result.quality.inverted, 0u);
  expect_volumes_and_periodic_pairs(result, domain);
  std::set<std::int32_t> particles(result.mesh.tet_particle.begin(), result.mesh.tet_particle.end());
  EXPECT_EQ(particles.size(), pack.size() + 1);
}

TEST(GmshBackend, CancelledProgressStops) {
  struct Cancel : Progress {
    bool cancelled() const override { return true; }
  } cancel;
  Pack pack = testing::empty_pack(Domain::periodic_box({1, 1, 1}));
  pack.add({0.5, 0.5, 0.5}, 0.24, 0);
  EXPECT_THROW(mesh_pack(pack, {.element_size = 0.2}, cancel), Cancelled);
}

// The HXT volume mesher (opt-in, not reproducible) on a periodic pack: the same invariants as
// the default's (volumes, periodic pairs, no inverted element, the angle after the sliver removal:
// 13.26 or 13.49 deg in 14 runs).
TEST(GmshBackend, TheHxtVolumeMesherKeepsTheInvariants) {
  const Domain domain = test_domain("periodic_box");
  const Pack pack = random_pack(domain, 7, 8, 1.2, 2.0);
  NullProgress progress;
  const MeshResult result = mesh_pack(pack, {.element_size = 1.5, .volume_mesher = VolumeMesher::hxt}, progress);
  EXPECT_EQ(result.quality.inverted, 0u);
  EXPECT_GE(result.quality.min_dihedral_deg, 5.0);
  RecordProperty("min_dihedral_deg", std::to_string(result.quality.min_dihedral_deg));
  expect_volumes_and_periodic_pairs(result, domain);
  EXPECT_EQ(parse_volume_mesher("hxt"), VolumeMesher::hxt);
  EXPECT_EQ(parse_volume_mesher("delaunay"), VolumeMesher::delaunay);
  EXPECT_THROW(parse_volume_mesher("frontal"), ScenarioError);
}

TEST(GmshBackend, SameInputGivesTheSameMesh) {
  const Pack pack = random_pack(test_domain("periodic_box"), 3, 6, 1.0, 2.0);
  NullProgress progress;
  const MeshResult a = mesh_pack(pack, {.element_size = 2.0}, progress);
  const MeshResult b = mesh_pack(pack, {.element_size = 2.0}, progress);
  EXPECT_EQ(a.mesh.nodes, b.mesh.nodes);
  EXPECT_EQ(a.mesh.tets, b.mesh.tets);
  EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
}

}  // namespace
}  // namespace packforge::mesh
