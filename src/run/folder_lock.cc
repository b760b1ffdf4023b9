#include "run/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>

#include "base/input_error.h"
#include "base/io_error.h"

namespace ppcbed {

void HoldFolderLock(const std::string& dir) {
  static std::mutex mutex;
  static std::map<std::string, int> held;  // canonical folder → open lock file, never closed
  const std::string key = std::filesystem::weakly_canonical(dir).string();
  std::lock_guard<std::mutex> guard(mutex);
  if (held.count(key) > 0) return;
  const std::string path = (std::filesystem::path(dir) / ".ppcbed.lock").string();
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw IoError("cannot open '" + path + "': " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int reason = errno;
    ::close(fd);
    if (reason == EWOULDBLOCK) {
      throw InputError("output folder '" + dir + "' is being written by another ppcbed right now (it holds " + path +
                       "); wait for it to finish or choose another --out");
    }
    throw IoError("cannot lock '" + path + "': " + std::strerror(reason));
  }
  held.emplace(key, fd);
}

}  // namespace ppcbed
