#include "cli/compare_command.h"

#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include <CLI/CLI.hpp>

#include "base/config_error.h"
#include "base/output_file.h"
#include "cli/exit_codes.h"
#include "cli/stop_signal.h"
#include "cli/subcommands.h"
#include "render/side_by_side.h"
#include "render/trace_plot.h"
#include "report/reports.h"
#include "report/run_table.h"
#include "run/summary_json.h"
#include "study/run_execution.h"
#include "trace/trace_reader.h"

namespace ppcbed {
namespace fs = std::filesystem;

namespace {

// Each run's folder is named after its scenario file; repeated names get a number.
std::vector<std::string> RunLabels(const std::vector<std::string>& scenarios) {
  std::vector<std::string> labels;
  std::map<std::string, int> seen;
  for (const auto& scenario : scenarios) {
    const std::string stem = fs::path(scenario).stem().string();
    const int repeat = ++seen[stem];
    labels.push_back(repeat == 1 ? stem : stem + '-' + std::to_string(repeat));
  }
  return labels;
}

// compare.{png,pdf,svg}: the runs side by side on shared axes (render/side_by_side.h).
std::vector<std::string> WriteComparisonFigure(const fs::path& out, const std::vector<std::string>& dirs,
                                               const std::vector<std::string>& labels) {
  std::vector<TraceTable> traces;
  for (const auto& dir : dirs) traces.emplace_back((fs::path(dir) / "trace.csv").string());
  std::vector<SideBySideRun> columns;
  double input_limit = 0;
  for (size_t i = 0; i < dirs.size(); ++i) {
    if (traces[i].rows() == 0) continue;  // a run that failed at once has nothing to draw
    columns.push_back({EscapeMarkup(labels[i]), &traces[i]});
    const Json summary = ReadJsonFile((fs::path(dirs[i]) / "summary.json").string());
    input_limit = std::max(input_limit, summary["input_limit"].is_number() ? summary["input_limit"].get<double>() : INFINITY);
  }
  if (columns.empty()) return {};
  return WriteGridFigure(SideBySideFigure(columns, input_limit), (out / "compare").string());
}

}  // namespace

int RunCompare(const CompareOptions& options) {
  if (options.scenarios.size() < 2 || options.scenarios.size() > 3) {
    throw ConfigError("compare: give two or three scenario files (got " + std::to_string(options.scenarios.size()) + ")");
  }
  std::vector<std::string> sets = options.sets;
  if (options.video.video) {
    for (auto& s : VideoOverrides(options.video)) sets.push_back(s);
  }
  const std::vector<std::string> labels = RunLabels(options.scenarios);
  std::vector<PreparedRun> runs;
  for (const auto& scenario : options.scenarios) runs.push_back(PrepareRun(scenario, sets));
  const fs::path out(options.out_dir);
  std::vector<std::string> dirs;
  for (const auto& label : labels) {
    dirs.push_back((out / label).string());
    PrepareOutputFolder(dirs.back(), options.force);
  }
  ClaimOutputFolder(options.out_dir,
                    {"compare.md", "compare.png", "compare.pdf", "compare.svg", "report.html", "video.mp4",
                     "video.partial.mp4"},
                    options.force, "a comparison");

  VideoRequest request;
  request.path = (out / "video.mp4").string();
  if (options.video.video) request.progress = RenderProgress();
  std::optional<VideoResult> video;
  const std::vector<RunReport> reports =
      ExecuteRuns(runs, dirs, options.stop, options.video.video ? &request : nullptr, &video);
  request.progress = nullptr;  // ends the progress bar's line before the report

  const std::string table = RunTable(dirs);
  WriteFileAtomically((out / "compare.md").string(), table);
  std::cout << table;
  int code = 0;
  for (size_t i = 0; i < runs.size(); ++i) {
    const RunMetrics& m = reports[i].metrics;
    std::cout << labels[i] << ": " << ToString(m.status) << (m.reason.empty() ? "" : " — " + m.reason) << "\n";
    const std::string png = (fs::path(dirs[i]) / "plot.png").string();
    PlotRun(dirs[i], png);
    std::cout << "  " << png << "\n";
    if (code == 0) code = ExitCodeFor(m.status);
  }
  for (const auto& file : WriteComparisonFigure(out, dirs, labels)) std::cout << "  " << file << "\n";
  std::cout << "  " << (out / "compare.md").string() << "\n";
  if (video) {
    std::cout << "  " << video->path << " (" << video->frames << " frames, " << video->seconds << " s to render"
              << (video->complete ? "" : ", stopped early") << ")\n";
  }
  std::cout << "  " << WriteCompareReport(options.out_dir, dirs, labels) << "\n";
  return code;
}

Subcommand AddCompareCommand(CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* compare = app.add_subcommand("compare", "run 2-3 scenarios side by side: compare.md, plots, and with --video one video");
  compare->add_option("scenarios", o->scenarios, "scenario YAML files")->required()->expected(2, 3);
  compare->add_option("--out", o->out_dir, "output folder (one subfolder per run)")->required();
  compare->add_option("--set", o->sets, "override a key in every scenario (repeatable)");
  compare->add_flag("--force", o->force, "replace a comparison already in the output folder");
  AddVideoFlags(compare, &o->video, "also render video.mp4: the runs side by side on one time axis");
  return {compare, [o] {
            o->stop = CatchStopSignals();
            return RunCompare(*o);
          }};
}

}  // namespace ppcbed
