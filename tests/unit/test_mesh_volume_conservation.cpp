// SPDX-License-Identifier: MIT
/// @file The volume-conserving step on gmsh meshes of single spheres (periodic box, rigid box, cut
/// by periodic faces): each particle's tetrahedra hold exactly its sphere's volume afterwards,
/// the periodic pairs still match, nothing is inverted, the smallest dihedral angle is kept.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mesh/mesh_pack.hpp"
#include "mesh/volume_conserving_surfaces.hpp"
#include "test_mesh_packs.hpp"

namespace packforge::mesh {
namespace {

double ball_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

double smallest_dihedral_deg(const TetMesh& mesh) { return measure_quality(mesh).min_dihedral_deg; }

struct Case {
  const char* name;
  Domain domain;
  std::vector<Vec3> centres;
  std::vector<double> radii;
};

class VolumeConservation : public ::testing::TestWithParam<Case> {};

TEST_P(VolumeConservation, EachParticleHoldsItsSphereVolume) {
  const Case& c = GetParam();
  Pack pack = testing::empty_pack(c.domain);
  for (std::size_t i = 0; i < c.centres.size(); ++i) pack.add(c.centres[i], c.radii[i], 0);
  NullProgress progress;
  // 12 elements per circle: the inscribed surfaces are about 7 % short.
  const MeshResult raw = mesh_pack(
      pack, {.element_size = 1.0, .min_gap = 0.0, .elements_per_circle = 12, .conserve_particle_volume = false}, progress);
  ASSERT_EQ(raw.gaps.shrunk + raw.gaps.nudged, 0u) << "the spheres must be meshed as placed";
  TetMesh mesh = raw.mesh;
  const std::vector<double> before = particle_volumes(mesh);
  for (std::size_t i = 0; i < pack.size(); ++i) {
    // Inscribed: short by about the mean sag, a few per cent (the check must be able to fail).
    EXPECT_LT(before[i] / ball_volume(c.radii[i]) - 1, -1e-2) << i;
  }
  const double min_before = smallest_dihedral_deg(mesh);
  const double ratio_before = measure_quality(mesh).min_radius_ratio;
  const double total_before = [&] {
    double v = 0;
    for (double m : material_volumes(mesh)) v += m;
    return v;
  }();

  const VolumeConservationReport report = conserve_particle_volumes(mesh, raw.gaps.centres, raw.gaps.radii, {});
  EXPECT_EQ(report.particles, pack.size());
  EXPECT_EQ(report.limited, 0u);
  EXPECT_GT(report.moved_nodes, 20u);
  const std::vector<double> after = particle_volumes(mesh);
  for (std::size_t i = 0; i < pack.size(); ++i) {
    EXPECT_NEAR(after[i] / ball_volume(c.radii[i]), 1.0, 1e-6) << i;
  }
  EXPECT_LT(report.largest_error_after, 1e-6);
  EXPECT_GT(report.largest_error_before, 1e-2);

  // The binder gives up what the particles gain: the domain is filled as before.
  double total_after = 0;
  for (double m : material_volumes(mesh)) total_after += m;
  EXPECT_NEAR(total_after / total_before, 1.0, 1e-12);

  // Nothing inverted, the bound kept, the structure valid.
  EXPECT_NO_THROW(check_structure(mesh));
  EXPECT_EQ(measure_quality(mesh).inverted, 0u);
  EXPECT_GE(smallest_dihedral_deg(mesh), min_before - 1e-9);
  EXPECT_GE(measure_quality(mesh).min_radius_ratio, ratio_before - 1e-12);
  EXPECT_NEAR(report.min_dihedral_bound_deg, min_before, 1e-9);

  // Periodic pairs still translates of each other, and every node still inside the domain's
  // faces: x(slave) = x(master) + L e_axis to 1e-12 L.
  const Vec3 L = c.domain.edge_lengths();
  for (const auto& p : mesh.periodic_pairs) {
    Vec3 d = mesh.nodes[p.slave] - mesh.nodes[p.master];
    d[p.axis] -= L[p.axis];
    EXPECT_LT(norm(d), 1e-12 * L[p.axis]) << p.slave << " " << p.master;
  }
  const Vec3 lo = c.domain.lower(), up = c.domain.upper();
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const std::int32_t tag = mesh.triangle_tag[f];
    if (tag < 1 || tag > 6) continue;
    const int axis = (tag - 1) / 2;
    const double plane = tag % 2 == 1 ? lo[axis] : up[axis];
    for (auto n : mesh.triangles[f]) {
      EXPECT_EQ(mesh.nodes[n][axis], raw.mesh.nodes[n][axis]);
      EXPECT_NEAR(mesh.nodes[n][axis], plane, 1e-12 * L[axis]);
    }
  }
  // The interface nodes moved outward, none inward (they started on the sphere).
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    if (!is_interface_tag(mesh.triangle_tag[f])) continue;
    const auto p = static_cast<std::size_t>(mesh.triangle_particle[f]);
    for (auto n : mesh.triangles[f]) {
      const double r = norm(c.domain.minimum_image(mesh.nodes[n] - raw.gaps.centres[p]));
      EXPECT_GE(r, c.radii[p] * (1 - 1e-9));
      EXPECT_LT(r, c.radii[p] * 1.05);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Spheres, VolumeConservation,
    ::testing::Values(
        Case{"inside_a_periodic_box", Domain::periodic_box({6, 6, 6}), {{3, 3, 3}}, {1.5}},
        Case{"inside_a_rigid_box", Domain::rigid_box({6, 6, 6}), {{3, 2.8, 3.1}}, {1.5}},
        // Crosses x = 0 at 66 deg (cap circle nodes move within the face, with their partners).
        Case{"cut_by_a_periodic_face", Domain::periodic_box({6, 6, 6}), {{0.6, 3, 3}}, {1.5}},
        // Crosses y = 6 and z = 6 and the edge between them (the edge's nodes stay), and a
        // second sphere clear of the faces.
        Case{"cut_by_two_periodic_faces", Domain::periodic_box({7, 7, 7}), {{3.2, 6.3, 6.2}, {3.5, 3, 2.4}}, {1.5, 1.2}}),
    [](const ::testing::TestParamInfo<Case>& param) { return std::string(param.param.name); });

// A hand-made particle: the octahedron inscribed in a sphere (centre c, radius 1) as eight
// tetrahedra about the centre, its faces the interface, and four binder tetrahedra on the faces
// round the top vertex T with their apex B above T. The full move pushes T past B; the step
// must hold T back and reach the volume with the other vertices.
TEST(VolumeConservation, ANodeWhoseMoveWouldInvertATetrahedronIsHeldBack) {
  TetMesh mesh;
  mesh.domain = Domain::periodic_box({10, 10, 10});
  mesh.materials = {{"HTPB", {}}, {"AP", {}}};
  mesh.particle_count = 1;
  const Vec3 c{5, 5, 5};
  // 0: centre; 1..4: equator (+x, +y, -x, -y); 5: top T; 6: bottom; 7: B, 0.4 above T (the full
  // move takes T 0.46 out; with B nearer, the binder tetrahedra flatten as the equator moves out
  // and the equator is held too).
  mesh.nodes = {c, c + Vec3{1, 0, 0}, c + Vec3{0, 1, 0}, c + Vec3{-1, 0, 0}, c + Vec3{0, -1, 0},
                c + Vec3{0, 0, 1}, c + Vec3{0, 0, -1}, c + Vec3{0, 0, 1.4}};
  auto add_tet = [&](std::array<std::uint32_t, 4> t, std::int32_t material) {
    mesh.tets.push_back(t);
    if (tet_volume(mesh, mesh.tets.size() - 1) < 0) std::swap(mesh.tets.back()[2], mesh.tets.back()[3]);
    mesh.tet_material.push_back(material);
    mesh.tet_particle.push_back(material == 0 ? -1 : 0);
  };
  for (std::uint32_t k = 0; k < 4; ++k) {
    const std::uint32_t a = 1 + k, b = 1 + (k + 1) % 4;
    for (std::uint32_t pole : {5u, 6u}) {
      add_tet({0, a, b, pole}, 1);
      mesh.triangles.push_back({a, b, pole});
      mesh.triangle_tag.push_back(kInterfaceTagBase + 1);
      mesh.triangle_particle.push_back(0);
    }
    add_tet({7, a, b, 5}, 0);
  }
  check_structure(mesh);
  const double min_before = smallest_dihedral_deg(mesh);
  const double ratio_before = measure_quality(mesh).min_radius_ratio;
  const Vec3 top = mesh.nodes[5];

  const VolumeConservationReport report = conserve_particle_volumes(mesh, {c}, {1.0}, {});
  EXPECT_EQ(report.held_back, 1u);
  EXPECT_EQ(report.limited, 0u);
  EXPECT_EQ(mesh.nodes[5], top);  // held back
  EXPECT_NEAR(particle_volumes(mesh)[0] / ball_volume(1.0), 1.0, 1e-9);
  EXPECT_EQ(measure_quality(mesh).inverted, 0u);
  EXPECT_GE(smallest_dihedral_deg(mesh), min_before - 1e-9);
  EXPECT_GE(measure_quality(mesh).min_radius_ratio, ratio_before - 1e-12);
  // The bottom vertex moved out by the same sag as the equator's (all edges sqrt 2 long).
  EXPECT_NEAR(norm(mesh.nodes[6] - c), norm(mesh.nodes[1] - c), 1e-12);
  EXPECT_GT(norm(mesh.nodes[6] - c), 1.2);
}

// mesh_pack applies the step by default: the particle materials' mesh volumes equal the exact
// ones, and the volumes before the step are kept for the report.
TEST(VolumeConservation, MeshPackAppliesItByDefault) {
  Pack pack = testing::random_pack(Domain::periodic_box({10, 10, 10}), 7, 8, 1.2, 2.0, 0.3);
  ASSERT_GE(pack.size(), 5u);
  NullProgress progress;
  const MeshResult r = mesh_pack(pack, {.element_size = 1.5, .elements_per_circle = 12}, progress);
  ASSERT_EQ(r.mesh_volumes_before_conservation.size(), r.mesh_volumes.size());
  EXPECT_EQ(r.conservation.particles + r.conservation.left_with_necks + r.conservation.left_on_walls, pack.size());
  EXPECT_EQ(r.conservation.limited, 0u);
  for (std::size_t k = 1; k < r.mesh_volumes.size(); ++k) {
    if (r.exact_volumes[k] <= 0) continue;
    EXPECT_LT(r.mesh_volumes_before_conservation[k] / r.exact_volumes[k] - 1, -1e-2) << k;
    EXPECT_NEAR(r.mesh_volumes[k] / r.exact_volumes[k], 1.0, 1e-6) << k;
  }
  EXPECT_NEAR(r.mesh_volumes[0] / r.exact_volumes[0], 1.0, 1e-6);
  EXPECT_EQ(r.quality.inverted, 0u);
  EXPECT_GE(r.quality.min_dihedral_deg, r.conservation.min_dihedral_bound_deg - 1e-9);
}

}  // namespace
}  // namespace packforge::mesh
