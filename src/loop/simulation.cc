#include "loop/simulation.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "base/number_format.h"
#include "loop/closed_loop_recorder.h"
#include "loop/sampled_loop.h"
#include "plant/continuous_integrators.h"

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
  const int n = plant.order();
  const long updates = ControlUpdates(options, n);
  if (options.sensors.Active() || options.actuator.Active()) {
    throw std::invalid_argument("sensor and actuator faults act at control updates: the continuous-time loop has none");
  }
  const double T = options.control_period;
  const double u_max = plant.input_limit();
  const Signal reference(options.reference);
  ClosedLoopRecorder recorder(n, controller, options, u_max, trace);
  auto saturate = [u_max](double v) { return std::isfinite(u_max) ? std::clamp(v, -u_max, u_max) : v; };

  ControlContext context;
  context.input_limit = u_max;
  context.x = options.x0;
  context.reference = reference.Sample(0.0);
  Eigen::VectorXd s = controller.InitialState(context);
  const Eigen::Index m = s.size();
  ControlOutput out = SizedOutput(controller);
  ControlOutput trial = SizedOutput(controller);
  Eigen::VectorXd x = options.x0, x_dot(n), trial_s(m);
  ControlContext trial_context;
  trial_context.input_limit = u_max;

  // y = [x; s]: the plant and the controller state integrated together, v evaluated at
  // every stage (no hold).
  auto rhs = [&](double t, const double* y, double* dy) {
    trial_context.t = t;
    trial_context.x = Eigen::Map<const Eigen::VectorXd>(y, n);
    trial_context.reference = reference.Sample(t);
    trial_s = Eigen::Map<const Eigen::VectorXd>(y + n, m);
    trial.funnel_violated = false;
    controller.Evaluate(trial_context, trial_s, &trial);
    if (trial.funnel_violated || !std::isfinite(trial.v)) return false;
    plant.Derivative(t, trial_context.x, saturate(trial.v), &x_dot);
    for (int i = 0; i < n; ++i) dy[i] = x_dot[i];
    for (Eigen::Index i = 0; i < m; ++i) dy[n + i] = trial.state_dot[i];
    return true;
  };
  std::unique_ptr<ContinuousIntegrator> integrator = MakeContinuousIntegrator(
      integration.integrator, rhs, static_cast<int>(n + m), integration.abs_tol, integration.rel_tol);
  std::vector<double> y(static_cast<size_t>(n + m));
  bool restarted = true;

  long k = 0;
  for (; k < updates; ++k) {
    const double t_k = static_cast<double>(k) * T;
    if (recorder.StopRequested(t_k)) break;
    context.t = t_k;
    context.x = x;
    context.reference = reference.Sample(t_k);
    if (!recorder.StateOk(t_k, x)) break;
    out.funnel_violated = false;
    controller.Evaluate(context, s, &out);
    if (!recorder.OutputOk(t_k, x[0] - context.reference.value[0], out)) break;
    recorder.Record(t_k, x, x, context.reference.value[0], out.v, saturate(out.v), out.signals);

    for (int i = 0; i < n; ++i) y[i] = x[i];
    for (Eigen::Index i = 0; i < m; ++i) y[n + i] = s[i];
    const IntegrationOutcome outcome = integrator->Integrate(t_k, static_cast<double>(k + 1) * T, &y, restarted);
    if (outcome.kind == IntegrationOutcome::Kind::kLeftFunnel) {
      recorder.End(RunStatus::kViolated, outcome.t, "e", NAN,
                   "|e| reached the performance function P inside the integrator");
      break;
    }
    if (outcome.kind != IntegrationOutcome::Kind::kReached) {
      recorder.End(RunStatus::kDiverged, outcome.t, "integrator", 0.0, outcome.detail);
      break;
    }
    x = Eigen::Map<const Eigen::VectorXd>(y.data(), n);
    s = Eigen::Map<const Eigen::VectorXd>(y.data() + n, m);
    const Eigen::VectorXd before = s;
    controller.ProjectState(&s);
    restarted = s != before;
  }
  const bool completed = k == updates && recorder.running();
  const double end_time = completed ? static_cast<double>(updates) * T : static_cast<double>(k) * T;
  return recorder.Finish(completed, end_time, x[0] - reference.Value(end_time), {});
}

}  // namespace ppcbed
