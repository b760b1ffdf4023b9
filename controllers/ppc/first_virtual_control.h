// The first virtual control α1 of Tables I/II and every partial derivative the second
// step needs. α1 is a function of (x1, θ̂, y_d, ẏ_d, β, β̇); with e = x1 − y_d, ζ = β η(e),
// g = e² + a, a = 1 − Ψ∞², and the regressor φ1 = k1·x1 (k1 ∈ ℝʳ, linear in x1):
//
//   α1 = −(c1 z1 + μ2)/μ1 − κ μ1 z1 − θ̂ᵀφ1 + ẏ_d,   μ1 = μ β η', μ2 = μ β̇ η
//      = −c1 A(ζ) g^{3/2}/(a β) − (β̇/β) e g / a − κ a β g^{−3/2} B(ζ) − (θ̂ᵀk1) x1 + ẏ_d
//
// with A = S/μ = ζ(1 − ζ²)/(1 + ζ²), B = μ S = ζ(1 + ζ²)/(1 − ζ²)³, and κ = 1 when the
// nonlinear damping term −μ1 z1 of Table II is on, 0 otherwise (Table I). The derivation of
// the partials is in docs/derivation.md §3; tests/controllers/first_virtual_control_test.cc
// checks each against a central finite difference.
#pragma once

#include <Eigen/Core>

namespace ppcbed::ppc {

struct FirstVirtualControlParams {
  double c1 = 0.0;        // 1/s
  double a = 0.0;         // 1 − Ψ∞²
  bool damping = false;   // κ
  Eigen::VectorXd k1;     // φ1 = k1·x1
};

struct FirstVirtualControlInput {
  double x1 = 0.0, yd = 0.0, yd_dot = 0.0, beta = 1.0, beta_dot = 0.0;
  Eigen::VectorXd theta_hat;
};

struct FirstVirtualControl {
  bool violated = false;  // |ζ| ≥ 1: outside the funnel, nothing below is defined
  double e = 0, zeta = 0, z1 = 0, mu = 0, mu1 = 0, mu2 = 0;
  double alpha1 = 0;
  double d_x1 = 0, d_yd = 0, d_yd_dot = 0, d_beta = 0, d_beta_dot = 0;
  Eigen::VectorXd d_theta_hat;  // ∂α1/∂θ̂ (row, stored as a vector)
  Eigen::VectorXd phi1;         // φ1(x1)
};

FirstVirtualControl EvaluateFirstVirtualControl(const FirstVirtualControlParams& params,
                                                const FirstVirtualControlInput& input);

}  // namespace ppcbed::ppc
