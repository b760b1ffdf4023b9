#include "config/yaml_section.h"

#include <gtest/gtest.h>

namespace ppcbed {
namespace {

YamlSection Section(const std::string& text, std::shared_ptr<YamlOrigin>* origin_out = nullptr) {
  auto origin = std::make_shared<YamlOrigin>();
  origin->file = "test.yaml";
  if (origin_out) *origin_out = origin;
  return YamlSection(YAML::Load(text), origin, "");
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "";
}

TEST(YamlSectionTest, ReadsTypedValuesAndRecordsDefaults) {
  YamlSection s = Section("a: 1.5\nb: 3\nc: true\nd: [1, 2]\ne: word\n");
  EXPECT_EQ(s.Double("a"), 1.5);
  EXPECT_EQ(s.Int("b"), 3);
  EXPECT_TRUE(s.Bool("c"));
  EXPECT_EQ(s.Vector("d"), (std::vector<double>{1, 2}));
  EXPECT_EQ(s.String("e"), "word");
  EXPECT_EQ(s.Double("missing", 0.25), 0.25);
  s.RejectUnknownKeys();
  EXPECT_EQ(s.Resolved()["missing"].as<std::string>(), "0.25");
}

TEST(YamlSectionTest, ANodeIsReadAsWrittenAndResolved) {
  YamlSection s = Section("m: {a: 1, b: [x, y]}\nnothing: null\n");
  const std::optional<YAML::Node> m = s.Node("m");
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ((*m)["b"][1].as<std::string>(), "y");
  EXPECT_FALSE(s.Node("absent").has_value());
  EXPECT_NE(ErrorOf([&] { s.Node("nothing"); }).find("nothing: has no value"), std::string::npos);
  EXPECT_EQ(s.Resolved()["m"]["a"].as<int>(), 1);
}

TEST(YamlSectionTest, ResolvedDoublesRoundTripExactly) {
  YamlSection s = Section("x: 0.1\n");
  const double x = s.Double("x");
  EXPECT_EQ(std::stod(s.Resolved()["x"].as<std::string>()), x);
  YamlSection t = Section("");
  const double third = t.Double("y", 1.0 / 3.0);
  EXPECT_EQ(std::stod(t.Resolved()["y"].as<std::string>()), third);
}

TEST(YamlSectionTest, UnknownKeyNamesFileLineAndNearestKnownKey) {
  YamlSection s = Section("kp: 1\n\nkdd: 2\n");
  s.Double("kp");
  s.Double("kd", 0.0);
  const std::string error = ErrorOf([&] { s.RejectUnknownKeys(); });
  EXPECT_NE(error.find("test.yaml:3"), std::string::npos) << error;
  EXPECT_NE(error.find("kdd: unknown key"), std::string::npos) << error;
  EXPECT_NE(error.find("did you mean 'kd'"), std::string::npos) << error;
}

TEST(YamlSectionTest, WrongTypeNamesKeyLineAndValue) {
  YamlSection s = Section("outer:\n  inner: abc\n");
  YamlSection outer = s.Section("outer");
  const std::string error = ErrorOf([&] { outer.Double("inner"); });
  EXPECT_NE(error.find("test.yaml:2: outer.inner: expected a number, got 'abc'"), std::string::npos) << error;
  EXPECT_NE(ErrorOf([&] { s.Double("outer"); }).find("got a mapping"), std::string::npos);
}

TEST(YamlSectionTest, MissingRequiredAndBadChoice) {
  YamlSection s = Section("mode: fsat\n");
  EXPECT_NE(ErrorOf([&] { s.Double("gain"); }).find("gain: required number is missing"), std::string::npos);
  const std::string error = ErrorOf([&] { s.String("mode", std::nullopt, {"fast", "slow"}); });
  EXPECT_NE(error.find("did you mean 'fast'"), std::string::npos) << error;
}

TEST(YamlSectionTest, MatrixAcceptsScalarTimesIdentityAndRows) {
  YamlSection s = Section("g: 2\nh: [[1, 0], [0, 3]]\nbad: [[1, 2]]\n");
  EXPECT_EQ(s.Matrix("g", 2), (std::vector<std::vector<double>>{{2, 0}, {0, 2}}));
  EXPECT_EQ(s.Matrix("h", 2), (std::vector<std::vector<double>>{{1, 0}, {0, 3}}));
  EXPECT_NE(ErrorOf([&] { s.Matrix("bad", 2); }).find("2x2"), std::string::npos);
}

TEST(YamlSectionTest, ParameterErrorIsLocatedAtItsKey) {
  YamlSection s = Section("a: 1\nb: -2\n");
  const std::string error = ErrorOf([&] { s.Rethrow(ParameterError("b", "must be positive (got -2)")); });
  EXPECT_EQ(error, "test.yaml:2: b: must be positive (got -2)");
}

TEST(YamlSectionTest, OverriddenKeysAreAttributedToSet) {
  std::shared_ptr<YamlOrigin> origin;
  YamlSection s = Section("c:\n  x: 1\n", &origin);
  origin->overridden["c.x"] = "--set";
  YamlSection c = s.Section("c");
  const std::string error = ErrorOf([&] { c.Rethrow(ParameterError("x", "bad")); });
  EXPECT_EQ(error, "--set c.x: c.x: bad");
}

TEST(NearestWordTest, SuggestsOnlyCloseWords) {
  EXPECT_EQ(NearestWord("psi_inff", {"psi_inf", "gamma"}), "psi_inf");
  EXPECT_EQ(NearestWord("zzzzzz", {"psi_inf", "gamma"}), "");
}

}  // namespace
}  // namespace ppcbed
