#include "config/yaml_section.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <map>

namespace ppcbed {

std::string YamlOrigin::Where(const std::string& path, const YAML::Mark& mark) const {
  // The key itself or a section above it came from --set (e.g. --set controller={a: 1}).
  for (size_t end = path.size(); end != std::string::npos && end > 0; end = path.rfind('.', end - 1)) {
    const auto it = overridden.find(path.substr(0, end));
    if (it != overridden.end()) return it->second + " " + it->first;
  }
  if (mark.line < 0) {
    // Not in the file: a --set made it or the section around it (--set sensors.bias.x1=5 for
    // sensors.bias, --set spec.delta=3 for spec.type).
    for (std::string p = path; !p.empty(); p = p.substr(0, std::min(p.size(), p.rfind('.')))) {
      for (const auto& [key, flag] : overridden) {
        if (key.size() > p.size() && key.compare(0, p.size(), p) == 0 && key[p.size()] == '.') return flag + " " + key;
      }
      if (p.find('.') == std::string::npos) break;
    }
    return file;
  }
  return file + ":" + std::to_string(mark.line + 1);
}

namespace {

// Optimal string alignment distance, case folded: a swapped pair of letters ("fsat") or a
// capital ("rk4" for RK4) is one typo or none, not two or three.
int EditDistance(const std::string& a_text, const std::string& b_text) {
  std::string a = a_text, b = b_text;
  for (std::string* s : {&a, &b}) {
    std::transform(s->begin(), s->end(), s->begin(), [](unsigned char c) { return std::tolower(c); });
  }
  std::vector<std::vector<int>> d(a.size() + 1, std::vector<int>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = static_cast<int>(i);
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    for (size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

std::string TypeName(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Null: return "nothing";
    default: return "'" + node.Scalar() + "'";
  }
}

bool ParseDouble(const YAML::Node& node, double* out) {
  if (!node.IsScalar()) return false;
  const std::string& text = node.Scalar();
  if (text == ".inf" || text == "inf") { *out = INFINITY; return true; }
  if (text == "-.inf" || text == "-inf") { *out = -INFINITY; return true; }
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  auto result = std::from_chars(begin, end, *out);
  return result.ec == std::errc() && result.ptr == end;
}

}  // namespace

std::string Abbreviated(const std::string& text, size_t at_most) {
  if (text.size() <= at_most) return text;
  return text.substr(0, at_most) + "… (" + std::to_string(text.size()) + " characters)";
}

std::string NearestWord(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  int best_distance = 1 << 30;
  for (const auto& c : candidates) {
    const int d = EditDistance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  // Short words are near nearly everything: "name" is two letters from "ramp".
  const int allowed = word.size() <= 4 ? 1 : std::max<int>(2, static_cast<int>(word.size()) / 3);
  return best_distance <= allowed ? best : "";
}

YamlSection::YamlSection(YAML::Node node, std::shared_ptr<const YamlOrigin> origin, std::string path)
    : node_(std::move(node)), origin_(std::move(origin)), path_(std::move(path)),
      resolved_(YAML::NodeType::Map) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
    throw ConfigError(origin_->Where(path_, node_.Mark()) + ": " + (path_.empty() ? "document" : path_) +
                      " must be a mapping of keys, got " + TypeName(node_));
  }
  RejectDuplicateKeys();
}

// yaml-cpp keeps both entries of a repeated key and looks up the first: refuse the file.
void YamlSection::RejectDuplicateKeys() const {
  if (!node_.IsMap()) return;
  std::map<std::string, int> first_line;
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    const int line = entry.first.Mark().line + 1;
    const auto [it, fresh] = first_line.emplace(key, line);
    if (!fresh) {
      throw ConfigError(origin_->Where(FullKey(key), entry.first.Mark()) + ": " + FullKey(key) +
                        ": given twice in one mapping (first at line " + std::to_string(it->second) +
                        "); remove one");
    }
  }
}

bool YamlSection::Has(const std::string& key) const {
  if (!node_.IsMap()) return false;
  const YAML::Node& map = node_;
  const YAML::Node value = map[key];
  return value.IsDefined() && !value.IsNull();
}

std::optional<YAML::Node> YamlSection::Get(const std::string& key) {
  known_.insert(key);
  if (!node_.IsMap()) return std::nullopt;
  const YAML::Node& map = node_;  // const lookup never inserts the key
  YAML::Node value = map[key];
  if (!value.IsDefined() || value.IsNull()) return std::nullopt;
  return value;
}

// A value, absent or given; a key written with no value (`key:`, `key: null`, --set key=null)
// would silently take its default, so it is refused.
std::optional<YAML::Node> YamlSection::GetValue(const std::string& key) {
  const YAML::Node& map = node_;
  if (node_.IsMap() && map[key].IsDefined() && map[key].IsNull()) {
    known_.insert(key);
    Fail(key, "has no value (null): give one, or remove the key for its default");
  }
  return Get(key);
}

std::optional<YAML::Node> YamlSection::Node(const std::string& key) {
  std::optional<YAML::Node> found = GetValue(key);
  if (found) resolved_[key] = YAML::Clone(*found);
  return found;
}

std::string YamlSection::Where(const std::string& key) const {
  // Locate the key itself (dotted keys descend), so a missing or bad value still points at
  // its line; fall back to the innermost mapping that exists.
  YAML::Mark mark = node_.Mark();
  YAML::Node node = node_;
  size_t start = 0;
  while (node.IsMap()) {
    const size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot - start);
    YAML::Node next;
    for (const auto& entry : node) {
      if (entry.first.Scalar() == part) {
        mark = entry.first.Mark();
        next = entry.second;
        break;
      }
    }
    if (!next || dot == std::string::npos) break;
    node = next;
    start = dot + 1;
  }
  return origin_->Where(FullKey(key), mark);
}

void YamlSection::Fail(const std::string& key, const std::string& problem) const {
  throw ConfigError(Where(key) + ": " + FullKey(key) + ": " + problem);
}

void YamlSection::Rethrow(const ParameterError& error) const { Fail(error.key(), error.problem()); }

double YamlSection::Double(const std::string& key, std::optional<double> fallback) {
  std::optional<YAML::Node> found = GetValue(key);
  const YAML::Node value = found.value_or(YAML::Node());
  double x = 0.0;
  if (!found) {
    if (!fallback) Fail(key, "required number is missing");
    x = *fallback;
  } else if (!ParseDouble(value, &x)) {
    Fail(key, "expected a number, got " + TypeName(value));
  }
  resolved_[key] = FormatDouble(x);  // exact text: yaml-cpp's own double output is lossy
  return x;
}

int YamlSection::Int(const std::string& key, std::optional<int> fallback) {
  std::optional<YAML::Node> found = GetValue(key);
  const YAML::Node value = found.value_or(YAML::Node());
  int x = 0;
  if (!found) {
    if (!fallback) Fail(key, "required integer is missing");
    x = *fallback;
  } else {
    const std::string& text = value.IsScalar() ? value.Scalar() : std::string();
    auto result = std::from_chars(text.data(), text.data() + text.size(), x);
    const bool whole = result.ptr == text.data() + text.size();
    if (!text.empty() && whole && result.ec == std::errc::result_out_of_range) {
      Fail(key, "must be a whole number from " + std::to_string(INT_MIN) + " to " + std::to_string(INT_MAX) +
                    " (got " + text + ")");
    }
    if (text.empty() || result.ec != std::errc() || !whole) Fail(key, "expected an integer, got " + TypeName(value));
  }
  resolved_[key] = x;
  return x;
}

bool YamlSection::Bool(const std::string& key, std::optional<bool> fallback) {
  std::optional<YAML::Node> found = GetValue(key);
  const YAML::Node value = found.value_or(YAML::Node());
  bool x = false;
  if (!found) {
    if (!fallback) Fail(key, "required true/false is missing");
    x = *fallback;
  } else {
    const std::string text = value.IsScalar() ? value.Scalar() : std::string();
    if (text == "true" || text == "on" || text == "yes") {
      x = true;
    } else if (text == "false" || text == "off" || text == "no") {
      x = false;
    } else {
      Fail(key, "expected true or false, got " + TypeName(value));
    }
  }
  resolved_[key] = x;
  return x;
}

std::string YamlSection::String(const std::string& key, std::optional<std::string> fallback,
                                const std::vector<std::string>& choices) {
  std::optional<YAML::Node> found = GetValue(key);
  const YAML::Node value = found.value_or(YAML::Node());
  std::string x;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  if (!found) {
    // A default that is no choice (spec.type's "none") means the key must be given.
    const bool required = !fallback || (!choices.empty() && std::find(choices.begin(), choices.end(), *fallback) == choices.end());
    if (required) Fail(key, choices.empty() ? "required value is missing" : "required value is missing (one of " + list + ")");
    x = *fallback;
  } else if (!value.IsScalar()) {
    Fail(key, "expected a word, got " + TypeName(value));
  } else {
    x = value.Scalar();
  }
  if (!choices.empty() && std::find(choices.begin(), choices.end(), x) == choices.end()) {
    const std::string near = NearestWord(x, choices);
    Fail(key, "'" + x + "' is not one of " + list + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
  }
  resolved_[key] = x;
  return x;
}

std::vector<double> YamlSection::Vector(const std::string& key, std::optional<std::vector<double>> fallback) {
  std::optional<YAML::Node> found = GetValue(key);
  const YAML::Node value = found.value_or(YAML::Node());
  std::vector<double> x;
  if (!found) {
    if (!fallback) Fail(key, "required list of numbers is missing");
    x = *fallback;
  } else if (value.IsScalar()) {
    double s = 0;
    if (!ParseDouble(value, &s)) Fail(key, "expected a number or a list of numbers, got " + TypeName(value));
    x = {s};
  } else if (value.IsSequence()) {
    for (size_t i = 0; i < value.size(); ++i) {
      double s = 0;
      if (!ParseDouble(value[i], &s)) {
        Fail(key, "entry " + std::to_string(i + 1) + " is not a number (" + TypeName(value[i]) + ")");
      }
      x.push_back(s);
    }
  } else {
    Fail(key, "expected a list of numbers, got " + TypeName(value));
  }
  YAML::Node out(YAML::NodeType::Sequence);
  for (double s : x) out.push_back(FormatDouble(s));
  out.SetStyle(YAML::EmitterStyle::Flow);
  resolved_[key] = out;
  return x;
}

std::vector<std::string> YamlSection::Strings(const std::string& key, std::optional<std::vector<std::string>> fallback) {
  std::optional<YAML::Node> found = GetValue(key);
  std::vector<std::string> x;
  if (!found) {
    if (!fallback) Fail(key, "required list is missing");
    x = *fallback;
  } else if (found->IsScalar()) {
    x = {found->Scalar()};
  } else if (found->IsSequence()) {
    for (size_t i = 0; i < found->size(); ++i) {
      if (!(*found)[i].IsScalar()) Fail(key, "entry " + std::to_string(i + 1) + " is not a single value (" + TypeName((*found)[i]) + ")");
      x.push_back((*found)[i].Scalar());
    }
  } else {
    Fail(key, "expected a list, got " + TypeName(*found));
  }
  YAML::Node out(YAML::NodeType::Sequence);
  for (const auto& s : x) out.push_back(s);
  out.SetStyle(YAML::EmitterStyle::Flow);
  resolved_[key] = out;
  return x;
}

std::vector<std::string> YamlSection::Keys() const {
  std::vector<std::string> keys;
  if (!node_.IsMap()) return keys;
  for (const auto& entry : node_) keys.push_back(entry.first.Scalar());
  return keys;
}

namespace {

YAML::Node RowsNode(const std::vector<std::vector<double>>& x) {
  YAML::Node out(YAML::NodeType::Sequence);
  for (const auto& r : x) {
    YAML::Node row(YAML::NodeType::Sequence);
    for (double e : r) row.push_back(FormatDouble(e));
    row.SetStyle(YAML::EmitterStyle::Flow);
    out.push_back(row);
  }
  out.SetStyle(YAML::EmitterStyle::Flow);
  return out;
}

}  // namespace

std::vector<std::vector<double>> YamlSection::Rows(const std::string& key,
                                                   std::optional<std::vector<std::vector<double>>> fallback) {
  std::optional<YAML::Node> found = GetValue(key);
  const YAML::Node value = found.value_or(YAML::Node());
  std::vector<std::vector<double>> x;
  if (!found) {
    if (!fallback) Fail(key, "required list of rows is missing");
    x = *fallback;
  } else if (value.IsSequence()) {
    for (size_t i = 0; i < value.size(); ++i) {
      const YAML::Node row = value[i];
      if (!row.IsSequence()) Fail(key, "row " + std::to_string(i + 1) + " is not a list of numbers");
      std::vector<double> r;
      double e = 0;
      for (size_t j = 0; j < row.size(); ++j) {
        if (!ParseDouble(row[j], &e)) {
          Fail(key, "row " + std::to_string(i + 1) + ", entry " + std::to_string(j + 1) + " is not a number (" +
                        TypeName(row[j]) + ")");
        }
        r.push_back(e);
      }
      if (!x.empty() && r.size() != x.front().size()) Fail(key, "rows have different lengths");
      x.push_back(r);
    }
  } else {
    Fail(key, "expected a list of rows, e.g. [[1, 0], [0, 1]], got " + TypeName(value));
  }
  resolved_[key] = RowsNode(x);
  return x;
}

ppcbed::Regressor YamlSection::Regressor(const std::string& key) {
  std::optional<YAML::Node> found = GetValue(key);
  if (!found) Fail(key, "required regressor is missing");
  const YAML::Node value = *found;
  if (value.IsSequence() && value.size() == 0) Fail(key, "is empty: give one entry per parameter, e.g. [\"sin(x1)\", \"x2\"]");
  if (!value.IsSequence()) {
    Fail(key, "expected a list with one entry per parameter, e.g. [\"sin(x1)\", \"x2\"] or rows [[1, 0], [0, 1]], got " +
                  TypeName(value));
  }
  if (value[0].IsSequence()) {
    const ppcbed::Regressor phi = ppcbed::Regressor::FromMatrix(Rows(key));
    return phi;
  }
  std::vector<Expression> entries;
  for (size_t j = 0; j < value.size(); ++j) {
    const YAML::Node entry = value[j];
    if (!entry.IsScalar()) Fail(key, "entry " + std::to_string(j + 1) + " is not an expression or a number");
    double number = 0;
    if (ParseDouble(entry, &number)) {
      if (!std::isfinite(number)) Fail(key, "entry " + std::to_string(j + 1) + " must be finite (got " + entry.Scalar() + ")");
      entries.push_back(Expression::Constant(number));
      continue;
    }
    try {
      entries.push_back(Expression::Parse(entry.Scalar()));
    } catch (const ExpressionError& error) {
      Fail(key, "entry " + std::to_string(j + 1) + " \"" + Abbreviated(entry.Scalar()) + "\": " + error.what());
    }
  }
  resolved_[key] = YAML::Clone(value);
  return ppcbed::Regressor(std::move(entries));
}

std::vector<std::vector<double>> YamlSection::Matrix(const std::string& key, int size,
                                                     std::optional<std::vector<std::vector<double>>> fallback) {
  std::vector<std::vector<double>> x;
  double s = 0;
  const YAML::Node& map = node_;
  if (Has(key) && map[key].IsScalar()) {
    known_.insert(key);
    if (!ParseDouble(map[key], &s)) {
      Fail(key, "expected a number (times identity) or a list of rows, got " + TypeName(map[key]));
    }
    x.assign(size, std::vector<double>(size, 0.0));
    for (int i = 0; i < size; ++i) x[i][i] = s;
    resolved_[key] = RowsNode(x);
  } else {
    x = Rows(key, std::move(fallback));
  }
  if (static_cast<int>(x.size()) != size || (size > 0 && static_cast<int>(x.front().size()) != size)) {
    Fail(key, "expected a " + std::to_string(size) + "x" + std::to_string(size) + " matrix, got " +
                  std::to_string(x.size()) + "x" + std::to_string(x.empty() ? 0 : x.front().size()));
  }
  return x;
}

YamlSection YamlSection::Section(const std::string& key, bool required) {
  std::optional<YAML::Node> found = Get(key);
  const YAML::Node value = found.value_or(YAML::Node());
  if (!found && required) Fail(key, "required section is missing");
  if (found && !value.IsMap()) Fail(key, "expected a mapping of keys, got " + TypeName(value));
  YamlSection child(found ? value : YAML::Node(YAML::NodeType::Map), origin_, FullKey(key));
  const YAML::Node& resolved = resolved_;
  if (resolved[key].IsDefined() && resolved[key].IsMap()) {
    child.resolved_ = resolved[key];  // reopened section: keep what was read before
  } else {
    resolved_[key] = child.resolved_;  // shared handle: the child's reads appear here
  }
  return child;
}

void YamlSection::RejectUnknownKeys() const { RejectKeysOtherThan({known_.begin(), known_.end()}); }

void YamlSection::RejectKeysOtherThan(const std::vector<std::string>& allowed) const {
  if (!node_.IsMap()) return;
  const std::set<std::string> known_set(allowed.begin(), allowed.end());
  const std::vector<std::string> known(known_set.begin(), known_set.end());
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (known_set.count(key) > 0) continue;
    const std::string near = NearestWord(key, known);
    const std::string where = origin_->Where(FullKey(key), entry.first.Mark());
    std::string message = where + ": " + FullKey(key) + ": unknown key";
    if (!near.empty()) message += " (did you mean '" + FullKey(near) + "'?)";
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    message += "; known keys here: " + list;
    throw ConfigError(message);
  }
}

}  // namespace ppcbed
