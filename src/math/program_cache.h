// The folder where compiled controller programs are kept between processes (TieredProgram).
// What is loaded from it runs inside ppcbed, so:
// - the folder must be the user's own and private: owned by the effective user and writable by
//   nobody else (created 0700); otherwise it is not used at all, and Problem() says why;
// - an object is loaded only when its ELF segments lie inside the file and its length and
//   SHA-256 match the record written beside it (program-<key>.sum) when it was compiled; a
//   truncated, planted or corrupted object is compiled anew instead (it never reaches dlopen);
// - beyond its size limit the least recently used objects are removed; Clean() removes every
//   file of ppcbed's (program-*), and nothing else.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace ppcbed {

// The SHA-256 of `bytes`, as 64 hex digits.
std::string Sha256Hex(const std::string& bytes);

class ProgramCache {
 public:
  // Opens `folder` (creating it 0700 when missing); an empty folder means no cache.
  ProgramCache(std::filesystem::path folder, std::uintmax_t limit_bytes);

  // "" when usable; else why not (no folder given, not private, cannot be created).
  const std::string& Problem() const { return problem_; }
  const std::filesystem::path& folder() const { return folder_; }

  std::filesystem::path ObjectPath(const std::string& key) const;
  // A scratch name in the folder for one compile of `key` by this process and thread.
  std::filesystem::path ScratchPath(const std::string& key) const;
  // "" when the object of `key` is there and intact (see above); else why not.
  std::string Verify(const std::string& key) const;
  // Checks the freshly compiled `scratch_object`, records its length and hash and moves it
  // into place under `key` (atomically: other processes see all of it or none); then evicts
  // beyond the limit. "" or why not (the scratch object is removed either way).
  std::string Store(const std::string& key, const std::filesystem::path& scratch_object) const;
  // Marks the object as used now (for eviction).
  void Touch(const std::string& key) const;

  struct Usage {
    int objects = 0;
    std::uintmax_t bytes = 0;   // objects, records and scratch files
    int stale_scratch = 0;      // scratch files of processes that no longer run
  };
  Usage Measure() const;
  // Removes ppcbed's files (objects, records, scratch files of processes that are gone).
  Usage Clean() const;

 private:
  void Evict() const;

  std::filesystem::path folder_;
  std::uintmax_t limit_bytes_;
  std::string problem_;
};

// "" when `object` is a private file of ours (not writable by others) and a whole ELF object;
// else what is wrong with it.
std::string ObjectFileProblem(const std::filesystem::path& object);

// "" when an ELF file of `bytes` is whole: its header, program and section headers and every
// loadable segment lie inside it; else what is missing.
std::string ElfProblem(const std::string& bytes);

}  // namespace ppcbed
