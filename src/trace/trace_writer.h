// trace.csv: one row per control update, numbers in shortest round-trip form. Rows go to
// "<path>.partial" and the file takes its final name only in Close(), so a crash never
// leaves a trace that looks finished. Read back with trace_reader.h.
#pragma once

#include <string>
#include <vector>

#include "base/output_file.h"
#include "trace/trace_sink.h"

namespace ppcbed {

class CsvTraceWriter final : public TraceSink {
 public:
  // Throws IoError naming the path when it cannot be opened.
  explicit CsvTraceWriter(std::string path);

  void Begin(const OutputLayout& columns) override;
  // Throws IoError as soon as a write fails (disk full), ending the run.
  void Row(const std::vector<double>& values) override;
  // Flushes, closes and renames into place. Throws IoError on a write error (disk full): the
  // partial file is kept under its .partial name.
  void Close();

 private:
  OutputFile file_;
  std::vector<char> line_;
};

}  // namespace ppcbed
