#include "study/paper/paper_ablations.h"

#include <cmath>

#include "study/paper/paper_numbers.h"
#include "trace/trace_reader.h"

namespace ppcbed {
namespace {

std::string SettlingWithUnit(const RunMetrics& m) {
  return m.settling_time ? FormatFixed(*m.settling_time, 3) + " s" : "never";
}
// "" for a run that completed, else " (the ablation run ended <status>)": a comparison with a
// run that did not complete proves nothing either way.
std::string Incomplete(const RunMetrics& m) {
  return m.status == RunStatus::kOk ? "" : std::string(" (the ablation run ended ") + ToString(m.status) + ")";
}
const std::string kRho1Off = "controller.rho1=" + FormatDouble(kVanishingRate);
const std::string kDeltaSmall = "controller.delta=" + FormatDouble(kVanishingRate);

// E1: is the lower input peak the δ law's doing? The proposed controller with ϱ1 → 0 against
// the baseline's runs, on the sampled reference engine (CVODE, the paper's continuous engine,
// fails at t = 0.6 ms on e(0) = 10 with δ ≈ 0: CV_CONV_FAILURE).
Ablation E1WithoutTheLaw(PaperRunner& runner, const std::vector<PaperRun>& runs, const std::vector<double>& errors,
                         std::vector<PaperRun>* out) {
  Ablation a{"E1: lower input peak", "the δ law (" + kRho1Off + ": δ stays ≈ 0; 1 ms sampled loop)", true, "", ""};
  for (double e0 : errors) {
    out->push_back(runner.Run("e1", "sappc", "ode", e0, {kRho1Off}, "rho1-off"));
    const RunMetrics& off = out->back().metrics;
    const RunMetrics& g = FindPaperRun(runs, PaperRunId("e1", "gppc", "ode", FormatDouble(e0))).metrics;
    a.claim_survives = a.claim_survives && off.status == RunStatus::kOk && off.peak_abs_u < g.peak_abs_u;
    a.verdict = a.claim_survives ? "still holds: the gap is not the δ law's (δ(0) = 0 against the fixed δ from t = 0)"
                                 : "fails: the δ law earns it";
    a.evidence += "e0 = " + General(e0) + ": " + General(off.peak_abs_u) + " vs " + General(g.peak_abs_u) +
                  " N (settling " + SettlingWithUnit(off) + " vs " + SettlingWithUnit(g) + ")" + Incomplete(off) + "; ";
  }
  return a;
}

// E2: the fixed δ that "cannot handle" the state, made small.
Ablation E2WithASmallFixedDelta(PaperRunner& runner, const Scan& scan_sappc) {
  const Scan small = ScanE2(runner, "gppc", {kDeltaSmall});
  const bool survives = std::isfinite(scan_sappc.limit) && scan_sappc.limit > small.limit;
  return {"E2: a state the fixed δ cannot handle", "the fixed δ's size (gppc " + kDeltaSmall + ")", survives,
          "largest x1(0) survived: gppc with δ = " + FormatDouble(kVanishingRate) + " " + FormatFixed(small.limit, 3) +
              " m, sappc " + FormatFixed(scan_sappc.limit, 3) + " m",
          survives ? "still holds: no fixed δ this small reaches the proposed controller's limit"
                   : "holds for the paper's δ only: a small enough fixed δ handles farther states than the proposed "
                     "controller"};
}

// E3/E4 on MuJoCo: the proposed controller with ϱ1 → 0 against the baseline.
Ablation MsdWithoutTheLaw(PaperRunner& runner, const std::vector<PaperRun>& runs, const std::string& experiment,
                          std::vector<PaperRun>* out) {
  const double x0 = FindPaperRun(runs, PaperRunId(experiment, "sappc", "mujoco", "")).x0;
  out->push_back(runner.Run(experiment, "sappc", "mujoco", x0, {kRho1Off}, "rho1-off"));
  const RunMetrics& off = out->back().metrics;
  const RunMetrics& g = FindPaperRun(runs, PaperRunId(experiment, "gppc", "mujoco", "")).metrics;
  const RunMetrics& p = FindPaperRun(runs, PaperRunId(experiment, "sappc", "mujoco", "")).metrics;
  if (experiment == "e3") {
    const bool faster = off.settling_time && g.settling_time && *off.settling_time < *g.settling_time;
    const bool survives = off.status == RunStatus::kOk && faster;
    return {"E3: converges faster", "the δ law (" + kRho1Off + ")", survives,
            "settling " + SettlingWithUnit(off) + " without the law, " + SettlingWithUnit(p) + " with it, baseline " +
                SettlingWithUnit(g) + Incomplete(off),
            survives ? "still holds: not the δ law's doing" : "fails: the δ law earns it"};
  }
  const bool survives = off.status == RunStatus::kOk && off.iae < g.iae;
  return {"E4: tracks tighter", "the δ law (" + kRho1Off + ")", survives,
          "IAE " + General(off.iae) + " m·s without the law, " + General(p.iae) + " with it, baseline " + General(g.iae) +
              Incomplete(off),
          survives ? "still holds: not the δ law's doing" : "fails: the δ law earns it"};
}

// E2 regions counted over a plane of initial states, not judged at one point.
Claim E2Plane(PaperRunner& runner, PlaneCount* plane) {
  const int n = static_cast<int>(std::lround(2 * PlaneCount::kHalfWidth / PlaneCount::kStep)) + 1;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x1 = -PlaneCount::kHalfWidth + i * PlaneCount::kStep, x2 = -PlaneCount::kHalfWidth + j * PlaneCount::kStep;
      const std::vector<std::string> at = {"initial.x2=" + FormatDouble(x2)};
      const bool p = runner.Survives("sappc", x1, at) == RunStatus::kOk;
      const bool g = runner.Survives("gppc", x1, at) == RunStatus::kOk;
      ++plane->states;
      plane->proposed += p;
      plane->baseline += g;
      plane->both += p && g;
    }
  }
  const std::string grid = std::to_string(n) + "×" + std::to_string(n) + " initial states over [−" +
                           General(PlaneCount::kHalfWidth) + ", " + General(PlaneCount::kHalfWidth) + "]², step " +
                           General(PlaneCount::kStep) + " m";
  return {"E2: the proposed controller's region of initial states is larger", plane->proposed > plane->baseline,
          grid + ": sappc keeps " + std::to_string(plane->proposed) + ", gppc " + std::to_string(plane->baseline) +
              "; sappc only " + std::to_string(plane->proposed - plane->both) + ", gppc only " +
              std::to_string(plane->baseline - plane->both)};
}

// Theorem 2 where it is tested: E3 from x1(0) = 6 m, where law (16) lowers δ (|e| > p).
Claim Theorem2WhereDeltaFalls(PaperRunner& runner, std::vector<PaperRun>* out) {
  constexpr double kX0 = 6.0;
  out->push_back(runner.Run("e3", "sappc", "mujoco", kX0, {}, std::string("x").append(FormatDouble(kX0))));
  const TraceTable trace(runner.RunFolder(out->back().id) + "/trace.csv");
  const auto& t = trace.Column(OutputRole::kTime);
  const auto& delta = trace.Column(OutputRole::kDecayRate);
  long falls = 0;
  double smallest = INFINITY;
  for (size_t k = 1; k < trace.rows(); ++k) {
    if (delta[k] < delta[k - 1]) ++falls;
    if (t[k] > 0) smallest = std::min(smallest, delta[k]);
  }
  const bool holds = out->back().metrics.status == RunStatus::kOk && falls > 0 && smallest > 0;
  return {"Theorem 2 where δ decreases (E3 from x1(0) = " + General(kX0) + " m): δ(t) > 0 for t > 0", holds,
          "δ falls on " + std::to_string(falls) + " control updates; smallest δ after t = 0: " + General(smallest) +
              " 1/s; status " + ToString(out->back().metrics.status)};
}

}  // namespace

AblationResults RunAblations(PaperRunner& runner, const std::vector<PaperRun>& runs,
                             const std::vector<double>& e1_errors, const Scan& scan_sappc) {
  AblationResults r;
  r.ablations.push_back(E1WithoutTheLaw(runner, runs, e1_errors, &r.runs));
  r.ablations.push_back(E2WithASmallFixedDelta(runner, scan_sappc));
  r.ablations.push_back(MsdWithoutTheLaw(runner, runs, "e3", &r.runs));
  r.ablations.push_back(MsdWithoutTheLaw(runner, runs, "e4", &r.runs));
  r.claims.push_back(E2Plane(runner, &r.plane));
  r.claims.push_back(Theorem2WhereDeltaFalls(runner, &r.runs));
  return r;
}

}  // namespace ppcbed
