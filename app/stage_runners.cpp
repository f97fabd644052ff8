// SPDX-License-Identifier: MIT
/// @file Statistics and agglomeration as stages of the command.
#include "app/stage_runners.hpp"

#include <spdlog/spdlog.h>

#include "exporters/agglomeration/agglomeration_files.hpp"
#include "exporters/agglomeration/gap_calibration.hpp"
#include "exporters/atomic_file.hpp"
#include "exporters/fields/field_files.hpp"
#include "exporters/meshes/mesh_writers.hpp"
#include "exporters/stats/stats_files.hpp"
#include "packer/errors.hpp"
#include "packer/stats/pack_stats.hpp"
#include "mesh/mesh_pack.hpp"
#include "voxelize/effective_conductivity.hpp"
#include "voxelize/voxelize.hpp"

#include <nlohmann/json.hpp>

namespace packforge::app {

std::vector<std::filesystem::path> run_stats_stage(const Pack& pack, const StatsSection& section,
                                                   const std::filesystem::path& folder,
                                                   const std::vector<double>& reference_diameters) {
  stats::StatsOptions options;
  options.contact_x = section.contact_x;
  options.rdf_bin_width = section.rdf_bin_width;
  options.rdf_max = section.rdf_max;
  options.profile_bins = section.profile_bins;
  options.reference_diameters = reference_diameters;
  const stats::StatsResult result = stats::compute_stats(pack, options);
  std::string contacts;
  for (const auto& c : result.near_contacts) contacts += fmt::format(" n_c({:g}) = {:.3f}", c.x, c.mean);
  spdlog::info("stats: packing fraction {:.5f},{} ({:.2f} s)", result.packing_fraction, contacts, result.seconds);

  exporters::WriteStatsOptions write_options;
  write_options.plots = false;
  auto files = exporters::write_stats(folder, pack, result, write_options);
  if (section.plots) {
    try {
      const auto plots = exporters::write_stats_plots(folder, write_options);
      files.insert(files.end(), plots.begin(), plots.end());
    } catch (const IoError& e) {
      spdlog::warn("stats: no plots: {}", e.what());
    }
  }
  spdlog::info("stats: {} files in {}", files.size(), folder.string());
  return files;
}

std::vector<std::filesystem::path> run_agglomeration_stage(const Pack& pack, const AgglomerationSection& section,
                                                           const std::filesystem::path& folder) {
  agglomeration::AgglomerationWriteOptions write_options;
  write_options.plot = section.plots;
  agglomeration::AgglomerationFiles files;
  const std::string unit = unit_name(pack.unit);
  if (section.target_mean) {
    agglomeration::GapCalibrationOptions options;
    options.target_mean = *section.target_mean;
    options.mean = agglomeration::parse_mean_diameter(section.mean);
    options.shielding = section.shielding;
    options.shielding_width = section.shielding_width;
    options.cutoff_diameter = section.cutoff_diameter.value_or(0);
    const auto calibration = agglomeration::calibrate_gap(pack, options);
    spdlog::info("agglomeration: gap {:.4g} {} gives {} = {:.4g} {} (target {:.4g}, {} evaluations)", calibration.gap,
                 unit, section.mean, calibration.achieved_mean, unit, calibration.target_mean, calibration.evaluations);
    for (const auto& w : calibration.result.warnings) spdlog::warn("agglomeration: {}", w);
    files = agglomeration::write_agglomeration(folder, pack, calibration, write_options);
  } else {
    agglomeration::AgglomerationOptions options;
    options.gap = *section.gap;
    options.shielding = section.shielding;
    options.shielding_width = section.shielding_width;
    options.cutoff_diameter = section.cutoff_diameter.value_or(0);
    const auto result = agglomeration::agglomerate(pack, options);
    for (const auto& w : result.warnings) spdlog::warn("agglomeration: {}", w);
    spdlog::info("agglomeration: {} agglomerates from {} Al particles, D43 {:.4g} {}", result.statistics.agglomerates,
                 result.statistics.aluminum_particles, result.statistics.d43, unit);
    files = agglomeration::write_agglomeration(folder, pack, result, write_options);
  }
  for (const auto& w : files.warnings) spdlog::warn("agglomeration: {}", w);
  std::vector<std::filesystem::path> written{files.agglomerates_csv, files.distribution_csv, files.summary_json};
  if (!files.plot_png.empty()) written.push_back(files.plot_png);
  spdlog::info("agglomeration: {} files in {}", written.size(), folder.string());
  return written;
}

namespace {

/// The voxel size closest to @p requested that puts whole voxels along every periodic axis.
double voxel_size_for(const Domain& domain, double requested) {
  const auto periodic = domain.periodic_axes();
  for (int a = 0; a < 3; ++a) {
    if (periodic[a]) {
      const double edge = domain.edge_lengths()[a];
      return edge / std::max(1.0, std::round(edge / requested));
    }
  }
  return requested;
}

}  // namespace

std::vector<std::filesystem::path> run_voxel_stage(const Pack& pack, const VoxelSection& section,
                                                   const std::filesystem::path& folder, Progress& progress) {
  namespace vx = packforge::voxelize;
  const std::string unit = unit_name(pack.unit);
  vx::VoxelOptions options;
  options.voxel_size = voxel_size_for(pack.domain, section.voxel_size);
  if (std::abs(options.voxel_size - section.voxel_size) > 1e-9 * section.voxel_size) {
    spdlog::info("voxels: voxel size {:.6g} {} (asked {:g}) so that whole voxels fill the period of the {}",
                 options.voxel_size, unit, section.voxel_size, pack.domain.describe());
  }
  options.fields = vx::parse_fields(section.fields);
  options.cutoff_diameter = section.cutoff_diameter;
  options.conductivity_rule = vx::parse_conductivity_rule(section.conductivity_rule);
  if (section.effective_conductivity && !options.wants(vx::Field::conductivity)) {
    options.fields.push_back(vx::Field::conductivity);
  }
  progress.start("voxelizing");
  const vx::VoxelResult fields = vx::voxelize(pack, options, progress);
  progress.finish();
  spdlog::info("voxels: {} x {} x {} voxels of {:.4g} {}, volume conserved to {:.2g}", fields.grid.counts[0],
               fields.grid.counts[1], fields.grid.counts[2], fields.grid.voxel_size, unit, fields.volume_conservation_error);

  std::vector<exporters::FieldFormat> formats;
  for (const auto& name : section.formats) formats.push_back(exporters::parse_field_format(name));
  std::filesystem::create_directories(folder);
  auto files = exporters::write_voxel_fields(folder / "fields", fields, formats);

  if (section.effective_conductivity) {
    progress.start("conductivity");
    const vx::EffectiveConductivity k = vx::effective_conductivity(fields.grid, fields.conductivity, {}, progress);
    progress.finish();
    nlohmann::json tensor = nlohmann::json::array();
    for (const auto& row : k.tensor) tensor.push_back(row);
    const nlohmann::json j{{"tensor_W_mK", tensor},
                           {"mean_diagonal_W_mK", k.mean_diagonal()},
                           {"asymmetry", k.asymmetry},
                           {"cg_iterations", k.iterations},
                           {"relative_residual", k.relative_residual},
                           {"voxel_size", fields.grid.voxel_size},
                           {"unit", unit},
                           {"method", "finite volumes, harmonic face conductivities, periodic, multigrid-preconditioned CG"}};
    const auto file = folder / "effective_conductivity.json";
    exporters::write_text_atomically(file, j.dump(2) + "\n");
    files.push_back(file);
    spdlog::info("voxels: effective conductivity K_xx {:.5g}, K_yy {:.5g}, K_zz {:.5g} W/(m K)", k.tensor[0][0],
                 k.tensor[1][1], k.tensor[2][2]);
  }
  spdlog::info("voxels: {} files in {}", files.size(), folder.string());
  return files;
}

mesh::MeshOptions mesh_options(const MeshSection& section) {
  mesh::MeshOptions options;
  options.backend = mesh::parse_backend(section.backend);
  options.element_size = section.element_size;
  options.min_gap = section.min_gap;
  options.gap_policy = mesh::parse_gap_policy(section.gap_policy);
  options.cutoff_diameter = section.cutoff_diameter.value_or(0.0);
  options.elements_per_circle = section.elements_per_circle.value_or(options.elements_per_circle);
  options.interface_grading = section.interface_grading.value_or(options.interface_grading);
  options.conserve_particle_volume = section.conserve_particle_volume.value_or(options.conserve_particle_volume);
  return options;
}

std::vector<std::filesystem::path> run_mesh_stage(const Pack& pack, const MeshSection& section,
                                                  const std::filesystem::path& folder, Progress& progress) {
  const mesh::MeshOptions options = mesh_options(section);
  progress.start("meshing");
  const mesh::MeshResult result = mesh::mesh_pack(pack, options, progress);
  progress.finish();
  spdlog::info("mesh: {} tetrahedra in {:.1f} s, min dihedral {:.2f} deg, {} inverted", result.quality.tets,
               result.seconds, result.quality.min_dihedral_deg, result.quality.inverted);
  std::filesystem::create_directories(folder);
  const auto files = exporters::write_meshes(folder, "pack", result, section.formats, options);
  spdlog::info("mesh: {} files in {}", files.size(), folder.string());
  return files;
}

}  // namespace packforge::app
