// SPDX-License-Identifier: MIT
/// @file The packforge command line: subcommands, and errors turned into one line and an exit code.
#include <algorithm>
#include <string_view>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "app/json_lines.hpp"
#include "app/stages.hpp"
#include "exporters/hdf5_file.hpp"
#include "mesh/library_version.hpp"
#include "packer/errors.hpp"
#include "packforge/version.hpp"
#include "voxelize/library_version.hpp"

namespace {

using namespace packforge;
using namespace packforge::app;

std::string version_text() {
  return fmt::format("packforge {}\n  {}\n  {}\n  {}\n", packforge::version, voxelize::library_version(),
                     mesh::library_version(), exporters::hdf5::library_version());
}

/// Says why the command failed: one line on stderr, a {"type":"error"} line under --log-json.
int failed(int code, std::string_view kind, std::string_view what) {
  if (json_lines_in_use()) {
    write_json_line({{"type", "error"}, {"exit_code", code}, {"message", std::string(kind) + std::string(what)}});
  } else {
    fmt::print(stderr, "packforge: {}{}\n", kind, what);
  }
  return code;
}

/// Runs @p body and maps each exception type to its exit code (exit_codes.hpp).
int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const ScenarioError& e) {
    return failed(exit_code::bad_input, "error: ", e.what());
  } catch (const StageUnavailable& e) {
    return failed(exit_code::unavailable, "error: ", e.what());
  } catch (const Cancelled& e) {
    return failed(exit_code::cancelled, "", e.what());
  } catch (const Error& e) {
    return failed(exit_code::failure, "error: ", e.what());
  } catch (const std::exception& e) {
    return failed(exit_code::failure, "unexpected error: ", e.what());
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"packforge: sphere packs of solid propellant, and what combustion solvers need from them"};
  cli.require_subcommand(1);
  cli.fallthrough();  // --quiet may follow the subcommand
  cli.set_version_flag("--version", version_text());
  bool quiet = false;
  cli.add_flag("-q,--quiet", quiet, "only warnings and errors");
  bool log_json = false;
  cli.add_flag("--log-json", log_json, "log and progress as JSON lines on stderr, for machines");

  RunArguments run_args;
  std::string output;
  auto* run = cli.add_subcommand("run", "run every stage the scene asks for (pack, then stats, voxels, mesh, agglomeration)");
  run->add_option("scene", run_args.scene_file, "scene file (TOML)")->required()->check(CLI::ExistingFile);
  run->add_option("-o,--output", output, "output folder (default: the scene's [scene] output)");
  run->add_flag("--force", run_args.force, "pack again even when the output folder holds this scene's pack");

  auto* check = cli.add_subcommand("check", "validate a scene and print what it asks for, without running it");
  std::filesystem::path check_scene;
  check->add_option("scene", check_scene, "scene file (TOML)")->required()->check(CLI::ExistingFile);

  auto* pack = cli.add_subcommand("pack", "pack the scene's particles (Lubachevsky-Stillinger)");
  RunArguments pack_args;
  pack->add_option("scene", pack_args.scene_file, "scene file (TOML)")->required()->check(CLI::ExistingFile);
  pack->add_option("-o,--output", output, "output folder (default: the scene's [scene] output)");
  pack->add_flag("--resume", pack_args.resume, "continue from the checkpoint in the output folder");
  pack->add_flag("--force", pack_args.force, "pack again even when the output folder holds this scene's pack");

  std::filesystem::path report_folder;
  auto* report = cli.add_subcommand("report", "draw report.html again for the output folder of a run");
  report->add_option("folder", report_folder, "output folder of `packforge run` (holds run.json)")
      ->required()->check(CLI::ExistingDirectory);

  std::filesystem::path pack_file;
  auto* info = cli.add_subcommand("info", "summarise and validate a pack file");
  info->add_option("pack", pack_file, "pack file (.h5 or .txt)")->required()->check(CLI::ExistingFile);

  std::filesystem::path convert_out;
  auto* convert = cli.add_subcommand("convert", "convert a pack file between HDF5 (.h5) and text (.txt)");
  convert->add_option("input", pack_file, "pack file to read")->required()->check(CLI::ExistingFile);
  convert->add_option("output", convert_out, "pack file to write; format from its extension")->required();

  StatsSection stats_section;
  auto* stats = cli.add_subcommand("stats", "statistics of a pack: n_c(X), g(r), g_ij, wall-layer densities, sizes");
  stats->add_option("pack", pack_file, "pack file (.h5 or .txt)")->required()->check(CLI::ExistingFile);
  stats->add_option("-o,--output", output, "output folder (default: 'stats' beside the pack file)");
  stats->add_option("--contact-x", stats_section.contact_x, "X values of n_c(X)")->delimiter(',')->check(CLI::Range(1.0, 10.0));
  stats->add_option("--rdf-max", stats_section.rdf_max, "largest r of g(r), in smallest diameters")->check(CLI::PositiveNumber);
  bool no_plots = false;
  stats->add_flag("--no-plots", no_plots, "CSV files only");

  AgglomerationSection agglomeration_section;
  double gap = -1, target_mean = -1, cutoff = -1;
  auto* agglomerate = cli.add_subcommand("agglomerate", "aluminum agglomerate sizes from a pack (proximity model)");
  agglomerate->add_option("pack", pack_file, "pack file (.h5 or .txt)")->required()->check(CLI::ExistingFile);
  agglomerate->add_option("-o,--output", output, "output folder (default: 'agglomeration' beside the pack file)");
  auto* gap_option = agglomerate->add_option("--gap", gap, "link distance between Al surfaces (pack's unit)")->check(CLI::NonNegativeNumber);
  auto* target_option = agglomerate->add_option("--target-mean", target_mean, "calibrate the gap to this mean agglomerate diameter")
                            ->check(CLI::PositiveNumber);
  gap_option->excludes(target_option);
  agglomerate->add_option("--mean", agglomeration_section.mean, "which mean --target-mean is")
      ->check(CLI::IsMember({"D43", "D50", "D10", "number"}));
  agglomerate->add_flag("--shielding", agglomeration_section.shielding, "coarse AP between two Al surfaces blocks their link");
  agglomerate->add_option("--shielding-width", agglomeration_section.shielding_width,
                          "shielding capsule radius over the smaller Al radius (0: the bare segment)")
      ->check(CLI::NonNegativeNumber);
  agglomerate->add_option("--cutoff", cutoff, "AP finer than this does not shield (pack's unit)")->check(CLI::NonNegativeNumber);

  VoxelSection voxel_section;
  auto* voxelize = cli.add_subcommand("voxelize", "voxel property fields of a pack (OpenVDB), homogenized binder");
  voxelize->add_option("pack", pack_file, "pack file (.h5 or .txt)")->required()->check(CLI::ExistingFile);
  voxelize->add_option("-o,--output", output, "output folder (default: 'voxels' beside the pack file)");
  voxelize->add_option("--voxel-size", voxel_section.voxel_size, "voxel edge (pack's unit)")->required()->check(CLI::PositiveNumber);
  voxelize->add_option("--fields", voxel_section.fields, "volume_fraction,level_set,label,conductivity,density,heat_capacity,fine_fraction")
      ->delimiter(',');
  double voxel_cutoff = -1;
  voxelize->add_option("--cutoff", voxel_cutoff, "homogenize particles finer than this into the binder")->check(CLI::PositiveNumber);
  voxelize->add_option("--rule", voxel_section.conductivity_rule, "binder blend conductivity rule")
      ->check(CLI::IsMember({"maxwell_garnett", "bruggeman"}));
  voxelize->add_option("--formats", voxel_section.formats, "vdb,xdmf,raw")->delimiter(',')->check(CLI::IsMember({"vdb", "xdmf", "raw"}));
  voxelize->add_flag("--conductivity", voxel_section.effective_conductivity, "also solve for the effective conductivity tensor");

  MeshSection mesh_section;
  auto* mesh = cli.add_subcommand("mesh", "conformal tetrahedral mesh of a pack (gmsh, CGAL)");
  mesh->add_option("pack", pack_file, "pack file (.h5 or .txt)")->required()->check(CLI::ExistingFile);
  mesh->add_option("-o,--output", output, "output folder (default: 'mesh' beside the pack file)");
  mesh->add_option("--element-size", mesh_section.element_size, "largest element edge (pack's unit)")
      ->required()->check(CLI::PositiveNumber);
  mesh->add_option("--backend", mesh_section.backend, "gmsh (every domain) or cgal (rigid boxes and cylinders)")
      ->check(CLI::IsMember({"gmsh", "cgal"}));
  double min_gap = -1, mesh_cutoff = -1;
  mesh->add_option("--min-gap", min_gap, "smallest gap after shrinking particles, or below which they merge (default: within 1 % volume)")
      ->check(CLI::PositiveNumber);
  mesh->add_option("--gap-policy", mesh_section.gap_policy, "shrink particles apart, or merge near contacts with necks")
      ->check(CLI::IsMember({"shrink", "merge"}));
  mesh->add_option("--cutoff", mesh_cutoff, "do not mesh particles finer than this")->check(CLI::PositiveNumber);
  mesh->add_option("--formats", mesh_section.formats, "openfoam,xdmf,msh41,msh22,vtu")
      ->delimiter(',')->check(CLI::IsMember({"openfoam", "xdmf", "msh41", "msh22", "vtu"}));

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // A machine that asked for JSON lines gets them even when the command line is wrong.
    const bool json = e.get_exit_code() != 0 && std::any_of(argv + 1, argv + argc, [](const char* a) {
      return std::string_view(a) == "--log-json";
    });
    if (!json) {
      const int rc = cli.exit(e);
      return rc == 0 ? 0 : exit_code::bad_input;
    }
    use_json_lines(true);
    failed(exit_code::bad_input, "error: ", e.what());
    write_json_line({{"type", "done"}, {"exit_code", exit_code::bad_input}});
    return exit_code::bad_input;
  }
  // Log lines go to stderr (stdout carries results); --quiet silences the terminal only, the
  // run's packforge.log keeps every line. --log-json writes the same lines as JSON objects.
  use_json_lines(log_json);
  std::shared_ptr<spdlog::sinks::sink> console;
  if (log_json) {
    console = make_json_log_sink();
  } else {
    console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
    console->set_pattern("[%H:%M:%S] %v");
  }
  console->set_level(quiet ? spdlog::level::warn : spdlog::level::info);
  auto logger = std::make_shared<spdlog::logger>("packforge", console);
  logger->set_level(spdlog::level::info);
  spdlog::set_default_logger(logger);

  const int code = guarded([&]() -> int {
    if (!output.empty()) run_args.output_folder = pack_args.output_folder = output;
    run_args.quiet = pack_args.quiet = quiet;
    if (*run) return command_run(run_args);
    if (*check) return command_check(check_scene);
    if (*report) return command_report(report_folder);
    if (*pack) return command_pack(pack_args);
    if (*info) return command_info(pack_file);
    if (*convert) return command_convert(pack_file, convert_out);
    const std::optional<std::filesystem::path> folder =
        output.empty() ? std::nullopt : std::optional<std::filesystem::path>(output);
    if (*stats) {
      stats_section.plots = !no_plots;
      return command_stats(pack_file, stats_section, folder);
    }
    if (*voxelize) {
      if (voxel_cutoff > 0) voxel_section.cutoff_diameter = voxel_cutoff;
      return command_voxelize(pack_file, voxel_section, folder, quiet);
    }
    if (*agglomerate) {
      if (gap < 0 && target_mean < 0) throw ScenarioError("agglomerate: give --gap or --target-mean");
      if (gap >= 0) agglomeration_section.gap = gap;
      if (target_mean > 0) agglomeration_section.target_mean = target_mean;
      if (cutoff >= 0) agglomeration_section.cutoff_diameter = cutoff;
      return command_agglomerate(pack_file, agglomeration_section, folder);
    }
    if (*mesh) {
      if (min_gap > 0) mesh_section.min_gap = min_gap;
      if (mesh_cutoff > 0) mesh_section.cutoff_diameter = mesh_cutoff;
      return command_mesh(pack_file, mesh_section, folder, quiet);
    }
    return exit_code::ok;
  });
  if (log_json) write_json_line({{"type", "done"}, {"exit_code", code}});
  return code;
}
