#include "controllers/ppc/decay_envelope.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

#include "controllers/ppc/funnel_math.h"
#include "test_support.h"

namespace ppcbed::ppc {
namespace {

std::vector<Regressor> Regressors(int n) {
  const std::vector<std::vector<std::string>> phi = {
      {"sin(x1)", "x1*x1"}, {"cos(x1)*x2", "x2*abs(x2)"}, {"x3*x1", "sin(x2)"}, {"x4", "tanh(x3)*x2"}};
  std::vector<Regressor> out;
  for (int i = 0; i < n; ++i) {
    std::vector<Expression> e;
    for (const std::string& text : phi[static_cast<size_t>(i)]) e.push_back(Expression::Parse(text));
    out.emplace_back(std::move(e));
  }
  return out;
}

void ExpectSame(const Envelope& a, const Envelope& b, int n, const std::string& where) {
  // == on doubles (a program may give +0 where the duals give −0); NaN only where both are.
  auto same = [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); };
  EXPECT_TRUE(same(a.psi, b.psi)) << where << " psi " << a.psi << " " << b.psi;
  EXPECT_TRUE(same(a.P, b.P)) << where << " P " << a.P << " " << b.P;
  EXPECT_TRUE(same(a.p, b.p)) << where << " p " << a.p << " " << b.p;
  EXPECT_TRUE(same(a.abs_e, b.abs_e)) << where;
  EXPECT_TRUE(same(a.delta_gain, b.delta_gain)) << where << " gain " << a.delta_gain << " " << b.delta_gain;
  EXPECT_TRUE(same(a.delta_rate, b.delta_rate)) << where << " rate " << a.delta_rate << " " << b.delta_rate;
  EXPECT_TRUE(same(a.psi_dot, b.psi_dot)) << where;
  for (int k = 0; k <= n; ++k) EXPECT_TRUE(same(a.beta[k], b.beta[k])) << where << " beta" << k << " " << a.beta[k] << " " << b.beta[k];
}

// The envelope's branches are Select()s, recorded into a program: compiled, it gives the duals'
// results for every reading of the law (sappc with and without saturation, both Ψ forms, both
// δ'' readings; gppc), n = 1 … 4 with nonlinear regressors, at states that take each branch:
// Ψ = 1 (P = ∞), p ≤ Ψ∞, |e| ≤ p and |e| > p, e of either sign.
class DecayEnvelopeProgramTest : public ::testing::TestWithParam<int> {};

TEST_P(DecayEnvelopeProgramTest, CompiledGivesTheDualsResultsOnEveryBranch) {
  const int n = GetParam();
  const std::filesystem::path cache = testing::TempOut("envelope_cache");
  const testing::ScopedCompileSettings compile(cache);
  std::mt19937 rng(40 + n);
  std::uniform_real_distribution<double> u(-1, 1);
  int laws = 0;
  for (const bool adaptive : {true, false}) {
    for (const bool saturation : {true, false}) {
      for (const bool rate_form : {true, false}) {
        for (const bool model_dd : {true, false}) {
          EnvelopeLaw law{adaptive, saturation, rate_form, model_dd, 0.05, 2.0, 10.0};
          const DecayEnvelope envelope(law, Regressors(n));
          if (envelope.program() == nullptr) continue;  // too short to be worth a program: the duals run
          ASSERT_TRUE(envelope.program()->CompileNow()) << envelope.program()->runner();
          ++laws;
          for (int trial = 0; trial < 30; ++trial) {
            std::vector<double> x(static_cast<size_t>(n)), theta = {u(rng), u(rng)};
            for (double& v : x) v = u(rng);
            EnvelopeInput in;
            in.t = 0.5 + u(rng);
            in.x = x.data();
            in.theta_hat = theta.data();
            in.delta = trial % 5 == 0 ? 0.0 : 2.0 + u(rng);
            in.psi = trial % 7 == 0 ? 1.0 : trial % 7 == 1 ? 0.05 : 0.5 + 0.4 * u(rng);
            in.s0 = trial % 3 == 0 ? 0.02 : 0.6 + 0.3 * u(rng);  // p tiny (≤ Ψ∞) or not
            for (int k = 0; k <= n; ++k) in.yd[k] = 0.5 * u(rng);
            const std::string where =
                std::string("law ").append(std::to_string(laws)).append(" trial ").append(std::to_string(trial));
            ExpectSame(envelope.Evaluate(in), envelope.EvaluateByDuals(in), n, where);
          }
        }
      }
    }
  }
  EXPECT_EQ(laws == 0, n == 1) << "n = 1 keeps no program";
  EXPECT_GE(laws, n == 1 ? 0 : 8) << "at n ≥ 2 every sappc reading keeps a program";
}

INSTANTIATE_TEST_SUITE_P(Orders, DecayEnvelopeProgramTest, ::testing::Values(1, 2, 3, 4),
                         [](const auto& test_info) { return std::string("N").append(std::to_string(test_info.param)); });

// The law at the update (the scalars) and the same law at the flow's value level are one
// recording: |e| is one Select in both (AbsError), so the Δ2 logarithm is taken once.
TEST(DecayEnvelopeTest, TheProgramTakesTheRateLogarithmOnce) {
  for (int n = 2; n <= 4; ++n) {
    const DecayEnvelope envelope(EnvelopeLaw{true, true, true, true, 0.05, 2.0, 10.0}, Regressors(n));
    ASSERT_NE(envelope.program(), nullptr) << n;
    const std::string source = envelope.program()->program().CSource("envelope");
    size_t logs = 0;
    for (size_t at = source.find("log("); at != std::string::npos; at = source.find("log(", at + 1)) ++logs;
    EXPECT_EQ(logs, 1u) << "n = " << n;
  }
}

// The n = 2 envelope by the duals at t = 1, δ = 1, x2 = 0, θ̂ = 0, y_d = 0.
Envelope AtRest(const DecayEnvelope& envelope, double x1, double psi, double s0) {
  const std::vector<double> x = {x1, 0.0}, theta = {0.0, 0.0};
  EnvelopeInput in;
  in.t = 1.0;
  in.x = x.data();
  in.theta_hat = theta.data();
  in.delta = 1.0;
  in.psi = psi;
  in.s0 = s0;
  return envelope.EvaluateByDuals(in);
}

// AbsError(−0) is −0 where std::abs gives +0; the law cannot tell: |e|/p − 1, |e| ≤ p and
// p − |e| come out the same, inside the funnel, outside it and on the floor p ≤ Ψ∞.
TEST(DecayEnvelopeTest, TheSignOfAZeroErrorDoesNotReachTheLaw) {
  const DecayEnvelope envelope(EnvelopeLaw{true, true, true, true, 0.05, 2.0, 10.0}, Regressors(2));
  for (const double s0 : {0.9, 0.02, 0.0, -0.0}) {
    for (const double psi : {1.0, 0.5}) {
      const Envelope plus = AtRest(envelope, 0.0, psi, s0), minus = AtRest(envelope, -0.0, psi, s0);  // e = ±0
      EXPECT_EQ(std::bit_cast<uint64_t>(plus.delta_gain), std::bit_cast<uint64_t>(minus.delta_gain)) << s0 << " " << psi;
      EXPECT_EQ(std::bit_cast<uint64_t>(plus.delta_rate), std::bit_cast<uint64_t>(minus.delta_rate)) << s0 << " " << psi;
    }
  }
}

// The branch-free law is the law: (11) and (16) case by case at plain doubles.
TEST(DecayEnvelopeTest, TheDeltaLawTakesEachOfItsCases) {
  const EnvelopeLaw law{true, true, true, true, 0.05, 2.0, 10.0};
  const DecayEnvelope envelope(law, Regressors(2));
  auto at = [&](double x1, double psi, double s0) { return AtRest(envelope, x1, psi, s0); };
  const double a = 1 - 0.05 * 0.05;
  const Envelope inside = at(0.1, 0.5, 0.9);  // |e| ≤ p: Δ1 = ϱ1 (|e|/p − 1)², no rate
  EXPECT_DOUBLE_EQ(inside.p, PerformanceI(0.5 * 0.9, a));
  EXPECT_DOUBLE_EQ(inside.delta_gain, 2.0 * (0.1 / inside.p - 1) * (0.1 / inside.p - 1));
  EXPECT_EQ(inside.delta_rate, 0.0);
  const Envelope outside = at(0.55, 0.5, 0.9);  // p < |e| < P: rate Δ2 = ϱ2 log((p − |e|)/(P − p) + 1)
  EXPECT_EQ(outside.delta_gain, 0.0);
  EXPECT_LT(outside.p, 0.55);
  EXPECT_LT(0.55, outside.P);
  EXPECT_DOUBLE_EQ(outside.delta_rate, 10.0 * std::log((outside.p - 0.55) / (outside.P - outside.p) + 1));
  const Envelope floor = at(0.1, 0.06, 0.5);  // p ≤ Ψ∞: both 0
  EXPECT_LE(floor.p, 0.05);
  EXPECT_EQ(floor.delta_gain, 0.0);
  EXPECT_EQ(floor.delta_rate, 0.0);
  const Envelope start = at(0.45, 1.0, 0.9);  // Ψ = 1: P = ∞, Δ2 = 0
  EXPECT_TRUE(std::isinf(start.P));
  EXPECT_EQ(start.delta_rate, 0.0);
}

}  // namespace
}  // namespace ppcbed::ppc
