#include "run/run_folder.h"

#include "trace/array_trace_sink.h"

#include <chrono>
#include <filesystem>

#include "base/input_error.h"
#include "base/io_error.h"
#include "base/output_file.h"
#include "run/folder_lock.h"

namespace ppcbed {
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kRunFiles = {"trace.csv",         "summary.json",         "scenario.resolved.yaml",
                                            "trace.csv.partial", "summary.json.partial", "scenario.resolved.yaml.partial",
                                            "video.mp4",         "video.partial.mp4",    "plot.png",
                                            "plot.svg",          "report.html"};

}  // namespace

void ClaimOutputFolder(const std::string& dir, const std::vector<std::string>& marks, bool force,
                       const std::string& what, const std::string& hint) {
  if (dir.empty()) throw InputError("--out: the output folder's name is empty");
  std::error_code error;
  const fs::file_status status = fs::status(dir, error);
  if (fs::exists(status) && !fs::is_directory(status)) {
    throw InputError("output folder '" + dir + "' is not a folder; choose another --out");
  }
  fs::create_directories(dir, error);
  if (error) throw IoError("cannot create output folder '" + dir + "': " + error.message());
  HoldFolderLock(dir);  // before looking at its files: no other process may be writing them
  for (const auto& name : marks) {
    const fs::path file = fs::path(dir) / name;
    std::error_code missing;
    if (!fs::exists(fs::symlink_status(file, missing))) continue;
    if (!force) throw InputError("output folder '" + dir + "' already holds " + what + " (" + name + "); " + hint);
    RemoveOwnFile(file);
  }
}

bool RemoveOwnFile(const fs::path& file) {
  std::error_code error;
  const fs::file_status status = fs::symlink_status(file, error);
  if (!fs::exists(status)) return false;
  if (fs::is_directory(status)) {
    throw InputError("'" + file.string() + "' is a folder where ppcbed writes a file; remove or rename it yourself");
  }
  fs::remove(file, error);
  if (error) throw IoError("cannot remove '" + file.string() + "': " + error.message());
  return true;
}

void PrepareOutputFolder(const std::string& out_dir, bool force) { ClaimOutputFolder(out_dir, kRunFiles, force, "a run"); }

RunFolder::RunFolder(const PreparedRun& run, std::string dir)
    : dir_(std::move(dir)), csv_((fs::path(dir_) / "trace.csv").string()) {
  WriteFileAtomically((fs::path(dir_) / "scenario.resolved.yaml").string(), run.resolved_yaml);
}

void RunFolder::WriteSummary(const PreparedRun& run, const RunMetrics& metrics, double wall_time_s,
                             const VideoSummary* video) const {
  WriteFileAtomically((fs::path(dir_) / "summary.json").string(), SummaryJson(run, metrics, wall_time_s, video));
}

RunReport ExecuteRun(PreparedRun& run, const std::string& out_dir, const std::atomic<bool>* stop, TraceSink* copy) {
  RunFolder folder(run, out_dir);
  RunReport report;
  report.out_dir = out_dir;
  TeeTraceSink both(folder.trace(), copy);
  const auto start = std::chrono::steady_clock::now();
  report.metrics = SimulatePrepared(run, copy != nullptr ? &both : folder.trace(), stop);
  folder.CloseTrace();
  report.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  folder.WriteSummary(run, report.metrics, report.wall_time_s);
  return report;
}

}  // namespace ppcbed
