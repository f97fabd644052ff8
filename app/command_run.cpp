// SPDX-License-Identifier: MIT
/// @file `packforge run` and `packforge pack`: the stages a scene asks for, logged, timed and
/// recorded in run.json.
#include <chrono>

#include <fmt/format.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>

#include "app/commands.hpp"
#include "app/report.hpp"
#include "app/run_record.hpp"
#include "app/scene.hpp"
#include "app/stage_pack.hpp"
#include "app/stage_runners.hpp"
#include "app/stages.hpp"
#include "app/terminal_progress.hpp"
#include "exporters/atomic_file.hpp"
#include "packer/errors.hpp"

namespace packforge::app {
namespace {

namespace fs = std::filesystem;

/// Adds packforge.log in @p folder to the default logger, for the rest of the process.
void log_to_folder(const fs::path& folder) {
  fs::create_directories(folder);
  auto sink = std::make_shared<spdlog::sinks::basic_file_sink_mt>((folder / "packforge.log").string());
  sink->set_pattern("[%Y-%m-%d %H:%M:%S.%e] %v");
  spdlog::default_logger()->sinks().push_back(sink);
  // Every line reaches the file as it is logged, so a run killed with SIGKILL keeps its record.
  spdlog::default_logger()->flush_on(spdlog::level::info);
  // A killed run's half-written outputs cannot be finished; they only fill the disk.
  for (const fs::path& file : exporters::remove_abandoned_partial_files(folder)) {
    spdlog::info("run: removed {}, left half-written by an interrupted run", file.string());
  }
}

/// Times one stage and appends its record.
template <class Body>
void timed_stage(RunRecord& record, const std::string& name, Body&& body) {
  const auto start = std::chrono::steady_clock::now();
  StageRecord stage;
  stage.stage = name;
  body(stage);
  stage.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stage.peak_memory_mib = peak_memory_mib();
  record.stages.push_back(std::move(stage));
}

/// The pack stage with Ctrl-C turned into a checkpoint and a clear way to continue.
PackStageOutcome pack_with_checkpoints(const Scene& scene, const fs::path& folder, const RunArguments& arguments,
                                       bool resume) {
  install_signal_handlers();
  const auto progress = console_progress(arguments.quiet);
  PackStageArguments pack_arguments{.resume = resume, .force = arguments.force};
  try {
    return run_pack_stage(scene, folder, pack_arguments, *progress);
  } catch (const Cancelled&) {
    throw Cancelled(fmt::format("interrupted; the checkpoint {} keeps the work done: continue with "
                                "`packforge run {}` or `packforge pack --resume {}`",
                                checkpoint_file_in(folder).string(), arguments.scene_file.string(),
                                arguments.scene_file.string()));
  }
}

}  // namespace

int command_run(const RunArguments& arguments) {
  const Scene scene = load_scene(arguments.scene_file);
  require_available(requested_stages(scene));
  const fs::path out = arguments.output_folder.value_or(scene.output_folder);
  log_to_folder(out);
  spdlog::info("run: scene '{}' ({}), outputs in {}", scene.name, scene.file.string(), out.string());

  RunRecord record{scene.file, utc_now(), resolved_scene_json(scene), {}};
  Pack pack;
  timed_stage(record, "pack", [&](StageRecord& stage) {
    // A checkpoint of this very scene is continued automatically: a killed run loses nothing.
    const bool resume = !arguments.force && fs::exists(checkpoint_file_in(out)) && !fs::exists(pack_file_in(out));
    PackStageOutcome outcome = pack_with_checkpoints(scene, out, arguments, resume);
    pack = std::move(outcome.pack);
    stage.outcome = outcome.outcome;
    stage.files = outcome.files;
  });
  if (scene.stats) {
    timed_stage(record, "stats", [&](StageRecord& stage) {
      stage.files = run_stats_stage(pack, *scene.stats, out / "stats", scene.population.diameters);
      stage.outcome = "ran";
    });
  }
  if (scene.voxels) {
    timed_stage(record, "voxels", [&](StageRecord& stage) {
      const auto progress = console_progress(arguments.quiet);
      stage.files = run_voxel_stage(pack, *scene.voxels, out / "voxels", *progress);
      stage.outcome = "ran";
    });
  }
  if (scene.mesh) {
    timed_stage(record, "mesh", [&](StageRecord& stage) {
      const auto progress = console_progress(arguments.quiet);
      stage.files = run_mesh_stage(pack, *scene.mesh, out / "mesh", *progress);
      stage.outcome = "ran";
    });
  }
  if (scene.agglomeration) {
    timed_stage(record, "agglomeration", [&](StageRecord& stage) {
      stage.files = run_agglomeration_stage(pack, *scene.agglomeration, out / "agglomeration");
      stage.outcome = "ran";
    });
  }
  write_run_record(out / "run.json", record);
  // The report is drawn from the finished record, and then recorded in it as one more step.
  timed_stage(record, "report", [&](StageRecord& stage) {
    const ReportOutcome report = write_report(out);
    log_report_outcome(report, out);
    stage.outcome = report.written ? "written" : "not written: " + report.problem;
    if (report.written) stage.files = {report_file_in(out)};
  });
  write_run_record(out / "run.json", record);
  if (stop_requested()) {
    // Ctrl-C reaches the report script too; the stages' outputs are complete, only the page is not.
    throw Cancelled(fmt::format("interrupted while drawing the report; every other output in {} is complete: "
                                "`packforge report {}` draws the page", out.string(), out.string()));
  }
  spdlog::info("run: done; run record {}", (out / "run.json").string());
  fmt::print("outputs in {}\n", out.string());
  return 0;
}

int command_pack(const RunArguments& arguments) {
  const Scene scene = load_scene(arguments.scene_file);
  const fs::path out = arguments.output_folder.value_or(scene.output_folder);
  log_to_folder(out);
  const PackStageOutcome outcome = pack_with_checkpoints(scene, out, arguments, arguments.resume);
  fmt::print("pack written to {}\n", pack_file_in(out).string());
  return 0;
}

}  // namespace packforge::app
