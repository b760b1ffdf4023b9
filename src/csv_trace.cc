#include "csv_trace.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace ppcbed {

CsvTraceWriter::CsvTraceWriter(std::string path) : path_(std::move(path)), partial_(path_ + ".partial") {
  file_ = std::fopen(partial_.c_str(), "wb");
  if (file_ == nullptr) {
    throw std::runtime_error("cannot write '" + partial_ + "': " + std::strerror(errno));
  }
  std::setvbuf(file_, nullptr, _IOFBF, 1 << 20);
  line_.resize(64);
}

CsvTraceWriter::~CsvTraceWriter() {
  if (file_ != nullptr) std::fclose(file_);  // left as .partial: Close() was not reached
}

void CsvTraceWriter::Begin(const std::vector<std::string>& columns) {
  std::string header;
  for (size_t i = 0; i < columns.size(); ++i) header += (i ? "," : "") + columns[i];
  header += '\n';
  std::fputs(header.c_str(), file_);
  line_.resize(columns.size() * 32 + 2);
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
  const size_t size = static_cast<size_t>(p - line_.data());
  if (std::fwrite(line_.data(), 1, size, file_) != size) {
    // Stop the run now rather than simulate on into a full disk; the rows so far stay in .partial.
    throw std::runtime_error("writing '" + partial_ + "' failed (disk full?): rows so far kept under that name");
  }
}

void CsvTraceWriter::Close() {
  if (file_ == nullptr) return;
  const bool failed = std::ferror(file_) != 0;
  const bool close_failed = std::fclose(file_) != 0;
  file_ = nullptr;
  if (failed || close_failed) {
    throw std::runtime_error("writing '" + partial_ + "' failed (disk full?): rows kept under that name");
  }
  std::error_code error;
  std::filesystem::rename(partial_, path_, error);
  if (error) throw std::runtime_error("cannot rename '" + partial_ + "' to '" + path_ + "': " + error.message());
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".partial";
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr) throw std::runtime_error("cannot write '" + temporary + "': " + std::strerror(errno));
  const size_t written = std::fwrite(text.data(), 1, text.size(), file);
  const bool close_failed = std::fclose(file) != 0;
  if (written != text.size() || close_failed) {
    std::remove(temporary.c_str());
    throw std::runtime_error("writing '" + path + "' failed (disk full?)");
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) throw std::runtime_error("cannot rename '" + temporary + "' to '" + path + "': " + error.message());
}

}  // namespace ppcbed
