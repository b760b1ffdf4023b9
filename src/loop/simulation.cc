#include "loop/simulation.h"

#include <cmath>

#include "loop/continuous_loop.h"
#include "loop/sampled_loop.h"

namespace ppcbed {

void StepControllerState(const ControlOutput& out, double T, Eigen::VectorXd* s) {
  for (Eigen::Index i = 0; i < s->size(); ++i) {
    const double a = out.state_rate[i];
    if (a == 0.0) {
      (*s)[i] += T * out.state_dot[i];
    } else {
      const double b = out.state_dot[i] - a * (*s)[i];
      (*s)[i] = (*s)[i] * std::exp(a * T) + b * (std::expm1(a * T) / a);
    }
  }
}

ControlOutput SizedOutput(const Controller& controller) {
  ControlOutput out;
  out.state_dot = Eigen::VectorXd::Zero(controller.states().size());
  out.state_rate = Eigen::VectorXd::Zero(controller.states().size());
  out.signals = Eigen::VectorXd::Zero(controller.signals().size());
  return out;
}

RunMetrics Simulate(Plant& plant, const Controller& controller, const SimulationOptions& options,
                    TraceSink* trace) {
  SampledLoop loop(plant, controller, options, trace);
  loop.StepToEnd();
  return loop.Finish();
}

RunMetrics SimulateContinuous(const OdePlant& plant, const Controller& controller, const SimulationOptions& options,
                              const ContinuousOptions& integration, TraceSink* trace) {
  ContinuousLoop loop(plant, controller, options, integration, trace);
  loop.StepToEnd();
  return loop.Finish();
}

}  // namespace ppcbed
