#include "controllers/ppc/decay_envelope.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "controllers/ppc/funnel_math.h"
#include "math/dual.h"
#include "math/symbolic_scalar.h"

namespace ppcbed::ppc {
namespace {

constexpr int kDelta = kMaxPlantOrder, kPsi = kMaxPlantOrder + 1, kTime = kMaxPlantOrder + 2;

// The coefficient of ε_1⋯ε_k in a value nested `values + k` levels deep (outermost ε last).
inline double Coefficient(double x, int, int) { return x; }
inline Sym Coefficient(const Sym& x, int, int) { return x; }
template <class T>
auto Coefficient(const Dual<T, 1>& x, int values, int derivatives) {
  return values > 0 ? Coefficient(x.v, values - 1, derivatives) : Coefficient(x.d[0], 0, derivatives - 1);
}

}  // namespace

DecayEnvelope::DecayEnvelope(const EnvelopeLaw& law, std::vector<Regressor> phi)
    : law_(law), phi_(std::move(phi)), n_(static_cast<int>(phi_.size())),
      r_(phi_.empty() ? 0 : phi_[0].size()), a_(1.0 - law.psi_inf * law.psi_inf) {
  if (n_ < 1 || n_ > kMaxPlantOrder) throw std::invalid_argument("DecayEnvelope: order out of range");
  if (r_ > kMaxParameters) throw std::invalid_argument("DecayEnvelope: more than 8 parameters");
  if (n_ == 1) return;
  StraightLineProgram recorded = Record();
  if (n_ >= 3 || recorded.operations() >= kShortestProgramAtOrder2) program_.emplace(std::move(recorded));
}

template <class T>
std::array<T, 2> DecayEnvelope::DeltaLaw(const T& abs_e, const T& p, const T& P) const {
  const T zero(0.0);
  const auto floor = LessEqual(p, law_.psi_inf);  // both 0
  const T first = Delta1(abs_e / p, law_.rho1);   // (11), (16) 1st case: the gain
  if (!law_.saturation) return {Select(floor, zero, first), zero};
  const auto inside = LessEqual(abs_e, p);
  const T second = Delta2(abs_e, p, P, law_.rho2);  // (16) 2nd case: the rate
  return {Select(floor, zero, Select(inside, first, zero)), Select(floor, zero, Select(inside, zero, second))};
}

template <class T>
T DecayEnvelope::Psi(const Flow<T>& w) const {
  using std::exp;
  if (law_.adaptive && law_.rate_form) return w[kPsi];
  return (1.0 - law_.psi_inf) * exp(-w[kDelta] * w[kTime]) + law_.psi_inf;
}

template <class T, class C>
DecayEnvelope::Flow<T> DecayEnvelope::Field(const Flow<T>& w, const Inputs<C>& in) const {
  Flow<T> f{};
  for (int k = 0; k + 1 < n_; ++k) {  // x_{k+1} + θ̂ᵀφ_k, the sum as Regressor::Dot forms it
    T unknown(0.0);
    const std::vector<Expression>& entries = phi_[static_cast<size_t>(k)].entries();
    for (size_t j = 0; j < entries.size(); ++j) {
      if (entries[j].IsZero()) continue;
      unknown = unknown + TimesCoefficient(entries[j].Evaluate<T>(w.data()), in.theta_hat[j]);
    }
    f[k] = w[k + 1] + unknown;
  }
  f[n_ - 1] = T(NAN);  // ẋ_n needs u: no β^(k) the controller uses depends on it
  f[kTime] = T(1.0);
  if (!law_.adaptive) return f;
  // y_d along t: its Taylor polynomial about the update time, exact in every derivative used.
  const T tau = MinusCoefficient(w[kTime], in.t);
  T yd(0.0), power(1.0);
  double factorial = 1.0;
  for (int j = 0; j <= n_; ++j) {
    if (j > 0) factorial *= j;
    yd = yd + TimesCoefficient(power, in.yd[j] / factorial);
    power = power * tau;
  }
  const T e = w[0] - yd;
  const T abs_e = AbsError(e);
  const T psi = Psi(w);
  const T P = PerformanceI(psi, a_);
  const T p = PerformanceI(TimesCoefficient(psi, in.s0), a_);
  const std::array<T, 2> law = DeltaLaw(abs_e, p, P);
  const T delta_dot = law[0] + law[1] * w[kDelta];
  f[kDelta] = law_.model_delta_derivatives ? delta_dot : DropDerivatives(delta_dot);
  if (law_.rate_form) f[kPsi] = -w[kDelta] * (w[kPsi] - law_.psi_inf);
  return f;
}

template <int Depth, class T, class C>
auto DecayEnvelope::NestedBeta(const Flow<T>& w, const Inputs<C>& in) const {
  if constexpr (Depth == 0) {
    return 1.0 / Psi(w);
  } else {
    const Flow<T> f = Field(w, in);
    Flow<Dual<T, 1>> lifted;
    for (size_t j = 0; j < w.size(); ++j) lifted[j] = Dual<T, 1>(w[j], {f[j]});
    return NestedBeta<Depth - 1>(lifted, in);
  }
}

template <int Depth, class C>
BasicEnvelope<C> DecayEnvelope::AtDepth(const Inputs<C>& in) const {
  Flow<C> w{};
  for (int k = 0; k < n_; ++k) w[k] = in.x[k];
  w[kDelta] = in.delta;
  w[kPsi] = in.psi;
  w[kTime] = in.t;
  BasicEnvelope<C> out;
  out.psi = Psi(w);
  out.P = PerformanceI(out.psi, a_);
  out.abs_e = AbsError(in.x[0] - in.yd[0]);
  if (law_.adaptive) {
    out.p = PerformanceI(out.psi * in.s0, a_);
    const std::array<C, 2> law = DeltaLaw(out.abs_e, out.p, out.P);
    out.delta_gain = law[0];
    out.delta_rate = law[1];
    if (law_.rate_form) out.psi_dot = -in.delta * (in.psi - law_.psi_inf);
  }
  const auto beta = NestedBeta<Depth>(w, in);
  for (int k = 0; k <= Depth; ++k) out.beta[k] = Coefficient(beta, Depth - k, k);
  return out;
}

template <class C>
BasicEnvelope<C> DecayEnvelope::Compute(const Inputs<C>& in) const {
  static_assert(kMaxPlantOrder == 4, "add the cases below");
  switch (n_) {
    case 1: return AtDepth<1>(in);
    case 2: return AtDepth<2>(in);
    case 3: return AtDepth<3>(in);
    default: return AtDepth<4>(in);
  }
}

// Program inputs: t, δ, Ψ, s0, x1 … xn, θ̂ (r), y_d^(0 … n); outputs: Scalars(), then β^(0 … n).
StraightLineProgram DecayEnvelope::Record() const {
  SymbolicGraph graph;
  const SymbolicGraph::Scope scope(&graph);
  Inputs<Sym> in;
  in.t = graph.Input();
  in.delta = graph.Input();
  in.psi = graph.Input();
  in.s0 = graph.Input();
  std::vector<Sym> x(static_cast<size_t>(n_)), theta(static_cast<size_t>(r_));
  for (Sym& v : x) v = graph.Input();
  for (Sym& v : theta) v = graph.Input();
  for (int k = 0; k <= n_; ++k) in.yd[static_cast<size_t>(k)] = graph.Input();
  in.x = x.data();
  in.theta_hat = theta.data();
  BasicEnvelope<Sym> r = Compute(in);
  std::vector<Sym> outputs;
  for (Sym* scalar : r.Scalars()) outputs.push_back(*scalar);
  outputs.insert(outputs.end(), r.beta.begin(), r.beta.begin() + n_ + 1);
  return StraightLineProgram(graph, outputs);
}

Envelope DecayEnvelope::EvaluateByDuals(const EnvelopeInput& e) const {
  return Compute(Inputs<double>{e.t, e.delta, e.psi, e.s0, e.x, e.theta_hat, e.yd});
}

Envelope DecayEnvelope::Evaluate(const EnvelopeInput& e) const {
  if (!program_) return EvaluateByDuals(e);
  std::array<double, 4 + 2 * kMaxPlantOrder + 1 + kMaxParameters> inputs;
  double* p = inputs.data();
  *p++ = e.t;
  *p++ = e.delta;
  *p++ = e.psi;
  *p++ = e.s0;
  p = std::copy(e.x, e.x + n_, p);
  p = std::copy(e.theta_hat, e.theta_hat + r_, p);
  std::copy(e.yd.begin(), e.yd.begin() + n_ + 1, p);
  std::array<double, 7 + kMaxPlantOrder + 1> o;  // Scalars(), then β
  if (!program_->RunCompiled(inputs.data(), o.data())) return EvaluateByDuals(e);
  Envelope out;
  const double* next = o.data();
  for (double* scalar : out.Scalars()) *scalar = *next++;
  std::copy(next, next + n_ + 1, out.beta.begin());
  return out;
}

}  // namespace ppcbed::ppc
