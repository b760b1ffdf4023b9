#include "math/signals.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ppcbed {
namespace {

// Each analytic derivative against a central difference of the one below it. With
// h = 1e-5 the truncation error is ~h²·|s'''|/6 ≈ 4e-9 for these signals.
TEST(SignalTest, SinusoidDerivativesMatchCentralDifferences) {
  SignalSpec spec;
  spec.type = "sinusoid";
  spec.a = -0.4;
  spec.omega = 2 * M_PI;
  spec.phi = 0.3;
  spec.b = -0.2;
  const Signal s(spec);
  const double h = 1e-5;
  for (double t : {0.0, 0.1234, 1.7, 3.9}) {
    const SignalSample mid = s.Sample(t), hi = s.Sample(t + h), lo = s.Sample(t - h);
    EXPECT_DOUBLE_EQ(mid.value[0], -0.4 * std::cos(2 * M_PI * t + 0.3) - 0.2);
    EXPECT_DOUBLE_EQ(s.Value(t), mid.value[0]);
    for (int k = 1; k <= SignalSample::kMaxDerivative; ++k) {
      const double fd = (hi.value[k - 1] - lo.value[k - 1]) / (2 * h);
      EXPECT_NEAR(mid.value[k], fd, 1e-7 * std::pow(2 * M_PI, k)) << "derivative " << k << " at t = " << t;
    }
  }
}

TEST(SignalTest, ConstantAndNone) {
  SignalSpec c;
  c.type = "constant";
  c.value = 1.5;
  const SignalSample s = Signal(c).Sample(2.0);
  EXPECT_EQ(s.value[0], 1.5);
  EXPECT_EQ(s.value[1], 0.0);
  EXPECT_EQ(Signal(SignalSpec{}).Value(3.0), 0.0);
}

TEST(SignalTest, ValidateNamesTheSignalAndValue) {
  SignalSpec bad;
  bad.type = "sinusoid";
  bad.omega = NAN;
  try {
    bad.Validate("reference");
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("reference.omega"), std::string::npos) << error.what();
  }
  bad.type = "square";
  EXPECT_THROW(bad.Validate("reference"), std::invalid_argument);
}

}  // namespace
}  // namespace ppcbed
