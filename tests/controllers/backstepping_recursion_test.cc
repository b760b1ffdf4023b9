#include "controllers/ppc/backstepping_recursion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <limits>
#include <random>

#include "controllers/ppc/funnel_math.h"
#include "test_support.h"

namespace ppcbed::ppc {
namespace {

Regressor Parse(const std::vector<std::string>& entries) {
  std::vector<Expression> e;
  for (const auto& text : entries) e.push_back(Expression::Parse(text));
  return Regressor(std::move(e));
}

// Nonlinear regressors in every step (strict-feedback), r = 2 or 3, non-diagonal Γ.
RecursionDesign Design(int n, bool damping) {
  RecursionDesign d;
  d.a = 1 - 0.05 * 0.05;
  d.kappa = damping ? 1.0 : 0.0;
  const std::vector<std::vector<std::string>> phi = {
      {"sin(x1)", "x1*x1", "tanh(x1)"},
      {"cos(x1)*x2", "x2*abs(x2)", "0.5*x1"},
      {"x3*x1", "sin(x2)", "x3"},
      {"x4", "tanh(x3)*x2", "x1*x4"}};
  const int r = n == 4 ? 3 : 2;
  for (int i = 0; i < n; ++i) d.phi.push_back(Parse({phi[i].begin(), phi[i].begin() + r}));
  d.c = {3, 4, 5, 6};
  d.c.resize(n);
  d.gamma = Eigen::MatrixXd::Identity(r, r) * 2;
  d.gamma(0, 1) = d.gamma(1, 0) = 0.5;
  return d;
}

struct Sample {
  std::vector<double> x, theta;
  RecursionInput in;
};

Sample RandomSample(int n, int r, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Sample s;
  s.theta.resize(r);
  for (double& t : s.theta) t = u(rng);
  for (int k = 0; k <= n; ++k) s.in.yd[k] = 0.5 * u(rng);
  s.in.beta[0] = 1.5 + u(rng);  // β ∈ [0.5, 2.5]
  for (int k = 1; k <= n; ++k) s.in.beta[k] = 0.5 * u(rng);
  const double a = 1 - 0.05 * 0.05, P = PerformanceI(1.0 / s.in.beta[0], a);
  s.x.resize(n);
  s.x[0] = s.in.yd[0] + 0.7 * std::min(P, 3.0) * u(rng);
  for (int k = 1; k < n; ++k) s.x[k] = u(rng);
  s.in.x = s.x.data();
  s.in.theta_hat = s.theta.data();
  return s;
}

// α_{n−1} in plain double arithmetic, for the differences.
double LastAlpha(const BacksteppingRecursion& rec, RecursionInput in) {
  const RecursionResult r = rec.Evaluate(in);
  EXPECT_FALSE(r.violated);
  return r.alpha[rec.order() - 2];
}

double Richardson(const std::function<double(double)>& f, double h) {
  auto central = [&](double s) { return (f(s) - f(-s)) / (2 * s); };
  return (4 * central(h / 2) - central(h)) / 3;
}

// Every partial of α_{n−1} in (x1 … x_{n−1}, θ̂, s) — the ones the last step uses, each built
// from partials of the lower steps up to order n − 1 — against Richardson-extrapolated central
// differences of the double-valued recursion, at random states, for n = 2, 3, 4.
class RecursionPartialsTest : public ::testing::TestWithParam<std::tuple<int, bool>> {};

TEST_P(RecursionPartialsTest, AutomaticDifferentiationMatchesRichardsonDifferences) {
  const int n = std::get<0>(GetParam());
  const bool damping = std::get<1>(GetParam());
  const BacksteppingRecursion rec(Design(n, damping));
  const int r = rec.parameters();
  std::mt19937 rng(100 + n);
  double worst = 0;
  for (int trial = 0; trial < 30; ++trial) {
    Sample s = RandomSample(n, r, rng);
    const std::vector<double> g = rec.LastGradient(s.in);
    ASSERT_EQ(static_cast<int>(g.size()), 1 + (n - 1) + r + 1);
    EXPECT_DOUBLE_EQ(g[0], LastAlpha(rec, s.in)) << "the value of the gradient path is the double path's";
    for (int v = 0; v < n - 1 + r + 1; ++v) {
      auto shifted = [&](double h) {
        Sample t = s;
        t.in.x = t.x.data();
        t.in.theta_hat = t.theta.data();
        if (v < n - 1) {
          t.x[v] += h;
        } else if (v < n - 1 + r) {
          t.theta[v - (n - 1)] += h;
        } else {
          t.in.s = h;
        }
        return LastAlpha(rec, t.in);
      };
      // The difference's own error: truncation, estimated by the change from h to h/2 (it
      // falls like h⁴), and rounding in α (many operations: up to 1e4 ulp of |α|) over h.
      const double h = 5e-4;
      const double fd = Richardson(shifted, h / 2);
      const double truncation = std::abs(Richardson(shifted, h) - fd);
      const double rounding = 1e4 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(g[0])) / h;
      const double allowed = 1e-9 * std::max(1.0, std::abs(fd)) + truncation + rounding;
      const double error = std::abs(g[1 + v] - fd);
      worst = std::max(worst, error / std::max(1.0, std::abs(fd)));
      EXPECT_LT(error, allowed) << "n=" << n << " variable " << v << " AD " << g[1 + v] << " FD " << fd << " α " << g[0];
    }
  }
  RecordProperty("worst_relative_difference", std::to_string(worst));
  EXPECT_LT(worst, 1e-5) << "AD and the differences agree to 5 digits at least";
}

INSTANTIATE_TEST_SUITE_P(Orders, RecursionPartialsTest,
                         ::testing::Combine(::testing::Values(2, 3, 4), ::testing::Bool()),
                         [](const auto& test_info) {
                           return "N" + std::to_string(std::get<0>(test_info.param)) +
                                  (std::get<1>(test_info.param) ? "Damped" : "");
                         });

void ExpectSameResult(const RecursionResult& a, const RecursionResult& b, int n, int r, const std::string& where) {
  // == on doubles: the program may give +0 where the duals give −0 (symbolic_scalar.h).
  ASSERT_EQ(a.violated, b.violated) << where;
  EXPECT_EQ(a.zeta, b.zeta) << where;
  if (a.violated) return;
  for (int i = 0; i < n; ++i) EXPECT_EQ(a.z[i], b.z[i]) << where << " z" << i + 1;
  for (int i = 0; i < std::max(1, n - 1); ++i) EXPECT_EQ(a.alpha[i], b.alpha[i]) << where << " alpha" << i + 1;
  EXPECT_EQ(a.partial, b.partial) << where;
  for (int j = 0; j < r; ++j) {
    EXPECT_EQ(a.dalpha_dtheta[j], b.dalpha_dtheta[j]) << where << " dalpha/dtheta" << j + 1;
    EXPECT_EQ(a.tau[j], b.tau[j]) << where << " tau" << j + 1;
  }
}

// Evaluate runs the straight-line program recorded from the nested duals at s = 0 (interpreted,
// then compiled): every result the same as the duals', at random states and compensator
// shifts, and outside the funnel, for n = 2 … 4 with nonlinear regressors in every step (n = 1
// runs the duals themselves). A shift s ≠ 0 also gives the duals' results (it runs them).
class RecursionProgramTest : public ::testing::TestWithParam<std::tuple<int, bool>> {};

TEST_P(RecursionProgramTest, GivesTheNestedDualsResultsInterpretedAndCompiled) {
  const int n = std::get<0>(GetParam());
  const bool damping = std::get<1>(GetParam());
  const std::filesystem::path cache = testing::TempOut("recursion_cache");
  const testing::ScopedCompileSettings compile(cache);
  const BacksteppingRecursion rec(Design(n, damping));
  const int r = rec.parameters();
  for (const bool compiled : {false, true}) {
    if (compiled) {
      ASSERT_TRUE(rec.program().CompileNow()) << rec.program().runner();
    }
    std::mt19937 rng(300 + n);
    for (int trial = 0; trial < 40; ++trial) {
      Sample s = RandomSample(n, r, rng);
      s.in.z_shift = trial % 2 == 0 ? 0.0 : 0.1;
      if (trial == 39) s.x[0] = s.in.yd[0] + 50.0;  // outside the funnel
      const std::string where = std::string(compiled ? "compiled" : "interpreted") + " trial " + std::to_string(trial);
      ExpectSameResult(rec.Evaluate(s.in), rec.EvaluateByDuals(s.in), n, r, where);
      s.in.s = 0.01 * (trial + 1);
      ExpectSameResult(rec.Evaluate(s.in), rec.EvaluateByDuals(s.in), n, r, where + " s " + std::to_string(s.in.s));
    }
  }
  EXPECT_EQ(rec.program().runner().rfind("compiled (", 0), 0u) << rec.program().runner();
}

INSTANTIATE_TEST_SUITE_P(Orders, RecursionProgramTest,
                         ::testing::Combine(::testing::Values(2, 3, 4), ::testing::Bool()),
                         [](const auto& test_info) {
                           return "N" + std::to_string(std::get<0>(test_info.param)) +
                                  (std::get<1>(test_info.param) ? "Damped" : "");
                         });

// Step 1 against Table I/II's printed α1 = −(c1 z1 + μ2)/μ1 − κ μ1 z1 − θ̂ᵀφ1 + ẏ_d, evaluated
// from its definitions (the recursion uses the cancelled form A g^{3/2}/(aβ)).
TEST(RecursionTest, FirstStepIsTheTablesAlpha1) {
  for (bool damping : {false, true}) {
    const RecursionDesign d = Design(2, damping);
    const BacksteppingRecursion rec(d);
    std::mt19937 rng(5);
    for (int trial = 0; trial < 50; ++trial) {
      const Sample s = RandomSample(2, 2, rng);
      const RecursionResult out = rec.Evaluate(s.in);
      const double e = s.x[0] - s.in.yd[0], beta = s.in.beta[0], beta_dot = s.in.beta[1];
      const double zeta = beta * Eta(e, d.a), z1 = S(zeta), mu = Mu(zeta);
      const double mu1 = mu * beta * EtaPrime(e, d.a), mu2 = mu * beta_dot * Eta(e, d.a);
      const double theta_phi1 = s.theta[0] * std::sin(s.x[0]) + s.theta[1] * s.x[0] * s.x[0];
      const double alpha1 = -(d.c[0] * z1 + mu2) / mu1 - d.kappa * mu1 * z1 - theta_phi1 + s.in.yd[1];
      EXPECT_NEAR(out.alpha[0], alpha1, 1e-10 * std::max(1.0, std::abs(alpha1)));
      EXPECT_NEAR(out.z[0], z1, 1e-12 * std::max(1.0, std::abs(z1)));
      EXPECT_DOUBLE_EQ(out.z[1], s.x[1] - out.alpha[0]);
    }
  }
}

TEST(RecursionTest, LeavingTheFunnelIsReportedNotComputed) {
  const BacksteppingRecursion rec(Design(3, false));
  std::mt19937 rng(1);
  Sample s = RandomSample(3, 2, rng);
  s.in.beta[0] = 2.0;
  s.x[0] = s.in.yd[0] + 1.0;  // P = I(0.5) ≈ 0.577 < |e|
  s.in.x = s.x.data();
  const RecursionResult out = rec.Evaluate(s.in);
  EXPECT_TRUE(out.violated);
  EXPECT_GE(std::abs(out.zeta), 1.0);
}

TEST(RecursionTest, RejectsOrdersAndParameterCountsWithoutACase) {
  RecursionDesign d = Design(4, false);
  d.phi.push_back(d.phi.back());
  EXPECT_THROW(BacksteppingRecursion{d}, std::invalid_argument);
  d = Design(2, false);
  d.gamma = Eigen::MatrixXd::Identity(7, 7);
  EXPECT_THROW(BacksteppingRecursion{d}, std::invalid_argument);
}

}  // namespace
}  // namespace ppcbed::ppc
