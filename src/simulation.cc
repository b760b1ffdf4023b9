#include "simulation.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "config_error.h"
#include "continuous_integrators.h"

namespace ppcbed {

const char* ToString(RunStatus status) {
  switch (status) {
    case RunStatus::kOk: return "ok";
    case RunStatus::kViolated: return "violated";
    case RunStatus::kDiverged: return "diverged";
    case RunStatus::kInterrupted: return "interrupted";
  }
  return "?";
}

namespace {

// "x1", "x2", …; built by append (GCC 12 warns falsely on "x" + std::to_string(i)).
std::vector<std::string> StateNames(int order) {
  std::vector<std::string> names;
  for (int i = 1; i <= order; ++i) names.push_back(std::string("x").append(std::to_string(i)));
  return names;
}

}  // namespace

std::vector<std::string> TraceColumns(int order, const Controller& controller) {
  std::vector<std::string> columns = {"t"};
  for (const auto& name : StateNames(order)) columns.push_back(name);
  for (const char* c : {"yd", "e", "v", "u"}) columns.emplace_back(c);
  for (const auto& s : controller.signal_names()) columns.push_back(s);
  return columns;
}

namespace {

// First entry that is not finite or exceeds the limit, as (name, value).
bool FindBad(const Eigen::VectorXd& values, const std::vector<std::string>& names, double limit,
             std::string* name, double* value) {
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i]) || std::abs(values[i]) > limit) {
      *name = names[i];
      *value = values[i];
      return true;
    }
  }
  return false;
}

// Bookkeeping shared by the sampled and the continuous loop: validity checks that end a run,
// the trace row and the metrics.
class ClosedLoopRecorder {
 public:
  ClosedLoopRecorder(int order, const Controller& controller, const SimulationOptions& options, double u_max,
                     TraceSink* trace)
      : options_(options), u_max_(u_max), trace_(trace), n_(order),
        state_names_(StateNames(order)), signal_names_(controller.signal_names()),
        internal_names_(controller.state_names()), funnel_(controller.funnel_signal()) {
    metrics_.has_funnel = funnel_ >= 0;
    metrics_.settling_band = options.settling_band;
    const std::vector<std::string> columns = TraceColumns(order, controller);
    if (trace_ != nullptr) trace_->Begin(columns);
    row_.resize(columns.size());
  }

  bool StopRequested(double t) {
    if (options_.stop == nullptr || !options_.stop->load(std::memory_order_relaxed)) return false;
    metrics_.status = RunStatus::kInterrupted;
    metrics_.reason = "stopped by a signal at t=" + FormatDouble(t);
    return true;
  }

  // False (and the run's end recorded) when the plant state is not finite or out of range.
  bool StateOk(double t, const Eigen::VectorXd& x) {
    if (!FindBad(x, state_names_, options_.divergence_limit, &bad_name_, &bad_value_)) return true;
    End(RunStatus::kDiverged, t, bad_name_, bad_value_, "plant state left the finite range");
    return false;
  }

  // False (and the run's end recorded) when the controller left the funnel or produced NaN.
  bool OutputOk(double t, double e, const ControlOutput& out) {
    if (out.funnel_violated) {
      End(RunStatus::kViolated, t, "e", e, "|e| reached the performance function P");
      return false;
    }
    // A huge but finite command is the law's own output (the actuator saturates it); only a
    // non-finite one ends the run.
    if (!std::isfinite(out.v)) {
      End(RunStatus::kDiverged, t, "v", out.v, "commanded input is not finite");
      return false;
    }
    if (FindBad(out.signals, signal_names_, INFINITY, &bad_name_, &bad_value_) && !std::isinf(bad_value_)) {
      End(RunStatus::kDiverged, t, bad_name_, bad_value_, "controller signal is NaN");
      return false;
    }
    if (FindBad(out.state_dot, internal_names_, INFINITY, &bad_name_, &bad_value_)) {
      End(RunStatus::kDiverged, t, bad_name_ + " derivative", bad_value_,
          "controller state derivative is not finite");
      return false;
    }
    return true;
  }

  // One trace row: the state at t, the command and the input applied from t on.
  void Record(double t, const Eigen::VectorXd& x, double yd, double v, double u, const Eigen::VectorXd& signals) {
    const double e = x[0] - yd;
    size_t c = 0;
    row_[c++] = t;
    for (int i = 0; i < n_; ++i) row_[c++] = x[i];
    row_[c++] = yd;
    row_[c++] = e;
    row_[c++] = v;
    row_[c++] = u;
    for (Eigen::Index i = 0; i < signals.size(); ++i) row_[c++] = signals[i];
    if (trace_ != nullptr) trace_->Row(row_);

    RunMetrics& m = metrics_;
    ++m.control_updates;
    m.peak_abs_u = std::max(m.peak_abs_u, std::abs(u));
    m.peak_abs_v = std::max(m.peak_abs_v, std::abs(v));
    m.iae += std::abs(e) * options_.control_period;
    if (std::abs(v) > u_max_) ++saturated_;
    if (std::abs(e) > options_.settling_band) last_outside_band_ = t;
    if (funnel_ >= 0) {
      const double P = signals[funnel_];
      if (std::isfinite(P) && P > 0) m.max_e_over_P = std::max(m.max_e_over_P, std::abs(e) / P);
    }
    last_e_ = e;
    last_signals_ = signals;  // named only in Finish: no string work per row
  }

  void End(RunStatus status, double t, const std::string& signal, double value, const std::string& reason) {
    metrics_.status = status;
    metrics_.failure_time = t;
    metrics_.failure_signal = signal;
    metrics_.failure_value = value;
    metrics_.reason = reason;
  }

  bool running() const { return metrics_.status == RunStatus::kOk; }

  // `end_time` is reached with error `e_end` when the run completed.
  RunMetrics Finish(bool completed, double end_time, double e_end, std::vector<std::string> warnings) {
    RunMetrics& m = metrics_;
    m.end_time = completed ? end_time : (m.failure_time ? *m.failure_time : end_time);
    if (completed) {
      m.final_abs_e = std::abs(e_end);
      if (std::abs(e_end) > options_.settling_band) last_outside_band_ = end_time;
      if (last_outside_band_ < 0) {
        m.settling_time = 0.0;
      } else if (last_outside_band_ < end_time) {
        m.settling_time = last_outside_band_ + options_.control_period;
      }
    } else if (m.control_updates > 0) {
      m.final_abs_e = std::abs(last_e_);
    }
    m.saturated_fraction = m.control_updates > 0 ? static_cast<double>(saturated_) / m.control_updates : 0.0;
    m.warnings = std::move(warnings);
    m.final_signals.clear();
    for (Eigen::Index i = 0; i < last_signals_.size(); ++i) m.final_signals.emplace_back(signal_names_[i], last_signals_[i]);
    return m;
  }

 private:
  const SimulationOptions& options_;
  double u_max_;
  TraceSink* trace_;
  int n_;
  std::vector<std::string> state_names_, signal_names_, internal_names_;
  int funnel_;
  RunMetrics metrics_;
  std::vector<double> row_;
  long saturated_ = 0;
  double last_outside_band_ = -1.0;  // time of the last row with |e| > band
  double last_e_ = 0.0;
  Eigen::VectorXd last_signals_;
  std::string bad_name_;
  double bad_value_ = 0.0;
};

long UpdateCount(const SimulationOptions& options, int order) {
  if (options.x0.size() != order) {
    throw std::invalid_argument("initial state has " + std::to_string(options.x0.size()) +
                                " entries, the plant has order " + std::to_string(order));
  }
  if (!(options.control_period > 0) || !(options.duration > 0)) {
    throw std::invalid_argument("duration and control period must be positive");
  }
  // Whole control periods that fit in the duration (a tolerance for decimal periods like 0.001).
  return static_cast<long>(std::floor(options.duration / options.control_period + 1e-9));
}

ControlOutput SizedOutput(const Controller& controller, Eigen::Index state_size) {
  ControlOutput out;
  out.state_dot = Eigen::VectorXd::Zero(state_size);
  out.signals = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(controller.signal_names().size()));
  return out;
}

}  // namespace

RunMetrics Simulate(Plant& plant, const Controller& controller, const SimulationOptions& options,
                    TraceSink* trace) {
  const int n = plant.order();
  const long updates = UpdateCount(options, n);
  const double T = options.control_period;
  const Signal reference(options.reference);
  ClosedLoopRecorder recorder(n, controller, options, plant.input_limit(), trace);
  plant.Reset(options.x0);

  ControlContext context;
  context.input_limit = plant.input_limit();
  context.x = plant.state();
  context.reference = reference.Sample(0.0);
  Eigen::VectorXd s = controller.InitialState(context);
  ControlOutput out = SizedOutput(controller, s.size());

  long k = 0;
  for (; k < updates; ++k) {
    const double t = static_cast<double>(k) * T;
    if (recorder.StopRequested(t)) break;
    context.t = t;
    context.x = plant.state();
    context.reference = reference.Sample(t);
    if (!recorder.StateOk(t, context.x)) break;
    out.funnel_violated = false;
    controller.Evaluate(context, s, &out);
    if (!recorder.OutputOk(t, context.x[0] - context.reference.value[0], out)) break;

    plant.Advance(t, out.v);
    recorder.Record(t, context.x, context.reference.value[0], out.v, plant.applied_input(), out.signals);
    if (plant.fault()) {
      recorder.End(RunStatus::kDiverged, t, "plant", 0.0, *plant.fault());
      break;
    }
    s += T * out.state_dot;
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
  ControlOutput out = SizedOutput(controller, m);
  ControlOutput trial = SizedOutput(controller, m);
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
    recorder.Record(t_k, x, context.reference.value[0], out.v, saturate(out.v), out.signals);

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
