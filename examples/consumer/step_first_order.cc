// Builds a scenario in code — the paper's E1 plant ẋ1 = θ x1 + u with θ = 1, here saturated at
// ū = 3 — and runs the self-adjusting PPC on it one control period at a time, printing the
// state every second and the run's summary at the end. Exit 0 when the run kept its funnel.
#include <yaml-cpp/yaml.h>

#include <cstdio>

#include "base/error.h"
#include "loop/sampled_loop.h"
#include "math/regressor.h"
#include "run/prepared_run.h"
#include "run/summary_json.h"

int main() {
  using namespace ppcbed;
  try {
    Scenario scenario;
    scenario.engine = "ode";
    OdeScenario plant;
    plant.theta = {1.0};
    plant.phi[0] = Regressor::FromMatrix({{1.0}});  // φ1 = x1
    plant.input_limit = 3.0;
    scenario.ode = plant;
    scenario.x1 = 2.0;
    scenario.duration = 5.0;
    scenario.control_period = 0.001;

    YAML::Node controller = YAML::Load(
        "{name: sappc, c: [5], gamma: 1, psi_inf: 0.05, theta_max: 2, theta_hat0: [0], phi1: [[1]], rho1: 1}");
    PreparedRun run = PrepareRun(scenario, controller, "step_first_order");

    SampledLoop loop(*run.plant, *run.controller, run.options, nullptr);
    const long per_second = static_cast<long>(1.0 / loop.period() + 0.5);
    while (!loop.done()) {
      if (loop.update() % per_second == 0) {
        std::printf("t = %.0f s  x1 = %+.6f  v = %+.4f\n", loop.time(), loop.state()[0], loop.output().v);
      }
      loop.Step();
    }
    const RunMetrics metrics = loop.Finish();
    std::printf("%s\n", SummaryJson(run, metrics, 0.0, nullptr).c_str());
    return metrics.status == RunStatus::kOk ? 0 : 3;
  } catch (const Error& error) {
    std::fprintf(stderr, "step_first_order: %s error: %s\n", ToString(error.kind()), error.what());
    return 2;
  }
}
