// Replays the fuzz corpus (fuzz/corpus/) and every input the fuzzer ever crashed on
// (fuzz/regressions/) through the fuzz target's code: each ends in success or a ConfigError.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/config_error.h"
#include "base/input_error.h"
#include "reader_input.h"
#include "scenario_input.h"
#include "test_support.h"

namespace ppcbed {
namespace {

TEST(ScenarioFuzzRegressionsTest, EveryStoredInputEndsInSuccessOrAConfigError) {
  int replayed = 0;
  for (const char* folder : {"fuzz/corpus", "fuzz/regressions"}) {
    for (const auto& entry : std::filesystem::directory_iterator(testing::SourcePath(folder))) {
      if (!entry.is_regular_file() || entry.path().filename() == "README.md") continue;
      std::ifstream in(entry.path(), std::ios::binary);
      std::stringstream text;
      text << in.rdbuf();
      try {
        ParseScenarioInput(text.str());
      } catch (const ConfigError&) {
      } catch (const std::exception& error) {
        ADD_FAILURE() << entry.path() << ": " << error.what();
      }
      ++replayed;
    }
  }
  EXPECT_GE(replayed, 11);
}

// The reader fuzz target's corpus (fuzz/reader_corpus/): a damaged trace, sweep or summary ends
// in an InputError, an intact one in success.
TEST(ReaderFuzzRegressionsTest, EveryStoredInputEndsInSuccessOrAnInputError) {
  int replayed = 0, refused = 0;
  for (const auto& entry : std::filesystem::directory_iterator(testing::SourcePath("fuzz/reader_corpus"))) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    try {
      ReadFileInput(text.str());
    } catch (const InputError&) {
      ++refused;
    } catch (const std::exception& error) {
      ADD_FAILURE() << entry.path() << ": " << error.what();
    }
    ++replayed;
  }
  EXPECT_GE(replayed, 5);
  EXPECT_EQ(refused, 2) << "trace_truncated and sweep_short_row are damaged, the others intact";
}

}  // namespace
}  // namespace ppcbed
