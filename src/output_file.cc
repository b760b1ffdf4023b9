#include "output_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "io_error.h"

namespace ppcbed {

OutputFile::OutputFile(std::string path, Mode mode, std::string partial) : path_(std::move(path)) {
  if (mode == Mode::kAtomic) partial_ = partial.empty() ? path_ + ".partial" : std::move(partial);
  file_ = std::fopen(current_path().c_str(), mode == Mode::kAppend ? "ab" : "wb");
  if (file_ == nullptr) throw IoError("cannot write '" + current_path() + "': " + std::strerror(errno));
  std::setvbuf(file_, nullptr, _IOFBF, 1 << 20);
}

OutputFile::~OutputFile() {
  if (file_ != nullptr) std::fclose(file_);
}

void OutputFile::Write(std::string_view text) {
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) {
    throw IoError("writing '" + current_path() + "' failed (disk full?): what was written so far is kept under that name");
  }
}

void OutputFile::Flush() {
  if (std::fflush(file_) != 0) throw IoError("writing '" + current_path() + "' failed (disk full?)");
}

void OutputFile::Commit() {
  if (file_ == nullptr) return;
  const bool failed = std::ferror(file_) != 0;
  const bool close_failed = std::fclose(file_) != 0;
  file_ = nullptr;
  if (failed || close_failed) {
    throw IoError("writing '" + current_path() + "' failed (disk full?): what was written is kept under that name");
  }
  if (!partial_.empty()) CommitPartialFile(partial_, path_);
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  OutputFile file(path, OutputFile::Mode::kAtomic);
  try {
    file.Write(text);
    file.Flush();
  } catch (const IoError&) {
    std::remove(file.current_path().c_str());  // half a small file is of no use
    throw IoError("writing '" + path + "' failed (disk full?)");
  }
  file.Commit();
}

void CommitPartialFile(const std::string& partial, const std::string& path) {
  std::error_code error;
  std::filesystem::rename(partial, path, error);
  if (error) throw IoError("cannot rename '" + partial + "' to '" + path + "': " + error.message());
}

}  // namespace ppcbed
