// Each scenario field is listed once (scenario_fields.h) and walked by two visitors: the YAML
// reader and Scenario::Validate. A bad value must be refused by both, under the same key and
// with the same problem, so a scenario built in code is held to the file's rules.
#include "run/scenario_fields.h"

#include <gtest/gtest.h>

#include <functional>

#include "run/scenario_checker.h"

namespace ppcbed {
namespace {

struct BadValue {
  std::string set;                          // --set override applied to a valid file
  std::function<void(Scenario*)> corrupt;  // the same value written into a parsed Scenario
  std::string key, problem;
};

std::string ReaderError(const std::string& text, const std::string& set) {
  try {
    ScenarioDocument doc = ScenarioDocumentFromText(text, "s.yaml", {set});
    YamlSection root(doc.root, doc.origin, "");
    ParseScenario(root);
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "";
}

Scenario Valid(const std::string& text) {
  ScenarioDocument doc = ScenarioDocumentFromText(text, "s.yaml", {});
  YamlSection root(doc.root, doc.origin, "");
  return ParseScenario(root);
}

constexpr const char* kMujoco = "model: m.xml\nduration: 2\n";
constexpr const char* kOde = "engine: ode\nduration: 2\node: {theta: [1], phi1: [[1, 0]], phi2: [[0, 1]]}\n";

std::vector<BadValue> MujocoCases() {
  return {
      {"duration=-1", [](Scenario* s) { s->duration = -1; }, "duration", "must be a positive number (got -1)"},
      {"initial.x1=.inf", [](Scenario* s) { s->x1 = INFINITY; }, "initial.x1", "must be finite (got inf)"},
      {"physics.timestep=0", [](Scenario* s) { s->timestep = 0.0; }, "physics.timestep", "must be a positive number (got 0)"},
      {"physics.integrator=rk4", [](Scenario* s) { s->integrator = "rk4"; }, "physics.integrator", "'rk4' is not one of Euler, RK4, implicit"},
      {"control_period=5", [](Scenario* s) { s->control_period = 5.0; }, "control_period", "is longer than the duration (5 s > 2 s)"},
      {"plant.input_limit=-3", [](Scenario* s) { s->input_limit = -3.0; }, "plant.input_limit", "must be a positive number (got -3)"},
      {"outputs.settling_band=0", [](Scenario* s) { s->settling_band = 0; }, "outputs.settling_band", "must be a positive number (got 0)"},
      {"outputs.divergence_limit=-1", [](Scenario* s) { s->divergence_limit = -1; }, "outputs.divergence_limit", "must be a positive number (got -1)"},
      {"reference.value=.inf", [](Scenario* s) { s->reference.value = INFINITY; }, "reference.value", "must be finite (got inf)"},
      {"video.width=65", [](Scenario* s) { s->video.width = 65; }, "video.width", "must be an even number of pixels from 64 to 7680 (got 65); H.264 with 4:2:0 chroma needs even sizes"},
      {"video.height=8000", [](Scenario* s) { s->video.height = 8000; }, "video.height", "must be an even number of pixels from 64 to 4320 (got 8000); H.264 with 4:2:0 chroma needs even sizes"},
      {"video.fps=0", [](Scenario* s) { s->video.fps = 0; }, "video.fps", "must be in [1, 240] frames per second (got 0)"},
      {"engine=sim", [](Scenario* s) { s->engine = "sim"; }, "engine", "'sim' is not one of mujoco, ode"},
  };
}

std::vector<BadValue> OdeCases() {
  return {
      {"ode.input_limit=0", [](Scenario* s) { s->ode->input_limit = 0; }, "ode.input_limit", "must be > 0 or .inf (got 0)"},
      {"ode.abs_tol=-1e-9", [](Scenario* s) { s->ode->abs_tol = -1e-9; }, "ode.abs_tol", "must be > 0 (got -1e-09)"},
      {"ode.phi1=[[1, 1]]", [](Scenario* s) { s->ode->phi[0] = Regressor::FromMatrix({{1, 1}}); }, "ode.phi1",
       "entry 1 (\"1*x1 + 1*x2\") reads x2, but phi1 may read x1 … x1 only (strict-feedback form)"},
      {"ode.phi2=[[0, 1], [1, 0]]", [](Scenario* s) { s->ode->phi[1] = Regressor::FromMatrix({{0, 1}, {1, 0}}); },
       "ode.phi2", "must have one entry (or matrix row) per parameter in theta (1), got 2"},
      {"ode.phi2=['x3']", [](Scenario* s) { s->ode->phi[1] = Regressor({Expression::Parse("x3")}); }, "ode.phi2",
       "entry 1 (\"x3\") reads x3, but phi2 may read x1 … x2 only (strict-feedback form)"},
      {"ode.input_gain=0", [](Scenario* s) { s->ode->input_gain = 0; }, "ode.input_gain", "must be a positive number (got 0)"},
      {"ode.theta=[]", [](Scenario* s) { s->ode->theta.clear(); }, "ode.theta", "needs at least one parameter"},
      {"ode.integrator=rk45", [](Scenario* s) { s->ode->integrator = "rk45"; }, "ode.integrator", "'rk45' is not one of dopri5, cvode"},
  };
}

void ExpectBothRefuse(const std::string& text, const BadValue& bad) {
  SCOPED_TRACE(bad.set);
  const std::string read = ReaderError(text, bad.set);
  EXPECT_NE(read.find(bad.key + ": " + bad.problem), std::string::npos) << read;
  Scenario s = Valid(text);
  bad.corrupt(&s);
  try {
    s.Validate();
    ADD_FAILURE() << "Validate accepted " << bad.set;
  } catch (const ParameterError& error) {
    EXPECT_EQ(error.key(), bad.key);
    EXPECT_EQ(error.problem(), bad.problem);
  }
}

TEST(ScenarioFieldsTest, ReaderAndValidateRefuseTheSameValuesWithTheSameWords) {
  for (const BadValue& bad : MujocoCases()) ExpectBothRefuse(kMujoco, bad);
  for (const BadValue& bad : OdeCases()) ExpectBothRefuse(kOde, bad);
}

TEST(ScenarioFieldsTest, ParsedScenariosPassValidate) {
  EXPECT_NO_THROW(Valid(kMujoco).Validate());
  EXPECT_NO_THROW(Valid(kOde).Validate());
}

TEST(ScenarioFieldsTest, ValidateRequiresTheEnginesInputs) {
  Scenario s = Valid(kOde);
  s.ode.reset();
  try {
    s.Validate();
    ADD_FAILURE();
  } catch (const ParameterError& error) {
    EXPECT_EQ(error.key(), "ode");
  }
  Scenario m;
  m.duration = 1;
  try {
    m.Validate();
    ADD_FAILURE();
  } catch (const ParameterError& error) {
    EXPECT_EQ(error.key(), "model");
  }
}

TEST(ScenarioFieldsTest, VideoValidateNamesItsSection) {
  VideoScenario video;
  video.fps = 500;
  try {
    video.Validate();
    ADD_FAILURE();
  } catch (const ParameterError& error) {
    EXPECT_EQ(error.key(), "video.fps");
  }
}

}  // namespace
}  // namespace ppcbed
