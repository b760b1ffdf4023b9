// Typed, line-aware reading of one YAML mapping of a scenario. Every read records the
// value it resolved (defaults included), so the resolved scenario can be written back, and
// the key it consumed, so unknown keys are rejected with the nearest known one suggested.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "base/config_error.h"
#include "math/regressor.h"

namespace ppcbed {

// Where scenario text came from: file name, and the keys overridden on the command line.
struct YamlOrigin {
  std::string file;
  std::map<std::string, std::string> overridden;  // full dotted path → the flag that set it (--set, --grid)

  // "<file>:<line>" for a node of the file, or "--set <path>" (or "--grid <path>") for an override.
  std::string Where(const std::string& path, const YAML::Mark& mark) const;
};

class YamlSection {
 public:
  // `path` is the dotted path of this mapping ("" for the document root).
  YamlSection(YAML::Node node, std::shared_ptr<const YamlOrigin> origin, std::string path);

  bool Has(const std::string& key) const;
  // Counts `key` as one this section may hold (unknown-key messages list it and suggest it)
  // though it was not read: an optional key left out.
  void Allow(const std::string& key) { known_.insert(key); }
  double Double(const std::string& key, std::optional<double> fallback = std::nullopt);
  int Int(const std::string& key, std::optional<int> fallback = std::nullopt);
  bool Bool(const std::string& key, std::optional<bool> fallback = std::nullopt);
  std::string String(const std::string& key, std::optional<std::string> fallback = std::nullopt,
                     const std::vector<std::string>& choices = {});
  // A scalar (read as a 1-vector) or a sequence of numbers.
  std::vector<double> Vector(const std::string& key, std::optional<std::vector<double>> fallback = std::nullopt);
  // A sequence of equal-length sequences (rows), or a scalar s meaning s·I of size `size`.
  std::vector<std::vector<double>> Matrix(const std::string& key, int size,
                                          std::optional<std::vector<std::vector<double>>> fallback = std::nullopt);
  // A list of equal-length rows of numbers, any shape (e.g. a regressor matrix).
  std::vector<std::vector<double>> Rows(const std::string& key,
                                        std::optional<std::vector<std::vector<double>>> fallback = std::nullopt);
  // A regressor: a list with one entry per component of θ, each an expression in x1 … xn or a
  // number (`["sin(x1)", "x2"]`), or a matrix Φ (list of rows, φ = Φx). A bad expression is
  // reported with its entry and the character where it goes wrong. Resolved as written.
  ppcbed::Regressor Regressor(const std::string& key);
  // A scalar (read as a 1-list) or a sequence of scalars, as text.
  std::vector<std::string> Strings(const std::string& key, std::optional<std::vector<std::string>> fallback = std::nullopt);
  // The value of `key` as written, any shape (a binding converts it to its own types); resolved
  // as written. Empty when the key is absent (a null is refused as for every key).
  std::optional<YAML::Node> Node(const std::string& key);
  // The keys of this mapping, in the document's order (none are marked read).
  std::vector<std::string> Keys() const;
  // A nested mapping. A missing optional section reads as empty.
  YamlSection Section(const std::string& key, bool required = false);

  // Throws ConfigError for the first key of this mapping nothing has read.
  void RejectUnknownKeys() const;
  // Throws ConfigError for the first key of this mapping that is not in `allowed`.
  void RejectKeysOtherThan(const std::vector<std::string>& allowed) const;
  // Throws ConfigError "<where>: <path>.<key>: <problem>".
  [[noreturn]] void Fail(const std::string& key, const std::string& problem) const;
  // Rethrows a ParameterError raised by Validate()/constructors, located in this section.
  [[noreturn]] void Rethrow(const ParameterError& error) const;

  // The values read, defaults included, in reading order.
  YAML::Node Resolved() const { return resolved_; }
  const std::string& path() const { return path_; }
  // Every key read so far, present or not (a read with a default counts).
  const std::set<std::string>& read_keys() const { return known_; }
  const YamlOrigin& origin() const { return *origin_; }
  std::string FullKey(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  // "<file>:<line>" of `key` (or of the innermost mapping holding it), or the --set that gave it.
  std::string Where(const std::string& key) const;

 private:
  void RejectDuplicateKeys() const;
  std::optional<YAML::Node> Get(const std::string& key);
  // Get, refusing a key given with no value (null) rather than reading it as absent.
  std::optional<YAML::Node> GetValue(const std::string& key);

  YAML::Node node_;
  std::shared_ptr<const YamlOrigin> origin_;
  std::string path_;
  std::set<std::string> known_;
  YAML::Node resolved_;
};

// Closest of `candidates` to `word` by edit distance, or "" if none is close.
std::string NearestWord(const std::string& word, const std::vector<std::string>& candidates);

// `text` cut to its first `at_most` characters, with its length, for quoting in a message.
std::string Abbreviated(const std::string& text, size_t at_most = 80);

}  // namespace ppcbed
