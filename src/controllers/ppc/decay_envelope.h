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
// Its branches (the law's cases, I(w) at |w| ≥ 1) are Select()s, so that it too is recorded once
// into a program (symbolic_scalar.h) that runs compiled.
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "math/regressor.h"
#include "math/tiered_program.h"
#include "plant/plant.h"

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

// At scalar T: double for callers, Sym when the envelope is recorded.
template <class T>
struct BasicEnvelope {
  T psi = 1.0, P = INFINITY, p = INFINITY;
  T abs_e = 0.0;
  // δ̇ = gain + rate·δ; rate ≠ 0 only in (16)'s Δ2 case (the loop may step it exactly).
  T delta_gain = 0.0, delta_rate = 0.0;
  T psi_dot = 0.0;  // rate form
  std::array<T, kMaxPlantOrder + 1> beta{};  // β^(k), k = 0 … n

  // The scalar fields in one order: the recorded program's outputs, before β^(0 … n).
  std::array<T*, 7> Scalars() { return {&psi, &P, &p, &abs_e, &delta_gain, &delta_rate, &psi_dot}; }
};
using Envelope = BasicEnvelope<double>;

class DecayEnvelope {
 public:
  static constexpr int kMaxParameters = 8;
  // Throws std::invalid_argument for n outside 1 … 4 or more than kMaxParameters parameters.
  DecayEnvelope(const EnvelopeLaw& law, std::vector<Regressor> phi);
  // Where the duals inline beat a compiled call (controller_bench): at n = 1 always, and at
  // n = 2 below this many operations (gppc's 30; sappc's readings, 52–141, gain). Such an
  // envelope keeps no program; at n ≥ 3 the nested duals always lose.
  static constexpr int kShortestProgramAtOrder2 = 40;
  // By the program recorded at construction once it is compiled, by the nested duals until
  // then (which beat the interpreter here); the same bits either way (tests/controllers).
  Envelope Evaluate(const EnvelopeInput& input) const;
  Envelope EvaluateByDuals(const EnvelopeInput& input) const;
  // The recorded program, or nullptr where the duals are faster (see above).
  const TieredProgram* program() const { return program_ ? &*program_ : nullptr; }

  // The inputs at scalar C: double, or Sym when the envelope is recorded.
  template <class C>
  struct Inputs {
    C t{}, delta{}, psi{}, s0{};
    const C* x = nullptr;
    const C* theta_hat = nullptr;
    std::array<C, kMaxPlantOrder + 1> yd{};
  };
  // The model flow F(w) and β(w), w = (x1 … xn, δ, Ψ, t); see the header comment.
  template <class T>
  using Flow = std::array<T, kMaxPlantOrder + 3>;

 private:
  // δ̇ of the law split as gain + rate·δ at |e|, p, P (doubles, duals or recorded).
  template <class T>
  std::array<T, 2> DeltaLaw(const T& abs_e, const T& p, const T& P) const;
  template <class T, class C>
  Flow<T> Field(const Flow<T>& w, const Inputs<C>& in) const;
  template <class T>
  T Psi(const Flow<T>& w) const;
  template <int Depth, class C>
  BasicEnvelope<C> AtDepth(const Inputs<C>& in) const;
  template <class C>
  BasicEnvelope<C> Compute(const Inputs<C>& in) const;
  template <int Depth, class T, class C>
  auto NestedBeta(const Flow<T>& w, const Inputs<C>& in) const;
  StraightLineProgram Record() const;

  EnvelopeLaw law_;
  std::vector<Regressor> phi_;
  int n_;
  int r_;
  double a_;
  std::optional<TieredProgram> program_;  // the envelope recorded for this law (symbolic_scalar.h)
};

}  // namespace ppcbed::ppc
