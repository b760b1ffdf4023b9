// The one way ppcbed writes a file. Atomic files are written under a partial name and take
// their final name only in Commit(), so a crash or a full disk never leaves a file that looks
// complete; append files (a sweep's rows, kept across --resume) are written in place.
// RAII: the destructor closes the file; an uncommitted atomic file stays under its partial
// name (the rows so far are kept, and nothing claims to be finished).
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace ppcbed {

class OutputFile {
 public:
  enum class Mode { kAtomic, kTruncate, kAppend };
  // `partial`: the name an atomic file has until Commit() (default "<path>.partial").
  // Throws IoError naming the file when it cannot be opened.
  OutputFile(std::string path, Mode mode, std::string partial = "");
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Throws IoError as soon as a write fails (disk full): what was written stays.
  void Write(std::string_view text);
  void Flush();
  // Closes and (atomic mode) renames into place. Throws IoError on a write or rename error;
  // an atomic file then keeps its partial name.
  void Commit();

  const std::string& path() const { return path_; }
  // Where the bytes are while the file is open.
  const std::string& current_path() const { return partial_.empty() ? path_ : partial_; }

 private:
  std::string path_, partial_;
  std::FILE* file_ = nullptr;
};

// Writes `text` to `path` atomically. Throws IoError.
void WriteFileAtomically(const std::string& path, const std::string& text);

// Renames a finished `partial` file to `path`. Throws IoError naming both.
void CommitPartialFile(const std::string& partial, const std::string& path);

}  // namespace ppcbed
