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

namespace ppcbed::ppc {

inline double Eta(double e, double a) { return e / std::sqrt(e * e + a); }
inline double EtaPrime(double e, double a) {
  const double g = e * e + a;
  return a / (g * std::sqrt(g));
}
inline double PerformanceI(double w, double a) {
  const double gap = 1.0 - w * w;
  return gap > 0 ? std::sqrt(a) * w / std::sqrt(gap) : (w > 0 ? INFINITY : -INFINITY);
}
inline double PerformanceIPrime(double w, double a) {
  const double gap = 1.0 - w * w;
  return gap > 0 ? std::sqrt(a) / (gap * std::sqrt(gap)) : INFINITY;
}
inline double S(double zeta) { return zeta / (1.0 - zeta * zeta); }
inline double SInverse(double s) { return 2.0 * s / (1.0 + std::sqrt(1.0 + 4.0 * s * s)); }
inline double Mu(double zeta) {
  const double gap = 1.0 - zeta * zeta;
  return (1.0 + zeta * zeta) / (gap * gap);
}
inline double Delta1(double ratio, double rho1) { return rho1 * (ratio - 1.0) * (ratio - 1.0); }
inline double Delta2(double abs_e, double p, double P, double rho2) {
  if (!std::isfinite(P)) return 0.0;
  return rho2 * std::log((p - abs_e) / (P - p) + 1.0);
}

}  // namespace ppcbed::ppc
