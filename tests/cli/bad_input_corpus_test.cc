// The adversarial corpus (issue 17) as a table: each case a command, the exit code it must
// give and the words its message must contain — the classes that were failures or misleading,
// and ones that already worked, so they stay working. {E3}, {E2}, {MSD} name shipped scenarios;
// {OUT} a fresh output folder; {F:name} a fixture file written by the test.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "corpus_runner.h"

namespace ppcbed {
namespace {

namespace fs = std::filesystem;
using testing::SourcePath;

using Case = testing::CorpusCase;

const std::map<std::string, std::string>& Fixtures() {
  static const std::map<std::string, std::string> fixtures = {
      {"dup_top", "model: MODEL\nduration: 1\nduration: 2\ncontroller: {name: pid, kp: 1}\n"},
      {"dup_nested", "model: MODEL\nduration: 1\ninitial:\n  x1: 0.1\n  x1: 0.2\ncontroller: {name: pid, kp: 1}\n"},
      {"dup_controller", "model: MODEL\nduration: 1\ncontroller:\n  name: pid\n  kp: 1\n  kp: 2\n"},
      {"not_a_map", "- 1\n- 2\n"},
      {"syntax", "model: [unclosed\n"},
      {"minimal", "model: MODEL\nduration: 1\ncontroller: {name: pid, kp: 10}\n"},
      {"bad_league", "rule: none\ntasks:\n  t:\n    controllers: [sappc]\n    grid: [initial.x1=0]\n    sets: [spec.type=paper]\n"},
      {"bad_expression", "engine: ode\nduration: 1\node:\n  phi2: [\"sin(x1\", x2]\n  phi1: [0, 0]\n  theta: [1, 1]\n"
                         "controller: {name: pid, kp: 1}\n"},
  };
  return fixtures;
}

std::vector<Case> Corpus() {
  return {
      // Counts that overflowed: refused before any conversion, naming the key.
      {"run {E3} --out {OUT} --set duration=1e19", 2, {"duration", "control updates", "outputs.max_control_updates"}},
      {"run {E3} --out {OUT} --set duration=1e308", 2, {"duration", "control updates"}},
      {"run {E3} --out {OUT} --set duration=3e9", 2, {"duration", "MB", "raise outputs.max_control_updates"}},
      {"run {E3} --out {OUT} --set physics.timestep=1e-300", 2, {"physics.timestep", "at most 1e9"}},
      {"run {E3} --out {OUT} --set outputs.max_control_updates=0", 2, {"outputs.max_control_updates", "positive"}},
      {"sweep {E2} --grid initial.x1=0:1:3 --shard 1/99999999999999999999 --out {OUT}", 2, {"--shard", "1000000"}},
      {"sweep {E2} --grid initial.x1=0:1:3 --shard 0/3 --out {OUT}", 2, {"--shard", "1 <= i <= N"}},
      {"sweep {E2} --grid initial.x1=0:1:3 --shard 4/3 --out {OUT}", 2, {"--shard"}},
      // Unbounded work: limits stated up front.
      {"sweep {E2} --grid initial.x1=0:1:10000000 --out {OUT}", 2, {"--grid", "runs in this shard", "--shard"}},
      {"sweep {E2} --grid initial.x1=0:1:3 --threads 3000 --out {OUT}", 2, {"--threads 3000", "per core"}},
      {"sweep {E2} --grid initial.x1=0:1:1e8 --out {OUT}", 2, {"--grid", "whole count"}},
      // Silent acceptance, now refused.
      {"run {F:dup_top} --out {OUT}", 2, {"dup_top.yaml:3", "duration: given twice", "first at line 2"}},
      {"run {F:dup_nested} --out {OUT}", 2, {"dup_nested.yaml:5", "initial.x1: given twice"}},
      {"run {F:dup_controller} --out {OUT}", 2, {"controller.kp: given twice"}},
      {"sweep {E2} --grid initial.x1=1,2 --grid initial.x1=3 --out {OUT}", 2, {"initial.x1", "has an axis already"}},
      {"run {E3} --video --fps 0 --out {OUT}", 2, {"--fps 0", "[1, 240]"}},
      {"run {E3} --video --fps 1e-300 --out {OUT}", 2, {"--fps", "[1, 240]"}},
      {"run {E3} --video --fps 500 --out {OUT}", 2, {"--fps 500"}},
      {"run {E3} --out {OUT} --set video.fps=0", 2, {"video.fps", "[1, 240]"}},
      {"run {E2} --out {OUT} --set ode.input_limit=.inf", 2, {"controller.saturation", "ode.input_limit is .inf"}},
      // A bad value is reported at its own key, not as an "unknown key" after it.
      {"run {E3} --out {OUT} --set controller.psi_inf=abc", 2, {"controller.psi_inf", "expected a number"}},
      {"run {E3} --out {OUT} --set controller.gamma=abc", 2, {"controller.gamma"}},
      {"run {E3} --out {OUT} --set controller.theta_max=[1]", 2, {"controller.theta_max", "expected a number"}},
      {"run {E3} --out {OUT} --set controller.lambda=x", 2, {"controller.lambda", "expected a number"}},
      {"run {E3} --out {OUT} --set controller.rho1=.nan", 2, {"controller.rho1"}},
      {"run {E3} --out {OUT} --set controller.c=[1,x]", 2, {"controller.c", "entry 2 is not a number"}},
      {"run {E3} --out {OUT} --set controller.phi2=5", 2, {"controller.phi2", "expected a list with one entry per parameter"}},
      {"run {MSD} --out {OUT} --set controller.kp=abc", 2, {"controller.kp", "expected a number"}},
      {"run {E3} --out {OUT} --set controller.gamma=.inf", 2, {"controller.gamma", "finite"}},
      // A finite but absurd Γ is accepted (it is symmetric and positive definite) and the run
      // says what happened: θ̂̇ overflows at the first update.
      {"run {E3} --out {OUT} --set controller.gamma=1e308", 4, {"diverged", "not finite"}},
      {"run {E3} --out {OUT} --set controller.psi_innf=0.1", 2, {"controller.psi_innf", "unknown key", "psi_inf"}},
      {"run {MSD} --out {OUT} --set controller.kpp=1", 2, {"controller.kpp", "unknown key", "kp"}},
      {"frobnicate", 2, {"unknown command 'frobnicate'", "commands: run"}},
      {"swep", 2, {"unknown command 'swep'", "did you mean 'sweep'"}},
      // Ranges and types that already worked.
      {"run {E3} --out {OUT} --set controller.psi_inf=1.5", 2, {"controller.psi_inf", "(0, 1)", "1.5"}},
      {"run {E3} --out {OUT} --set controller.psi_inf=0", 2, {"controller.psi_inf"}},
      {"run {E3} --out {OUT} --set controller.c=[20,-1]", 2, {"controller.c", "c2 must be positive", "-1"}},
      {"run {E3} --out {OUT} --set controller.c=[20]", 2, {"controller.c", "needs 2 gains"}},
      {"run {E3} --out {OUT} --set controller.gamma=[[1,0],[0,-2]]", 2, {"controller.gamma", "positive definite"}},
      {"run {E3} --out {OUT} --set controller.gamma=[[1,0.5],[0,1]]", 2, {"controller.gamma", "symmetric"}},
      {"run {E3} --out {OUT} --set controller.theta_max=-2", 2, {"controller.theta_max", "-2"}},
      {"run {E3} --out {OUT} --set controller.theta_hat0=[8,8]", 2, {"controller.theta_hat0", "has norm"}},
      {"run {E3} --out {OUT} --set controller.rho1=0", 2, {"controller.rho1", "positive"}},
      {"run {E3} --out {OUT} --set controller.eps0=-1", 2, {"controller.eps0"}},
      {"run {E3} --out {OUT} --set controller.lambda=0", 2, {"controller.lambda", "positive"}},
      {"run {E3} --out {OUT} --set controller.psi_form=exact", 2, {"controller.psi_form", "rate, literal"}},
      {"run {E3} --out {OUT} --set controller.adaptation_term=raw", 2, {"controller.adaptation_term", "projected, table"}},
      {"run {E3} --out {OUT} --set controller.delta_update=rk4", 2, {"controller.delta_update", "exponential, euler"}},
      {"run {E3} --out {OUT} --set controller.name=pdd", 2, {"controller.name", "did you mean 'pid'"}},
      {"run {E3} --out {OUT} --set controller.saturation=maybe", 2, {"controller.saturation", "true or false"}},
      {"run {E3} --out {OUT} --set duration=-1", 2, {"duration", "positive", "-1"}},
      {"run {E3} --out {OUT} --set duration=abc", 2, {"duration", "expected a number"}},
      {"run {E3} --out {OUT} --set initial.x1=.inf", 2, {"initial.x1", "finite"}},
      {"run {E3} --out {OUT} --set initial.x3=1", 2, {"initial.x3", "the plant has order 2", "x3 does not exist"}},
      {"run {E3} --out {OUT} --set initial.x5=1", 2, {"initial.x5", "unknown key"}},
      {"run {N3} --out {OUT} --set initial.x4=1", 2, {"initial.x4", "order 3", "x4 does not exist"}},
      // Regressors: the entry and the character of a bad expression, strict feedback, order.
      {"run {F:bad_expression} --out {OUT}", 2, {"bad_expression.yaml:4:", "ode.phi2", "entry 1", "at character 7", "expected ')'"}},
      {"run {N3} --out {OUT} --set 'controller.phi2=[sin(x1), x2, cosh(x]'", 2, {"controller.phi2", "entry 3", "at character 6"}},
      {"run {N3} --out {OUT} --set 'controller.phi2=[sin(x1), x3, 0]'", 2, {"controller.phi2", "reads x3", "strict-feedback"}},
      {"run {N3} --out {OUT} --set 'ode.phi1=[x2, 0, 0]'", 2, {"ode.phi1", "reads x2", "strict-feedback"}},
      {"run {N3} --out {OUT} --set 'ode.phi2=[sin(x1), x2]'", 2, {"ode.phi2", "one entry (or matrix row) per parameter", "got 2"}},
      {"run {N3} --out {OUT} --set 'controller.phi3=[0, x3]'", 2, {"controller.phi3", "must have 3 entries like phi1"}},
      {"run {E3} --out {OUT} --set 'controller.phi3=[x3, x3]'", 2, {"controller.phi3", "the plant has order 2"}},
      {"run {N3} --out {OUT} --set 'controller.phi2=[sine(x1), x2, 0]'", 2, {"controller.phi2", "unknown name 'sine'"}},
      {"run {N3} --out {OUT} --set controller.input_gain=-1", 2, {"controller.input_gain", "positive", "-1"}},
      {"run {N3} --out {OUT} --set 'controller.phi2=[.inf, x2, 0]'", 2, {"controller.phi2", "entry 1 must be finite"}},
      {"run {N3} --out {OUT} --set 'controller.phi2=[.nan, x2, 0]'", 2, {"controller.phi2", "entry 1", "malformed number"}},
      {"run {N3} --out {OUT} --set ode.input_gain=0", 2, {"ode.input_gain", "positive"}},
      {"run {E2} --out {OUT} --set ode.phi3=[0]", 2, {"controller", "phi3"}},
      // The field's controllers and the yardstick, by key.
      {"run {E3} --out {OUT} --set 'controller={name: lcppc, k: [2], rho0: [1.5, 5], rho_inf: [0.01, 0.5], decay: [1, 1]}'", 2,
       {"controller.k", "one value per level, 2 for this plant (got 1)"}},
      {"run {E3} --out {OUT} --set 'controller={name: lcppc, k: [2, 20], rho0: [1.5, 5], rho_inf: [2, 0.5], decay: [1, 1]}'", 2,
       {"controller.rho_inf", "entry 1 must be below rho0's"}},
      {"run {E3} --out {OUT} --set 'controller={name: funnel, gain: -1, psi0: [1.5, 5], psi_inf: [0.01, 0.5], decay: [1, 1]}'", 2,
       {"controller.gain", "positive", "-1"}},
      {"run {N3} --out {OUT} --set 'controller={name: funnel, gain: 1, psi0: [1, 1], psi_inf: [0.1, 0.1, 0.1], decay: [1, 1, 1]}'", 2,
       {"controller.psi0", "one value per level, 3 for this plant", "got 2"}},
      {"run {E3} --out {OUT} --set 'controller={name: pid, kp: 900, ki: 1, anti_windup: back_calculation}'", 2,
       {"controller.tracking_time", "missing"}},
      {"run {E3} --out {OUT} --set spec.type=exponential --set spec.rho0=1", 2, {"spec.rho_inf", "required"}},
      {"run {E3} --out {OUT} --set spec.type=paper --set spec.delta=3 --set spec.psi_inf=2", 2, {"spec.psi_inf", "(0, 1)"}},
      {"league {F:bad_league} --out {OUT}", 2, {"bad_league.yaml:4:", "tasks.t.scenario", "required value is missing"}},
      // Stressors: by key, with the plant's order and the engine in view.
      {"run {E3} --out {OUT} --set sensors.noise_std.x3=0.1", 2, {"sensors.noise_std.x3", "the plant has order 2"}},
      {"run {E3} --out {OUT} --set sensors.quantum.x1=-0.001", 2, {"sensors.quantum.x1", ">= 0", "-0.001"}},
      {"run {E3} --out {OUT} --set sensors.noise_std.x1=.inf", 2, {"sensors.noise_std.x1", "finite"}},
      {"run {E3} --out {OUT} --set sensors.delay=-1", 2, {"sensors.delay", ">= 0"}},
      {"run {E3} --out {OUT} --set sensors.delay=1.5", 2, {"sensors.delay"}},
      {"run {E3} --out {OUT} --set sensors.noise_std=0.1", 2, {"sensors.noise_std"}},
      {"run {E3} --out {OUT} --set sensors.sigma=0.1", 2, {"sensors.sigma", "unknown key"}},
      {"run {E3} --out {OUT} --set actuator.effectiveness=1.5", 2, {"actuator.effectiveness", "[0, 1]"}},
      {"run {E3} --out {OUT} --set actuator.rate_limit=0", 2, {"actuator.rate_limit", "> 0 or .inf"}},
      {"run {E3} --out {OUT} --set actuator.delay=-3", 2, {"actuator.delay", ">= 0"}},
      {"run {E2} --out {OUT} --set ode.continuous=true --set actuator.delay=1", 2, {"actuator", "continuous-time loop"}},
      {"run {E3} --out {OUT} --set parameter_change.field=theta", 2, {"parameter_change.field", "body_mass"}},
      {"run {E3} --out {OUT} --set parameter_change.field=body_mass", 2, {"parameter_change.name", "names the body"}},
      {"run {E3} --out {OUT} --set parameter_change.field=body_mass --set parameter_change.name=payload", 2,
       {"parameter_change.name", "no body named 'payload'"}},
      {"run {E3} --out {OUT} --set parameter_change.factor=2", 2, {"parameter_change.field", "required"}},
      {"run {E2} --out {OUT} --set parameter_change.field=theta --set parameter_change.index=3", 2,
       {"parameter_change.index", "must be 1 …", "got 3"}},
      {"run {E2} --out {OUT} --set parameter_change.field=body_mass", 2, {"parameter_change.field", "theta, input_gain"}},
      {"run {E3} --out {OUT} --set plant.joint2=slide", 2, {"plant", "another joint"}},
      {"run {E3} --out {OUT} --set control_period=0.0015", 2, {"control_period", "whole multiple"}},
      {"run {E3} --out {OUT} --set control_period=10", 2, {"control_period", "longer than the duration"}},
      {"run {E3} --out {OUT} --set physics.integrator=rk4", 2, {"physics.integrator", "did you mean 'RK4'"}},
      {"run {E3} --out {OUT} --set physics.timestep=0", 2, {"physics.timestep", "positive"}},
      {"run {E3} --out {OUT} --set engine=sim", 2, {"engine", "mujoco, ode"}},
      {"run {E3} --out {OUT} --set model=nonexistent.xml", 2, {"model"}},
      {"run {E3} --out {OUT} --set plant.input_limit=5", 2, {"plant.input_limit", "ctrlrange"}},
      {"run {E3} --out {OUT} --set ode.input_limit=25", 2, {"ode.input_limit", "is 25", "saturates at 20"}},
      {"run {E3} --out {OUT} --set plant.joint=hinge", 2, {"plant"}},
      {"run {E3} --out {OUT} --set reference.type=square", 2, {"reference.type", "none, constant, sinusoid"}},
      {"run {E3} --out {OUT} --set reference.a=.inf", 2, {"reference.a", "finite"}},
      {"run {E3} --out {OUT} --set outputs.settling_band=0", 2, {"outputs.settling_band", "positive"}},
      {"run {E3} --out {OUT} --set outputs.divergence_limit=-1", 2, {"outputs.divergence_limit"}},
      {"run {E3} --out {OUT} --set video.width=65", 2, {"video.width", "even"}},
      {"run {E3} --out {OUT} --set video.height=8000", 2, {"video.height", "4320"}},
      {"run {E3} --out {OUT} --set video.shadows=maybe", 2, {"video.shadows", "true or false"}},
      {"run {E3} --out {OUT} --set ode.abs_tol=0", 2, {"ode.abs_tol"}},
      {"run {E2} --out {OUT} --set ode.theta=[]", 2, {"ode.theta", "at least one parameter"}},
      {"run {E2} --out {OUT} --set ode.phi1=[[1,1]]", 2, {"ode.phi1", "strict-feedback"}},
      {"run {E2} --out {OUT} --set ode.integrator=rk45", 2, {"ode.integrator", "dopri5, cvode"}},
      {"run {E2} --out {OUT} --set physics.timestep=0.001", 2, {"physics", "engine mujoco only"}},
      {"run {E3} --out {OUT} --set =1", 2, {"--set", "key=value"}},
      {"run {E3} --out {OUT} --set duration", 2, {"--set duration", "key=value"}},
      {"run {E3} --out {OUT} --set a..b=1", 2, {"empty key component"}},
      {"run {E3} --out {OUT} --set duration.x=1", 2, {"duration", "is a value, not a section"}},
      {"run {E3} --out {OUT} --set 'controller.c=[1,'", 2, {"controller.c", "not valid YAML"}},
      {"run {E3} --out {OUT} --set 'controller={a: 1}'", 2, {"--set controller", "controller.name", "missing"}},
      {"run {F:not_a_map} --out {OUT}", 2, {"must be a mapping"}},
      {"run {F:syntax} --out {OUT}", 2, {"syntax.yaml:", "YAML syntax error"}},
      {"run /nonexistent/scenario.yaml --out {OUT}", 2, {"/nonexistent/scenario.yaml", "does not exist"}},
      {"run {E3}", 2, {"--out"}},
      {"run {E3} --out {OUT} --video --video-size 100", 2, {"--video-size 100", "WIDTHxHEIGHT"}},
      {"run {E3} --out {OUT} --video-size 1280x720", 2, {"--video-size requires --video"}},
      {"run {E3} --out {OUT} --video-size 1281x720 --video", 2, {"video.width", "even"}},
      {"sweep {E2} --grid initial.x9=1,2 --out {OUT}", 2, {"--grid initial.x9", "unknown key", "initial.x1"}},
      {"sweep {E2} --grid initial.x1 --out {OUT}", 2, {"--grid initial.x1", "key=a:b:n"}},
      {"sweep {E2} --grid initial.x1=0:1 --out {OUT}", 2, {"--grid", "a:b:n"}},
      {"sweep {E2} --grid initial.x1=0:1:0 --out {OUT}", 2, {"--grid", "whole count"}},
      {"sweep {E2} --grid initial.x1=1,,2 --out {OUT}", 2, {"--grid", "empty value"}},
      {"sweep {E2} --grid initial.x1=0:1:2 --controllers sappc,nope --out {OUT}", 2, {"nope"}},
      {"sweep-merge {OUT}/missing --out {OUT}/merged", 2, {"missing"}},
      {"plot /nonexistent/run", 2, {"/nonexistent/run"}},
      {"table /nonexistent/run", 2, {"/nonexistent/run"}},
      {"compare {E3} /nonexistent.yaml --out {OUT}", 2, {"/nonexistent.yaml"}},
      {"compare {E3} --out {OUT}", 2, {"scenarios"}},
      {"paper --out {OUT} --scenarios /nonexistent", 2, {"/nonexistent"}},
      // Runs that end badly report it in their exit code.
      {"run {E3} --out {OUT} --set control_period=0.01 --set physics.timestep=0.01", 3, {"violated"}},
      {"run {E2} --out {OUT} --set initial.x1=5 --set controller.psi_form=literal", 6, {"unbounded", "reopened"}},
      {"run {E3} --out {OUT} --set controller.nonlinear_damping=true --set duration=1", 3, {"violated"}},
      {"run {E3} --out {OUT} --set duration=0.01", 0, {"ok"}},
      {"run {F:minimal} --out {OUT}", 0, {"ok"}},
  };
}

// In four shards (each case starts the executable, about 0.3 s of dynamic loading), so that
// ctest -j can spread them.
class BadInputCorpusShard : public ::testing::TestWithParam<int> {};
constexpr int kShards = 4;

TEST_P(BadInputCorpusShard, EveryCaseExitsAsExpectedNamingTheCulprit) {
  std::map<std::string, std::string> fixtures;
  for (const auto& [name, text] : Fixtures()) {
    fixtures[name] = std::regex_replace(text, std::regex("MODEL"), SourcePath("models/msd.xml"));
  }
  const testing::CorpusRunner runner("corpus", fixtures);
  const std::vector<Case> corpus = Corpus();
  EXPECT_GE(corpus.size(), 100u);
  runner.RunShard(corpus, GetParam(), kShards);
}

INSTANTIATE_TEST_SUITE_P(Shards, BadInputCorpusShard, ::testing::Range(0, kShards));

}  // namespace
}  // namespace ppcbed
