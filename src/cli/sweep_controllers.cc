#include "sweep_controllers.h"

#include <filesystem>

#include "registry.h"

namespace ppcbed {
namespace fs = std::filesystem;

namespace {

// "e2" of "e2_gppc" when the stem ends in a registered controller's name, else "".
std::string ScenarioPrefix(const std::string& stem) {
  std::string prefix;
  for (const auto& entry : ControllerRegistry()) {
    const std::string suffix = "_" + entry.name;
    if (stem.size() > suffix.size() && stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0) {
      prefix = stem.substr(0, stem.size() - suffix.size());
    }
  }
  return prefix;
}

}  // namespace

std::vector<ControllerChoice> ResolveControllers(const std::string& base_scenario,
                                                 const std::vector<std::string>& controllers) {
  if (controllers.empty()) return {ControllerChoice{"", base_scenario, {}}};
  const fs::path base(base_scenario);
  const std::string prefix = ScenarioPrefix(base.stem().string());
  std::vector<ControllerChoice> choices;
  for (const auto& c : controllers) {
    if (fs::path(c).extension() == ".yaml") {
      choices.push_back({"", c, {}});
      continue;
    }
    const fs::path sibling = base.parent_path() / (prefix + "_" + c + ".yaml");
    if (!prefix.empty() && fs::exists(sibling)) {
      choices.push_back({c, sibling.string(), {}});
    } else {
      choices.push_back({c, base_scenario, {"controller.name=" + c}});
    }
  }
  return choices;
}

}  // namespace ppcbed
