#include "simulation.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "closed_loop_recorder.h"
#include "continuous_integrators.h"
#include "number_format.h"

namespace ppcbed {

namespace {

long UpdateCount(const SimulationOptions& options, int order) {
  if (options.x0.size() != order) {
    throw std::invalid_argument("initial state has " + std::to_string(options.x0.size()) +
                                " entries, the plant has order " + std::to_string(order));
  }
  if (!(options.control_period > 0) || !(options.duration > 0)) {
    throw std::invalid_argument("duration and control period must be positive");
  }
  // Whole control periods that fit in the duration (a tolerance for decimal periods like 0.001),
  // checked before the conversion: a double beyond long's range has no defined cast.
  const double updates = std::floor(options.duration / options.control_period + 1e-9);
  if (!(updates < 0x1p62)) {
    throw std::invalid_argument("duration / control period = " + FormatDouble(updates) + " control updates is too many");
  }
  return static_cast<long>(updates);
}

}  // namespace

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
  const int n = plant.order();
  const long updates = UpdateCount(options, n);
  const double T = options.control_period;
  const Signal reference(options.reference);
  ClosedLoopRecorder recorder(n, controller, options, plant.input_limit(), trace);
  std::optional<SensorChannel> sensors;
  if (options.sensors.Active()) sensors.emplace(options.sensors, n);
  std::optional<ActuatorChannel> actuator;
  if (options.actuator.Active()) actuator.emplace(options.actuator, plant.input_limit(), T);
  plant.Reset(options.x0);
  plant.WatchStop(options.stop);

  // The controller sees the measurement (context.x); the recorder and the metrics the true
  // state x at t_k, kept apart only when sensors can make the two differ (one copy per update).
  ControlContext context;
  Eigen::VectorXd truth;
  const Eigen::VectorXd& x = sensors ? truth : context.x;
  auto sample = [&] {
    if (!sensors) {
      context.x = plant.state();
      return;
    }
    truth = plant.state();
    context.x = sensors->Measure(truth);
  };
  context.input_limit = plant.input_limit();
  sample();
  context.reference = reference.Sample(0.0);
  Eigen::VectorXd s = controller.InitialState(context);
  ControlOutput out = SizedOutput(controller);

  long k = 0;
  for (; k < updates; ++k) {
    const double t = static_cast<double>(k) * T;
    if (recorder.StopRequested(t)) break;
    context.t = t;
    if (k > 0) sample();
    context.reference = reference.Sample(t);
    if (!recorder.StateOk(t, x)) break;
    out.funnel_violated = false;
    controller.Evaluate(context, s, &out);
    if (!recorder.OutputOk(t, x[0] - context.reference.value[0], out)) {
      if (!std::isfinite(out.v)) recorder.ExplainEnd(controller.NonFiniteCause(context));
      break;
    }

    plant.Advance(t, actuator ? actuator->Apply(t, out.v) : out.v);
    recorder.Record(t, x, context.x, context.reference.value[0], out.v, plant.applied_input(), out.signals);
    if (plant.fault()) {
      recorder.End(RunStatus::kDiverged, t, "plant", NAN, *plant.fault());
      break;
    }
    StepControllerState(out, T, &s);
    controller.ProjectState(&s);
  }
  const bool completed = k == updates && recorder.running();
  const double end_time = completed ? static_cast<double>(updates) * T : static_cast<double>(k) * T;
  return recorder.Finish(completed, end_time, plant.state()[0] - reference.Value(end_time), plant.warnings());
}

RunMetrics SimulateContinuous(const OdePlant& plant, const Controller& controller, const SimulationOptions& options,
                              const ContinuousOptions& integration, TraceSink* trace) {
  const int n = plant.order();
  const long updates = UpdateCount(options, n);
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
