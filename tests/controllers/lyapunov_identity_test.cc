// The Lyapunov identity of Tables I and II for n = 1 … 4, along the exact closed-loop flow of
// a strict-feedback ODE plant with nonlinear regressors, a non-diagonal Γ and an input gain
// b = 1.5 (θ known to the test only). With V = ½Σ z_i² + ½θ̃ᵀΓ⁻¹θ̃ the design gives exactly
//   V̇ = −Σ c_i z_i² − κ[μ1² z1² + Σ_{i≥2} (Σ_{k<i} (∂α_{i−1}/∂x_k)² + 1) z_i²]
//       + C b ξ z_{n−1}                            (Table II with ξ; C = μ1 for n = 2, else 1)
//       + θ̃ᵀ(τ_n − Γ⁻¹θ̂̇) + Σ_{i=2}^{n−1} z_i (∂α_{i−1}/∂θ̂)(Γτ_n − θ̂̇)
//       + z_n (∂α_{n−1}/∂θ̂)(Γτ_n − θ̂̇)            (adaptation_term: table only)
// with u = h(v) under Table II (the saturation's smooth part; g(v) = 0). The θ̂̇ terms vanish
// while the projection is inactive. V̇ is a Richardson central difference in time along the
// flow; μ1, τ_n and the partials of α_i are the test's own (from the trace signals by central
// differences), not the controller's. So every term of the recursion enters, and each group of
// terms is checked to be well above the tolerance where it is present (dropping it would fail).
//
// sappc: the design treats β^(k) as known signals, but the controller obtains β^(n) from the δ
// law differentiated along the model with θ̂ for θ (decay_envelope.h). That is exact when the
// derivatives of e it needs do not involve θ: φ1 … φ_{n−2} = 0 for psi_form rate (β^(n) needs
// δ^(n−1), hence e^(n−2)) and φ1 … φ_{n−1} = 0 for literal. The sappc cases use such plants;
// SappcResidualWhereTheDeltaModelNeedsTheta measures the mismatch otherwise.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <functional>
#include <random>

#include "controllers/ppc/backstepping_recursion.h"
#include "controllers/ppc/decay_envelope.h"
#include "controllers/ppc/funnel_math.h"
#include "controllers/ppc/ppc_backstepping.h"
#include "test_support.h"

namespace ppcbed::ppc {
namespace {

constexpr double kGain = 1.5, kLimit = 20.0;

struct IdentityCase {
  std::string name;
  int n = 2;
  DecayLaw decay = DecayLaw::kFixed;
  PsiForm form = PsiForm::kRate;
  bool saturation = false, damping = false, on_bound = false;
  AdaptationTerm term = AdaptationTerm::kProjected;
  int zero_regressors = 0;  // φ1 … φ_m = 0
};

std::vector<Regressor> Regressors(int n, int zero) {
  const std::vector<std::vector<std::string>> all = {
      {"sin(x1)", "0.5*x1*x1"}, {"cos(x1)*x2", "x2*abs(x2)"}, {"x3*x1", "sin(x2)"}, {"x4", "tanh(x3)*x2"}};
  std::vector<Regressor> phi;
  for (int i = 0; i < n; ++i) {
    std::vector<Expression> e;
    for (const auto& text : all[i]) e.push_back(Expression::Parse(i < zero ? "0" : text));
    phi.emplace_back(std::move(e));
  }
  return phi;
}

PpcParams Params(const IdentityCase& tc) {
  PpcParams p;
  p.decay = tc.decay;
  p.c = {3, 4, 5, 6};
  p.c.resize(tc.n);
  p.gamma = Eigen::Matrix2d::Identity();
  p.gamma << 2, 0.5, 0.5, 1;
  p.psi_inf = 0.05;
  p.theta_max = 3;
  p.theta_hat0 = Eigen::Vector2d::Zero();
  p.phi = Regressors(tc.n, tc.zero_regressors);
  p.input_gain = kGain;
  p.saturation = tc.saturation;
  p.lambda = 5;
  p.nonlinear_damping = tc.damping;
  p.psi_form = tc.form;
  p.adaptation_term = tc.term;
  p.rho1 = 2;
  p.rho2 = 10;
  p.delta = 0.8;
  return p;
}

class Harness {
 public:
  explicit Harness(const IdentityCase& tc)
      : tc_(tc), p_(Params(tc)), controller_(p_, tc.n), theta_(0.6, -0.4), reference_(testing::PaperReference()) {
    const auto names = controller_.signals().names();
    for (size_t i = 0; i < names.size(); ++i) slot_[names[i]] = static_cast<int>(i);
  }
  ControlOutput Evaluate(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& s) const {
    ControlContext c;
    c.t = t;
    c.x = x;
    c.reference = reference_.Sample(t);
    c.input_limit = tc_.saturation ? kLimit : 1e12;
    ControlOutput o = SizedOutput(controller_);
    controller_.Evaluate(c, s, &o);
    return o;
  }
  double Signal(const ControlOutput& o, const std::string& name) const { return o.signals[slot_.at(name)]; }
  double Z(const ControlOutput& o, int i) const { return Signal(o, "z" + std::to_string(i)); }
  double Alpha(const ControlOutput& o, int i) const { return Signal(o, "alpha" + std::to_string(i)); }
  double Lyapunov(const ControlOutput& o, const Eigen::VectorXd& s) const {
    double v = 0;
    for (int i = 1; i <= tc_.n; ++i) v += 0.5 * Z(o, i) * Z(o, i);
    const Eigen::Vector2d tilde = theta_ - s.head(2);
    return v + 0.5 * tilde.dot(p_.gamma.inverse() * tilde);
  }
  // The true plant: ẋ_i = x_{i+1} + θᵀφ_i, ẋ_n = b·u + θᵀφ_n, u = h(v) or v.
  Eigen::VectorXd Flow(const Eigen::VectorXd& x, double v) const {
    const int n = tc_.n;
    Eigen::VectorXd dx(n);
    const double u = tc_.saturation ? kLimit * std::tanh(v / kLimit) : v;
    for (int i = 0; i < n; ++i) dx[i] = (i + 1 < n ? x[i + 1] : kGain * u) + p_.phi[i].Dot(theta_, x.data());
    return dx;
  }

  // α_i at (t, x, s) with β^(k) held at their values at (t, x0, s): the design's partials
  // treat β and its derivatives as known signals (the controller's own AD does the same; this
  // is the double-valued recursion, differenced).
  double DesignAlpha(double t, const Eigen::VectorXd& x0, const Eigen::VectorXd& x, const Eigen::VectorXd& s,
                     int i) const {
    EnvelopeInput ein;
    ein.t = t;
    ein.x = x0.data();
    ein.theta_hat = s.data();
    const auto names = controller_.states().names();
    auto state = [&](const std::string& name, double fallback) {
      const auto it = std::find(names.begin(), names.end(), name);
      return it == names.end() ? fallback : s[it - names.begin()];
    };
    ein.delta = state("delta", p_.delta);
    ein.psi = state("Psi", 1.0);
    ein.s0 = SInverse(state("mu0", 1.0));
    const SignalSample ref = reference_.Sample(t);
    for (int k = 0; k <= tc_.n; ++k) ein.yd[k] = ref.value[k];
    RecursionInput rin;
    rin.x = x.data();
    rin.theta_hat = s.data();
    rin.yd = ein.yd;
    rin.beta = envelope_.Evaluate(ein).beta;
    return recursion_.Evaluate(rin).alpha[i - 1];
  }
  const IdentityCase& tc_;
  PpcParams p_;
  PpcBackstepping controller_;
  DecayEnvelope envelope_{EnvelopeLawOf(p_), p_.phi};
  BacksteppingRecursion recursion_{RecursionDesignOf(p_)};
  Eigen::Vector2d theta_;
  ppcbed::Signal reference_;
  std::map<std::string, int> slot_;
};

int StateIndex(const Controller& controller, const std::string& name) {
  const auto names = controller.states().names();
  return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
}

double Richardson(const std::function<double(double)>& f, double h) {
  auto central = [&](double s) { return (f(s) - f(-s)) / (2 * s); };
  return (4 * central(h / 2) - central(h)) / 3;
}

struct Checked {
  int states = 0;
  std::map<std::string, int> significant;  // states where a term group is ≫ the tolerance
  double worst = 0;                         // |V̇ − expected| / tolerance
  int unresolved = 0;                       // states the difference in time cannot resolve
};

// Draws states, checks the identity at each; returns what was checked.
Checked CheckIdentity(const IdentityCase& tc, int wanted, bool expect_exact) {
  const Harness H(tc);
  const PpcBackstepping& ctl = H.controller_;
  const int n = tc.n;
  const bool adaptive = tc.decay == DecayLaw::kAdaptive;
  std::mt19937 rng(17 + n);
  std::uniform_real_distribution<double> u(-1, 1);
  Checked out;
  for (int attempt = 0; attempt < 4000 && out.states < wanted; ++attempt) {
    const double t = 0.05 + 1.5 * (u(rng) + 1);
    Eigen::VectorXd s = Eigen::VectorXd::Zero(ctl.states().size());
    const Eigen::Vector2d direction = Eigen::Vector2d(u(rng), u(rng)).normalized();
    s.head(2) = H.p_.theta_max * (tc.on_bound ? 1.0 : 0.3 * (u(rng) + 1)) * direction;
    if (adaptive) {
      s[StateIndex(ctl, "delta")] = 1.0 + (u(rng) + 1);
      s[StateIndex(ctl, "mu0")] = 30 + 20 * u(rng);
      if (tc.form == PsiForm::kRate) s[StateIndex(ctl, "Psi")] = 0.1 + 0.4 * (u(rng) + 1);
    }
    const int xi_index = StateIndex(ctl, "xi");
    const bool with_xi = xi_index < static_cast<int>(s.size());
    if (with_xi) s[xi_index] = 10 * u(rng);
    const double yd = H.reference_.Value(t);
    const double P = H.Evaluate(t, Eigen::VectorXd::Constant(n, 0.0) + Eigen::VectorXd::Unit(n, 0) * yd, s).signals[0];
    // x near the manifold z_k = 0 (as along a trajectory), so that no z_k is in the hundreds.
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    x[0] = yd + 0.8 * std::min(P, 2.0) * u(rng);
    for (int k = 1; k < n; ++k) x[k] = H.Alpha(H.Evaluate(t, x, s), k) + 0.5 * u(rng);
    const ControlOutput o = H.Evaluate(t, x, s);
    if (o.funnel_violated || std::abs(H.Signal(o, "zeta")) > 0.9) continue;
    if (adaptive) {  // clear of the δ law's switches, where the flow is not differentiable
      const double pif = H.Signal(o, "p");
      if (std::abs(x[0] - yd) / pif > 0.9 || pif < 2 * H.p_.psi_inf) continue;
    }
    // The test's own μ1, partials of α_i (x and θ̂), τ_n.
    const double zeta = H.Signal(o, "zeta"), e = x[0] - yd, a = 1 - H.p_.psi_inf * H.p_.psi_inf;
    const double mu1 = Mu(zeta) / H.Signal(o, "Psi") * EtaPrime(e, a);
    std::vector<std::vector<double>> d_x(n + 1, std::vector<double>(n, 0.0));  // d_x[i][k] = ∂α_i/∂x_{k+1}
    std::vector<Eigen::Vector2d> d_theta(n + 1, Eigen::Vector2d::Zero());
    for (int i = 1; i < n; ++i) {
      for (int k = 0; k < i; ++k) {
        d_x[i][k] = Richardson([&](double h) { return H.DesignAlpha(t, x, x + h * Eigen::VectorXd::Unit(n, k), s, i); }, 1e-5);
      }
      for (int j = 0; j < 2; ++j) {
        d_theta[i][j] = Richardson([&](double h) {
          Eigen::VectorXd sh = s;
          sh[j] += h;
          return H.DesignAlpha(t, x, x, sh, i);
        }, 1e-5);
      }
    }
    Eigen::Vector2d tau = mu1 * H.p_.phi[0].Dot(Eigen::Vector2d(1, 0), x.data()) * H.Z(o, 1) * Eigen::Vector2d(1, 0) +
                          mu1 * H.p_.phi[0].Dot(Eigen::Vector2d(0, 1), x.data()) * H.Z(o, 1) * Eigen::Vector2d(0, 1);
    for (int i = 2; i <= n; ++i) {
      for (int j = 0; j < 2; ++j) {
        const Eigen::Vector2d unit = Eigen::Vector2d::Unit(j);
        double omega = H.p_.phi[i - 1].Dot(unit, x.data());
        for (int k = 1; k < i; ++k) omega -= d_x[i - 1][k - 1] * H.p_.phi[k - 1].Dot(unit, x.data());
        tau[j] += omega * H.Z(o, i);
      }
    }
    const Eigen::Vector2d gamma_tau = H.p_.gamma * tau;
    const Eigen::Vector2d theta_dot = o.state_dot.head(2);
    const bool projecting = (theta_dot - gamma_tau).norm() > 1e-7 * gamma_tau.norm();
    if (projecting != tc.on_bound) continue;

    // V̇ along the exact flow.
    const Eigen::VectorXd x_dot = H.Flow(x, o.v);
    const auto along_flow = [&](double h) {
      const Eigen::VectorXd sh = s + h * o.state_dot;
      return H.Lyapunov(H.Evaluate(t + h, x + h * x_dot, sh), sh);
    };
    const double v_dot = Richardson(along_flow, 2e-6);
    const double v_dot_error = std::abs(Richardson(along_flow, 4e-6) - v_dot);  // its error: truncation falls 16× from 2h to h

    std::map<std::string, double> terms;
    double gains = 0;
    for (int i = 1; i <= n; ++i) gains -= H.p_.c[i - 1] * H.Z(o, i) * H.Z(o, i);
    terms["gains"] = gains;
    if (tc.damping) {
      double damping = mu1 * mu1 * H.Z(o, 1) * H.Z(o, 1);
      for (int i = 2; i <= n; ++i) {
        double sum = 1;
        for (int k = 0; k < i - 1; ++k) sum += d_x[i - 1][k] * d_x[i - 1][k];
        damping += sum * H.Z(o, i) * H.Z(o, i);
      }
      terms["damping"] = -damping;
    }
    if (with_xi) terms["xi"] = (n == 2 ? mu1 : 1.0) * kGain * s[xi_index] * H.Z(o, n - 1);
    const Eigen::Vector2d tilde = H.theta_ - s.head(2);
    double projection = tilde.dot(tau - H.p_.gamma.inverse() * theta_dot);
    for (int i = 2; i < n; ++i) projection += H.Z(o, i) * d_theta[i - 1].dot(gamma_tau - theta_dot);
    if (tc.term == AdaptationTerm::kTable) projection += H.Z(o, n) * d_theta[n - 1].dot(gamma_tau - theta_dot);
    if (tc.on_bound) terms["projection"] = projection;

    double expected = 0, scale = 1;
    for (const auto& [name, value] : terms) {
      expected += value;
      scale += std::abs(value);
    }
    // Where the higher derivatives make v huge (n = 4, |ζ| near 1, nonlinear damping) the
    // time scale of the loop falls below the difference's step: such a state checks nothing.
    if (!(v_dot_error <= 1e-6 * scale)) {
      ++out.unresolved;
      continue;
    }
    const double tolerance = 1e-7 * scale + v_dot_error;
    const double error = std::abs(v_dot - expected);
    out.worst = std::max(out.worst, error / tolerance);
    if (expect_exact) {
      EXPECT_NEAR(v_dot, expected, tolerance) << tc.name << " t=" << t << " x=" << x.transpose() << " s=" << s.transpose();
    }
    for (const auto& [name, value] : terms) {
      if (std::abs(value) > 10 * tolerance) ++out.significant[name];  // dropping it would fail
    }
    ++out.states;
  }
  return out;
}

class LyapunovIdentityAnyOrderTest : public ::testing::TestWithParam<IdentityCase> {};

TEST_P(LyapunovIdentityAnyOrderTest, VDotIsExactlyTheDesignsSum) {
  const IdentityCase& tc = GetParam();
  const int wanted = tc.n == 4 ? 10 : 25;
  Checked c = CheckIdentity(tc, wanted, true);
  EXPECT_EQ(c.states, wanted) << c.unresolved << " states unresolved";
  // The damping terms grow like β⁴ and faster with n (NOTES item 2): where they are on, they
  // dwarf the others, and only they can be told apart from the tolerance.
  std::vector<std::string> present = {tc.damping ? "damping" : "gains"};
  if (tc.saturation && !tc.damping) present.push_back("xi");
  if (tc.on_bound && !tc.damping) present.push_back("projection");
  for (const auto& name : present) {
    // A term above ten tolerances at a state fails the identity there if it is dropped.
    EXPECT_GE(c.significant[name], std::max(3, c.states / 4)) << name << " is too small to be tested";
  }
  RecordProperty("worst_error_over_tolerance", std::to_string(c.worst));
  RecordProperty("unresolved_states", std::to_string(c.unresolved));
}

std::vector<IdentityCase> Cases() {
  std::vector<IdentityCase> cases;
  for (int n = 1; n <= 4; ++n) {
    const std::string N = "N" + std::to_string(n);
    // gppc: nonlinear φ in every step, θ̃ ≠ 0.
    cases.push_back({N + "GppcTableI", n, DecayLaw::kFixed});
    // Nonlinear damping for n ≤ 3: at n = 4 its terms reach |v| ~ 1e47 at ordinary states, and
    // no difference in time resolves V̇ there (3977 of 4000 random states, measured).
    const bool damped = n <= 3;
    if (damped) cases.push_back({N + "GppcTableIDamped", n, DecayLaw::kFixed, PsiForm::kRate, false, true});
    if (n >= 2) {
      cases.push_back({N + "GppcTableII", n, DecayLaw::kFixed, PsiForm::kRate, true});
      cases.push_back({N + "GppcTableII" + (damped ? "Damped" : "") + "OnTheBound", n, DecayLaw::kFixed,
                       PsiForm::kRate, true, damped, true});
      cases.push_back({N + "GppcTableIITableTermOnTheBound", n, DecayLaw::kFixed, PsiForm::kRate, true, false, true,
                       AdaptationTerm::kTable});
    }
    // sappc: both Ψ readings, with the φ_i that the δ model needs exact set to 0.
    const int rate_zero = std::max(0, n - 2), literal_zero = std::max(0, n - 1);
    cases.push_back({N + "SappcRateTableI", n, DecayLaw::kAdaptive, PsiForm::kRate, false, false, false,
                     AdaptationTerm::kProjected, rate_zero});
    cases.push_back({N + "SappcLiteralTableI", n, DecayLaw::kAdaptive, PsiForm::kLiteral, false, false, false,
                     AdaptationTerm::kProjected, literal_zero});
    if (n >= 2) {
      cases.push_back({N + "SappcRateTableII" + (damped ? "Damped" : ""), n, DecayLaw::kAdaptive, PsiForm::kRate,
                       true, damped, false, AdaptationTerm::kProjected, rate_zero});
      cases.push_back({N + "SappcLiteralTableIIOnTheBound", n, DecayLaw::kAdaptive, PsiForm::kLiteral, true, false,
                       true, AdaptationTerm::kProjected, literal_zero});
    }
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Orders, LyapunovIdentityAnyOrderTest, ::testing::ValuesIn(Cases()),
                         [](const auto& test_info) { return test_info.param.name; });

// Where the δ model needs θ (n = 3, psi_form rate, φ1 ≠ 0: β^(3) needs δ̈, hence ė with θ̂
// for θ), the cancellation is not exact: V̇ differs from the design's sum. With θ̂ → θ in the
// model it would be; the residual is what the paper's "β^(k) known" assumption hides.
TEST(LyapunovIdentityAnyOrderTest, SappcResidualWhereTheDeltaModelNeedsTheta) {
  const IdentityCase tc{"N3SappcRateFull", 3, DecayLaw::kAdaptive, PsiForm::kRate};
  const Checked c = CheckIdentity(tc, 25, false);
  EXPECT_EQ(c.states, 25);
  EXPECT_GT(c.worst, 100) << "the residual is well above the identity's tolerance";
  RecordProperty("worst_residual_over_tolerance", std::to_string(c.worst));
}

}  // namespace
}  // namespace ppcbed::ppc
