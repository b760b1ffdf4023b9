// The envelope of the paper's Section II–III at one instant: Ψ, P = I(Ψ) (4), the PIF
// p = I(Ψ S⁻¹(μ0)) (8), the decay-rate law (11)/(16), and β = 1/Ψ with its time derivatives
// β^(1) … β^(n) that the virtual controls need (α_i needs β up to β^(i), v needs β^(n)).
//
// The derivatives are those along the model flow with θ̂ standing in for θ (θ̂ and the input
// held), w = (x1 … xn, δ, Ψ, t):
//   ẋ_k = x_{k+1} + θ̂ᵀφ_k (k < n),   δ̇ = law (11)/(16),   Ψ̇ = −δ(Ψ − Ψ∞) (psi_form rate),   ṫ = 1,
// with Ψ = (1 − Ψ∞)e^{−δt} + Ψ∞ for psi_form literal and y_d(t) its Taylor polynomial at t.
// β^(k) = L_F^k β is computed exactly by nested forward-mode duals, one direction per level:
// w ← w + ε_j F(w) for j = 1 … n, and β^(k) is the coefficient of ε_1⋯ε_k. β^(n) needs
// δ^(n−1) (rate) or δ^(n) (literal), hence e^(n−2) or e^(n−1): never ẋ_n (which needs u).
// delta_ddot: neglect holds δ̇ at its value, so δ^(k) = 0 for k ≥ 2. docs/derivation.md §10.
#pragma once

#include <array>
#include <vector>

#include "plant.h"
#include "regressor.h"

namespace ppcbed::ppc {

struct EnvelopeLaw {
  bool adaptive = true;          // sappc: δ from the law; gppc: δ constant
  bool saturation = true;        // law (16), else (11)
  bool rate_form = true;         // psi_form rate (Ψ a state), else literal
  bool model_delta_derivatives = true;  // delta_ddot: model | neglect
  double psi_inf = 0.0, rho1 = 0.0, rho2 = 0.0;
};

struct EnvelopeInput {
  double t = 0.0;
  const double* x = nullptr;           // x1 … xn
  const double* theta_hat = nullptr;   // r
  double delta = 0.0;
  double psi = 1.0;                    // the Ψ state (rate form)
  double s0 = 0.0;                     // S⁻¹(μ0) (sappc)
  std::array<double, kMaxPlantOrder + 1> yd{};  // y_d^(k), k = 0 … n
};

struct Envelope {
  double psi = 1.0, P = INFINITY, p = INFINITY;
  double abs_e = 0.0;
  // δ̇ = gain + rate·δ; rate ≠ 0 only in (16)'s Δ2 case (the loop may step it exactly).
  double delta_gain = 0.0, delta_rate = 0.0;
  double psi_dot = 0.0;  // rate form
  std::array<double, kMaxPlantOrder + 1> beta{};  // β^(k), k = 0 … n
};

class DecayEnvelope {
 public:
  DecayEnvelope(const EnvelopeLaw& law, std::vector<Regressor> phi);
  Envelope Evaluate(const EnvelopeInput& input) const;

  // δ̇ of the law split as gain + rate·δ at |e|, p, P (doubles or duals).
  template <class T>
  std::array<T, 2> DeltaLaw(const T& abs_e, const T& p, const T& P) const;
  // The model flow F(w) and β(w), w = (x1 … xn, δ, Ψ, t); see the header comment.
  template <class T>
  using Flow = std::array<T, kMaxPlantOrder + 3>;
  template <class T>
  Flow<T> Field(const Flow<T>& w, const EnvelopeInput& in) const;
  template <class T>
  T Psi(const Flow<T>& w) const;

 private:
  template <int Depth>
  Envelope EvaluateAtDepth(const EnvelopeInput& input) const;
  template <int Depth, class T>
  auto NestedBeta(const Flow<T>& w, const EnvelopeInput& in) const;

  EnvelopeLaw law_;
  std::vector<Regressor> phi_;
  int n_;
  double a_;
};

}  // namespace ppcbed::ppc
