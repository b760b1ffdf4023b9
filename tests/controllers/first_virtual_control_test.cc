// Every analytic partial of α1 against a central finite difference at random states.
#include "ppc/first_virtual_control.h"
#include "ppc/funnel_math.h"

#include <gtest/gtest.h>

#include <functional>
#include <random>

namespace ppcbed::ppc {
namespace {

// Richardson-extrapolated central difference, D = (4 D(h/2) - D(h))/3: truncation O(h^4),
// rounding O(eps |alpha| / h). The step is scaled to the distance from the funnel's edge,
// since alpha1's derivatives grow like (1 - zeta^2)^-k there.
double CentralDifference(const std::function<double(double)>& f, double x, double h) {
  const double coarse = (f(x + h) - f(x - h)) / (2 * h);
  const double fine = (f(x + h / 2) - f(x - h / 2)) / h;
  return (4 * fine - coarse) / 3;
}

// Agreement to 1e-6 relative to the larger of the derivative, alpha1 and 1.
void ExpectPartial(double analytic, const std::function<double(double)>& f, double x, double h, double scale,
                   const std::string& what) {
  const double numeric = CentralDifference(f, x, h);
  EXPECT_NEAR(analytic, numeric, 1e-6 * std::max({1.0, std::abs(numeric), scale})) << what;
}

class FirstVirtualControlTest : public ::testing::TestWithParam<bool> {};

TEST_P(FirstVirtualControlTest, PartialsMatchCentralDifferences) {
  FirstVirtualControlParams params;
  params.c1 = 20;
  params.a = 1 - 0.01 * 0.01;
  params.damping = GetParam();
  params.k1 = Eigen::Vector2d(0.7, -1.3);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> uniform(-1, 1);
  int checked = 0;
  while (checked < 200) {
    FirstVirtualControlInput in;
    in.beta = 1.0 + 20.0 * (uniform(rng) + 1.0);  // Ψ from 1 to 1/41
    in.yd = 0.5 * uniform(rng);
    in.x1 = in.yd + 1.5 * uniform(rng) / in.beta;
    in.yd_dot = 2 * uniform(rng);
    in.beta_dot = 30 * uniform(rng);
    in.theta_hat = Eigen::Vector2d(3 * uniform(rng), 3 * uniform(rng));
    const FirstVirtualControl f = EvaluateFirstVirtualControl(params, in);
    if (f.violated || std::abs(f.zeta) > 0.95) continue;  // stay clear of the singularity
    ++checked;
    const double scale = std::abs(f.alpha1);
    auto with = [&](auto set) {
      return [&, set](double value) {
        FirstVirtualControlInput changed = in;
        set(changed, value);
        return EvaluateFirstVirtualControl(params, changed).alpha1;
      };
    };
    const double margin = 1.0 - std::abs(f.zeta);  // distance to the funnel edge in ζ
    const double h_e = 1e-3 * margin / (in.beta * EtaPrime(f.e, params.a));  // δζ = 1e-3·margin
    const double h_beta = 1e-3 * margin * in.beta;
    const double h = 1e-4;
    ExpectPartial(f.d_x1, with([](auto& i, double v) { i.x1 = v; }), in.x1, h_e, scale, "∂α1/∂x1");
    ExpectPartial(f.d_yd, with([](auto& i, double v) { i.yd = v; }), in.yd, h_e, scale, "∂α1/∂y_d");
    ExpectPartial(f.d_yd_dot, with([](auto& i, double v) { i.yd_dot = v; }), in.yd_dot, h, scale, "∂α1/∂ẏ_d");
    ExpectPartial(f.d_beta, with([](auto& i, double v) { i.beta = v; }), in.beta, h_beta, scale, "∂α1/∂β");
    ExpectPartial(f.d_beta_dot, with([](auto& i, double v) { i.beta_dot = v; }), in.beta_dot, h, scale, "∂α1/∂β̇");
    for (int k = 0; k < 2; ++k) {
      ExpectPartial(f.d_theta_hat[k], with([k](auto& i, double v) { i.theta_hat[k] = v; }), in.theta_hat[k], h, scale,
                    "∂α1/∂θ̂" + std::to_string(k + 1));
    }
    // The closed form equals the table's expression −(c1 z1 + μ2)/μ1 − κμ1z1 − θ̂ᵀφ1 + ẏ_d.
    const double table = -(params.c1 * f.z1 + f.mu2) / f.mu1 - (params.damping ? f.mu1 * f.z1 : 0.0) -
                         in.theta_hat.dot(f.phi1) + in.yd_dot;
    EXPECT_NEAR(f.alpha1, table, 1e-9 * std::max(1.0, std::abs(table)));
  }
}

INSTANTIATE_TEST_SUITE_P(NonlinearDamping, FirstVirtualControlTest, ::testing::Values(false, true),
                         [](const auto& test_info) { return test_info.param ? "On" : "Off"; });

TEST(FirstVirtualControlBoundaryTest, OutsideTheFunnelIsFlagged) {
  FirstVirtualControlParams params;
  params.c1 = 1;
  params.a = 1 - 0.05 * 0.05;
  params.k1 = Eigen::VectorXd::Zero(1);
  FirstVirtualControlInput in;
  in.theta_hat = Eigen::VectorXd::Zero(1);
  in.beta = 10;  // P = I(0.1) ≈ 0.1
  in.x1 = 0.2;
  EXPECT_TRUE(EvaluateFirstVirtualControl(params, in).violated);
  in.x1 = 0.05;
  EXPECT_FALSE(EvaluateFirstVirtualControl(params, in).violated);
}

}  // namespace
}  // namespace ppcbed::ppc
