#include "classic/saturated_pid.h"

#include <cmath>

#include "config_error.h"

namespace ppcbed {

SaturatedPid::SaturatedPid(const SaturatedPidParams& params, int plant_order) : params_(params), order_(plant_order) {
  states_.Add("integral", "[x1]·s");
  signals_.Add("integral", "[x1]·s");
  if (!(params.kp > 0) || !std::isfinite(params.kp)) {
    throw ParameterError("kp", "must be a positive gain in N/m (got " + FormatDouble(params.kp) + ")");
  }
  if (!(params.kd >= 0) || !std::isfinite(params.kd)) {
    throw ParameterError("kd", "must be a non-negative gain in N·s/m (got " + FormatDouble(params.kd) + ")");
  }
  if (!(params.ki >= 0) || !std::isfinite(params.ki)) {
    throw ParameterError("ki", "must be a non-negative gain in N/(m·s) (got " + FormatDouble(params.ki) + ")");
  }
  if (params.kd > 0 && plant_order < 2) {
    throw ParameterError("kd", "needs a plant of order 2 (velocity x2); this plant has order " + std::to_string(plant_order));
  }
}

Eigen::VectorXd SaturatedPid::InitialState(const ControlContext& /*context*/) const {
  return Eigen::VectorXd::Zero(1);
}

void SaturatedPid::Evaluate(const ControlContext& c, const Eigen::VectorXd& state, ControlOutput* out) const {
  const double position_error = c.reference.value[0] - c.x[0];
  const double velocity_error = order_ >= 2 ? c.reference.value[1] - c.x[1] : 0.0;
  const double v = params_.kp * position_error + params_.kd * velocity_error + params_.ki * state[0];
  const bool winding_up = std::abs(v) > c.input_limit && position_error * v > 0;
  out->v = v;
  out->state_dot[0] = winding_up ? 0.0 : position_error;
  out->signals[0] = state[0];
}

}  // namespace ppcbed
