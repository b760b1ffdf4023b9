#include "base/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "base/io_error.h"

namespace ppcbed {

namespace {

// Never through a link: a trace.csv.partial left as a link to elsewhere would write outside the
// folder. A partial file is ppcbed's own name, so a stale one (a killed run's, or a link) is
// removed and the file made anew (O_EXCL).
int OpenForWriting(const std::string& path, OutputFile::Mode mode) {
  int flags = O_WRONLY | O_CREAT | O_NOFOLLOW | O_CLOEXEC;
  if (mode == OutputFile::Mode::kAppend) flags |= O_APPEND;
  if (mode == OutputFile::Mode::kTruncate) flags |= O_TRUNC;
  if (mode == OutputFile::Mode::kAtomic) {
    struct stat st;
    if (lstat(path.c_str(), &st) == 0 && !S_ISDIR(st.st_mode)) unlink(path.c_str());
    flags |= O_EXCL;
  }
  return open(path.c_str(), flags, 0644);
}

}  // namespace

OutputFile::OutputFile(std::string path, Mode mode, std::string partial) : path_(std::move(path)) {
  if (mode == Mode::kAtomic) partial_ = partial.empty() ? path_ + ".partial" : std::move(partial);
  const int fd = OpenForWriting(current_path(), mode);
  file_ = fd < 0 ? nullptr : fdopen(fd, mode == Mode::kAppend ? "ab" : "wb");
  if (file_ == nullptr) {
    const int reason = errno;
    if (fd >= 0) close(fd);
    throw IoError("cannot write '" + current_path() + "': " +
                  (reason == ELOOP ? std::string("it is a symbolic link, which ppcbed does not write through")
                                   : std::strerror(reason)));
  }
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
