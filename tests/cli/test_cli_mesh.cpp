// SPDX-License-Identifier: MIT
/// @file `packforge mesh` and the scene's [mesh] section with the merge gap policy: a pack of
/// touching particles meshed into every format, the merge recorded in the report.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "exporters/pack_file.hpp"
#include "tests/cli/run_command.hpp"

namespace {

namespace fs = std::filesystem;
using packforge::testing::run_packforge;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("packforge-mesh-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string text_of(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(MeshCommand, MergeWritesEveryFormatWithTheNecksInTheReport) {
  // Two touching AP spheres and an Al sphere touching the second, in a periodic box.
  packforge::Pack pack = packforge::make_pack(packforge::Domain::periodic_box({10, 10, 10}));
  pack.species.push_back({"Al", "Al", *packforge::default_material_properties("Al")});
  pack.add({3, 5, 5}, 1.5, 0);
  pack.add({6, 5, 5}, 1.5, 0);
  pack.add({7.25, 5 + 1.25 * std::sqrt(3.0), 5}, 1.0, 1);
  const fs::path dir = scratch("merge");
  packforge::exporters::write_pack(dir / "pack.h5", pack);
  const auto o = run_packforge("mesh " + (dir / "pack.h5").string() + " --element-size 1 --gap-policy merge " +
                               "--formats openfoam,xdmf,msh41,msh22,vtu -o " + (dir / "mesh").string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  for (const char* f : {"pack.msh", "pack_v22.msh", "pack.vtu", "pack.xdmf", "pack_facets.xdmf", "pack.h5",
                        "pack_openfoam/constant/polyMesh/faces", "pack_mesh_report.txt"}) {
    EXPECT_TRUE(fs::exists(dir / "mesh" / f)) << f;
  }
  const std::string report = text_of(dir / "mesh/pack_mesh_report.txt");
  EXPECT_NE(report.find("gap_policy = merge"), std::string::npos) << report;
  EXPECT_NE(report.find("merged_pairs = 2\nmerged_bodies = 1\n"), std::string::npos) << report;
  EXPECT_NE(report.find("inverted = 0"), std::string::npos) << report;
  // The AP/Al contact is a physical group of its own.
  EXPECT_NE(text_of(dir / "mesh/pack_v22.msh").find("\"interface_AP_Al\""), std::string::npos);
  EXPECT_NE(run_packforge("mesh " + (dir / "pack.h5").string() + " --element-size 1 --gap-policy glue").exit_code, 0);
}

TEST(MeshCommand, TheSceneAcceptsTheMergePolicy) {
  const fs::path dir = scratch("scene");
  const fs::path scene = dir / "scene.toml";
  std::ofstream(scene) << "[scene]\nunit = \"um\"\noutput = \"out\"\n"
                          "[domain]\nkind = \"periodic_box\"\nsize = [100, 100, 100]\n"
                          "[[species]]\nmaterial = \"AP\"\ndiameter = 30\ncount = 8\n"
                          "[packing]\nseed = 1\n"
                          "[mesh]\nelement_size = 10\ngap_policy = \"merge\"\n";
  const auto o = run_packforge("check " + scene.string());
  EXPECT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("stages      pack, mesh"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("mesh        gmsh, element size 10 um, gap policy merge (min gap from the element size), "
                          "cutoff none, formats msh41"),
            std::string::npos)
      << o.output;
}

// The value of "key = value" in a report, or "" when the key is missing.
std::string report_value(const std::string& report, const std::string& key) {
  const std::string head = "\n" + key + " = ";
  const auto at = report.find(head);
  if (at == std::string::npos) return "";
  const auto from = at + head.size();
  return report.substr(from, report.find('\n', from) - from);
}

// The [mesh] keys travel from the scene through `packforge run` to the mesher: the report opens
// with the settings used, and the settings act (no volume step when it is off; the default
// step makes the particle volume exact).
TEST(MeshCommand, TheScenesMeshKeysReachTheMesher) {
  const auto mesh_report = [](const std::string& name, const std::string& keys) {
    const fs::path dir = scratch(name);
    const fs::path scene = dir / "scene.toml";
    std::ofstream(scene) << "[scene]\nunit = \"um\"\noutput = \"out\"\n"
                            "[domain]\nkind = \"periodic_box\"\nsize = [100, 100, 100]\n"
                            "[[species]]\nmaterial = \"AP\"\ndiameter = 30\ncount = 4\n"
                            "[packing]\nseed = 1\ntarget_fraction = 0.05\n"
                            "[mesh]\nelement_size = 12\nformats = [\"vtu\"]\n" + keys;
    const auto o = run_packforge("run " + scene.string());
    EXPECT_EQ(o.exit_code, 0) << o.output;
    return text_of(dir / "out/mesh/pack_mesh_report.txt");
  };
  const std::string set = mesh_report("keys", "elements_per_circle = 9\ninterface_grading = 0.125\n"
                                              "conserve_particle_volume = false\ncutoff_diameter = 2\n");
  EXPECT_EQ(report_value(set, "backend"), "gmsh") << set;
  EXPECT_EQ(report_value(set, "element_size"), "12");
  EXPECT_EQ(report_value(set, "elements_per_circle"), "9");
  EXPECT_EQ(report_value(set, "interface_grading"), "0.125");
  EXPECT_EQ(report_value(set, "conserve_particle_volume"), "false");
  EXPECT_EQ(report_value(set, "cutoff_diameter"), "2");
  EXPECT_EQ(report_value(set, "min_gap_requested"), "auto");
  EXPECT_EQ(report_value(set, "conserved_particles"), "0");
  // Without the step an inscribed polyhedron is short of its sphere's volume by more than 1 %.
  EXPECT_LT(std::stod(report_value(set, "material.AP.volume_error")), -0.01) << set;

  const std::string defaults = mesh_report("defaults", "");
  EXPECT_EQ(report_value(defaults, "elements_per_circle"), "12") << defaults;
  EXPECT_EQ(report_value(defaults, "interface_grading"), "0.3");
  EXPECT_EQ(report_value(defaults, "conserve_particle_volume"), "true");
  EXPECT_EQ(report_value(defaults, "conserved_particles"), "4");
  EXPECT_LT(std::abs(std::stod(report_value(defaults, "material.AP.volume_error"))), 1e-9) << defaults;
}

}  // namespace
