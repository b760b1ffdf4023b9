#include "scenario_input.h"

#include <vector>

#include "run/prepared_run.h"

namespace ppcbed {
namespace {

// The text before a line "%%" and the --set assignments after it, one a line.
ScenarioDocument DocumentOf(const std::string& input) {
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
  return ScenarioDocumentFromText(text, "fuzz.yaml", sets);
}

}  // namespace

void ParseScenarioInput(const std::string& input) {
  ScenarioDocument doc = DocumentOf(input);
  YamlSection root(doc.root, doc.origin, "");
  const Scenario scenario = ParseScenario(root);
  // The MuJoCo model is not loaded (a fuzz input names any path): its plant has order 2.
  const int order = scenario.ode && scenario.engine == "ode" ? scenario.ode->order() : 2;
  const std::unique_ptr<Controller> controller = MakeScenarioController(root, order);
  // One evaluation at the initial state: the parsed numbers reach the controller's math.
  ControlContext context;
  context.x = scenario.InitialState(order);
  context.input_limit = 20;
  context.reference = Signal(scenario.reference).Sample(0.0);
  const Eigen::VectorXd state = controller->InitialState(context);
  ControlOutput out = SizedOutput(*controller);
  controller->Evaluate(context, state, &out);
}

}  // namespace ppcbed
