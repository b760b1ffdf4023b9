#include "trace/trace_writer.h"

#include <charconv>
#include <cmath>
#include <cstring>

#include "base/csv.h"

namespace ppcbed {

CsvTraceWriter::CsvTraceWriter(std::string path) : file_(std::move(path), OutputFile::Mode::kAtomic) {
  line_.resize(64);
}

void CsvTraceWriter::Begin(const OutputLayout& columns) {
  file_.Write(CsvLine(columns.names()) + "\n");
  line_.resize(static_cast<size_t>(columns.size()) * 32 + 2);
}

void CsvTraceWriter::Row(const std::vector<double>& values) {
  char* p = line_.data();
  char* const end = p + line_.size();
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) *p++ = ',';
    const double x = values[i];
    if (std::isfinite(x)) {
      p = std::to_chars(p, end, x).ptr;
    } else {
      const char* text = std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf");
      const size_t len = std::strlen(text);
      std::memcpy(p, text, len);
      p += len;
    }
  }
  *p++ = '\n';
  // A failed write stops the run now rather than simulate on into a full disk.
  file_.Write(std::string_view(line_.data(), static_cast<size_t>(p - line_.data())));
}

void CsvTraceWriter::Close() { file_.Commit(); }

}  // namespace ppcbed
