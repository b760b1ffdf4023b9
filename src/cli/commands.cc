#include "commands.h"

#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <set>

#include "compare_command.h"
#include "config_error.h"
#include "mujoco_error.h"
#include "paper_command.h"
#include "registry.h"
#include "render_error.h"
#include "sweep_command.h"
#include "trace_plot.h"
#include "run_outputs.h"
#include "run_table.h"

#ifndef PPCBED_SOURCE_DIR
#define PPCBED_SOURCE_DIR "."
#endif

namespace ppcbed {
namespace fs = std::filesystem;

namespace {

std::atomic<bool> stop_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "signal handler needs a lock-free flag");

extern "C" void OnStopSignal(int) { stop_requested.store(true); }

void CatchStopSignals() {
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
}

int CommandRun(const std::string& scenario, std::vector<std::string> sets, const std::string& out, bool force,
               const VideoFlags& video) {
  if (video.video) {
    for (auto& s : VideoOverrides(video)) sets.push_back(s);
  }
  std::vector<PreparedRun> runs;
  runs.push_back(PrepareRun(scenario, sets));
  PreparedRun& run = runs.front();
  PrepareOutputFolder(out, force);
  CatchStopSignals();
  const fs::path dir(out);
  VideoRequest request;
  request.path = (dir / "video.mp4").string();
  if (video.video) request.progress = RenderProgress();
  std::optional<VideoResult> video_result;
  const RunReport report = ExecuteRuns(runs, {out}, &stop_requested, video.video ? &request : nullptr, &video_result).front();
  request.progress = nullptr;  // ends the progress bar's line before the report
  const RunMetrics& m = report.metrics;
  std::cout << "ppcbed run: " << ToString(m.status) << " (" << run.controller_name << ", t = " << m.end_time << " s of "
            << run.options.duration << " s, " << m.control_updates << " control updates, " << report.wall_time_s
            << " s wall)\n";
  if (!m.reason.empty()) std::cout << "  " << m.reason << "\n";
  std::cout << "  " << (dir / "trace.csv").string() << "\n  " << (dir / "summary.json").string() << "\n  "
            << (dir / "scenario.resolved.yaml").string() << "\n";
  if (video_result) {
    const std::string png = (dir / "plot.png").string();
    PlotRun(out, png);
    std::cout << "  " << video_result->path << " (" << video_result->frames << " frames, " << video_result->seconds
              << " s to render" << (video_result->complete ? "" : ", stopped early") << ")\n  " << png << "\n";
  }
  for (const auto& w : m.warnings) std::cout << "  MuJoCo warning: " << w << "\n";
  return ExitCodeFor(m.status);
}

void ListFiles(const fs::path& root, const std::string& extension, const std::string& title) {
  std::cout << title << " (" << root.string() << "):\n";
  std::set<std::string> files;
  std::error_code error;
  if (fs::is_directory(root)) {
    for (const auto& entry : fs::recursive_directory_iterator(root, error)) {
      if (entry.is_regular_file() && entry.path().extension() == extension) {
        files.insert(fs::relative(entry.path(), root).string());
      }
    }
  }
  for (const auto& f : files) std::cout << "  " << f << "\n";
  if (files.empty()) std::cout << "  (none)\n";
}

int CommandList() {
  std::cout << "controllers:\n";
  for (const auto& entry : ControllerRegistry()) std::cout << "  " << entry.name << " — " << entry.summary << "\n";
  ListFiles(fs::path(PPCBED_SOURCE_DIR) / "models", ".xml", "models");
  ListFiles(fs::path(PPCBED_SOURCE_DIR) / "scenarios", ".yaml", "scenarios");
  return 0;
}

}  // namespace

int RunCli(int argc, char** argv) {
  InstallMujocoHandlers();
  CLI::App app{"ppcbed: a MuJoCo testbed for prescribed performance control under input saturation"};
  app.require_subcommand(1);

  std::string scenario, out;
  std::vector<std::string> sets;
  bool force = false;
  VideoFlags video;
  auto add_video_flags = [](CLI::App* command, VideoFlags* flags, const char* help) {
    CLI::Option* on = command->add_flag("--video", flags->video, help);
    command->add_option("--video-size", flags->size, "video frame WIDTHxHEIGHT, even (default: video.width/height, 1280x720)")
        ->needs(on);
    command->add_option("--fps", flags->fps, "video frames per simulated second (default: video.fps, 30)")->needs(on);
  };
  CLI::App* run = app.add_subcommand("run", "run one scenario and write trace.csv, summary.json, scenario.resolved.yaml");
  run->add_option("scenario", scenario, "scenario YAML file")->required();
  run->add_option("--out", out, "output folder")->required();
  run->add_option("--set", sets, "override a scenario key: --set initial.x1=0.3 (repeatable)");
  run->add_flag("--force", force, "replace a run already in the output folder");
  add_video_flags(run, &video, "also render video.mp4 (H.264) and plot.png");
  CompareOptions compare_options;
  CLI::App* compare = app.add_subcommand("compare", "run 2-3 scenarios side by side: compare.md, plots, and with --video one video");
  compare->add_option("scenarios", compare_options.scenarios, "scenario YAML files")->required()->expected(2, 3);
  compare->add_option("--out", compare_options.out_dir, "output folder (one subfolder per run)")->required();
  compare->add_option("--set", compare_options.sets, "override a key in every scenario (repeatable)");
  compare->add_flag("--force", compare_options.force, "replace a comparison already in the output folder");
  add_video_flags(compare, &compare_options.video, "also render video.mp4: the runs side by side on one time axis");
  app.add_subcommand("list", "list the controllers, models and scenarios ppcbed knows");
  PaperOptions paper_options;
  paper_options.scenario_dir = (fs::path(PPCBED_SOURCE_DIR) / "scenarios" / "paper").string();
  CLI::App* paper = app.add_subcommand("paper", "run the paper's experiments E1-E4 on both engines and compare");
  paper->add_option("--out", paper_options.out_dir, "output folder (default runs/paper)");
  paper->add_option("--scenarios", paper_options.scenario_dir, "folder with e1_sappc.yaml … e4_gppc.yaml");
  paper->add_flag("--force", paper_options.force, "replace a paper run already in the output folder");
  SweepOptions sweep_options;
  CLI::App* sweep = app.add_subcommand("sweep", "run a scenario over a grid of keys in parallel: sweep.csv and heat maps");
  sweep->add_option("scenario", sweep_options.scenario, "base scenario YAML file")->required();
  sweep->add_option("--grid", sweep_options.grids, "axis: key=a:b:n (n values from a to b) or key=v1,v2,... (repeatable)")
      ->required();
  sweep->add_option("--set", sweep_options.sets, "override a key in every run (repeatable)");
  sweep->add_option("--controllers", sweep_options.controllers,
                    "controllers to compare, names or scenario files (comma-separated)")
      ->delimiter(',');
  sweep->add_option("--threads", sweep_options.threads, "worker threads (default: the core count)");
  sweep->add_option("--shard", sweep_options.shard, "run slice i/N of the grid (for Slurm arrays, GNU parallel)");
  sweep->add_flag("--resume", sweep_options.resume, "skip the grid points already in <out>/sweep.csv");
  sweep->add_flag("--force", sweep_options.force, "replace a sweep already in the output folder");
  sweep->add_option("--out", sweep_options.out_dir, "output folder")->required();
  std::vector<std::string> merge_dirs;
  std::string merge_out;
  bool merge_force = false;
  CLI::App* merge = app.add_subcommand("sweep-merge", "join the shards of a sweep, checking none is missing or duplicated");
  merge->add_option("shards", merge_dirs, "shard output folders")->required();
  merge->add_option("--out", merge_out, "output folder")->required();
  merge->add_flag("--force", merge_force, "replace a sweep already in the output folder");
  std::string plot_dir, plot_out;
  CLI::App* plot = app.add_subcommand("plot", "plot a finished run: e(t) in its funnel, delta(t), v and u (PNG)");
  plot->add_option("run", plot_dir, "run folder (with trace.csv and summary.json)")->required();
  plot->add_option("--out", plot_out, "PNG file (default <run>/plot.png)");
  std::vector<std::string> table_dirs;
  CLI::App* table = app.add_subcommand("table", "print a markdown table comparing finished runs");
  table->add_option("runs", table_dirs, "run folders (each with a summary.json)")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? 0 : 2;
  }
  try {
    if (run->parsed()) return CommandRun(scenario, sets, out, force, video);
    if (compare->parsed()) {
      CatchStopSignals();
      compare_options.stop = &stop_requested;
      return RunCompare(compare_options);
    }
    if (paper->parsed()) {
      CatchStopSignals();
      paper_options.stop = &stop_requested;
      return RunPaper(paper_options);
    }
    if (sweep->parsed()) {
      CatchStopSignals();
      sweep_options.stop = &stop_requested;
      return RunSweep(sweep_options);
    }
    if (merge->parsed()) return MergeSweeps(merge_dirs, merge_out, merge_force);
    if (plot->parsed()) {
      const std::string png = plot_out.empty() ? (fs::path(plot_dir) / "plot.png").string() : plot_out;
      PlotRun(plot_dir, png);
      std::cout << png << "\n";
      return 0;
    }
    if (table->parsed()) {
      std::cout << RunTable(table_dirs);
      return 0;
    }
    return CommandList();
  } catch (const ConfigError& error) {
    std::cerr << "ppcbed: " << error.what() << "\n";
    return 2;
  } catch (const MujocoError& error) {
    std::cerr << "ppcbed: " << error.what() << "\n";
    return 2;
  } catch (const RenderError& error) {
    std::cerr << "ppcbed: video: " << error.what() << "\n";
    return 2;
  } catch (const std::runtime_error& error) {
    std::cerr << "ppcbed: " << error.what() << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "ppcbed: internal error: " << error.what() << "\n";
    return 1;
  }
}

}  // namespace ppcbed
