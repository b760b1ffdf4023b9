// The closed-loop simulation: the loop owns time and the controller's internal state.
//
// Control updates happen at t_k = k·T (T = control period, a whole number of plant steps):
//   1. read x(t_k) from the plant, sample y_d(t_k) and its derivatives;
//   2. evaluate the controller: v_k, ṡ_k = f(t_k, x(t_k), s_k), signals;
//   3. hold v_k over [t_k, t_k + T] (zero-order hold) while the plant advances;
//   4. integrate the controller state by forward Euler, s_{k+1} = s_k + T·ṡ_k, then project
//      it back onto the controller's invariant set (Controller::ProjectState).
// Forward Euler at the control rate is what a sampled-data implementation of the continuous
// laws executes; the reference engine's continuous mode shows what it costs.
// Time is t_k = k·T, computed from k, never accumulated, so runs are bit-reproducible.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "controller.h"
#include "ode_plant.h"
#include "plant.h"
#include "run_metrics.h"
#include "signals.h"

namespace ppcbed {

struct SimulationOptions {
  double duration = 0.0;         // s
  double control_period = 0.0;   // s
  Eigen::VectorXd x0;            // initial plant state
  SignalSpec reference;
  double settling_band = 0.01;   // |e| band for the settling time, m
  double divergence_limit = 1e6; // |x_i| above this ends the run as diverged
  const std::atomic<bool>* stop = nullptr;  // set asynchronously (signal) to end as interrupted
};

// Receives the trace, one row per control update.
class TraceSink {
 public:
  virtual ~TraceSink() = default;
  virtual void Begin(const std::vector<std::string>& columns) = 0;
  virtual void Row(const std::vector<double>& values) = 0;
};

// Column names of the trace: t, x1..xn, yd, e, v, u, then the controller's signals.
std::vector<std::string> TraceColumns(int order, const Controller& controller);

// Runs the closed loop to the end or to the first violation, divergence or stop request.
// Never throws for what the physics or the controller do; throws std::invalid_argument for
// inconsistent options (sizes, periods).
RunMetrics Simulate(Plant& plant, const Controller& controller, const SimulationOptions& options,
                    TraceSink* trace);

// The continuous-time closed loop the paper analyses: plant and controller state integrated
// together by controlled Dormand–Prince 5(4) (tolerances abs_tol, rel_tol), v evaluated at
// every stage, no hold. Rows are written at t_k = k·T (T = control period, here only the output
// period). A trial stage outside the funnel is retried with a smaller step; the run ends as
// violated when no step down to 1e-12·T stays inside, and as diverged when one output period
// needs more than 20000 steps (a stiff stretch: the explicit method would crawl).
RunMetrics SimulateContinuous(const OdePlant& plant, const Controller& controller, const SimulationOptions& options,
                              double abs_tol, double rel_tol, TraceSink* trace);

}  // namespace ppcbed
