#include "math/program_cache.h"

#include <elf.h>
#include <fcntl.h>
#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <sstream>
#include <thread>
#include <vector>

namespace ppcbed {
namespace fs = std::filesystem;
namespace {

constexpr std::uintmax_t kLargestObject = 64u << 20;
constexpr const char* kPrefix = "program-";

std::string OctalMode(mode_t mode) {
  char text[8];
  std::snprintf(text, sizeof(text), "%04o", static_cast<unsigned>(mode & 07777));
  return text;
}

// Owned by us and writable by nobody else: "" or the problem.
std::string PrivateProblem(const struct stat& st, const std::string& what) {
  if (st.st_uid != geteuid()) return what + " belongs to user " + std::to_string(st.st_uid) + ", not to this user";
  if (st.st_mode & (S_IWGRP | S_IWOTH)) return what + " is writable by others (mode " + OctalMode(st.st_mode) + ")";
  return "";
}

std::string OpenFolder(const fs::path& folder) {
  if (folder.empty()) return "no cache folder (no PPCBED_CACHE_DIR, XDG_CACHE_HOME or home folder)";
  std::error_code error;
  if (folder.has_parent_path()) fs::create_directories(folder.parent_path(), error);
  if (mkdir(folder.c_str(), 0700) != 0 && errno != EEXIST) {
    return "cannot create the cache folder " + folder.string() + ": " + std::strerror(errno);
  }
  struct stat st;
  if (stat(folder.c_str(), &st) != 0) return "cannot read the cache folder " + folder.string() + ": " + std::strerror(errno);
  if (!S_ISDIR(st.st_mode)) return "the cache folder " + folder.string() + " is not a folder";
  return PrivateProblem(st, "the cache folder " + folder.string());
}

// Reads a private regular file of ours, at most `limit` bytes: "" or the problem.
std::string ReadPrivateFile(const fs::path& path, std::uintmax_t limit, std::string* bytes) {
  const int fd = open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return path.filename().string() + ": " + std::strerror(errno);
  struct stat st;
  std::string problem;
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) problem = path.filename().string() + " is not a regular file";
  if (problem.empty()) problem = PrivateProblem(st, path.filename().string());
  if (problem.empty() && static_cast<std::uintmax_t>(st.st_size) > limit) problem = path.filename().string() + " is too large";
  if (problem.empty()) {
    bytes->resize(static_cast<size_t>(st.st_size));
    size_t done = 0;
    while (done < bytes->size()) {
      const ssize_t n = read(fd, bytes->data() + done, bytes->size() - done);
      if (n <= 0) break;
      done += static_cast<size_t>(n);
    }
    if (done != bytes->size()) problem = "cannot read " + path.filename().string();
  }
  close(fd);
  return problem;
}

std::string Record(const std::string& object_bytes) {
  return "ppcbed program object 1\nsize " + std::to_string(object_bytes.size()) + "\nsha256 " +
         Sha256Hex(object_bytes) + "\n";
}

bool WriteNew(const fs::path& path, const std::string& bytes) {
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
  if (fd < 0) return false;
  const bool ok = write(fd, bytes.data(), bytes.size()) == static_cast<ssize_t>(bytes.size());
  return close(fd) == 0 && ok;
}

bool OursAndGone(const std::string& name) {  // program-<key>.so.<pid>.<thread>…: a scratch file
  const size_t so = name.find(".so.");
  if (so == std::string::npos) return false;
  const long pid = std::atol(name.c_str() + so + 4);
  return pid > 0 && kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

}  // namespace

std::string Sha256Hex(const std::string& bytes) {
  // No atexit clean-up of OpenSSL: the compile thread (tiered_program.cc) may still be hashing
  // while the process exits, and OpenSSL's clean-up would pull its locks from under it.
  static const bool initialized = OPENSSL_init_crypto(OPENSSL_INIT_NO_ATEXIT, nullptr) == 1;
  (void)initialized;
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr);
  static const char* hex = "0123456789abcdef";
  std::string text;
  for (unsigned int k = 0; k < length; ++k) {
    text += hex[digest[k] >> 4];
    text += hex[digest[k] & 15];
  }
  return text;
}

std::string ElfProblem(const std::string& bytes) {
  const auto fits = [&](std::uint64_t offset, std::uint64_t size) {
    return offset <= bytes.size() && size <= bytes.size() - offset;
  };
  if (bytes.size() < sizeof(Elf64_Ehdr) || std::memcmp(bytes.data(), ELFMAG, SELFMAG) != 0) return "not an ELF file";
  Elf64_Ehdr header;
  std::memcpy(&header, bytes.data(), sizeof(header));
  if (header.e_ident[EI_CLASS] != ELFCLASS64 || header.e_phentsize != sizeof(Elf64_Phdr)) return "not a 64-bit ELF object";
  if (!fits(header.e_phoff, std::uint64_t{header.e_phnum} * sizeof(Elf64_Phdr))) return "its program headers are cut off";
  if (header.e_shoff != 0 && !fits(header.e_shoff, std::uint64_t{header.e_shnum} * header.e_shentsize)) {
    return "its section headers are cut off";
  }
  for (int k = 0; k < header.e_phnum; ++k) {
    Elf64_Phdr segment;
    std::memcpy(&segment, bytes.data() + header.e_phoff + k * sizeof(Elf64_Phdr), sizeof(segment));
    if (segment.p_type == PT_LOAD && !fits(segment.p_offset, segment.p_filesz)) {
      return "segment " + std::to_string(k) + " lies past the end of the file (" + std::to_string(bytes.size()) + " bytes)";
    }
  }
  return "";
}

std::string ObjectFileProblem(const fs::path& object) {
  std::string bytes;
  std::string problem = ReadPrivateFile(object, kLargestObject, &bytes);
  if (problem.empty()) problem = ElfProblem(bytes);
  return problem.empty() ? "" : "the compiled object " + object.filename().string() + ": " + problem;
}

ProgramCache::ProgramCache(fs::path folder, std::uintmax_t limit_bytes)
    : folder_(std::move(folder)), limit_bytes_(limit_bytes), problem_(OpenFolder(folder_)) {}

fs::path ProgramCache::ObjectPath(const std::string& key) const { return folder_ / (kPrefix + key + ".so"); }

fs::path ProgramCache::ScratchPath(const std::string& key) const {
  std::ostringstream name;
  name << kPrefix << key << ".so." << getpid() << "." << std::this_thread::get_id();
  return folder_ / name.str();
}

std::string ProgramCache::Verify(const std::string& key) const {
  const fs::path object = ObjectPath(key);
  std::string bytes, record;
  if (std::string p = ReadPrivateFile(object, kLargestObject, &bytes); !p.empty()) return p;
  if (std::string p = ReadPrivateFile(fs::path(object).replace_extension(".sum"), 4096, &record); !p.empty()) return p;
  if (std::string p = ElfProblem(bytes); !p.empty()) return object.filename().string() + ": " + p;
  if (record != Record(bytes)) return object.filename().string() + " does not match its recorded length and SHA-256";
  return "";
}

std::string ProgramCache::Store(const std::string& key, const fs::path& scratch_object) const {
  std::error_code ignored;
  std::string bytes;
  chmod(scratch_object.c_str(), 0600);  // the compiler's umask may have left it group-writable
  std::string problem = ReadPrivateFile(scratch_object, kLargestObject, &bytes);
  if (problem.empty()) problem = ElfProblem(bytes);
  const fs::path object = ObjectPath(key), record = fs::path(object).replace_extension(".sum");
  const fs::path scratch_record = scratch_object.string() + ".sum";
  if (problem.empty() && !WriteNew(scratch_record, Record(bytes))) problem = "cannot write " + scratch_record.string();
  // The object first: a reader that meets the new record beside the old object only compiles again.
  if (problem.empty() && std::rename(scratch_object.c_str(), object.c_str()) != 0) problem = std::strerror(errno);
  if (problem.empty() && std::rename(scratch_record.c_str(), record.c_str()) != 0) problem = std::strerror(errno);
  fs::remove(scratch_object, ignored);
  fs::remove(scratch_record, ignored);
  if (problem.empty()) Evict();
  return problem.empty() ? "" : "the compiled object " + scratch_object.filename().string() + ": " + problem;
}

// The access time says when an object was last used (set explicitly: mounts may not keep it);
// the modification time stays when it was compiled.
void ProgramCache::Touch(const std::string& key) const {
  const timespec times[2] = {{0, UTIME_NOW}, {0, UTIME_OMIT}};
  utimensat(AT_FDCWD, ObjectPath(key).c_str(), times, 0);
}

ProgramCache::Usage ProgramCache::Measure() const {
  Usage usage;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(folder_, error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(kPrefix, 0) != 0 || !entry.is_regular_file(error)) continue;
    usage.bytes += entry.file_size(error);
    usage.objects += entry.path().extension() == ".so";
    usage.stale_scratch += OursAndGone(name);
  }
  return usage;
}

ProgramCache::Usage ProgramCache::Clean() const {
  Usage removed;
  std::error_code error;
  std::vector<fs::path> doomed;
  for (const auto& entry : fs::directory_iterator(folder_, error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(kPrefix, 0) != 0 || !entry.is_regular_file(error)) continue;
    const bool scratch = name.find(".so.") != std::string::npos;
    if (scratch && !OursAndGone(name)) continue;  // another process is compiling it now
    removed.bytes += entry.file_size(error);
    removed.objects += entry.path().extension() == ".so";
    removed.stale_scratch += scratch;
    doomed.push_back(entry.path());
  }
  for (const fs::path& p : doomed) fs::remove(p, error);
  return removed;
}

void ProgramCache::Evict() const {
  struct Object {
    timespec used;
    fs::path path;
    std::uintmax_t bytes;
  };
  std::vector<Object> objects;
  std::uintmax_t total = 0;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(folder_, error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(kPrefix, 0) != 0 || entry.path().extension() != ".so" || !entry.is_regular_file(error)) continue;
    struct stat st;
    if (stat(entry.path().c_str(), &st) != 0) continue;
    objects.push_back({st.st_atim, entry.path(), static_cast<std::uintmax_t>(st.st_size)});
    total += objects.back().bytes;
  }
  std::sort(objects.begin(), objects.end(), [](const Object& a, const Object& b) {
    return a.used.tv_sec != b.used.tv_sec ? a.used.tv_sec < b.used.tv_sec : a.used.tv_nsec < b.used.tv_nsec;
  });
  for (size_t k = 0; total > limit_bytes_ && k + 1 < objects.size(); ++k) {  // never the last used
    fs::remove(objects[k].path, error);
    fs::remove(fs::path(objects[k].path).replace_extension(".sum"), error);
    total -= objects[k].bytes;
  }
}

}  // namespace ppcbed
