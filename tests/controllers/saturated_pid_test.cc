#include "classic/saturated_pid.h"

#include <gtest/gtest.h>

#include "config_error.h"

namespace ppcbed {
namespace {

ControlContext Context(double x1, double x2, double yd, double yd_dot) {
  ControlContext c;
  c.x = Eigen::Vector2d(x1, x2);
  c.reference.value = {yd, yd_dot, 0, 0, 0};
  c.input_limit = 20.0;
  return c;
}

ControlOutput Output() {
  ControlOutput out;
  out.state_dot = Eigen::VectorXd::Zero(1);
  out.signals = Eigen::VectorXd::Zero(1);
  return out;
}

TEST(SaturatedPidTest, LawIsProportionalDerivativeIntegral) {
  const SaturatedPid pid({10.0, 2.0, 3.0}, 2);
  ControlOutput out = Output();
  pid.Evaluate(Context(0.5, 0.1, 0.2, 0.3), Eigen::VectorXd::Constant(1, 0.4), &out);
  EXPECT_DOUBLE_EQ(out.v, 10.0 * (0.2 - 0.5) + 2.0 * (0.3 - 0.1) + 3.0 * 0.4);
  EXPECT_DOUBLE_EQ(out.state_dot[0], 0.2 - 0.5);
}

TEST(SaturatedPidTest, IntegratorHoldsOnlyWhileWindingUp) {
  const SaturatedPid pid({100.0, 0.0, 1.0}, 2);
  ControlOutput out = Output();
  pid.Evaluate(Context(0.0, 0.0, 1.0, 0.0), Eigen::VectorXd::Zero(1), &out);  // v = 100 > ū, error > 0
  EXPECT_EQ(out.state_dot[0], 0.0);
  pid.Evaluate(Context(0.0, 0.0, 1.0, 0.0), Eigen::VectorXd::Constant(1, -200.0), &out);  // v < −ū, error > 0
  EXPECT_EQ(out.state_dot[0], 1.0) << "integrating out of saturation is allowed";
}

TEST(SaturatedPidTest, ConstructorQuotesBadGains) {
  try {
    SaturatedPid({-1.0, 0.0, 0.0}, 2);
    FAIL();
  } catch (const ParameterError& error) {
    EXPECT_EQ(error.key(), "kp");
    EXPECT_NE(std::string(error.what()).find("-1"), std::string::npos);
  }
  EXPECT_THROW(SaturatedPid({1.0, -1.0, 0.0}, 2), ParameterError);
  EXPECT_THROW(SaturatedPid({1.0, 0.0, NAN}, 2), ParameterError);
  EXPECT_THROW(SaturatedPid({1.0, 1.0, 0.0}, 1), ParameterError);
}

}  // namespace
}  // namespace ppcbed
