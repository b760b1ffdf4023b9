// What the controller measures of the plant state: encoder and ADC faults of a real rig.
// At each control update t_k the sensor samples the true state,
//   m_i(t_k) = q_i · round((x_i(t_k) + σ_i·w_i,k) / q_i)      (q_i = 0: not quantised)
// with w_i,k independent N(0, 1) from one seeded stream (GaussianNoise), drawn for every state
// at every update whether σ_i is 0 or not, so changing σ2 leaves x1's noise as it was. Noise
// comes before quantisation, as an ADC sees its analog input. The sample reaches the
// controller `delay` control periods later; until the first sample arrives it holds the one
// taken at t = 0.
#pragma once

#include <Eigen/Core>
#include <array>
#include <deque>
#include <optional>

#include "loop/stressors/gaussian_noise.h"
#include "plant/plant.h"

namespace ppcbed {

struct SensorSpec {
  std::array<std::optional<double>, kMaxPlantOrder> noise_std{};  // σ_i per state, in x_i's unit; absent: 0
  std::array<std::optional<double>, kMaxPlantOrder> quantum{};    // q_i per state, in x_i's unit; absent: exact
  int delay = 0;       // whole control periods between sampling and the controller
  int seed = 1;        // of the noise stream

  // True when the measured state can differ from the true state.
  bool Active() const;
};

// x read by an encoder of resolution q > 0: q·round(x/q), or x itself where q is finer than
// x's own resolution (|x/q| ≥ 2^52; x/q overflowing for a subnormal q).
double Quantize(double x, double q);

class SensorChannel {
 public:
  // Throws ParameterError (config_error.h) for a negative σ, q or delay, or for a state beyond `order`.
  SensorChannel(const SensorSpec& spec, int order);

  // The measurement the controller sees at this update, given the true state now. Call once
  // per control update, in order.
  const Eigen::VectorXd& Measure(const Eigen::VectorXd& x);

 private:
  Eigen::VectorXd Sample(const Eigen::VectorXd& x);

  Eigen::ArrayXd sigma_, quantum_;
  bool exact_;  // no noise, no quantisation: the sample is x itself
  int delay_;
  GaussianNoise noise_;
  std::deque<Eigen::VectorXd> in_flight_;  // samples taken, not yet delivered (oldest first)
  Eigen::VectorXd delivered_;
};

}  // namespace ppcbed
