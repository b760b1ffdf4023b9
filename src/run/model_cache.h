// Compiled models shared between the runs of a sweep: one mjModel per (file, physics
// overrides), read-only once cached; each run still owns its mjData and controller state.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <mujoco/mujoco.h>

#include "run/scenario.h"

namespace ppcbed {

using SharedModel = std::shared_ptr<const mjModel>;

// Loads `s.model` and applies the scenario's physics overrides. Throws MujocoError.
std::shared_ptr<mjModel> LoadScenarioModel(const Scenario& s);

class ModelCache {
 public:
  // Thread-safe. Throws MujocoError when the model cannot be loaded.
  SharedModel Get(const Scenario& s);

 private:
  std::mutex mutex_;
  std::map<std::string, SharedModel> models_;
};

}  // namespace ppcbed
