#include "reader_input.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "base/csv.h"
#include "base/input_error.h"
#include "run/summary_json.h"
#include "trace/trace_reader.h"

namespace ppcbed {
namespace {

// A scratch file per process, rewritten for each input and removed when the process exits.
struct Scratch {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("ppcbed_reader_fuzz_" + std::to_string(::getpid()))).string();
  ~Scratch() {
    std::error_code ignored;
    std::filesystem::remove(path, ignored);
  }
};

std::string ScratchFile(const std::string& contents) {
  static const Scratch scratch;
  std::ofstream(scratch.path, std::ios::binary | std::ios::trunc) << contents;
  return scratch.path;
}

void ReadTrace(const std::string& path) {
  const TraceTable trace(path);
  for (OutputRole role : {OutputRole::kTime, OutputRole::kError, OutputRole::kFunnel, OutputRole::kApplied}) {
    if (trace.Has(role) && trace.Column(role).size() != trace.rows()) throw std::logic_error("column length");
  }
}

void ReadSweep(const std::string& path) {
  const CsvTable csv = ReadCsv(path);
  for (const auto& row : csv.rows) {
    if (row.size() != csv.header.size()) throw std::logic_error("ReadCsv let a short row through");
  }
}

void ReadSummary(const std::string& path) {
  const Json summary = ReadJsonFile(path);
  (void)summary.is_object();
}

}  // namespace

void ReadFileInput(const std::string& input) {
  const size_t newline = input.find('\n');
  const std::string kind = input.substr(0, newline);
  const std::string path = ScratchFile(newline == std::string::npos ? "" : input.substr(newline + 1));
  if (kind == "trace") {
    ReadTrace(path);
  } else if (kind == "sweep") {
    ReadSweep(path);
  } else if (kind == "json") {
    ReadSummary(path);
  }
}

}  // namespace ppcbed
