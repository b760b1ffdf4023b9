// What reaches the plant of the controller's command: the actuator faults of a real rig.
// With v_k the command computed at t_k and ū the plant's input limit,
//   w_k = v_{k−d}              (input delay d whole control periods; v = 0 before t = 0)
//   s_k = Sat_ū(w_k)
//   r_k = r_{k−1} + clamp(s_k − r_{k−1}, −R·T, R·T)     (rate limit R per second; r_{−1} = 0)
//   u_k = η(t_k)·r_k,   η(t) = 1 before t_loss, η after  (loss of effectiveness)
// and u_k is held over [t_k, t_k + T]. The plant's own saturation then has nothing left to
// clip (|u_k| ≤ ū for η ≤ 1). A rate limit acts at the control rate, on the held input.
#pragma once

#include <cmath>
#include <deque>

namespace ppcbed {

struct ActuatorSpec {
  int delay = 0;                  // d: whole control periods
  double rate_limit = INFINITY;   // R [input unit/s]; .inf: none
  double effectiveness = 1.0;     // η in [0, 1]
  double effectiveness_at = 0.0;  // t_loss [s]

  // True when the input can differ from Sat(v_k).
  bool Active() const { return delay != 0 || std::isfinite(rate_limit) || effectiveness != 1.0; }
};

class ActuatorChannel {
 public:
  // Throws ParameterError (config_error.h) naming the key (actuator.delay, …) and the bad value.
  ActuatorChannel(const ActuatorSpec& spec, double input_limit, double control_period);

  // The input to hold over the period starting at t, for the command v computed at t. Call once
  // per control update, in order.
  double Apply(double t, double v);

 private:
  ActuatorSpec spec_;
  double input_limit_;
  double max_step_;  // R·T
  size_t delay_;
  std::deque<double> in_flight_;
  double rate_limited_ = 0.0;  // r_{k−1}
};

}  // namespace ppcbed
