// From a scenario file to a ready-to-run closed loop: the model loaded and overridden, the
// plant bound, the controller built, and the resolved scenario text.
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "controller.h"
#include "model_cache.h"
#include "mujoco_handles.h"
#include "mujoco_plant.h"
#include "scenario.h"
#include "simulation.h"

namespace ppcbed {

struct PreparedRun {
  std::string scenario_file;
  Scenario scenario;
  SharedModel model;  // engine mujoco: the compiled model (shared within a sweep)
  std::unique_ptr<Plant> plant;
  OdePlant* ode_plant = nullptr;  // set for engine ode (owned by `plant`)
  std::unique_ptr<Controller> controller;
  std::string controller_name;
  SimulationOptions options;
  std::string resolved_yaml;  // scenario.resolved.yaml
};

// Throws ConfigError (scenario problems, with file/key/line) or MujocoError (model problems).
// With a `cache`, runs of the same model and physics share one compiled mjModel.
PreparedRun PrepareRun(const std::string& scenario_file, const std::vector<std::string>& overrides,
                       ModelCache* cache = nullptr);

// The `controller:` section of `root` built for a plant of order `plant_order`, then every key
// of the scenario checked as used. Throws ConfigError.
std::unique_ptr<Controller> MakeScenarioController(YamlSection& root, int plant_order);

// Runs the prepared closed loop with the engine and mode the scenario names (sampled loop, or
// the continuous-time loop for `ode.continuous: true`).
RunMetrics SimulatePrepared(PreparedRun& run, TraceSink* trace, const std::atomic<bool>* stop = nullptr);

}  // namespace ppcbed
