// What the reader fuzz target does with one input: the files ppcbed reads back from disk (a
// run's trace.csv for `plot`, a shard's sweep.csv for `sweep-merge` and `--resume`, a
// summary.json for `table`) must be refused with a message naming the file, never crash.
#pragma once

#include <string>

namespace ppcbed {

// `input`: a first line "trace", "sweep" or "json", then the file's bytes. Writes them to a
// scratch file and reads it the way the command does. Throws InputError for bad input, and
// nothing else.
void ReadFileInput(const std::string& input);

}  // namespace ppcbed
