// The explicit registry of controllers (no static self-registration): the CLI and the
// scenario loader choose from it by `controller.name`.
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

const std::vector<ControllerEntry>& ControllerRegistry();

// Reads `name` and the parameters from `section`, rejects unknown keys and locates any
// ParameterError at its key's line. Throws ConfigError.
std::unique_ptr<Controller> MakeController(YamlSection& section, int plant_order);

}  // namespace ppcbed
