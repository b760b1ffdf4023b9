#include "ppc/ppc_backstepping.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "config_error.h"
#include "ppc/funnel_math.h"

namespace ppcbed::ppc {
namespace {

std::string Quote(double x) { return FormatDouble(x); }

void RequirePositive(double x, const std::string& key, const std::string& unit) {
  if (!(x > 0) || !std::isfinite(x)) {
    throw ParameterError(key, "must be a positive number" + unit + " (got " + Quote(x) + ")");
  }
}

}  // namespace

PpcBackstepping::PpcBackstepping(const PpcParams& params, int plant_order) : params_(params), n_(plant_order) {
  const PpcParams& p = params_;
  if (n_ != 1 && n_ != 2) {
    throw ParameterError("name", "supports plants of order 1 or 2, this plant has order " + std::to_string(n_));
  }
  if (static_cast<int>(p.c.size()) != n_) {
    throw ParameterError("c", "needs " + std::to_string(n_) + " gains c1..c" + std::to_string(n_) + " (got " +
                                  std::to_string(p.c.size()) + ")");
  }
  for (size_t i = 0; i < p.c.size(); ++i) {
    if (!(p.c[i] > 0) || !std::isfinite(p.c[i])) {
      throw ParameterError("c", "c" + std::to_string(i + 1) + " must be positive (got " + Quote(p.c[i]) + ")");
    }
  }
  if (!(p.psi_inf > 0 && p.psi_inf < 1)) throw ParameterError("psi_inf", "must lie in (0, 1) (got " + Quote(p.psi_inf) + ")");
  RequirePositive(p.theta_max, "theta_max", "");
  r_ = static_cast<int>(p.phi1.rows());
  if (r_ < 1) throw ParameterError("phi1", "needs at least one row (one unknown parameter)");
  if (p.phi1.cols() != n_) {
    throw ParameterError("phi1", "needs " + std::to_string(n_) + " columns (x1..xn), got " + std::to_string(p.phi1.cols()));
  }
  if (n_ == 2 && (p.phi2.rows() != r_ || p.phi2.cols() != 2)) {
    throw ParameterError("phi2", "must be " + std::to_string(r_) + "x2 like phi1 (got " + std::to_string(p.phi2.rows()) +
                                     "x" + std::to_string(p.phi2.cols()) + ")");
  }
  if (n_ == 2 && p.phi1.col(1).cwiseAbs().maxCoeff() != 0.0) {
    throw ParameterError("phi1", "may depend on x1 only (strict-feedback form): its x2 column must be 0");
  }
  if (p.gamma.rows() != r_ || p.gamma.cols() != r_) {
    throw ParameterError("gamma", "must be " + std::to_string(r_) + "x" + std::to_string(r_) + " (got " +
                                      std::to_string(p.gamma.rows()) + "x" + std::to_string(p.gamma.cols()) + ")");
  }
  for (Eigen::Index i = 0; i < p.gamma.size(); ++i) {
    if (!std::isfinite(p.gamma.data()[i])) throw ParameterError("gamma", "entries must be finite (got " + Quote(p.gamma.data()[i]) + ")");
  }
  if (p.gamma != p.gamma.transpose()) throw ParameterError("gamma", "must be symmetric");  // exact, no norm to overflow
  if (Eigen::LLT<Eigen::MatrixXd>(p.gamma).info() != Eigen::Success) {
    const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(p.gamma).eigenvalues().minCoeff();
    throw ParameterError("gamma", "must be positive definite (smallest eigenvalue " + Quote(smallest) + ")");
  }
  if (p.theta_hat0.size() != r_) {
    throw ParameterError("theta_hat0", "needs " + std::to_string(r_) + " entries (got " + std::to_string(p.theta_hat0.size()) + ")");
  }
  if (p.theta_hat0.norm() > p.theta_max) {
    throw ParameterError("theta_hat0", "has norm " + Quote(p.theta_hat0.norm()) + " > theta_max " + Quote(p.theta_max));
  }
  if (p.saturation) {
    if (n_ == 1) throw ParameterError("saturation", "Table II needs n >= 2 (the compensator ξ enters z_n, n > 1)");
    if (p.compensator) RequirePositive(p.lambda, "lambda", " in 1/s");
  }
  if (p.decay == DecayLaw::kAdaptive) {
    RequirePositive(p.rho1, "rho1", "");
    if (p.saturation) RequirePositive(p.rho2, "rho2", "");
    if (!(p.eps0 >= 0) || !std::isfinite(p.eps0)) throw ParameterError("eps0", "must be >= 0 (got " + Quote(p.eps0) + ")");
  } else {
    RequirePositive(p.delta, "delta", " in 1/s");
  }
  a_ = 1.0 - p.psi_inf * p.psi_inf;
  alpha_params_.c1 = p.c[0];
  alpha_params_.a = a_;
  alpha_params_.damping = p.nonlinear_damping;
  alpha_params_.k1 = p.phi1.col(0);

  DeclareOutputs();
}

// State and signals, declared once: each slot index is what Evaluate writes.
void PpcBackstepping::DeclareOutputs() {
  const PpcParams& p = params_;
  const bool adaptive = p.decay == DecayLaw::kAdaptive;
  for (int k = 1; k <= r_; ++k) states_.Add(std::string("theta_hat_").append(std::to_string(k)), "-");
  if (adaptive) {
    delta_index_ = states_.Add("delta", "1/s");
    mu0_index_ = states_.Add("mu0", "-");
  }
  if (p.saturation && p.compensator) xi_index_ = states_.Add("xi", "[u]");
  if (p.psi_form == PsiForm::kRate && adaptive) psi_index_ = states_.Add("Psi", "-");

  slots_.P = signals_.Add(OutputRole::kFunnel, "[x1]");
  if (adaptive) slots_.p = signals_.Add(OutputRole::kFunnelIndex, "[x1]");
  slots_.psi = signals_.Add("Psi", "-");
  slots_.delta = signals_.Add(OutputRole::kDecayRate, "1/s");
  if (adaptive) slots_.delta_dot = signals_.Add("delta_dot", "1/s^2");
  if (xi_index_ >= 0) slots_.xi = signals_.Add("xi", "[u]");
  slots_.zeta = signals_.Add("zeta", "-");
  slots_.z1 = signals_.Add("z1", "-");
  if (n_ == 2) {
    slots_.z2 = signals_.Add("z2", "[x2]");
    slots_.alpha1 = signals_.Add("alpha1", "[x2]");
  }
  for (int k = 1; k <= r_; ++k) {
    const int slot = signals_.Add(std::string("theta_hat_").append(std::to_string(k)), "-");
    if (k == 1) slots_.theta_hat = slot;
  }
}

double PpcBackstepping::InitialMu0(const ControlContext& c) const {
  // At t = 0: Ψ = 1, β = 1, β̇ = 0 (δ(0) = 0 in both Ψ forms), ξ(0) = 0.
  FirstVirtualControlInput in;
  in.x1 = c.x[0];
  in.yd = c.reference.value[0];
  in.yd_dot = c.reference.value[1];
  in.theta_hat = params_.theta_hat0;
  const FirstVirtualControl f = EvaluateFirstVirtualControl(alpha_params_, in);
  double sum = f.z1 * f.z1;
  if (n_ == 2) {
    const double z2 = c.x[1] - f.alpha1;
    sum += z2 * z2;
  }
  const double lambda_max_inv = 1.0 / Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(params_.gamma).eigenvalues().minCoeff();
  const double spread = params_.theta_max + params_.theta_hat0.norm();
  return std::sqrt(sum + lambda_max_inv * spread * spread + params_.eps0);
}

Eigen::VectorXd PpcBackstepping::InitialState(const ControlContext& c) const {
  Eigen::VectorXd s = Eigen::VectorXd::Zero(states_.size());
  s.head(r_) = params_.theta_hat0;
  if (delta_index_ >= 0) {
    s[delta_index_] = 0.0;
    s[mu0_index_] = InitialMu0(c);
  }
  if (psi_index_ >= 0) s[psi_index_] = 1.0;
  return s;
}

Eigen::VectorXd PpcBackstepping::Project(const Eigen::VectorXd& theta, const Eigen::VectorXd& gamma_tau) const {
  const double bound2 = params_.theta_max * params_.theta_max;
  const double outward = theta.dot(gamma_tau);  // ∇𝒫ᵀΓτ / 2 for 𝒫 = ‖θ̂‖² − θM²
  if (theta.squaredNorm() < bound2 || outward <= 0) return gamma_tau;
  const Eigen::VectorXd gamma_theta = params_.gamma * theta;
  return gamma_tau - gamma_theta * (outward / theta.dot(gamma_theta));
}

void PpcBackstepping::ProjectState(Eigen::VectorXd* s) const {
  const double norm = s->head(r_).norm();
  if (norm > params_.theta_max) {
    s->head(r_) *= params_.theta_max / norm;
    // Rounding can leave the scaled norm an ulp above θM; shrink until it is not.
    while (s->head(r_).norm() > params_.theta_max) s->head(r_) *= std::nextafter(1.0, 0.0);
  }
  if (delta_index_ >= 0) (*s)[delta_index_] = std::max(0.0, (*s)[delta_index_]);
  if (psi_index_ >= 0) (*s)[psi_index_] = std::clamp((*s)[psi_index_], params_.psi_inf, 1.0);
}

PpcBackstepping::DecayRateLaw PpcBackstepping::DeltaLaw(double abs_e, double p, double P) const {
  if (p <= params_.psi_inf) return {};
  if (!params_.saturation || abs_e <= p) return {Delta1(abs_e / p, params_.rho1), 0.0};  // (11), (16) first case
  return {0.0, Delta2(abs_e, p, P, params_.rho2)};                                      // (16) second case
}

double PpcBackstepping::DeltaDdot(double abs_e, double abs_e_dot, double p, double P, double p_dot, double P_dot,
                                  double delta, double delta_dot) const {
  if (p <= params_.psi_inf) return 0.0;
  if (!params_.saturation || abs_e <= p) {
    const double ratio_dot = (abs_e_dot * p - abs_e * p_dot) / (p * p);
    return 2.0 * params_.rho1 * (abs_e / p - 1.0) * ratio_dot;
  }
  if (!std::isfinite(P)) return 0.0;  // Δ2 ≡ 0 while P = ∞
  const double log_L_dot = (P_dot - abs_e_dot) / (P - abs_e) - (P_dot - p_dot) / (P - p);
  return params_.rho2 * (log_L_dot * delta + std::log((P - abs_e) / (P - p)) * delta_dot);
}

void PpcBackstepping::Evaluate(const ControlContext& c, const Eigen::VectorXd& s, ControlOutput* out) const {
  const PpcParams& p = params_;
  const Eigen::VectorXd theta = s.head(r_);
  const bool adaptive = delta_index_ >= 0;
  const double delta = adaptive ? s[delta_index_] : p.delta;
  const double xi = xi_index_ >= 0 ? s[xi_index_] : 0.0;
  const double t = c.t;
  const double yd = c.reference.value[0], yd_dot = c.reference.value[1], yd_ddot = c.reference.value[2];
  const double e = c.x[0] - yd;
  const double abs_e = std::abs(e);
  const double one_minus = 1.0 - p.psi_inf;

  // Envelope Ψ, P and PIF p at t; then δ̇ and Ψ̇ (δ̇ needs Ψ only, Ψ̇ needs δ̇ in the literal form).
  const double decay = std::exp(-delta * t);
  const double psi = psi_index_ >= 0 ? s[psi_index_] : one_minus * decay + p.psi_inf;
  const double P = PerformanceI(psi, a_);
  const double s0 = adaptive ? SInverse(s[mu0_index_]) : 0.0;
  const double pif = adaptive ? PerformanceI(psi * s0, a_) : INFINITY;
  const DecayRateLaw delta_law = adaptive ? DeltaLaw(abs_e, pif, P) : DecayRateLaw{};
  const double delta_dot = delta_law.Dot(delta);
  const double q_dot = delta_dot * t + delta;  // d(δ t)/dt, literal form
  const double psi_dot = psi_index_ >= 0 ? -delta * (psi - p.psi_inf) : -one_minus * decay * q_dot;
  const double beta = 1.0 / psi;
  const double beta_dot = -psi_dot / (psi * psi);

  FirstVirtualControlInput in;
  in.x1 = c.x[0];
  in.yd = yd;
  in.yd_dot = yd_dot;
  in.beta = beta;
  in.beta_dot = beta_dot;
  in.theta_hat = theta;
  const FirstVirtualControl f = EvaluateFirstVirtualControl(alpha_params_, in);

  double v = 0.0, z2 = 0.0;
  Eigen::VectorXd tau = f.mu1 * f.phi1 * f.z1;  // τ1 = ω1 z1
  Eigen::VectorXd omega2;
  if (!f.violated && n_ == 2) {
    z2 = c.x[1] - f.alpha1 - xi;
    omega2 = p.phi2 * c.x - f.d_x1 * f.phi1;
    tau += omega2 * z2;
  }
  const Eigen::VectorXd gamma_tau = p.gamma * tau;
  const Eigen::VectorXd theta_dot = f.violated ? Eigen::VectorXd::Zero(r_) : Project(theta, gamma_tau);
  // θ̂̇ in v's term ∂α1/∂θ̂·θ̂̇: the update as integrated, or Γτ2 as Table II prints it.
  const Eigen::VectorXd& theta_dot_in_v = p.adaptation_term == AdaptationTerm::kProjected ? theta_dot : gamma_tau;

  double delta_ddot = 0.0;
  if (f.violated) {
    out->funnel_violated = true;
    v = 0.0;
  } else if (n_ == 1) {
    v = f.alpha1;
  } else {
    // β̈ from Ψ̈, which needs δ̈ (docs/derivation.md §4).
    if (adaptive && p.delta_ddot == DeltaDdot::kModel) {
      const double e_dot = c.x[1] + theta.dot(f.phi1) - yd_dot;  // model with θ̂ for θ, d = 0
      const double abs_e_dot = e >= 0 ? e_dot : -e_dot;
      const double p_dot = PerformanceIPrime(psi * s0, a_) * s0 * psi_dot;
      const double P_dot = PerformanceIPrime(psi, a_) * psi_dot;
      delta_ddot = DeltaDdot(abs_e, abs_e_dot, pif, P, p_dot, P_dot, delta, delta_dot);
    }
    const double psi_ddot = psi_index_ >= 0 ? -delta_dot * (psi - p.psi_inf) - delta * psi_dot
                                            : one_minus * decay * (q_dot * q_dot - (delta_ddot * t + 2.0 * delta_dot));
    const double beta_ddot = (2.0 * psi_dot * psi_dot - psi * psi_ddot) / (psi * psi * psi);
    const double kappa = p.nonlinear_damping ? 1.0 : 0.0;
    v = -p.c[1] * z2 - f.mu1 * f.z1 - p.lambda * xi * (xi_index_ >= 0 ? 1.0 : 0.0) - theta.dot(omega2) +
        f.d_x1 * c.x[1] + f.d_yd * yd_dot + f.d_yd_dot * yd_ddot + f.d_beta * beta_dot + f.d_beta_dot * beta_ddot +
        f.d_theta_hat.dot(theta_dot_in_v) - kappa * (f.d_x1 * f.d_x1 + 1.0) * z2;
  }

  out->v = v;
  out->state_dot.setZero();
  out->state_dot.head(r_) = theta_dot;
  out->state_rate.setZero();
  if (adaptive) {
    out->state_dot[delta_index_] = delta_dot;
    // Exact over the period in the Δ2 case (δ·exp(TΔ2) > 0); forward Euler can cross zero.
    if (p.delta_update == DeltaUpdate::kExponential) out->state_rate[delta_index_] = delta_law.rate;
  }
  if (xi_index_ >= 0) {
    const double h = c.input_limit * std::tanh(v / c.input_limit);
    out->state_dot[xi_index_] = -p.lambda * xi + h - v;
  }
  if (psi_index_ >= 0) out->state_dot[psi_index_] = psi_dot;

  Eigen::VectorXd& signal = out->signals;
  signal[slots_.P] = P;
  if (adaptive) signal[slots_.p] = pif;
  signal[slots_.psi] = psi;
  signal[slots_.delta] = delta;
  if (adaptive) signal[slots_.delta_dot] = delta_dot;
  if (xi_index_ >= 0) signal[slots_.xi] = xi;
  signal[slots_.zeta] = f.zeta;
  signal[slots_.z1] = f.z1;
  if (n_ == 2) {
    signal[slots_.z2] = z2;
    signal[slots_.alpha1] = f.alpha1;
  }
  signal.segment(slots_.theta_hat, r_) = theta;
}

}  // namespace ppcbed::ppc
