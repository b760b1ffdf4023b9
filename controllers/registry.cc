#include "registry.h"

#include "classic/saturated_pid.h"

namespace ppcbed {
namespace {

std::unique_ptr<Controller> MakePid(YamlSection& p, int order) {
  SaturatedPidParams params;
  params.kp = p.Double("kp");
  params.kd = p.Double("kd", 0.0);
  params.ki = p.Double("ki", 0.0);
  return std::make_unique<SaturatedPid>(params, order);
}

}  // namespace

const std::vector<ControllerEntry>& ControllerRegistry() {
  static const std::vector<ControllerEntry> registry = {
      {"pid", "saturated PID tracking y_d with conditional-integration anti-windup (kp, kd, ki)", MakePid},
  };
  return registry;
}

std::unique_ptr<Controller> MakeController(YamlSection& section, int plant_order) {
  std::vector<std::string> names;
  for (const auto& entry : ControllerRegistry()) names.push_back(entry.name);
  const std::string name = section.String("name", std::nullopt, names);
  for (const auto& entry : ControllerRegistry()) {
    if (entry.name != name) continue;
    try {
      std::unique_ptr<Controller> controller = entry.make(section, plant_order);
      section.RejectUnknownKeys();
      return controller;
    } catch (const ParameterError& error) {
      section.RejectUnknownKeys();  // a misspelt key explains a bad value better
      section.Rethrow(error);
    } catch (const ConfigError&) {
      section.RejectUnknownKeys();  // e.g. "kp is missing" because "kpp" was written
      throw;
    }
  }
  section.Fail("name", "no controller named '" + name + "'");
}

}  // namespace ppcbed
