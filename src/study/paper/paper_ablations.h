// What earns each claim of `ppcbed paper`: every claim run again without the mechanism it
// credits (the δ law switched off by ϱ1 → 0, or the baseline's fixed δ made small), with a
// verdict on whether the claim survives; the E2 regions counted over a plane of initial states;
// and Theorem 2 checked on a run where δ actually decreases.
#pragma once

#include <string>
#include <vector>

#include "study/paper/paper_claims.h"
#include "study/paper/paper_runner.h"

namespace ppcbed {

// ϱ1 (or the baseline's δ) an ablation uses for "→ 0": small enough that δ stays below 1e-5
// over a 10 s run, positive as the laws require.
constexpr double kVanishingRate = 1e-6;

struct Ablation {
  std::string claim;    // the claim, as EvaluateClaims names it, shortened
  std::string removed;  // what the ablation removes, with the override that does it
  bool claim_survives = false;
  std::string evidence;
  std::string verdict;  // what the outcome says about the claim, in words
};

// E2 over the plane x(0) ∈ [−kHalfWidth, kHalfWidth]² in steps of kStep (default readings).
struct PlaneCount {
  static constexpr double kHalfWidth = 8.0, kStep = 1.0;
  int states = 0, proposed = 0, baseline = 0, both = 0;
};

struct AblationResults {
  std::vector<PaperRun> runs;  // written under runs/<id>/ like the others
  std::vector<Ablation> ablations;
  PlaneCount plane;
  std::vector<Claim> claims;   // E2 over the plane; Theorem 2 where δ decreases
};

// `runs` and `scan_sappc` are the paper's own (RunAll). Throws PaperInterrupted.
AblationResults RunAblations(PaperRunner& runner, const std::vector<PaperRun>& runs,
                             const std::vector<double>& e1_errors, const Scan& scan_sappc);

}  // namespace ppcbed
