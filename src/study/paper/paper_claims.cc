#include "study/paper/paper_claims.h"

#include <cmath>

#include "study/paper/paper_numbers.h"

namespace ppcbed {
namespace {

std::string Settling(const RunMetrics& m) { return m.settling_time ? FormatFixed(*m.settling_time, 3) : "never"; }

// The fixed decay rate of the baseline's run of `experiment` (its resolved controller.delta).
std::string FixedDelta(const std::vector<PaperRun>& runs, const std::string& experiment) {
  for (const auto& r : runs) {
    if (r.experiment == experiment && r.controller == "gppc") return General(r.Number("controller.delta"));
  }
  return "?";
}

// "Ψ∞ = 0.01 m" when the settling band is Ψ∞, else "the 0.02 m band (Ψ∞ = 0.01)".
std::string SettlingBand(const PaperRun& r) {
  const double band = r.metrics.settling_band, psi_inf = r.Number("controller.psi_inf");
  if (band == psi_inf) return "Ψ∞ = " + General(band) + " m";
  return "the " + General(band) + " m band (Ψ∞ = " + General(psi_inf) + ")";
}

Claim Theorem3(const std::vector<PaperRun>& runs) {
  Claim c{"Theorem 3 (E3/E4): |e| < P, bounded signals, |u| ≤ ū", true, ""};
  for (const auto& r : runs) {
    if ((r.experiment == "e3" || r.experiment == "e4") && r.controller == "sappc") {
      const RunMetrics& m = r.metrics;
      c.holds = c.holds && m.status == RunStatus::kOk && m.max_e_over_P < 1 && m.peak_abs_u <= r.input_limit;
      c.evidence += r.id + " max|e|/P " + FormatFixed(m.max_e_over_P, 3) + "; ";
    }
  }
  return c;
}

Claim Theorem2(const std::vector<PaperRun>& runs) {
  Claim c{"Theorem 2: δ(t) > 0 for t > 0 and bounded", true,
          "final δ > 0 and finite in every completed sappc run (per-update check: ctest PaperMsdTest)"};
  for (const auto& r : runs) {
    if (r.controller != "sappc" || r.metrics.status != RunStatus::kOk) continue;
    const double d = FinalValue(r.metrics, OutputRole::kDecayRate);
    c.holds = c.holds && d > 0 && std::isfinite(d);
  }
  return c;
}

Claim E1InputPeak(const std::vector<PaperRun>& runs, const std::vector<double>& e1_errors) {
  Claim c{"E1: lower input peak than the fixed δ = " + FixedDelta(runs, "e1") + " for the same initial error", true, ""};
  for (double e0 : e1_errors) {
    const PaperRun& p = FindPaperRun(runs, PaperRunId("e1", "sappc", "ode-continuous", FormatDouble(e0)));
    const PaperRun& g = FindPaperRun(runs, PaperRunId("e1", "gppc", "ode-continuous", FormatDouble(e0)));
    c.holds = c.holds && p.metrics.peak_abs_u < g.metrics.peak_abs_u;
    c.evidence += "e0 = " + General(e0) + ": " + General(p.metrics.peak_abs_u) + " vs " + General(g.metrics.peak_abs_u) + " N; ";
  }
  return c;
}

Claim E2Region(const std::vector<PaperRun>& runs, const Scan& sappc, const Scan& gppc) {
  const PaperRun& e2 = FindPaperRun(runs, PaperRunId("e2", "sappc", "ode", "1"));
  const bool holds = std::isfinite(sappc.limit) && (!std::isfinite(gppc.limit) || sappc.limit > gppc.limit);
  return {"E2: an initial state the fixed δ = " + FixedDelta(runs, "e2") +
              " cannot handle that the proposed controller handles",
          holds,
          "largest x1(0) survived: sappc " + FormatFixed(sappc.limit, 3) + " m, gppc " + FormatFixed(gppc.limit, 3) +
              " m (x2(0) = " + General(e2.Number("initial.x2")) + ", bisection to 1/" +
              std::to_string(1 << Scan::kScanBisections) + " m)"};
}

Claim E3Convergence(const std::vector<PaperRun>& runs) {
  const PaperRun& p = FindPaperRun(runs, PaperRunId("e3", "sappc", "mujoco", ""));
  const PaperRun& g = FindPaperRun(runs, PaperRunId("e3", "gppc", "mujoco", ""));
  const auto& ps = p.metrics.settling_time;
  const auto& gs = g.metrics.settling_time;
  return {"E3: the proposed converges faster than the fixed δ = " + FixedDelta(runs, "e3"), ps && gs && *ps < *gs,
          "settling into " + SettlingBand(p) + ": " + Settling(p.metrics) + " s vs " + Settling(g.metrics) + " s (MuJoCo)"};
}

Claim E4Tracking(const std::vector<PaperRun>& runs) {
  const PaperRun& p = FindPaperRun(runs, PaperRunId("e4", "sappc", "mujoco", ""));
  const PaperRun& g = FindPaperRun(runs, PaperRunId("e4", "gppc", "mujoco", ""));
  const bool both_inside = p.metrics.settling_time == 0.0 && g.metrics.settling_time == 0.0;
  const std::string settling = both_inside ? "both stay inside the " + General(p.metrics.settling_band) +
                                                 " m band from t = 0 (settling 0)"
                                           : "settling " + Settling(p.metrics) + " s vs " + Settling(g.metrics) + " s";
  return {"E4 (e(0) = 0): the proposed tracks tighter than the fixed δ = " + FixedDelta(runs, "e4"),
          p.metrics.iae < g.metrics.iae,
          settling + "; IAE " + General(p.metrics.iae) + " vs " + General(g.metrics.iae) + " m·s, final δ " +
              General(FinalValue(p.metrics, OutputRole::kDecayRate)) + " vs " + FixedDelta(runs, "e4")};
}

}  // namespace

std::vector<Claim> EvaluateClaims(const std::vector<PaperRun>& runs, const std::vector<double>& e1_errors,
                                  const Scan& scan_sappc, const Scan& scan_gppc) {
  return {Theorem3(runs), Theorem2(runs), E1InputPeak(runs, e1_errors), E2Region(runs, scan_sappc, scan_gppc),
          E3Convergence(runs), E4Tracking(runs)};
}

}  // namespace ppcbed
