// The scalar functions of global prescribed performance (paper Section II and Table I),
// with a = 1 − Ψ∞² throughout:
//   η(e)  = e / √(e² + a)                  normalised error, |η| < 1, e = I(η)
//   η'(e) = a / (e² + a)^{3/2}             (the paper's ρ)
//   I(w)  = √a · w / √(1 − w²)             P = I(Ψ) (4), p = I(Ψ S⁻¹(μ0)) (8)
//   S(ζ)  = ζ / (1 − ζ²)                   z1 = S(ζ), ζ = β η(e)
//   S⁻¹(s) = 2s / (1 + √(1 + 4s²))          (= (√(4s²+1) − 1)/(2s), without cancellation)
//   μ(ζ)  = S'(ζ) = (1 + ζ²) / (1 − ζ²)²
//   Δ1(r) = ϱ1 (r − 1)²                    (11), (16), r = |e|/p
//   Δ2    = ϱ2 log((p − |e|)/(P − p) + 1)   (16); 0 when P = ∞ (its limit)
#pragma once

#include <cmath>

#include "math/dual.h"

namespace ppcbed::ppc {

// Templated on the scalar so that the same lines serve plain doubles, the dual numbers that
// differentiate them (dual.h) and recorded scalars (symbolic_scalar.h): branches are Select()s.
template <class T>
T Eta(const T& e, double a) {
  using std::sqrt;
  return e / sqrt(e * e + a);
}
template <class T>
T EtaPrime(const T& e, double a) {
  using std::sqrt;
  const T g = e * e + a;
  return a / (g * sqrt(g));
}
template <class T>
T PerformanceI(const T& w, double a) {
  using std::sqrt;
  const T gap = 1.0 - w * w;
  const T outside = Select(Less(0.0, w), T(INFINITY), T(-INFINITY));
  return Select(Less(0.0, gap), std::sqrt(a) * w / sqrt(gap), outside);
}
inline double S(double zeta) { return zeta / (1.0 - zeta * zeta); }
inline double SInverse(double s) { return 2.0 * s / (1.0 + std::sqrt(1.0 + 4.0 * s * s)); }
inline double Mu(double zeta) {
  const double gap = 1.0 - zeta * zeta;
  return (1.0 + zeta * zeta) / (gap * gap);
}
// |e| as a Select for every scalar type alike, so that the law at the update and its flow in
// the recorded envelope are one node (std::abs would differ from it only by the sign of a zero
// e, which no use of |e| can see: |e|/p − 1, |e| ≤ p and p − |e| come out the same).
template <class T>
T AbsError(const T& e) {
  return Select(LessEqual(0.0, e), e, -e);
}
template <class T>
T Delta1(const T& ratio, double rho1) {
  return rho1 * (ratio - 1.0) * (ratio - 1.0);
}
template <class T>
T Delta2(const T& abs_e, const T& p, const T& P, double rho2) {
  using std::log;
  return Select(IsFinite(P), rho2 * log((p - abs_e) / (P - p) + 1.0), T(0.0));
}

}  // namespace ppcbed::ppc
