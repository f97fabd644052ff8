// SPDX-License-Identifier: MIT
/// @file Writes every mesh format for a periodic and a bounded pack into PACKFORGE_MESH_SAMPLES
/// (a ctest fixture), with the expected tag counts, for the real-client checks in tests/python;
/// and checks here what can be checked without them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numbers>

#include <fmt/format.h>

#include "exporters/meshes/mesh_writers.hpp"
#include "mesh/mesh_pack.hpp"
#include "packer/errors.hpp"
#include "test_mesh_packs.hpp"

namespace packforge::mesh {
namespace {

std::filesystem::path sample_folder() {
  const char* env = std::getenv("PACKFORGE_MESH_SAMPLES");
  return env ? std::filesystem::path(env) : std::filesystem::temp_directory_path() / "packforge_mesh_samples";
}

// Expected counts for the readers: "cells MATERIAL_TAG COUNT", "particle_cells ID COUNT",
// "facets TAG COUNT", "periodic AXIS COUNT", "nodes N", "tets N".
void write_expected(const std::filesystem::path& path, const TetMesh& m) {
  std::map<int, std::size_t> cells, particles, facets, periodic;
  for (auto k : m.tet_material) ++cells[k + 1];
  for (auto p : m.tet_particle) ++particles[p + 1];
  for (auto t : m.triangle_tag) ++facets[t];
  for (const auto& p : m.periodic_pairs) ++periodic[p.axis];
  std::ofstream out(path);
  out << "nodes " << m.nodes.size() << "\ntets " << m.tets.size() << "\ntriangles " << m.triangles.size() << "\n";
  for (auto [k, n] : cells) out << "cells " << k << " " << n << "\n";
  for (auto [k, n] : particles) out << "particle_cells " << k << " " << n << "\n";
  for (auto [k, n] : facets) out << "facets " << k << " " << n << "\n";
  for (auto [k, n] : periodic) out << "periodic " << k << " " << n << "\n";
  out << "unit_metres " << metres_per(m.unit) << "\n";
  for (std::size_t k = 0; k < m.materials.size(); ++k)
    out << "conductivity " << k + 1 << " " << m.materials[k].properties.conductivity << "\n";
}

class MeshSamples : public ::testing::TestWithParam<std::string> {};

TEST_P(MeshSamples, EveryFormatIsWritten) {
  // "cgal_DOMAIN" meshes DOMAIN with the CGAL backend, "fine_DOMAIN" with gmsh at h = 1 and 24
  // elements per circle (for the k_eff comparison), anything else with gmsh at h = 2.
  const std::string param = GetParam();
  const bool cgal = param.rfind("cgal_", 0) == 0;
  const bool fine = param.rfind("fine_", 0) == 0;
  const Domain domain = testing::test_domain(cgal || fine ? param.substr(5) : param);
  const Pack pack = testing::random_pack(domain, 11, 8, 1.2, 1.8, 0.3);
  NullProgress progress;
  const MeshResult result = mesh_pack(pack,
                                      {.backend = cgal ? MeshBackend::cgal : MeshBackend::gmsh,
                                       .element_size = fine ? 1.0 : 2.0,
                                       .elements_per_circle = fine ? 24.0 : 16.0},
                                      progress);
  const auto folder = sample_folder() / GetParam();
  std::filesystem::remove_all(folder);
  const auto written = exporters::write_meshes(folder, "pack", result, {"msh41", "msh22", "vtu", "xdmf", "openfoam"});
  EXPECT_EQ(written.size(), 6u);
  for (const auto& p : written) EXPECT_TRUE(std::filesystem::exists(p)) << p;
  for (const char* f : {"points", "faces", "owner", "neighbour", "boundary", "cellZones", "faceZones"})
    EXPECT_TRUE(std::filesystem::exists(folder / "pack_openfoam" / "constant" / "polyMesh" / f)) << f;
  EXPECT_TRUE(std::filesystem::exists(folder / "pack_facets.xdmf"));
  EXPECT_TRUE(std::filesystem::exists(folder / "pack.h5"));
  write_expected(folder / "expected.txt", result.mesh);

  // The .msh 2.2 element count and the report's figures, read back here.
  std::ifstream msh(folder / "pack_v22.msh");
  std::string line;
  while (std::getline(msh, line) && line != "$Elements") {}
  std::size_t elements = 0;
  msh >> elements;
  EXPECT_EQ(elements, result.mesh.tets.size() + result.mesh.triangles.size());
  std::ifstream report(folder / "pack_mesh_report.txt");
  const std::string text((std::istreambuf_iterator<char>(report)), {});
  EXPECT_NE(text.find("material.AP.relative_change = "), std::string::npos);
  EXPECT_NE(text.find("min_dihedral_deg = "), std::string::npos);
  // The volume-conserving step: every particle material's volume exact (no particle limited),
  // reported with the inscribed surfaces' shortfall before it.
  EXPECT_EQ(result.conservation.limited, 0u);
  for (std::size_t k = 1; k < result.mesh_volumes.size(); ++k) {
    if (result.exact_volumes[k] <= 0) continue;
    EXPECT_NEAR(result.mesh_volumes[k] / result.exact_volumes[k], 1.0, 1e-6) << k;
    EXPECT_LT(result.mesh_volumes_before_conservation[k] / result.exact_volumes[k], 1.0 - 1e-3) << k;
  }
  const auto at = text.find("material.AP.volume_error = ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_LT(std::abs(std::stod(text.substr(at + 27))), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Domains, MeshSamples, ::testing::Values("periodic_box", "rigid_box", "cylinder_rigid", "cgal_rigid_box",
                                                                  "cgal_cylinder_rigid", "fine_rigid_box"));

// Merged packs (gap policy "merge") in every format, for the same real-client checks: two
// touching AP spheres, an Al sphere touching the second (an AP/Al contact interface), a lone AP
// sphere, and in the periodic box an AP/Al pair touching across the face x = 0.
class MergeSamples : public ::testing::TestWithParam<std::string> {};

TEST_P(MergeSamples, EveryFormatIsWritten) {
  const std::string param = GetParam();
  const bool cgal = param.find("cgal") != std::string::npos;
  const bool periodic = param.find("periodic") != std::string::npos;
  Pack pack = testing::empty_pack(periodic ? Domain::periodic_box({10, 10, 10}) : Domain::rigid_box({10, 10, 10}));
  pack.add({3, 5, 5}, 1.5, 0);
  pack.add({6, 5, 5}, 1.5, 0);
  pack.add({6 + 2.5 * 0.5, 5 + 2.5 * std::sqrt(3.0) / 2, 5}, 1.0, 1);
  pack.add({5, 5, 8.2}, 1.2, 0);
  if (periodic) {
    pack.add({9, 2.5, 2.5}, 1.5, 0);
    pack.add({1.5, 2.5, 2.5}, 1.0, 1);  // 2.5 from the AP sphere through the face x = 10
  }
  NullProgress progress;
  const MeshResult result = mesh_pack(
      pack, {.backend = cgal ? MeshBackend::cgal : MeshBackend::gmsh, .element_size = 1.0, .gap_policy = GapPolicy::merge},
      progress);
  EXPECT_EQ(result.gaps.necks.size(), periodic ? 3u : 2u);
  EXPECT_EQ(result.quality.inverted, 0u);
  const auto tags = triangle_tags(result.mesh);
  EXPECT_TRUE(std::find(tags.begin(), tags.end(), contact_tag(1, 2)) != tags.end());
  const auto folder = sample_folder() / param;
  std::filesystem::remove_all(folder);
  const auto written = exporters::write_meshes(folder, "pack", result, {"msh41", "msh22", "vtu", "xdmf", "openfoam"});
  for (const auto& p : written) EXPECT_TRUE(std::filesystem::exists(p)) << p;
  write_expected(folder / "expected.txt", result.mesh);
  std::ifstream report(folder / "pack_mesh_report.txt");
  const std::string text((std::istreambuf_iterator<char>(report)), {});
  EXPECT_NE(text.find("gap_policy = merge"), std::string::npos);
  EXPECT_NE(text.find(fmt::format("merged_pairs = {}", periodic ? 3 : 2)), std::string::npos);
  EXPECT_NE(text.find("material.AP.fraction_in_necks = "), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Domains, MergeSamples,
                         ::testing::Values("merge_periodic_box", "merge_rigid_box", "merge_cgal_rigid_box"));

// The simple cubic array (spheres of volume fraction 0.2, conductivity 10, in unit cells of
// conductivity 1) at element sizes h with the surface at the same size, into
// PACKFORGE_MESH_SC_SAMPLES/h_<h>: tests/python/mesh_sc_convergence.py solves each with dolfinx
// and compares k_eff with the reference of tests/python/sc_array_reference.py (the voxel path's).
class ScArraySamples : public ::testing::TestWithParam<double> {};

TEST_P(ScArraySamples, OneSphereInAPeriodicCubeIsWritten) {
  const char* env = std::getenv("PACKFORGE_MESH_SC_SAMPLES");
  const std::filesystem::path root = env ? env : std::filesystem::temp_directory_path() / "packforge_mesh_sc_samples";
  const double h = GetParam();
  const double fraction = 0.2, radius = std::cbrt(3 * fraction / (4 * std::numbers::pi));
  // Eight cells (a periodic pack admits diameters up to half the period): the same k_eff.
  Pack pack = make_pack(Domain::periodic_box({2, 2, 2}));
  pack.binder.properties.conductivity = 1.0;
  pack.species[0].properties.conductivity = 10.0;
  for (int c = 0; c < 8; ++c) pack.add({0.5 + (c & 1), 0.5 + (c >> 1 & 1), 0.5 + (c >> 2 & 1)}, radius, 0);
  NullProgress progress;
  const MeshResult result =
      mesh_pack(pack, {.element_size = h, .elements_per_circle = 2 * std::numbers::pi * radius / h}, progress);
  EXPECT_EQ(result.gaps.shrunk + result.gaps.nudged, 0u);
  EXPECT_EQ(result.quality.inverted, 0u);
  const auto folder = root / fmt::format("h_{}", h);
  std::filesystem::remove_all(folder);
  exporters::write_meshes(folder, "pack", result, {"xdmf"});
  write_expected(folder / "expected.txt", result.mesh);
  std::ofstream(folder / "sc.txt") << "h " << h << "\nfraction " << fraction << "\ncontrast 10\ntets "
                                   << result.mesh.tets.size() << "\nexact_particle_volume " << result.exact_volumes[1]
                                   << "\nmesh_particle_volume " << result.mesh_volumes[1] << "\nseconds " << result.seconds << "\n";
}

INSTANTIATE_TEST_SUITE_P(Sizes, ScArraySamples, ::testing::Values(0.2, 0.14, 0.1, 0.07));

TEST(MeshFormats, UnknownFormatIsAScenarioError) {
  EXPECT_THROW(exporters::parse_mesh_format("stl"), ScenarioError);
  EXPECT_EQ(exporters::parse_mesh_format("msh22"), exporters::MeshFormat::msh22);
}

}  // namespace
}  // namespace packforge::mesh
