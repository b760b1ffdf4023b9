// The required performance of a run, stated independently of any controller (a scenario's
// `spec:` section): an envelope ρ(t) the tracking error must stay inside, |e(t)| < ρ(t).
//   exponential:  ρ(t) = (ρ0 − ρ∞) e^{−l t} + ρ∞        (Bechlioulis and Rovithakis' form)
//   paper:        ρ(t) = I(Ψ(t)) = √a Ψ / √(1 − Ψ²),  Ψ(t) = (1 − Ψ∞) e^{−δ t} + Ψ∞,
//                 a = 1 − Ψ∞²: the paper's P (4) with a fixed δ; ρ(0) = ∞, ρ∞ = Ψ∞.
// Every controller, PID included, is judged against it (run_metrics.h: SpecMetrics).
#pragma once

#include <cmath>
#include <string>

namespace ppcbed {

// ρ(t) = (ρ0 − ρ∞) e^{−l t} + ρ∞, the exponential envelope of the spec and of the model-free
// funnel laws (lcppc, funnel).
inline double ExponentialEnvelope(double rho0, double rho_inf, double decay, double t) {
  return (rho0 - rho_inf) * std::exp(-decay * t) + rho_inf;
}

struct PerformanceSpec {
  std::string type = "none";  // none | exponential | paper
  double rho0 = 1.0;          // exponential: ρ(0) [x1's unit]
  double rho_inf = 0.01;      // exponential: ρ∞ [x1's unit]
  double decay = 1.0;         // exponential: l [1/s]
  double delta = 1.0;         // paper: δ [1/s]
  double psi_inf = 0.01;      // paper: Ψ∞ ∈ (0, 1) [x1's unit]

  bool Active() const { return type != "none"; }
  double Rho(double t) const {
    if (type == "exponential") return ExponentialEnvelope(rho0, rho_inf, decay, t);
    const double psi = (1.0 - psi_inf) * std::exp(-delta * t) + psi_inf;
    const double gap = 1.0 - psi * psi;
    return gap > 0 ? std::sqrt(1.0 - psi_inf * psi_inf) * psi / std::sqrt(gap) : INFINITY;
  }
  double RhoInfinity() const { return type == "exponential" ? rho_inf : psi_inf; }
};

}  // namespace ppcbed
