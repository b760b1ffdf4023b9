#include "simulation.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "config_error.h"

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

void EndRun(RunMetrics* m, RunStatus status, double t, const std::string& signal, double value,
            const std::string& reason) {
  m->status = status;
  m->failure_time = t;
  m->failure_signal = signal;
  m->failure_value = value;
  m->reason = reason;
}

}  // namespace

RunMetrics Simulate(Plant& plant, const Controller& controller, const SimulationOptions& options,
                    TraceSink* trace) {
  const int n = plant.order();
  if (options.x0.size() != n) {
    throw std::invalid_argument("initial state has " + std::to_string(options.x0.size()) +
                                " entries, the plant has order " + std::to_string(n));
  }
  if (!(options.control_period > 0) || !(options.duration > 0)) {
    throw std::invalid_argument("duration and control period must be positive");
  }
  // Whole control periods that fit in the duration (a tolerance for decimal periods like 0.001).
  const long updates = static_cast<long>(std::floor(options.duration / options.control_period + 1e-9));
  const double T = options.control_period;
  const double u_max = plant.input_limit();
  const Signal reference(options.reference);

  const std::vector<std::string> state_names = StateNames(n);
  const std::vector<std::string> signal_names = controller.signal_names();
  std::vector<std::string> internal_names = controller.state_names();
  for (auto& s : internal_names) s = "controller state " + s;
  const int funnel = controller.funnel_signal();

  RunMetrics m;
  m.has_funnel = funnel >= 0;
  m.settling_band = options.settling_band;
  plant.Reset(options.x0);

  ControlContext context;
  context.input_limit = u_max;
  context.t = 0.0;
  context.x = plant.state();
  context.reference = reference.Sample(0.0);
  Eigen::VectorXd s = controller.InitialState(context);
  ControlOutput out;
  out.state_dot = Eigen::VectorXd::Zero(s.size());
  out.signals = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(signal_names.size()));

  const std::vector<std::string> columns = TraceColumns(n, controller);
  if (trace != nullptr) trace->Begin(columns);
  std::vector<double> row(columns.size());

  long saturated = 0;
  double last_outside_band = -1.0;  // time of the last row with |e| > band
  std::string bad_name;
  double bad_value = 0.0;
  long k = 0;
  for (; k < updates; ++k) {
    const double t = static_cast<double>(k) * T;
    if (options.stop != nullptr && options.stop->load(std::memory_order_relaxed)) {
      m.status = RunStatus::kInterrupted;
      m.reason = "stopped by a signal at t=" + FormatDouble(t);
      break;
    }
    context.t = t;
    context.x = plant.state();
    context.reference = reference.Sample(t);
    const double e = context.x[0] - context.reference.value[0];
    if (FindBad(context.x, state_names, options.divergence_limit, &bad_name, &bad_value)) {
      EndRun(&m, RunStatus::kDiverged, t, bad_name, bad_value, "plant state left the finite range");
      break;
    }
    out.funnel_violated = false;
    controller.Evaluate(context, s, &out);
    if (out.funnel_violated) {
      EndRun(&m, RunStatus::kViolated, t, "e", e, "|e| reached the performance function P");
      break;
    }
    // A huge but finite command is the law's own output (the actuator saturates it); only a
    // non-finite one ends the run.
    if (!std::isfinite(out.v)) {
      EndRun(&m, RunStatus::kDiverged, t, "v", out.v, "commanded input is not finite");
      break;
    }
    if (FindBad(out.signals, signal_names, INFINITY, &bad_name, &bad_value) && !std::isinf(bad_value)) {
      EndRun(&m, RunStatus::kDiverged, t, bad_name, bad_value, "controller signal is NaN");
      break;
    }
    if (FindBad(out.state_dot, internal_names, INFINITY, &bad_name, &bad_value)) {
      EndRun(&m, RunStatus::kDiverged, t, bad_name + " derivative", bad_value, "controller state derivative is not finite");
      break;
    }

    plant.Advance(t, out.v);
    const double u = plant.applied_input();

    // Row k: the state at t_k and the input held over [t_k, t_k + T].
    size_t c = 0;
    row[c++] = t;
    for (int i = 0; i < n; ++i) row[c++] = context.x[i];
    row[c++] = context.reference.value[0];
    row[c++] = e;
    row[c++] = out.v;
    row[c++] = u;
    for (Eigen::Index i = 0; i < out.signals.size(); ++i) row[c++] = out.signals[i];
    if (trace != nullptr) trace->Row(row);

    ++m.control_updates;
    m.peak_abs_u = std::max(m.peak_abs_u, std::abs(u));
    m.peak_abs_v = std::max(m.peak_abs_v, std::abs(out.v));
    m.iae += std::abs(e) * T;
    if (std::abs(out.v) > u_max) ++saturated;
    if (std::abs(e) > options.settling_band) last_outside_band = t;
    if (funnel >= 0) {
      const double P = out.signals[funnel];
      if (std::isfinite(P) && P > 0) m.max_e_over_P = std::max(m.max_e_over_P, std::abs(e) / P);
    }
    m.final_signals.clear();
    for (size_t i = 0; i < signal_names.size(); ++i) m.final_signals.emplace_back(signal_names[i], out.signals[i]);

    if (plant.fault()) {
      EndRun(&m, RunStatus::kDiverged, t, "plant", 0.0, *plant.fault());
      break;
    }
    s += T * out.state_dot;
    controller.ProjectState(&s);
  }

  const bool completed = k == updates && m.status == RunStatus::kOk;
  m.end_time = completed ? static_cast<double>(updates) * T
                         : (m.failure_time ? *m.failure_time : static_cast<double>(k) * T);
  if (completed) {
    const double e_end = plant.state()[0] - reference.Value(m.end_time);
    m.final_abs_e = std::abs(e_end);
    if (std::abs(e_end) > options.settling_band) last_outside_band = m.end_time;
    if (last_outside_band < 0) {
      m.settling_time = 0.0;
    } else if (last_outside_band < m.end_time) {
      m.settling_time = last_outside_band + T;
    }
  } else if (m.control_updates > 0) {
    m.final_abs_e = std::abs(row[n + 2]);
  }
  m.saturated_fraction = m.control_updates > 0 ? static_cast<double>(saturated) / m.control_updates : 0.0;
  m.warnings = plant.warnings();
  return m;
}

}  // namespace ppcbed
