#include "ppc/first_virtual_control.h"

#include <cmath>

#include "ppc/funnel_math.h"

namespace ppcbed::ppc {

FirstVirtualControl EvaluateFirstVirtualControl(const FirstVirtualControlParams& p,
                                                const FirstVirtualControlInput& in) {
  FirstVirtualControl out;
  const double a = p.a;
  const double e = in.x1 - in.yd;
  const double g = e * e + a;
  const double sg = std::sqrt(g);
  const double beta = in.beta;
  const double eta = e / sg;
  const double eta_p = a / (g * sg);
  const double zeta = beta * eta;
  out.e = e;
  out.zeta = zeta;
  out.phi1 = p.k1 * in.x1;
  if (!(std::abs(zeta) < 1.0)) {
    out.violated = true;
    return out;
  }
  const double z2 = zeta * zeta;
  const double gap = 1.0 - z2;
  out.z1 = zeta / gap;
  out.mu = (1.0 + z2) / (gap * gap);
  out.mu1 = out.mu * beta * eta_p;
  out.mu2 = out.mu * in.beta_dot * eta;

  // A(ζ) = S/μ, B(ζ) = μ S and their ζ-derivatives (docs/derivation.md §3).
  const double A = zeta * gap / (1.0 + z2);
  const double A_p = (1.0 - 4.0 * z2 - z2 * z2) / ((1.0 + z2) * (1.0 + z2));
  const double B = zeta * (1.0 + z2) / (gap * gap * gap);
  const double B_p = (1.0 + 8.0 * z2 + 3.0 * z2 * z2) / (gap * gap * gap * gap);
  const double kappa = p.damping ? 1.0 : 0.0;
  const double g32 = g * sg;         // g^{3/2}
  const double gm32 = 1.0 / g32;     // g^{−3/2}
  const double ratio = in.beta_dot / beta;
  const double theta_k1 = in.theta_hat.dot(p.k1);

  const double T1 = -p.c1 * A * g32 / (a * beta);
  const double T2 = -ratio * e * g / a;
  const double T3 = -kappa * a * beta * gm32 * B;
  out.alpha1 = T1 + T2 + T3 - theta_k1 * in.x1 + in.yd_dot;

  // ∂/∂e of the e-dependent terms; ∂ζ/∂e = β η', ∂ζ/∂β = η = ζ/β.
  const double dT1_de = -p.c1 * A_p - 3.0 * p.c1 * e * A * sg / (a * beta);
  const double dT2_de = -ratio * (3.0 * e * e + a) / a;
  const double dT3_de = -kappa * a * beta * (B_p * beta * a * gm32 * gm32 - 3.0 * e * B * gm32 / g);
  const double d_e = dT1_de + dT2_de + dT3_de;
  out.d_x1 = d_e - theta_k1;
  out.d_yd = -d_e;
  out.d_yd_dot = 1.0;
  const double dT1_db = -p.c1 * g32 / (a * beta * beta) * (A_p * zeta - A);
  const double dT2_db = in.beta_dot / (beta * beta) * e * g / a;
  const double dT3_db = -kappa * a * gm32 * (B + zeta * B_p);
  out.d_beta = dT1_db + dT2_db + dT3_db;
  out.d_beta_dot = -e * g / (a * beta);
  out.d_theta_hat = -out.phi1;
  return out;
}

}  // namespace ppcbed::ppc
