#include "loop/stressors/actuator_channel.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "base/config_error.h"
#include "base/number_format.h"

namespace ppcbed {

ActuatorChannel::ActuatorChannel(const ActuatorSpec& spec, double input_limit, double control_period)
    : spec_(spec), input_limit_(input_limit), max_step_(spec.rate_limit * control_period),
      delay_(static_cast<size_t>(std::max(spec.delay, 0))) {
  if (spec.delay < 0) {
    throw ParameterError("actuator.delay", "must be a whole number of control periods >= 0 (got " +
                                std::to_string(spec.delay) + ")");
  }
  if (!(spec.rate_limit > 0)) {
    throw ParameterError("actuator.rate_limit", "must be > 0 or .inf (got " + FormatDouble(spec.rate_limit) + ")");
  }
  if (!(spec.effectiveness >= 0 && spec.effectiveness <= 1)) {
    throw ParameterError("actuator.effectiveness", "must be in [0, 1], the share of the input the actuator "
                                "still delivers (got " + FormatDouble(spec.effectiveness) + ")");
  }
  if (!(spec.effectiveness_at >= 0) || !std::isfinite(spec.effectiveness_at)) {
    throw ParameterError("actuator.effectiveness_at", "must be a time >= 0 (got " +
                                FormatDouble(spec.effectiveness_at) + ")");
  }
}

// The commands of the last `delay` periods are in flight; before the first has arrived the
// actuator delivers 0. The line holds only what was sent, so a delay longer than the run costs
// the run's length, not the delay's.
double ActuatorChannel::Apply(double t, double v) {
  double delayed = v;
  if (delay_ > 0) {
    in_flight_.push_back(v);
    delayed = 0.0;
    if (in_flight_.size() > delay_) {
      delayed = in_flight_.front();
      in_flight_.pop_front();
    }
  }
  const double saturated = std::isfinite(input_limit_) ? std::clamp(delayed, -input_limit_, input_limit_) : delayed;
  // Without a limit the input is Sat(v) exactly (r + (s − r) need not round back to s).
  rate_limited_ = std::isfinite(max_step_) ? rate_limited_ + std::clamp(saturated - rate_limited_, -max_step_, max_step_)
                                           : saturated;
  const double eta = t >= spec_.effectiveness_at ? spec_.effectiveness : 1.0;
  return eta * rate_limited_;
}

}  // namespace ppcbed
