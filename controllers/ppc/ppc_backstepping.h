// Global prescribed performance control by adaptive backstepping with tuning functions
// (Shao, Wang, Yang, Song: "Self-Adjusting Prescribed Performance Control for Nonlinear
// Systems with Input Saturation"), for strict-feedback plants of order n = 1 or 2:
//   ẋ1 = x2 + θᵀφ1(x1) + d1,   ẋ2 = u + θᵀφ2(x1, x2) + d2,   u = Sat(v), |u| ≤ ū.
// θ ∈ ℝʳ is unknown (only ‖θ‖ ≤ θM is known); φ_i = Φ_i x are linear regressors given by the
// scenario. Two registry names share this class:
//   sappc — the proposed controller: decay rate δ(t) from law (16) (with saturation) or (11)
//           (without), δ(0) = 0, guided by the PIF p(t) = I[Ψ(t) S⁻¹(μ0)] of (8).
//   gppc  — the baseline of [zhao2021]: the same design with a constant δ, no PIF, no δ law.
//
// Envelope (4), (5):  P = I(Ψ), β = 1/Ψ, Ψ(0) = 1 so P(0) = ∞, and either
//   psi_form = literal:  Ψ = (1 − Ψ∞) exp(−δ(t)·t) + Ψ∞        (eq. (5) read as written)
//   psi_form = rate:     Ψ̇ = −δ(t) (Ψ − Ψ∞)                   (δ as an instantaneous rate)
// Control (Table I without saturation, Table II with; n = 2 expanded in docs/derivation.md):
//   z1 = S(β η(e)),  z2 = x2 − α1 − ξ  (ξ ≡ 0 without saturation),
//   α1 = −(c1 z1 + μ2)/μ1 − κ μ1 z1 − θ̂ᵀφ1 + ẏ_d,
//   v  = −c2 z2 − μ1 z1 − λξ − θ̂ᵀω2 + ∂α1/∂x1 x2 + Σ_k ∂α1/∂y_d^(k) y_d^(k+1)
//        + Σ_k ∂α1/∂β^(k) β^(k+1) + ∂α1/∂θ̂ θ̂̇ − κ [(∂α1/∂x1)² + 1] z2     (n = 2; v = α1 for n = 1)
//   ω1 = μ1 φ1, ω2 = φ2 − ∂α1/∂x1 φ1, τ1 = ω1 z1, τn = τ_{n−1} + ωn zn,
//   θ̂̇ = Proj(Γ τn) onto the ball ‖θ̂‖ ≤ θM (Krstić, Kanellakopoulos, Kokotović 1995),
//   ξ̇ = −λ ξ + h(v) − v, h(v) = ū tanh(v/ū)  (17), ξ(0) = 0,
// κ = 1 when nonlinear_damping is on (Table II's −μ1 z1 and −[(∂α1/∂x1)² + 1] z2), else 0.
//
// Parameters (scenario `controller:` keys; units for the MSD, x1 in m):
//   c            [1/s]     gains c1..cn, each > 0 (a list of n numbers)
//   gamma        [-]       adaptation gain Γ (r×r, symmetric positive definite; a number means ·I)
//   psi_inf      [-]       Ψ∞ ∈ (0, 1): steady-state bound, P → Ψ∞ (in units of e)
//   theta_max    [-]       θM > 0, bound on ‖θ‖ and on ‖θ̂‖ via the projection
//   theta_hat0   [-]       θ̂(0), ‖θ̂(0)‖ ≤ θM (default 0)
//   phi1, phi2   [-]       regressor matrices Φ_i (r rows, n columns): φ_i = Φ_i x; Φ1 may
//                          only use x1 (strict-feedback form)
//   saturation   bool      Table II (ξ compensator, law (16)) or Table I (no ξ, law (11));
//                          needs a finite ū (PrepareRun refuses ū = ∞: InputLimitKey)
//   compensator  bool      with saturation: ξ in z2 (default true). The paper gives ξ to its
//                          own design only; gppc carries it too unless this is false
//   lambda       [1/s]     λ > 0 of the compensator (saturation with ξ only)
//   nonlinear_damping bool κ above
//   psi_form     literal | rate
//   adaptation_term projected | table: θ̂̇ in ∂α1/∂θ̂·θ̂̇ is Proj(Γτ2) (exact cancellation)
//                or Γτ2 as Table II prints it; equal while the projection is inactive
//   sappc only:  rho1 [1/s²] ϱ1 > 0, rho2 [1/s] ϱ2 > 0 (saturation only), eps0 [-] ε0 ≥ 0,
//                delta_ddot: model | neglect — δ̈ (for β̈) from differentiating the δ law
//                along the model with θ̂ for θ and d = 0, or taken as 0
//                delta_update: exponential | euler — in (16)'s Δ2 case δ̇ = Δ2·δ is
//                declared linear (ControlOutput::state_rate), so the loop steps δ·e^{TΔ2};
//                euler leaves it to forward Euler, δ(1 + TΔ2), clamped at 0
//   gppc only:   delta [1/s] > 0
// Internal state: θ̂ (r), then δ and μ0 (sappc; μ0 is fixed at t = 0 from the initial
// state, derivative 0), ξ (saturation), Ψ (psi_form = rate).
// Signals: P (role kFunnel), p (sappc, kFunnelIndex), Psi, delta (kDecayRate), delta_dot
// (sappc), xi (saturation), zeta, z1, z2 and alpha1 (n = 2), theta_hat_1..r.
// The constructor throws ParameterError naming the key and quoting the bad value.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "controller.h"
#include "ppc/first_virtual_control.h"

namespace ppcbed::ppc {

enum class DecayLaw { kAdaptive, kFixed };  // sappc, gppc
enum class PsiForm { kLiteral, kRate };
enum class DeltaDdot { kModel, kNeglect };
enum class AdaptationTerm { kProjected, kTable };
enum class DeltaUpdate { kExponential, kEuler };

struct PpcParams {
  DecayLaw decay = DecayLaw::kAdaptive;
  std::vector<double> c;
  Eigen::MatrixXd gamma;
  double psi_inf = 0.0;
  double theta_max = 0.0;
  Eigen::VectorXd theta_hat0;
  Eigen::MatrixXd phi1, phi2;  // r × n
  bool saturation = true;
  bool compensator = true;  // ξ of (17) in z_n (saturation only)
  double lambda = 0.0;
  bool nonlinear_damping = false;
  PsiForm psi_form = PsiForm::kRate;
  double rho1 = 0.0, rho2 = 0.0, eps0 = 0.0;
  DeltaDdot delta_ddot = DeltaDdot::kModel;
  AdaptationTerm adaptation_term = AdaptationTerm::kProjected;
  DeltaUpdate delta_update = DeltaUpdate::kExponential;
  double delta = 0.0;  // gppc
};

class PpcBackstepping final : public Controller {
 public:
  PpcBackstepping(const PpcParams& params, int plant_order);

  std::string name() const override { return params_.decay == DecayLaw::kAdaptive ? "sappc" : "gppc"; }
  Eigen::VectorXd InitialState(const ControlContext& context) const override;
  void Evaluate(const ControlContext& context, const Eigen::VectorXd& state, ControlOutput* output) const override;
  void ProjectState(Eigen::VectorXd* state) const override;
  std::string InputLimitKey() const override { return params_.saturation ? "saturation" : ""; }

  // Projection of Krstić et al. for the ball ‖θ̂‖ ≤ θM: Γτ, minus its outward normal part
  // when θ̂ is on (or beyond) the boundary and Γτ points out.
  Eigen::VectorXd Project(const Eigen::VectorXd& theta_hat, const Eigen::VectorXd& gamma_tau) const;
  // μ0 of (8) from the initial state (sappc).
  double InitialMu0(const ControlContext& context) const;
  const PpcParams& params() const { return params_; }

 private:
  // δ̇ = gain + rate·δ from law (16) (saturation) or (11); rate ≠ 0 only in (16)'s Δ2 case.
  struct DecayRateLaw {
    double gain = 0.0, rate = 0.0;
    double Dot(double delta) const { return gain + rate * delta; }
  };
  DecayRateLaw DeltaLaw(double abs_e, double p, double P) const;
  // δ̈: the δ law differentiated along the trajectory; abs_e_dot = d|e|/dt.
  double DeltaDdot(double abs_e, double abs_e_dot, double p, double P, double p_dot, double P_dot, double delta,
                   double delta_dot) const;

  void DeclareOutputs();

  PpcParams params_;
  int n_;
  int r_;
  double a_;
  FirstVirtualControlParams alpha_params_;
  int delta_index_ = -1, mu0_index_ = -1, xi_index_ = -1, psi_index_ = -1;  // in states_
  struct SignalSlots {
    int P = -1, p = -1, psi = -1, delta = -1, delta_dot = -1, xi = -1, zeta = -1, z1 = -1, z2 = -1, alpha1 = -1;
    int theta_hat = -1;  // first of r
  } slots_;  // in signals_
};

}  // namespace ppcbed::ppc
