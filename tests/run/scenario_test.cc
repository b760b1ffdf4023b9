#include "run/scenario.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "test_support.h"

namespace ppcbed {
namespace {

class ScenarioFileTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& text) {
    if (dir_.empty()) dir_ = testing::TempOut("scenario");
    std::filesystem::create_directories(dir_);
    path_ = (dir_ / (std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".yaml")).string();
    std::ofstream(path_) << text;
    return path_;
  }
  Scenario Parse(const std::string& text, const std::vector<std::string>& sets = {}) {
    ScenarioDocument doc = LoadScenarioDocument(Write(text), sets);
    YamlSection root(doc.root, doc.origin, "");
    Scenario s = ParseScenario(root);
    root.Section("controller");
    root.RejectUnknownKeys();
    return s;
  }
  std::string ErrorOf(const std::string& text, const std::vector<std::string>& sets = {}) {
    try {
      Parse(text, sets);
    } catch (const ConfigError& error) {
      return error.what();
    }
    return "";
  }
  std::filesystem::path dir_;
  std::string path_;
};

constexpr const char* kMinimal = "model: m.xml\nduration: 2\ncontroller: {name: pid}\n";

TEST_F(ScenarioFileTest, MinimalScenarioGetsDefaultsAndAModelPathBesideTheFile) {
  const Scenario s = Parse(kMinimal);
  EXPECT_EQ(s.engine, "mujoco");
  EXPECT_EQ(s.duration, 2.0);
  EXPECT_EQ(s.x1, 0.0);
  EXPECT_EQ(s.reference.type, "constant");
  EXPECT_EQ(s.disturbance.type, "none");
  EXPECT_EQ(std::filesystem::path(s.model), std::filesystem::path(path_).parent_path() / "m.xml");
}

TEST_F(ScenarioFileTest, SetOverridesAnyKeyAndCreatesSections) {
  const Scenario s = Parse(kMinimal, {"initial.x1=0.3", "duration=7", "reference.type=sinusoid", "reference.a=2",
                                      "reference.omega=3"});
  EXPECT_EQ(s.x1, 0.3);
  EXPECT_EQ(s.duration, 7.0);
  EXPECT_EQ(s.reference.a, 2.0);
}

TEST_F(ScenarioFileTest, ErrorsNameFileKeyAndLine) {
  EXPECT_NE(ErrorOf("model: m.xml\nduration: 2\ninitial:\n  x5: 1\ncontroller: {name: pid}\n")
                .find(":4: initial.x5: unknown key"),
            std::string::npos);
  EXPECT_NE(ErrorOf("model: m.xml\nduration: -1\ncontroller: {name: pid}\n").find(":2: duration: must be a positive"),
            std::string::npos);
  EXPECT_NE(ErrorOf("model: m.xml\nduration: two\ncontroller: {name: pid}\n").find(":2: duration: expected a number"),
            std::string::npos);
  EXPECT_NE(ErrorOf("model: m.xml\ncontroller: {name: pid}\n").find("duration: required"), std::string::npos);
  EXPECT_NE(ErrorOf("model: m.xml\nduration: 1\ndurration: 2\ncontroller: {name: pid}\n").find("did you mean 'duration'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("model: m.xml\nduration: [1\n").find(": YAML syntax error"), std::string::npos);
  // Found by the fuzzer (fuzz/regressions/empty_model_path): a tag with no value is an empty path.
  EXPECT_NE(ErrorOf("model: !.xml\nduration: 2\ncontroller: {name: pid}\n").find(":1: model: must name an MJCF file"),
            std::string::npos);
  EXPECT_NE(ErrorOf("model: m.xml\nduration: 1\nreference: {type: sinusoid, a: 1, omega: 1, value: 3}\ncontroller: {name: pid}\n")
                .find("reference.value: unknown key"),
            std::string::npos);
}

TEST_F(ScenarioFileTest, BadSetIsReportedAsSet) {
  EXPECT_NE(ErrorOf(kMinimal, {"initial.x9=1"}).find("--set initial.x9: initial.x9: unknown key"), std::string::npos);
  EXPECT_NE(ErrorOf(kMinimal, {"duration=0"}).find("--set duration: duration: must be a positive"), std::string::npos);
  EXPECT_NE(ErrorOf(kMinimal, {"novalue"}).find("expected key=value"), std::string::npos);
  EXPECT_NE(ErrorOf(kMinimal, {"duration.x=1"}).find("'duration' is a value, not a section"), std::string::npos);
}

TEST(ScenarioTest, MissingFileIsNamed) {
  try {
    LoadScenarioDocument("/nonexistent/s.yaml", {});
    FAIL();
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/s.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace ppcbed
