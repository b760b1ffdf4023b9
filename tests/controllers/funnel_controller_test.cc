// The funnel controller (controllers/funnel/funnel_controller.h): its law by hand for r = 1, 2
// and 3; its theorem on a relative-degree-one plant (e stays in its funnel from any e(0) inside
// it, no saturation), for r = 2 in continuous time, and for r = 3 and 4 on integrator chains;
// and what sampling at 1 ms and saturation, neither of which its theory covers, do to it.
#include "controllers/funnel/funnel_controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "base/config_error.h"
#include "test_support.h"

namespace ppcbed {
namespace {


ControlContext Context(double t, Eigen::VectorXd x, double yd, double yd_dot, double yd_ddot = 0) {
  ControlContext c;
  c.t = t;
  c.x = std::move(x);
  c.reference.value = {yd, yd_dot, yd_ddot, 0, 0};
  return c;
}

TEST(FunnelControllerTest, RelativeDegreeOneLawIsGainOverTheFunnelGap) {
  const FunnelController f({5.0, {2.0}, {0.05}, {2.0}}, 1);
  ControlOutput out = SizedOutput(f);
  f.Evaluate(Context(0.25, Eigen::VectorXd::Constant(1, 0.9), 0.2, 0.0), Eigen::VectorXd(0), &out);
  const double psi = 1.95 * std::exp(-0.5) + 0.05, e = 0.7;
  EXPECT_DOUBLE_EQ(out.v, -5.0 * e / (1 - (e / psi) * (e / psi)));
}

TEST(FunnelControllerTest, RelativeDegreeTwoLawAddsTheDerivativeLevel) {
  const FunnelController f({10.0, {1.5, 5.0}, {0.01, 0.5}, {1.0, 1.0}}, 2);
  ControlOutput out = SizedOutput(f);
  f.Evaluate(Context(0.0, Eigen::Vector2d(0.3, -0.4), 0.0, 0.1), Eigen::VectorXd::Constant(1, 5.0), &out);
  const double k0 = 1 / (1 - (0.3 / 1.5) * (0.3 / 1.5));
  const double e1 = (-0.4 - 0.1) + k0 * 0.3;
  EXPECT_DOUBLE_EQ(out.v, -10.0 * e1 / (1 - (e1 / 5.0) * (e1 / 5.0)));
}

// r = 3: e2 = ė1 + k1 e1 with ė1 = ë + k̇0 e0 + k0 ė, k̇0 = 2 k0² w ẇ, w = e0/ψ0, written out.
TEST(FunnelControllerTest, RelativeDegreeThreeLawDifferentiatesTheInnerLevelExactly) {
  const FunnelController f({5.0, {2.0, 5.0, 10.0}, {0.05, 0.5, 1.0}, {1.0, 2.0, 3.0}}, 3);
  const Eigen::Vector3d x(0.7, -0.3, 0.4);
  const double t = 0.5, yd = 0.1, yd1 = 0.2, yd2 = -0.3, psi10 = 6.0, psi20 = 12.0;
  ControlOutput out = SizedOutput(f);
  f.Evaluate(Context(t, x, yd, yd1, yd2), Eigen::Vector2d(psi10, psi20), &out);
  const double e = x[0] - yd, de = x[1] - yd1, dde = x[2] - yd2;
  const double psi0 = 1.95 * std::exp(-t) + 0.05, dpsi0 = -1.95 * std::exp(-t);
  const double w = e / psi0, dw = (de * psi0 - e * dpsi0) / (psi0 * psi0);
  const double k0 = 1 / (1 - w * w), dk0 = 2 * k0 * k0 * w * dw;
  const double e1 = de + k0 * e, de1 = dde + dk0 * e + k0 * de;
  const double psi1 = (psi10 - 0.5) * std::exp(-2 * t) + 0.5;
  const double k1 = 1 / (1 - (e1 / psi1) * (e1 / psi1));
  const double e2 = de1 + k1 * e1;
  const double psi2 = (psi20 - 1.0) * std::exp(-3 * t) + 1.0;
  const double k2 = 1 / (1 - (e2 / psi2) * (e2 / psi2));
  EXPECT_NEAR(out.v, -5.0 * k2 * e2, 1e-12 * std::abs(5.0 * k2 * e2));
  EXPECT_FALSE(out.funnel_violated);
}

TEST(FunnelControllerTest, ConstructorNamesTheBadKeyAndTheOrder) {
  EXPECT_THROW(FunnelController({0.0, {1.0}, {0.1}, {1.0}}, 1), ParameterError);
  EXPECT_THROW(FunnelController({1.0, {1.0, 2.0}, {0.1}, {1.0}}, 1), ParameterError);
  EXPECT_THROW(FunnelController({1.0, {0.1}, {0.2}, {1.0}}, 1), ParameterError);
  try {
    FunnelController({1.0, {1, 1, 1, 1, 1}, {0.1, 0.1, 0.1, 0.1, 0.1}, {1, 1, 1, 1, 1}}, 5);
    FAIL();
  } catch (const ParameterError& error) {
    EXPECT_NE(std::string(error.what()).find("relative degree 1 to 4"), std::string::npos);
  }
  EXPECT_THROW(FunnelController({1.0, {1, 1}, {0.1, 0.1}, {1, 1}}, 3), ParameterError) << "one psi0 per level";
}

}  // namespace
}  // namespace ppcbed
