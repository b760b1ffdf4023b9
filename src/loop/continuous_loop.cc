#include "loop/continuous_loop.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "loop/sampled_loop.h"

namespace ppcbed {

namespace {

// ControlUpdates, after refusing what acts at control updates (before anything is traced).
long ContinuousUpdates(const SimulationOptions& options, int order) {
  const long updates = ControlUpdates(options, order);
  if (options.sensors.Active() || options.actuator.Active()) {
    throw std::invalid_argument("sensor and actuator faults act at control updates: the continuous-time loop has none");
  }
  return updates;
}

}  // namespace

ContinuousLoop::ContinuousLoop(const OdePlant& plant, const Controller& controller, const SimulationOptions& options,
                               const ContinuousOptions& integration, TraceSink* trace)
    : plant_(plant),
      controller_(controller),
      options_(options),
      reference_(options.reference),
      period_(options.control_period),
      updates_(ContinuousUpdates(options, plant.order())),
      u_max_(plant.input_limit()),
      n_(plant.order()),
      recorder_(n_, controller, options_, u_max_, trace) {
  context_.input_limit = u_max_;
  context_.x = options_.x0;
  context_.reference = reference_.Sample(0.0);
  s_ = controller_.InitialState(context_);
  const Eigen::Index m = s_.size();
  out_ = SizedOutput(controller_);
  trial_ = SizedOutput(controller_);
  x_ = options_.x0;
  x_dot_.resize(n_);
  trial_s_.resize(m);
  trial_context_.input_limit = u_max_;
  // y = [x; s]: the plant and the controller state integrated together.
  integrator_ = MakeContinuousIntegrator(
      integration.integrator, [this](double t, const double* y, double* dy) { return Derivative(t, y, dy); },
      static_cast<int>(n_ + m), integration.abs_tol, integration.rel_tol);
  y_.resize(static_cast<size_t>(n_ + m));
}

// v evaluated at every stage (no hold); false where the controller left its funnel or its
// command is not finite, which the integrator reports.
bool ContinuousLoop::Derivative(double t, const double* y, double* dy) {
  const Eigen::Index m = s_.size();
  trial_context_.t = t;
  trial_context_.x = Eigen::Map<const Eigen::VectorXd>(y, n_);
  trial_context_.reference = reference_.Sample(t);
  trial_s_ = Eigen::Map<const Eigen::VectorXd>(y + n_, m);
  trial_.funnel_violated = false;
  controller_.Evaluate(trial_context_, trial_s_, &trial_);
  if (trial_.funnel_violated) {
    left_signal_ = trial_.violated_signal;
    left_value_ = left_signal_ >= 0 ? trial_.signals[left_signal_] : y[0] - trial_context_.reference.value[0];
  }
  if (trial_.funnel_violated || !std::isfinite(trial_.v)) return false;
  plant_.Derivative(t, trial_context_.x, Saturate(trial_.v), &x_dot_);
  for (int i = 0; i < n_; ++i) dy[i] = x_dot_[i];
  for (Eigen::Index i = 0; i < m; ++i) dy[n_ + i] = trial_.state_dot[i];
  return true;
}

void ContinuousLoop::StepToEnd() {
  while (Step()) {
  }
}

bool ContinuousLoop::Step() {
  if (ended_ || k_ >= updates_) {
    ended_ = true;
    return false;
  }
  const double t_k = time();
  ended_ = true;  // until the period has passed every check
  if (recorder_.StopRequested(t_k)) return false;
  context_.t = t_k;
  context_.x = x_;
  context_.reference = reference_.Sample(t_k);
  if (!recorder_.StateOk(t_k, x_)) return false;
  out_.funnel_violated = false;
  controller_.Evaluate(context_, s_, &out_);
  const double e = x_[0] - context_.reference.value[0];
  if (!recorder_.OutputOk(t_k, e, e, out_)) return false;  // no sensors in continuous time
  recorder_.Record(t_k, x_, x_, context_.reference.value[0], out_.v, Saturate(out_.v), out_.signals);

  const Eigen::Index m = s_.size();
  for (int i = 0; i < n_; ++i) y_[static_cast<size_t>(i)] = x_[i];
  for (Eigen::Index i = 0; i < m; ++i) y_[static_cast<size_t>(n_ + i)] = s_[i];
  const IntegrationOutcome outcome = integrator_->Integrate(t_k, static_cast<double>(k_ + 1) * period_, &y_, restarted_);
  if (outcome.kind == IntegrationOutcome::Kind::kLeftFunnel) {
    EndInsideTheIntegrator(outcome.t);
    return false;
  }
  if (outcome.kind != IntegrationOutcome::Kind::kReached) {
    recorder_.End(RunStatus::kDiverged, outcome.t, "integrator", 0.0, outcome.detail);
    return false;
  }
  x_ = Eigen::Map<const Eigen::VectorXd>(y_.data(), n_);
  s_ = Eigen::Map<const Eigen::VectorXd>(y_.data() + n_, m);
  const Eigen::VectorXd before = s_;
  controller_.ProjectState(&s_);
  restarted_ = s_ != before;
  ++k_;
  ended_ = k_ == updates_;
  return !ended_;
}

// Said as the sampled loop says it: the inner funnel that was left, or |e| against P, with the
// value at the evaluation that left it.
void ContinuousLoop::EndInsideTheIntegrator(double t) {
  if (left_signal_ >= 0) {
    const std::string name = controller_.signals()[left_signal_].name;
    recorder_.End(RunStatus::kViolated, t, name, left_value_,
                  "|" + name + "| reached 1 inside the integrator: an inner funnel of the controller was left");
  } else {
    recorder_.End(RunStatus::kViolated, t, "e", left_value_, "|e| reached the performance function P inside the integrator");
  }
}

RunMetrics ContinuousLoop::Finish() {
  if (finished_) throw std::logic_error("ContinuousLoop::Finish: the episode was finished already");
  finished_ = ended_ = true;
  const bool completed = k_ == updates_ && recorder_.running();
  const double end_time = time();
  return recorder_.Finish(completed, end_time, x_[0] - reference_.Value(end_time), {});
}

}  // namespace ppcbed
