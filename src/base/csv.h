// CSV as ppcbed writes and reads it (trace.csv, sweep.csv): comma-separated, a header line,
// fields with a comma, quote or newline quoted ("" for a quote; a newline becomes a space).
// The one reader checks what it reads and names the file and line of the first bad row.
#pragma once

#include <string>
#include <vector>

namespace ppcbed {

// One field, quoted when it needs to be.
std::string CsvField(const std::string& text);
// One line joined from fields (each through CsvField).
std::string CsvLine(const std::vector<std::string>& fields);
// One line split into fields (the inverse of CsvLine).
std::vector<std::string> SplitCsvLine(const std::string& line);

struct CsvTable {
  std::string path;                               // for messages
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;     // each row has header.size() fields
  std::vector<long> lines;                        // the file line of each row (1-based)

  // Index of a header column; throws InputError naming the file when it is missing.
  size_t Column(const std::string& name) const;
  // "<path>:<line>" of row i, for messages.
  std::string Where(size_t row) const;
};

// Reads a CSV file. Throws InputError naming the file when it cannot be read, has no header, or
// a row's field count differs from the header's (with the line), or when the file does not end
// with a newline (a truncated last row).
CsvTable ReadCsv(const std::string& path);

}  // namespace ppcbed
