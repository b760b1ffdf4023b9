#include "run/model_cache.h"

#include "base/config_error.h"
#include "plant/mujoco_handles.h"

namespace ppcbed {

std::shared_ptr<mjModel> LoadScenarioModel(const Scenario& s) {
  std::shared_ptr<mjModel> model(LoadModelFromFile(s.model).release(), MjModelDeleter());
  if (s.timestep) model->opt.timestep = *s.timestep;
  if (s.integrator == "Euler") model->opt.integrator = mjINT_EULER;
  if (s.integrator == "RK4") model->opt.integrator = mjINT_RK4;
  if (s.integrator == "implicit") model->opt.integrator = mjINT_IMPLICIT;
  return model;
}

SharedModel ModelCache::Get(const Scenario& s) {
  const std::string key = s.model + "|" + (s.timestep ? FormatDouble(*s.timestep) : "-") + "|" + s.integrator;
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = models_.find(key);
  if (it == models_.end()) it = models_.emplace(key, LoadScenarioModel(s)).first;
  return it->second;
}

}  // namespace ppcbed
