// Saturated PID tracking controller with conditional-integration anti-windup: a plain,
// well-understood baseline that exercises the loop, the trace and the summary.
//
//   v = kp·(y_d − x1) + kd·(ẏ_d − x2) + ki·ι
//   ι̇ = y_d − x1, except ι̇ = 0 while |v| > ū and (y_d − x1) has the sign of v
//   (integrating then would only drive the actuator deeper into saturation).
//
// Parameters (scenario `controller:` keys):
//   kp  [N/m]       proportional gain, > 0
//   kd  [N·s/m]     derivative gain on the velocity error, ≥ 0 (needs plant order 2 if > 0)
//   ki  [N/(m·s)]   integral gain, ≥ 0 (default 0: PD)
// Internal state: ι [m·s]. Signals: "integral" (ι).
// The constructor throws ParameterError (key "kp", "kd" or "ki") quoting a bad value.
#pragma once

#include "controller.h"

namespace ppcbed {

struct SaturatedPidParams {
  double kp = 0.0;
  double kd = 0.0;
  double ki = 0.0;
};

class SaturatedPid final : public Controller {
 public:
  SaturatedPid(const SaturatedPidParams& params, int plant_order);

  std::string name() const override { return "pid"; }
  Eigen::VectorXd InitialState(const ControlContext& context) const override;
  void Evaluate(const ControlContext& context, const Eigen::VectorXd& state, ControlOutput* output) const override;

 private:
  SaturatedPidParams params_;
  int order_;
};

}  // namespace ppcbed
