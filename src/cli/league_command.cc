#include "cli/league_command.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>

#include "base/config_error.h"
#include "base/csv.h"
#include "base/input_error.h"
#include "base/output_file.h"
#include "cli/stop_signal.h"
#include "cli/subcommands.h"
#include "cli/sweep_command.h"
#include "cli/sweep_merge_command.h"
#include "plant/mujoco_error.h"
#include "report/reports.h"
#include "run/run_folder.h"
#include "run/summary_json.h"
#include "study/league/league_suite.h"
#include "study/league/league_table.h"
#include "study/sweep/sweep_grid.h"

namespace ppcbed {
namespace fs = std::filesystem;

namespace {

SweepOptions TaskSweep(const LeagueOptions& o, const LeagueTask& task) {
  SweepOptions s;
  s.scenario = task.scenario;
  s.grids = task.grid;
  s.sets = task.sets;
  s.controllers = task.controllers;
  s.threads = o.threads;
  s.shard = o.shard;
  s.resume = o.resume;
  s.force = o.force;
  s.progress = o.progress;
  s.out_dir = (fs::path(o.out_dir) / task.name).string();
  s.stop = o.stop;
  return s;
}

// Every shard of every task was made by this suite: the same scenario, sets and grid (the
// quick grid under --quick). Checked for all before anything is merged.
void CheckShardsAgainstSuite(const LeagueOptions& o, const LeagueSuite& suite) {
  for (const auto& dir : o.merge) {
    if (dir.empty()) throw ConfigError("--merge: an empty folder name in the list; give the shard folders, comma-separated");
  }
  for (const auto& task : suite.tasks) {
    SweepOptions expected = TaskSweep(o, task);
    const SweepIdentity identity = IdentityOf(expected);
    for (const auto& dir : o.merge) {
      const fs::path manifest_path = fs::path(dir) / task.name / "sweep.json";
      if (!fs::exists(manifest_path)) {
        throw InputError("--merge: shard '" + dir + "' has no task '" + task.name + "' (" + manifest_path.string() +
                         " is missing)");
      }
      const Json manifest = ReadJsonFile(manifest_path.string());
      std::string differs;
      if (manifest.value("scenario", "") != identity.scenario) differs = "scenario";
      else if (manifest.value("sets", std::vector<std::string>{}) != identity.sets) differs = "sets";
      else if (!manifest.contains("grid") || manifest["grid"].dump() != identity.grid_json) differs = "grid or controllers";
      if (!differs.empty()) {
        throw InputError("--merge: shard '" + dir + "', task '" + task.name + "' was run with another " + differs +
                         " than " + o.suite + (o.quick ? " --quick" : "") + " states; merge shards of this suite only");
      }
    }
  }
}

// Every task's sweep checked before the first run (the grids, the quick grid too, and each
// controller's first point): a mistake in the last task is found before the first one runs,
// and named with the suite's file, line and task.
void CheckTasks(const LeagueOptions& o, const LeagueSuite& suite) {
  for (const auto& task : suite.tasks) {
    try {
      SweepOptions sweep = TaskSweep(o, task);
      CheckSweep(sweep);
      if (task.quick_grid != task.grid) {
        sweep.grids = task.quick_grid;
        CheckSweep(sweep);
      }
    } catch (const InputError& error) {  // ConfigError too
      throw ConfigError(task.where + ": task '" + task.name + "': " + error.what());
    } catch (const MujocoError& error) {
      throw ConfigError(task.where + ": task '" + task.name + "': " + error.what());
    }
  }
}

// The tables from the tasks' sweep.csv files, written beside them.
void WriteTables(const LeagueSuite& suite, const std::string& out_dir) {
  std::vector<TaskResult> results;
  for (const auto& task : suite.tasks) {
    const CsvTable sweep = ReadCsv((fs::path(out_dir) / task.name / "sweep.csv").string());
    results.push_back({task, TaskStandings(sweep)});
  }
  const std::string md = LeagueMarkdown(suite, results);
  WriteFileAtomically((fs::path(out_dir) / "league.json").string(), LeagueJson(suite, results).dump(2) + "\n");
  WriteFileAtomically((fs::path(out_dir) / "league.md").string(), md);
  std::vector<std::string> names;
  for (const auto& task : suite.tasks) names.push_back(task.name);
  std::cout << md << "\n  " << (fs::path(out_dir) / "league.md").string() << "\n  "
            << (fs::path(out_dir) / "league.json").string() << "\n  " << WriteLeagueReport(out_dir, md, names) << "\n";
}

}  // namespace

int RunLeague(const LeagueOptions& o) {
  LeagueSuite suite = ReadLeagueSuite(o.suite);
  if (o.quick) {
    for (auto& task : suite.tasks) task.grid = task.quick_grid;
  }
  const bool one_shard = ParseShard(o.shard).count == 1;
  if (!o.merge.empty() && !one_shard) throw ConfigError("--merge joins shards: give it without --shard");
  if (!o.merge.empty()) CheckShardsAgainstSuite(o, suite);
  if (o.merge.empty()) CheckTasks(o, suite);
  ClaimOutputFolder(o.out_dir, {"league.md", "league.json", "report.html"}, o.force || o.resume, "a league",
                    "pass --resume to continue it or --force to replace it");
  for (const auto& task : suite.tasks) {
    if (!o.merge.empty()) {
      std::vector<std::string> shards;
      for (const auto& dir : o.merge) shards.push_back((fs::path(dir) / task.name).string());
      try {
        MergeSweeps(shards, (fs::path(o.out_dir) / task.name).string(), o.force);
      } catch (const InputError& error) {
        throw InputError("--merge, task '" + task.name + "': " + error.what());
      }
      continue;
    }
    const int code = RunSweep(TaskSweep(o, task));
    if (code != 0) {
      std::cerr << "ppcbed league: interrupted in task '" << task.name << "'; the same command with --resume continues\n";
      return code;
    }
  }
  if (!one_shard) {
    std::cout << "ppcbed league: shard " << o.shard << " of every task done in " << o.out_dir
              << "; join the shards with: ppcbed league " << o.suite << " --merge SHARD_DIR… --out DIR\n";
    return 0;
  }
  WriteTables(suite, o.out_dir);
  return 0;
}

Subcommand AddLeagueCommand(CLI::App& app) {
  auto o = std::make_shared<LeagueOptions>();
  CLI::App* league = app.add_subcommand("league", "rank every controller of a suite on every task by the task's spec");
  league->add_option("suite", o->suite, "suite YAML file (benchmarks/…)")->required();
  league->add_option("--threads", o->threads, "worker threads (default: the core count)")->check(CLI::Range(0, 1 << 20));
  league->add_option("--shard", o->shard, "run slice i/N of every task's grid");
  league->add_option("--merge", o->merge, "join the shard folders of earlier --shard calls (comma-separated)")
      ->delimiter(',');
  league->add_flag("--resume", o->resume, "skip the runs already in <out>/<task>/sweep.csv");
  league->add_flag("--force", o->force, "replace a league already in the output folder");
  league->add_flag("--quick", o->quick, "each task's quick_grid: a smoke test of the suite");
  league->add_option("--out", o->out_dir, "output folder")->required();
  return {league, [o] {
            o->stop = CatchStopSignals();
            return RunLeague(*o);
          }};
}

}  // namespace ppcbed
