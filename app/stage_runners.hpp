// SPDX-License-Identifier: MIT
/// @file The stages that run on a pack, as the command runs them: compute, write the files into
/// the stage's folder, log what was done.
#pragma once

#include <filesystem>
#include <vector>

#include "app/scene.hpp"
#include "mesh/mesh_options.hpp"
#include "packer/pack.hpp"
#include "packer/progress.hpp"

namespace packforge::app {

/// Statistics of @p pack into @p folder (CSV files and, when asked, PNG plots). A missing
/// matplotlib costs the plots only, with a warning.
/// @param reference_diameters the diameters the scene asked for (compared with the pack's), or empty
/// @return the files written
std::vector<std::filesystem::path> run_stats_stage(const Pack& pack, const StatsSection& section,
                                                   const std::filesystem::path& folder,
                                                   const std::vector<double>& reference_diameters = {});

/// Aluminum agglomeration of @p pack into @p folder: with the section's gap, or its gap calibrated
/// to the section's target mean. @return the files written
std::vector<std::filesystem::path> run_agglomeration_stage(const Pack& pack, const AgglomerationSection& section,
                                                           const std::filesystem::path& folder);

/// Voxel fields of @p pack into @p folder (fields.vdb, fields.h5 + fields.xdmf, fields.json +
/// raw), and the effective conductivity tensor when asked (effective_conductivity.json). On
/// periodic axes the voxel size is adjusted to the nearest size that divides the period (a
/// rescaled domain moves the period), and the adjustment is logged.
/// @return the files written
std::vector<std::filesystem::path> run_voxel_stage(const Pack& pack, const VoxelSection& section,
                                                   const std::filesystem::path& folder, Progress& progress);

/// The mesh stage's options from the scene's [mesh] section: each key given, MeshOptions's
/// default for each key left out. @throws ScenarioError for an unknown backend or gap policy
mesh::MeshOptions mesh_options(const MeshSection& section);

/// A conformal tetrahedral mesh of @p pack into @p folder, in the section's formats (pack.msh,
/// pack.xdmf, pack_openfoam/, pack.vtu, and pack_mesh_report.txt, which opens with the options used).
/// @return the files written
std::vector<std::filesystem::path> run_mesh_stage(const Pack& pack, const MeshSection& section,
                                                  const std::filesystem::path& folder, Progress& progress);

}  // namespace packforge::app
