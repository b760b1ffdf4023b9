#include "scenario_input.h"

#include <vector>

#include "registry.h"
#include "scenario.h"

namespace ppcbed {

void ParseScenarioInput(const std::string& input) {
  std::string text = input;
  std::vector<std::string> sets;
  const size_t separator = input.find("\n%%\n");
  if (separator != std::string::npos) {
    text = input.substr(0, separator);
    const std::string rest = input.substr(separator + 4);
    for (size_t start = 0; start < rest.size();) {
      const size_t end = rest.find('\n', start);
      sets.push_back(rest.substr(start, end == std::string::npos ? std::string::npos : end - start));
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  ScenarioDocument doc = ScenarioDocumentFromText(text, "fuzz.yaml", sets);
  YamlSection root(doc.root, doc.origin, "");
  const Scenario scenario = ParseScenario(root);
  const int order = scenario.ode && scenario.engine == "ode" ? scenario.ode->order() : 2;
  YamlSection section = root.Section("controller", true);
  std::unique_ptr<Controller> controller = MakeController(section, order);
  root.RejectUnknownKeys();
  // One evaluation at the initial state: the parsed numbers reach the controller's math.
  ControlContext context;
  context.x = order == 1 ? Eigen::VectorXd::Constant(1, scenario.x1) : Eigen::VectorXd(Eigen::Vector2d(scenario.x1, scenario.x2));
  context.input_limit = 20;
  context.reference = Signal(scenario.reference).Sample(0.0);
  const Eigen::VectorXd state = controller->InitialState(context);
  ControlOutput out;
  out.state_dot = Eigen::VectorXd::Zero(state.size());
  out.signals = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(controller->signal_names().size()));
  controller->Evaluate(context, state, &out);
}

}  // namespace ppcbed
