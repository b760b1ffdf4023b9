#include "base/csv.h"

#include <fstream>
#include <sstream>

#include "base/input_error.h"

namespace ppcbed {

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '\n') {
      quoted += ' ';
      continue;
    }
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::string CsvLine(const std::vector<std::string>& fields) {
  std::string line;
  for (size_t i = 0; i < fields.size(); ++i) line.append(i ? "," : "").append(CsvField(fields[i]));
  return line;
}

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(field);
      field.clear();
    } else {
      field += c;
    }
  }
  fields.push_back(field);
  return fields;
}

size_t CsvTable::Column(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  throw InputError("'" + path + "' has no column '" + name + "'");
}

std::string CsvTable::Where(size_t row) const { return path + ":" + std::to_string(lines.at(row)); }

CsvTable ReadCsv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read '" + path + "'");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  CsvTable table;
  table.path = path;
  if (text.empty()) throw InputError("'" + path + "' is empty (no header line)");
  if (text.back() != '\n') {
    throw InputError("'" + path + "' does not end with a newline: its last row is truncated");
  }
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  table.header = SplitCsvLine(line);
  for (long number = 2; std::getline(lines, line); ++number) {
    if (line.empty()) continue;
    std::vector<std::string> fields = SplitCsvLine(line);
    if (fields.size() != table.header.size()) {
      throw InputError(path + ":" + std::to_string(number) + ": " + std::to_string(fields.size()) +
                       " fields where the header has " + std::to_string(table.header.size()));
    }
    table.rows.push_back(std::move(fields));
    table.lines.push_back(number);
  }
  return table;
}

}  // namespace ppcbed
