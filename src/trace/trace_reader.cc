#include "trace/trace_reader.h"

#include <cstdlib>

#include "base/csv.h"
#include "base/input_error.h"

namespace ppcbed {

TraceTable::TraceTable(const std::string& path) : path_(path) {
  const CsvTable csv = ReadCsv(path);
  names_ = csv.header;
  columns_.resize(names_.size());
  for (size_t r = 0; r < csv.rows.size(); ++r) {
    for (size_t c = 0; c < names_.size(); ++c) {
      const std::string& field = csv.rows[r][c];
      char* end = nullptr;
      const double x = std::strtod(field.c_str(), &end);
      if (field.empty() || *end != '\0') {
        throw InputError(csv.Where(r) + ": column '" + names_[c] + "': '" + field + "' is not a number");
      }
      columns_[c].push_back(x);
    }
  }
  rows_ = csv.rows.size();
  if (rows_ == 0) throw InputError("'" + path + "' has no rows");
}

bool TraceTable::Has(const std::string& name) const {
  for (const auto& n : names_) {
    if (n == name) return true;
  }
  return false;
}

const std::vector<double>& TraceTable::Column(const std::string& name) const {
  for (size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == name) return columns_[i];
  }
  throw InputError("'" + path_ + "' has no column '" + name + "'");
}

}  // namespace ppcbed
