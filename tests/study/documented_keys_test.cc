// What the README documents equals what is written: the metric columns of sweep.csv (the one
// field list of study/sweep/sweep_rows.cc) and the keys of summary.json.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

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

}  // namespace
}  // namespace ppcbed
