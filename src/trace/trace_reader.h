// trace.csv read back (plots, the paper's engine comparison): the numeric columns of a
// finished run, checked as they are read, and found by role (output_layout.h) or name.
#pragma once

#include <string>
#include <vector>

#include "trace/output_layout.h"

namespace ppcbed {

class TraceTable {
 public:
  // Reads `path`. Throws InputError naming the file (and line) when it cannot be read, has no
  // rows, a row with the wrong field count or a field that is not a number.
  explicit TraceTable(const std::string& path);

  bool Has(const std::string& name) const;
  bool Has(OutputRole role) const { return Has(RoleColumn(role)); }
  // The column's values; throws InputError naming the file when it is missing.
  const std::vector<double>& Column(const std::string& name) const;
  const std::vector<double>& Column(OutputRole role) const { return Column(RoleColumn(role)); }
  size_t rows() const { return rows_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
  size_t rows_ = 0;
};

}  // namespace ppcbed
