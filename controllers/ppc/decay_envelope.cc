#include "ppc/decay_envelope.h"

#include <cmath>
#include <stdexcept>

#include "dual.h"
#include "ppc/funnel_math.h"

namespace ppcbed::ppc {
namespace {

constexpr int kDelta = kMaxPlantOrder, kPsi = kMaxPlantOrder + 1, kTime = kMaxPlantOrder + 2;

// The coefficient of ε_1⋯ε_k in a value nested `values + k` levels deep (outermost ε last).
inline double Coefficient(double x, int, int) { return x; }
template <class T>
double Coefficient(const Dual<T, 1>& x, int values, int derivatives) {
  return values > 0 ? Coefficient(x.v, values - 1, derivatives) : Coefficient(x.d[0], 0, derivatives - 1);
}

}  // namespace

DecayEnvelope::DecayEnvelope(const EnvelopeLaw& law, std::vector<Regressor> phi)
    : law_(law), phi_(std::move(phi)), n_(static_cast<int>(phi_.size())), a_(1.0 - law.psi_inf * law.psi_inf) {
  if (n_ < 1 || n_ > kMaxPlantOrder) throw std::invalid_argument("DecayEnvelope: order out of range");
}

template <class T>
std::array<T, 2> DecayEnvelope::DeltaLaw(const T& abs_e, const T& p, const T& P) const {
  if (Value(p) <= law_.psi_inf) return {T(0.0), T(0.0)};
  if (!law_.saturation || Value(abs_e) <= Value(p)) return {Delta1(abs_e / p, law_.rho1), T(0.0)};  // (11), (16) 1st
  return {T(0.0), Delta2(abs_e, p, P, law_.rho2)};                                                  // (16) 2nd case
}

template <class T>
T DecayEnvelope::Psi(const Flow<T>& w) const {
  using std::exp;
  if (law_.adaptive && law_.rate_form) return w[kPsi];
  return (1.0 - law_.psi_inf) * exp(-w[kDelta] * w[kTime]) + law_.psi_inf;
}

template <class T>
DecayEnvelope::Flow<T> DecayEnvelope::Field(const Flow<T>& w, const EnvelopeInput& in) const {
  Flow<T> f{};
  for (int k = 0; k + 1 < n_; ++k) f[k] = w[k + 1] + phi_[k].Dot(in.theta_hat, w.data());
  f[n_ - 1] = T(NAN);  // ẋ_n needs u: no β^(k) the controller uses depends on it
  f[kTime] = T(1.0);
  if (!law_.adaptive) return f;
  // y_d along t: its Taylor polynomial about the update time, exact in every derivative used.
  const T tau = w[kTime] - in.t;
  T yd(0.0), power(1.0);
  double factorial = 1.0;
  for (int j = 0; j <= n_; ++j) {
    if (j > 0) factorial *= j;
    yd = yd + power * (in.yd[j] / factorial);
    power = power * tau;
  }
  const T e = w[0] - yd;
  const T abs_e = Value(e) >= 0 ? e : -e;
  const T psi = Psi(w);
  const T P = PerformanceI(psi, a_);
  const T p = PerformanceI(psi * in.s0, a_);
  const std::array<T, 2> law = DeltaLaw(abs_e, p, P);
  const T delta_dot = law[0] + law[1] * w[kDelta];
  f[kDelta] = law_.model_delta_derivatives ? delta_dot : T(Value(delta_dot));
  if (law_.rate_form) f[kPsi] = -w[kDelta] * (w[kPsi] - law_.psi_inf);
  return f;
}

template <int Depth, class T>
auto DecayEnvelope::NestedBeta(const Flow<T>& w, const EnvelopeInput& in) const {
  if constexpr (Depth == 0) {
    return 1.0 / Psi(w);
  } else {
    const Flow<T> f = Field(w, in);
    Flow<Dual<T, 1>> lifted;
    for (size_t j = 0; j < w.size(); ++j) lifted[j] = Dual<T, 1>(w[j], {f[j]});
    return NestedBeta<Depth - 1>(lifted, in);
  }
}

template <int Depth>
Envelope DecayEnvelope::EvaluateAtDepth(const EnvelopeInput& in) const {
  Flow<double> w{};
  for (int k = 0; k < n_; ++k) w[k] = in.x[k];
  w[kDelta] = in.delta;
  w[kPsi] = in.psi;
  w[kTime] = in.t;
  Envelope out;
  out.psi = Psi(w);
  out.P = PerformanceI(out.psi, a_);
  out.abs_e = std::abs(in.x[0] - in.yd[0]);
  if (law_.adaptive) {
    out.p = PerformanceI(out.psi * in.s0, a_);
    const std::array<double, 2> law = DeltaLaw(out.abs_e, out.p, out.P);
    out.delta_gain = law[0];
    out.delta_rate = law[1];
    if (law_.rate_form) out.psi_dot = -in.delta * (in.psi - law_.psi_inf);
  }
  const auto beta = NestedBeta<Depth>(w, in);
  for (int k = 0; k <= Depth; ++k) out.beta[k] = Coefficient(beta, Depth - k, k);
  return out;
}

Envelope DecayEnvelope::Evaluate(const EnvelopeInput& in) const {
  static_assert(kMaxPlantOrder == 4, "add the cases below");
  switch (n_) {
    case 1: return EvaluateAtDepth<1>(in);
    case 2: return EvaluateAtDepth<2>(in);
    case 3: return EvaluateAtDepth<3>(in);
    default: return EvaluateAtDepth<4>(in);
  }
}

}  // namespace ppcbed::ppc
