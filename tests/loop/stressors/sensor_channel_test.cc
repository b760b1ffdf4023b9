// The sensor model of sensor_channel.h: seeded noise with the σ asked for, quantisation to the
// encoder's resolution, whole-period delay, and refusals that name the key.
#include "loop/stressors/sensor_channel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "base/config_error.h"

namespace ppcbed {
namespace {

SensorSpec Noisy(double sigma1, double sigma2, int seed) {
  SensorSpec spec;
  spec.noise_std[0] = sigma1;
  spec.noise_std[1] = sigma2;
  spec.seed = seed;
  return spec;
}

std::vector<double> Measured(const SensorSpec& spec, int entry, int count, const Eigen::Vector2d& x) {
  SensorChannel channel(spec, 2);
  std::vector<double> out;
  for (int k = 0; k < count; ++k) out.push_back(channel.Measure(x)[entry]);
  return out;
}

TEST(SensorChannelTest, NoStressorIsInactiveAndExact) {
  SensorSpec spec;
  EXPECT_FALSE(spec.Active());
  spec.noise_std[1] = 0.0;  // given as 0: still exact
  EXPECT_FALSE(spec.Active());
  SensorChannel channel(spec, 2);
  const Eigen::Vector2d x(0.1, -0.3);
  EXPECT_EQ(channel.Measure(x), Eigen::VectorXd(x));
}

// The sample mean and standard deviation of 20000 draws: the standard error of the mean is
// σ/√N = 0.007σ and that of the deviation σ/√(2N) = 0.005σ; the bounds are 5 of each.
TEST(SensorChannelTest, NoiseHasTheStatedDeviationAndNoBias) {
  const int count = 20000;
  const std::vector<double> m = Measured(Noisy(0.002, 0.0, 7), 0, count, Eigen::Vector2d(0.5, 0.0));
  double mean = 0, square = 0;
  for (double v : m) mean += v / count;
  for (double v : m) square += (v - mean) * (v - mean) / (count - 1);
  EXPECT_NEAR(mean, 0.5, 5 * 0.002 / std::sqrt(count));
  EXPECT_NEAR(std::sqrt(square), 0.002, 5 * 0.002 / std::sqrt(2.0 * count));
}

TEST(SensorChannelTest, SameSeedSameNumbersOtherSeedOthers) {
  const Eigen::Vector2d x(0.5, 0.2);
  EXPECT_EQ(Measured(Noisy(0.01, 0.01, 3), 0, 100, x), Measured(Noisy(0.01, 0.01, 3), 0, 100, x));
  const std::vector<double> a = Measured(Noisy(0.01, 0.01, 3), 0, 100, x);
  const std::vector<double> b = Measured(Noisy(0.01, 0.01, 4), 0, 100, x);
  int equal = 0;
  for (size_t i = 0; i < a.size(); ++i) equal += a[i] == b[i];
  EXPECT_EQ(equal, 0);
}

// Every state draws its deviate at every update, so σ2 does not shift x1's sequence.
TEST(SensorChannelTest, OneStatesNoiseDoesNotDependOnAnothersSigma) {
  const Eigen::Vector2d x(0.5, 0.2);
  EXPECT_EQ(Measured(Noisy(0.01, 0.0, 9), 0, 50, x), Measured(Noisy(0.01, 0.3, 9), 0, 50, x));
}

TEST(SensorChannelTest, QuantisationRoundsToTheResolution) {
  SensorSpec spec;
  spec.quantum[0] = 0.001;  // a 1 mm encoder
  SensorChannel channel(spec, 2);
  for (double x1 : {0.0, 0.0004, 0.0006, -0.0123456, 1.23449}) {
    const double m = channel.Measure(Eigen::Vector2d(x1, 0.7))[0];
    EXPECT_NEAR(m, 0.001 * std::round(x1 / 0.001), 1e-15) << x1;
    EXPECT_LE(std::abs(m - x1), 0.0005 + 1e-15) << x1;
    EXPECT_EQ(channel.Measure(Eigen::Vector2d(x1, 0.7))[1], 0.7);  // x2 not quantised
  }
}

TEST(SensorChannelTest, DelayDeliversTheSampleTakenDPeriodsBefore) {
  SensorSpec spec;
  spec.delay = 3;
  SensorChannel channel(spec, 2);
  std::vector<double> seen;
  for (int k = 0; k < 8; ++k) seen.push_back(channel.Measure(Eigen::Vector2d(10.0 + k, 0.0))[0]);
  // Until the first sample arrives (k = 3) the controller holds the one taken at t = 0.
  EXPECT_EQ(seen, (std::vector<double>{10, 10, 10, 10, 11, 12, 13, 14}));
}

TEST(SensorChannelTest, ABadValueOrAStateBeyondTheOrderNamesItsKey) {
  SensorSpec beyond;
  beyond.noise_std[2] = 0.1;
  try {
    SensorChannel(beyond, 2);
    FAIL() << "accepted x3 on an order-2 plant";
  } catch (const ParameterError& error) {
    EXPECT_EQ(error.key(), "sensors.noise_std.x3");
    EXPECT_NE(std::string(error.what()).find("order 2"), std::string::npos);
  }
  SensorSpec negative;
  negative.quantum[0] = -1e-3;
  EXPECT_THROW(SensorChannel(negative, 2), ParameterError);
  SensorSpec late;
  late.delay = -1;
  EXPECT_THROW(SensorChannel(late, 2), ParameterError);
}

}  // namespace
}  // namespace ppcbed
