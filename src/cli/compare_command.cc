#include "compare_command.h"

#include <filesystem>
#include <iostream>
#include <map>
#include <regex>

#include "config_error.h"
#include "csv_trace.h"
#include "progress_bar.h"
#include "run_outputs.h"
#include "run_table.h"
#include "trace_plot.h"

namespace ppcbed {
namespace fs = std::filesystem;

std::vector<std::string> VideoOverrides(const VideoFlags& flags) {
  std::vector<std::string> sets;
  if (!flags.size.empty()) {
    static const std::regex pattern(R"((\d{1,5})x(\d{1,5}))");
    std::smatch match;
    if (!std::regex_match(flags.size, match, pattern)) {
      throw ConfigError("--video-size " + flags.size + ": expected WIDTHxHEIGHT, e.g. --video-size 1280x720");
    }
    sets.push_back("video.width=" + match[1].str());
    sets.push_back("video.height=" + match[2].str());
  }
  if (flags.fps != 0) sets.push_back("video.fps=" + FormatDouble(flags.fps));
  return sets;
}

std::function<void(long, long)> RenderProgress() {
  auto bar = std::make_shared<ProgressBar>("frames");
  return [bar](long done, long total) { bar->Update(done, total); };
}

int RunCompare(const CompareOptions& options) {
  if (options.scenarios.size() < 2 || options.scenarios.size() > 3) {
    throw ConfigError("compare: give two or three scenario files (got " + std::to_string(options.scenarios.size()) + ")");
  }
  std::vector<std::string> sets = options.sets;
  if (options.video.video) {
    for (auto& s : VideoOverrides(options.video)) sets.push_back(s);
  }
  // Each run's folder is named after its scenario file; repeated names get a number.
  std::vector<std::string> labels;
  std::map<std::string, int> seen;
  for (const auto& scenario : options.scenarios) {
    const std::string stem = fs::path(scenario).stem().string();
    const int repeat = ++seen[stem];
    labels.push_back(repeat == 1 ? stem : stem + '-' + std::to_string(repeat));
  }
  std::vector<PreparedRun> runs;
  for (const auto& scenario : options.scenarios) runs.push_back(PrepareRun(scenario, sets));
  const fs::path out(options.out_dir);
  std::vector<std::string> dirs;
  for (const auto& label : labels) {
    dirs.push_back((out / label).string());
    PrepareOutputFolder(dirs.back(), options.force);
  }
  for (const char* name : {"compare.md", "video.mp4", "video.partial.mp4"}) {
    if (!fs::exists(out / name)) continue;
    if (!options.force) {
      throw std::runtime_error("output folder '" + options.out_dir + "' already holds a comparison (" + name +
                               "); choose another --out or pass --force to replace it");
    }
    fs::remove(out / name);
  }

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
  std::cout << "  " << (out / "compare.md").string() << "\n";
  if (video) {
    std::cout << "  " << video->path << " (" << video->frames << " frames, " << video->seconds << " s to render"
              << (video->complete ? "" : ", stopped early") << ")\n";
  }
  return code;
}

}  // namespace ppcbed
