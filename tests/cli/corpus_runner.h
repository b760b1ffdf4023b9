// The machinery of the adversarial-corpus table tests (bad_input_corpus_test.cc, pass 2;
// adversarial_pass3_test.cc, pass 3): each case a command, the exit code it must give, the words
// its output must contain and, optionally, a path under {OUT} that must not exist afterwards.
// Placeholders: {E3}, {E2}, {MSD}, {N3} shipped scenarios; {OUT} a fresh output folder per case;
// {F:name} a fixture file (name with its extension, .yaml when none); {SRC} the source tree.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "test_support.h"

namespace ppcbed::testing {

struct CorpusCase {
  std::string args;
  int code;
  std::vector<std::string> words;
  std::string absent = "";  // relative to {OUT}: must not exist (work that must not have started)
  std::vector<std::string> unwanted = {};  // words the output must not contain (a wrong hint)
};

class CorpusRunner {
 public:
  // Writes every fixture (name → text, with {SRC} and the scenario placeholders expanded).
  CorpusRunner(const std::string& name, const std::map<std::string, std::string>& fixtures)
      : dir_(TempOut(name)) {
    std::filesystem::create_directories(dir_);
    for (const auto& [file, text] : fixtures) std::ofstream(FixturePath(file)) << Expand(text, -1);
  }

  std::string Expand(const std::string& args, int n) const {
    std::string s = args;
    const std::map<std::string, std::string> names = {
        {"{E3}", SourcePath("scenarios/paper/e3_sappc.yaml")},
        {"{E2}", SourcePath("scenarios/paper/e2_sappc.yaml")},
        {"{MSD}", SourcePath("scenarios/msd_pd.yaml")},
        {"{N3}", SourcePath("scenarios/higher_order/pendulum_lag_sappc.yaml")},
        {"{SRC}", SourcePath("")},
        {"{OUT}", Out(n).string()},
        {"{DIR}", dir_.string()},
    };
    for (const auto& [key, value] : names) {
      for (size_t at; (at = s.find(key)) != std::string::npos;) s.replace(at, key.size(), value);
    }
    for (size_t at; (at = s.find("{F:")) != std::string::npos;) {
      const size_t end = s.find('}', at);
      s.replace(at, end - at + 1, FixturePath(s.substr(at + 3, end - at - 3)).string());
    }
    return s;
  }

  // Runs every case whose index is `shard` modulo `shards`.
  void RunShard(const std::vector<CorpusCase>& corpus, int shard, int shards) const {
    for (size_t n = static_cast<size_t>(shard); n < corpus.size(); n += static_cast<size_t>(shards)) {
      const CorpusCase& c = corpus[n];
      const CommandResult r = RunPpcbed(Expand(c.args, static_cast<int>(n)));
      EXPECT_EQ(r.code, c.code) << c.args << "\n" << r.output;
      for (const auto& word : c.words) {
        EXPECT_NE(r.output.find(word), std::string::npos) << c.args << ": no '" << word << "' in\n" << r.output;
      }
      for (const auto& word : c.unwanted) {
        EXPECT_EQ(r.output.find(word), std::string::npos) << c.args << ": '" << word << "' in\n" << r.output;
      }
      if (!c.absent.empty()) {
        EXPECT_FALSE(std::filesystem::exists(Out(static_cast<int>(n)) / c.absent)) << c.args << ": " << c.absent;
      }
    }
  }

  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path Out(int n) const { return dir_ / ("out" + std::to_string(n)); }
  std::filesystem::path FixturePath(const std::string& name) const {
    return dir_ / (std::filesystem::path(name).has_extension() ? name : name + ".yaml");
  }
  std::filesystem::path dir_;
};

}  // namespace ppcbed::testing
