// trace.csv: one row per control update, numbers in shortest round-trip form. Rows go to
// "<path>.partial" and the file takes its final name only in Close(), so a crash never
// leaves a trace that looks finished.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "simulation.h"

namespace ppcbed {

class CsvTraceWriter final : public TraceSink {
 public:
  // Throws std::runtime_error naming the path when it cannot be opened.
  explicit CsvTraceWriter(std::string path);
  ~CsvTraceWriter() override;
  CsvTraceWriter(const CsvTraceWriter&) = delete;
  CsvTraceWriter& operator=(const CsvTraceWriter&) = delete;

  void Begin(const std::vector<std::string>& columns) override;
  // Throws std::runtime_error as soon as a write fails (disk full), ending the run.
  void Row(const std::vector<double>& values) override;
  // Flushes, closes and renames into place. Throws std::runtime_error on a write error
  // (disk full): the partial file is kept under its .partial name.
  void Close();

 private:
  std::string path_;
  std::string partial_;
  std::FILE* file_ = nullptr;
  std::vector<char> line_;
};

// Writes `text` to `path` atomically (temporary file, then rename). Throws on failure.
void WriteFileAtomically(const std::string& path, const std::string& text);

}  // namespace ppcbed
