// The explicit registry of controllers (no static self-registration): the CLI and the
// scenario loader choose from it by `controller.name`. A binding adds its own at run time.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "config/yaml_section.h"
#include "loop/controller.h"

namespace ppcbed {

struct ControllerEntry {
  std::string name;
  std::string summary;  // one line for `ppcbed list`
  // Every key the entry's parameters may use (with "name"): a misspelt key is reported as
  // unknown, while a bad value of a real key is reported at that key, not at the keys after it.
  std::vector<std::string> keys;
  // Reads the entry's parameters from the `controller:` section and builds the controller.
  std::function<std::unique_ptr<Controller>(YamlSection& params, int plant_order)> make;
};

// The built-in controllers, then those registered at run time, in the order registered.
std::vector<ControllerEntry> ControllerRegistry();

// Adds a controller made outside the library (a binding's controller written in its own
// language) under entry.name, so that scenarios, sweeps and leagues name it like a built-in
// one; an earlier registration of that name is replaced. Safe from any thread. Throws
// std::invalid_argument when the name is empty or a built-in controller's.
void RegisterController(ControllerEntry entry);
// Whether `name` is a built-in controller's.
bool IsBuiltInController(const std::string& name);
// Removes a run-time registration; false when there was none of that name.
bool UnregisterController(const std::string& name);

// Reads `name` and the parameters from `section`, rejects unknown keys and locates any
// ParameterError at its key's line. Throws ConfigError.
std::unique_ptr<Controller> MakeController(YamlSection& section, int plant_order);

}  // namespace ppcbed
