// The controller interface of the simulation loop, in the style of Drake's systems: a
// controller is an immutable object; its internal state (integrator, θ̂, ξ, δ, …) belongs to
// the caller, who integrates the derivative the controller returns. Reset, replay and
// testing a controller at any state need nothing more.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "signals.h"

namespace ppcbed {

// What a controller sees at one control update.
struct ControlContext {
  double t = 0.0;              // s
  Eigen::VectorXd x;           // plant state x1..xn (x1 in m, x2 in m/s for the MSD)
  SignalSample reference;      // y_d and its derivatives
  double input_limit = 0.0;    // ū [N], read from the plant (the MJCF ctrlrange)
};

// What a controller returns at one control update. The loop sizes the vectors once.
struct ControlOutput {
  double v = 0.0;                 // commanded input [N], before saturation
  Eigen::VectorXd state_dot;      // d/dt of the controller's internal state
  Eigen::VectorXd signals;        // values of signal_names(), for the trace
  // Set when the prescribed performance funnel is left (|e| ≥ P, i.e. |ζ| ≥ 1): the
  // transformed error is undefined there and the run ends as "violated".
  bool funnel_violated = false;
};

class Controller {
 public:
  virtual ~Controller() = default;

  // Registry name (e.g. "pd").
  virtual std::string name() const = 0;
  // Names of the internal state entries, in order; may be empty.
  virtual std::vector<std::string> state_names() const = 0;
  // Names of the signals written to the trace after the loop's own columns.
  virtual std::vector<std::string> signal_names() const = 0;
  // Index in signal_names() of the performance function P(t), or -1 when the controller
  // has no funnel. The loop computes max |e|/P from it.
  virtual int funnel_signal() const { return -1; }

  // Internal state at t = 0; may depend on the initial plant state (e.g. μ0 of the PIF).
  virtual Eigen::VectorXd InitialState(const ControlContext& context) const = 0;
  // Command, state derivative and signals at `context` and internal state `state`.
  virtual void Evaluate(const ControlContext& context, const Eigen::VectorXd& state,
                        ControlOutput* output) const = 0;
  // Maps a state produced by a discrete integration step back into the set the continuous
  // law keeps invariant (‖θ̂‖ ≤ θM, δ ≥ 0, …). Default: no constraint.
  virtual void ProjectState(Eigen::VectorXd* /*state*/) const {}
};

}  // namespace ppcbed
