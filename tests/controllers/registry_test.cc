// The registry's run-time entries (a binding's controllers): found by name like the built-in
// ones, their keys checked the same way, replaced and removed; built-in names are not taken.
#include "controllers/registry.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "base/config_error.h"
#include "controllers/classic/saturated_pid.h"

namespace ppcbed {
namespace {

ControllerEntry PdEntry(const std::string& name) {
  return {name, "a PD for the test", {"kp"}, [](YamlSection& p, int order) -> std::unique_ptr<Controller> {
            SaturatedPidParams params;
            params.kp = p.Double("kp");
            return std::make_unique<SaturatedPid>(params, order);
          }};
}

YamlSection SectionOf(const std::string& text) {
  auto origin = std::make_shared<YamlOrigin>();
  origin->file = "test.yaml";
  return YamlSection(YAML::Load(text), origin, "controller");
}

TEST(ControllerRegistryTest, ARunTimeEntryIsMadeByNameAndItsKeysAreChecked) {
  RegisterController(PdEntry("test_pd"));
  const auto names = [] {
    std::vector<std::string> n;
    for (const auto& e : ControllerRegistry()) n.push_back(e.name);
    return n;
  };
  EXPECT_EQ(names().back(), "test_pd");
  YamlSection good = SectionOf("{name: test_pd, kp: 4}");
  EXPECT_EQ(MakeController(good, 2)->name(), "pid");
  YamlSection misspelt = SectionOf("{name: test_pd, kq: 4}");
  try {
    MakeController(misspelt, 2);
    FAIL() << "kq was accepted";
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("controller.kq"), std::string::npos) << error.what();
  }
  RegisterController(PdEntry("test_pd"));  // again: replaced, not listed twice
  const std::vector<std::string> after = names();
  EXPECT_EQ(std::count(after.begin(), after.end(), "test_pd"), 1);
  EXPECT_TRUE(UnregisterController("test_pd"));
  EXPECT_FALSE(UnregisterController("test_pd"));
  YamlSection gone = SectionOf("{name: test_pd, kp: 4}");
  EXPECT_THROW(MakeController(gone, 2), ConfigError);
}

TEST(ControllerRegistryTest, BuiltInNamesAreNotTaken) {
  EXPECT_TRUE(IsBuiltInController("sappc"));
  EXPECT_FALSE(IsBuiltInController("test_pd"));
  EXPECT_THROW(RegisterController(PdEntry("pid")), std::invalid_argument);
  EXPECT_THROW(RegisterController(PdEntry("")), std::invalid_argument);
  EXPECT_FALSE(UnregisterController("pid"));
}

}  // namespace
}  // namespace ppcbed
