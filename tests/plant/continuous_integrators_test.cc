// The two continuous-time integrators against each other and where they differ.
#include "plant/continuous_integrators.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ppcbed {
namespace {

// ẏ = −λ(y − cos t) − sin t has the solution y = cos t for y(0) = 1, for any λ; λ = 1e6 is stiff.
ClosedLoopRhs StiffRelaxation(double lambda) {
  return [lambda](double t, const double* y, double* dy) {
    dy[0] = -lambda * (y[0] - std::cos(t)) - std::sin(t);
    return true;
  };
}

TEST(ContinuousIntegratorsTest, BothFollowTheExactSolutionOfANonStiffProblem) {
  for (const char* name : {"dopri5", "cvode"}) {
    auto integrator = MakeContinuousIntegrator(name, StiffRelaxation(2.0), 1, 1e-10, 1e-10);
    std::vector<double> y = {1.0};
    double worst = 0;
    for (int k = 0; k < 100; ++k) {
      const IntegrationOutcome o = integrator->Integrate(k * 0.05, (k + 1) * 0.05, &y, false);
      ASSERT_EQ(o.kind, IntegrationOutcome::Kind::kReached) << name;
      worst = std::max(worst, std::abs(y[0] - std::cos((k + 1) * 0.05)));
    }
    EXPECT_LT(worst, 1e-8) << name;  // 100 output periods at tolerance 1e-10
  }
}

TEST(ContinuousIntegratorsTest, StiffProblemStopsDormandPrinceAndNotCvode) {
  auto dopri = MakeContinuousIntegrator("dopri5", StiffRelaxation(1e8), 1, 1e-10, 1e-10);
  std::vector<double> y = {1.0};
  IntegrationOutcome o = dopri->Integrate(0.0, 1.0, &y, false);
  EXPECT_EQ(o.kind, IntegrationOutcome::Kind::kTooStiff);
  EXPECT_NE(o.detail.find("ode.integrator: cvode"), std::string::npos) << o.detail;

  auto cvode = MakeContinuousIntegrator("cvode", StiffRelaxation(1e8), 1, 1e-10, 1e-10);
  y = {1.0};
  o = cvode->Integrate(0.0, 1.0, &y, false);
  ASSERT_EQ(o.kind, IntegrationOutcome::Kind::kReached);
  EXPECT_NEAR(y[0], std::cos(1.0), 1e-8);
}

TEST(ContinuousIntegratorsTest, LeavingTheFunnelIsReportedWithItsTime) {
  // y' = 1 from 0; the "funnel" is y < 0.5, left at t = 0.5.
  ClosedLoopRhs rhs = [](double, const double* y, double* dy) {
    if (y[0] >= 0.5) return false;
    dy[0] = 1.0;
    return true;
  };
  for (const char* name : {"dopri5", "cvode"}) {
    auto integrator = MakeContinuousIntegrator(name, rhs, 1, 1e-10, 1e-10);
    std::vector<double> y = {0.0};
    const IntegrationOutcome o = integrator->Integrate(0.0, 1.0, &y, false);
    EXPECT_EQ(o.kind, IntegrationOutcome::Kind::kLeftFunnel) << name;
    EXPECT_NEAR(o.t, 0.5, 1e-3) << name;
  }
  EXPECT_THROW(MakeContinuousIntegrator("euler", rhs, 1, 1e-10, 1e-10), std::invalid_argument);
}

}  // namespace
}  // namespace ppcbed
