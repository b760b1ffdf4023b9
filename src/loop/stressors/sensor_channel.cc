#include "loop/stressors/sensor_channel.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "base/config_error.h"
#include "base/number_format.h"

namespace ppcbed {
namespace {

// The given entries of `values` for a plant of `order` states (absent: 0). `what` names the key.
Eigen::ArrayXd PerState(const std::array<std::optional<double>, kMaxPlantOrder>& values, int order,
                        const std::string& what) {
  Eigen::ArrayXd result = Eigen::ArrayXd::Zero(order);
  for (int i = 0; i < kMaxPlantOrder; ++i) {
    if (!values[static_cast<size_t>(i)]) continue;
    const double value = *values[static_cast<size_t>(i)];
    const std::string key = what + ".x" + std::to_string(i + 1);
    if (i >= order) {
      throw ParameterError(key, "the plant has order " + std::to_string(order) + ", so x" + std::to_string(i + 1) +
                                    " does not exist");
    }
    if (!(value >= 0) || !std::isfinite(value)) {
      throw ParameterError(key, "must be a finite number >= 0 (got " + FormatDouble(value) + ")");
    }
    result[i] = value;
  }
  return result;
}

}  // namespace

bool SensorSpec::Active() const {
  for (int i = 0; i < kMaxPlantOrder; ++i) {
    if (noise_std[static_cast<size_t>(i)].value_or(0.0) != 0.0) return true;
    if (quantum[static_cast<size_t>(i)].value_or(0.0) != 0.0) return true;
  }
  return delay != 0;
}

SensorChannel::SensorChannel(const SensorSpec& spec, int order)
    : sigma_(PerState(spec.noise_std, order, "sensors.noise_std")),
      quantum_(PerState(spec.quantum, order, "sensors.quantum")),
      exact_((sigma_ == 0).all() && (quantum_ == 0).all()), delay_(spec.delay),
      noise_(static_cast<std::uint64_t>(spec.seed)) {
  if (spec.delay < 0) {
    throw ParameterError("sensors.delay", "must be a whole number of control periods >= 0 (got " +
                                              std::to_string(spec.delay) + ")");
  }
}

double Quantize(double x, double q) {
  const double steps = x / q;
  return std::abs(steps) < 0x1p52 ? q * std::round(steps) : x;
}

Eigen::VectorXd SensorChannel::Sample(const Eigen::VectorXd& x) {
  if (exact_) return x;
  Eigen::VectorXd m(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double noisy = x[i] + sigma_[i] * noise_.Next();
    m[i] = quantum_[i] > 0 ? Quantize(noisy, quantum_[i]) : noisy;
  }
  return m;
}

const Eigen::VectorXd& SensorChannel::Measure(const Eigen::VectorXd& x) {
  in_flight_.push_back(Sample(x));
  if (delivered_.size() == 0) delivered_ = in_flight_.front();  // t = 0: the first sample
  if (static_cast<int>(in_flight_.size()) > delay_) {
    delivered_ = std::move(in_flight_.front());
    in_flight_.pop_front();
  }
  return delivered_;
}

}  // namespace ppcbed
