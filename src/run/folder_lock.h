// An output folder has one writer at a time: two `ppcbed run --force` into the same --out at
// once would interleave their files (a summary from one, a trace from the other). The first to
// claim a folder holds an advisory lock on <dir>/.ppcbed.lock until the process exits.
#pragma once

#include <string>

namespace ppcbed {

// Takes the folder's lock for the rest of this process (again for a folder it already holds: a
// no-op). Throws InputError when another process holds it, IoError when the lock file cannot
// be opened.
void HoldFolderLock(const std::string& dir);

}  // namespace ppcbed
