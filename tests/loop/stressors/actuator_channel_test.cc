// The actuator model of actuator_channel.h: input delay, saturation, rate limit and loss of
// effectiveness, in that order, against the recursion written out by hand.
#include "loop/stressors/actuator_channel.h"

#include <gtest/gtest.h>

#include <vector>

#include "base/config_error.h"

namespace ppcbed {
namespace {

std::vector<double> Applied(const ActuatorSpec& spec, const std::vector<double>& commands, double T = 0.01) {
  ActuatorChannel channel(spec, 5.0, T);
  std::vector<double> out;
  for (size_t k = 0; k < commands.size(); ++k) out.push_back(channel.Apply(static_cast<double>(k) * T, commands[k]));
  return out;
}

TEST(ActuatorChannelTest, WithoutStressorsTheInputIsTheSaturatedCommandExactly) {
  ActuatorSpec spec;
  EXPECT_FALSE(spec.Active());
  spec.delay = 1;  // a delay alone must not pass the input through rate-limit arithmetic
  EXPECT_EQ(Applied(spec, {0.1, 0.3, 7.0, -0.7}), (std::vector<double>{0.0, 0.1, 0.3, 5.0}));
}

TEST(ActuatorChannelTest, DelayHoldsZeroUntilTheFirstCommandArrives) {
  ActuatorSpec spec;
  spec.delay = 2;
  EXPECT_EQ(Applied(spec, {1, 2, 3, 4, 5}), (std::vector<double>{0, 0, 1, 2, 3}));
}

// R = 100 /s at T = 0.01 s: at most 1 per period, towards Sat(v).
TEST(ActuatorChannelTest, RateLimitMovesAtMostRTPerPeriod) {
  ActuatorSpec spec;
  spec.rate_limit = 100.0;
  const std::vector<double> u = Applied(spec, {10, 10, 10, 10, 10, 10, -0.5, -0.5});
  const std::vector<double> expected = {1, 2, 3, 4, 5, 5, 4, 3};
  ASSERT_EQ(u.size(), expected.size());
  for (size_t k = 0; k < u.size(); ++k) EXPECT_NEAR(u[k], expected[k], 1e-12) << k;
}

TEST(ActuatorChannelTest, EffectivenessScalesTheInputFromItsTime) {
  ActuatorSpec spec;
  spec.effectiveness = 0.4;
  spec.effectiveness_at = 0.02;  // from the third update on
  EXPECT_EQ(Applied(spec, {10, 10, 10, 2, -10}), (std::vector<double>{5, 5, 2, 0.8, -2}));
}

TEST(ActuatorChannelTest, BadValuesNameTheirKey) {
  auto key = [](const ActuatorSpec& spec) {
    try {
      ActuatorChannel(spec, 5.0, 0.01);
    } catch (const ParameterError& error) {
      return error.key();
    }
    return std::string("accepted");
  };
  ActuatorSpec spec;
  spec.delay = -2;
  EXPECT_EQ(key(spec), "actuator.delay");
  spec = {};
  spec.rate_limit = 0;
  EXPECT_EQ(key(spec), "actuator.rate_limit");
  spec = {};
  spec.effectiveness = 1.5;
  EXPECT_EQ(key(spec), "actuator.effectiveness");
  spec = {};
  spec.effectiveness_at = -1;
  EXPECT_EQ(key(spec), "actuator.effectiveness_at");
}

}  // namespace
}  // namespace ppcbed
