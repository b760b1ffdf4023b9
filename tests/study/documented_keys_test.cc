// What the docs say equals what the code takes and writes: the metric columns of sweep.csv (the
// one field list of study/sweep/sweep_rows.cc), the keys of summary.json, and each controller's
// keys in docs/controllers.md (the registry's key lists).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "controllers/registry.h"
#include "loop/sampled_loop.h"
#include "run/prepared_run.h"
#include "run/summary_json.h"
#include "study/sweep/sweep_rows.h"
#include "test_support.h"

namespace ppcbed {
namespace {

using testing::Slurp;
using testing::SourcePath;

// The `quoted` words of `text`, in order.
std::vector<std::string> CodeWords(const std::string& text) {
  std::vector<std::string> words;
  const std::regex code("`([A-Za-z_0-9]+)`");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), code); it != std::sregex_iterator(); ++it) {
    words.push_back((*it)[1]);
  }
  return words;
}

TEST(DocumentedKeysTest, TheReadmeListsTheSweepColumnsInTheirOrder) {
  const std::string readme = Slurp(SourcePath("README.md"));
  const std::string from = "one column per grid key, then", to = "(the metrics of `summary.json`)";
  const size_t begin = readme.find(from), end = readme.find(to, begin);
  ASSERT_NE(begin, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  EXPECT_EQ(CodeWords(readme.substr(begin, end - begin)), SweepMetricColumns());
}

TEST(DocumentedKeysTest, TheReadmeTableOfSummaryJsonHasEveryKeyWritten) {
  const std::string readme = Slurp(SourcePath("README.md"));
  const size_t table = readme.find("`summary.json`:\n");
  ASSERT_NE(table, std::string::npos);
  std::set<std::string> documented;
  std::istringstream lines(readme.substr(table));
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line) && (line.empty() || line[0] == '|')) {
    if (line.rfind("| `", 0) != 0) continue;
    const std::string first_cell = line.substr(0, line.find(" | ", 2));
    for (const auto& word : CodeWords(first_cell)) documented.insert(word);
  }
  // A run with every optional key: a spec, and one command from outside.
  PreparedRun run = PrepareRun(SourcePath("scenarios/stressors/msd_sensors_sappc.yaml"), {"duration=0.05"});
  SampledLoop loop(*run.plant, *run.controller, run.options, nullptr);
  loop.Step(1.0);
  while (loop.Step()) {
  }
  const Json summary = Json::parse(SummaryJson(run, loop.Finish(), 0, nullptr));
  std::set<std::string> written;
  for (const auto& item : summary.items()) written.insert(item.key());
  EXPECT_EQ(documented, written);
}

// The cells of a markdown table row "| a | b | c |".
std::vector<std::string> Cells(const std::string& row) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(row.substr(1));
  while (std::getline(in, cell, '|')) {
    const size_t start = cell.find_first_not_of(' ');
    cells.push_back(start == std::string::npos ? "" : cell.substr(start));
  }
  return cells;
}

// The keys of every table row under the heading (`## …`) that names `name`. In a table two
// controllers share, a row whose meaning starts "`other`:" is the other one's.
std::set<std::string> DocumentedControllerKeys(const std::string& doc, const std::string& name) {
  std::set<std::string> keys;
  std::istringstream lines(doc);
  std::string line;
  bool inside = false;
  while (std::getline(lines, line)) {
    if (line.rfind("## ", 0) == 0) inside = line.find("`" + name + "`") != std::string::npos;
    if (!inside || line.rfind("| `", 0) != 0) continue;
    const std::vector<std::string> cells = Cells(line);
    const std::string& meaning = cells.at(2);
    const size_t owner_end = meaning.find("`:");
    if (!meaning.empty() && meaning[0] == '`' && owner_end != std::string::npos && meaning.substr(1, owner_end - 1) != name) continue;
    for (const auto& word : CodeWords(cells[0])) keys.insert(word);
  }
  // "phi1 … phi4" stands for the four regressor keys.
  if (keys.count("phi1") && keys.count("phi4")) keys.insert({"phi2", "phi3"});
  return keys;
}

TEST(DocumentedKeysTest, EveryControllersTableListsTheKeysTheRegistryTakes) {
  const std::string doc = Slurp(SourcePath("docs/controllers.md"));
  for (const ControllerEntry& entry : ControllerRegistry()) {
    const std::set<std::string> registry(entry.keys.begin(), entry.keys.end());
    EXPECT_EQ(DocumentedControllerKeys(doc, entry.name), registry) << entry.name;
  }
}

}  // namespace
}  // namespace ppcbed
