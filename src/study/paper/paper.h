// The paper's four experiments on both engines, as one study. Runs E1–E4 with the proposed
// controller (sappc) and the baseline (gppc) — on MuJoCo where the plant is mechanical (E3/E4),
// on the reference ODE engine always (sampled like MuJoCo, and in continuous time) — scans E2's
// initial state for each controller's limit, compares the engines, runs the ablations and
// evaluates the paper's claims. Writes <out>/paper.md, <out>/paper.json, fig1 … fig4 and every
// run under <out>/runs/<id>/. `ppcbed paper` is flags → PaperOptions → RunPaper → its printout.
#pragma once

#include <string>
#include <vector>

#include "study/paper/paper_claims.h"
#include "study/paper/paper_figures.h"
#include "study/paper/paper_options.h"
#include "study/study_observer.h"

namespace ppcbed {

struct PaperOutcome {
  bool complete = false;              // false: stopped; the runs so far are kept, no paper.md or paper.json
  std::string markdown;               // paper.md
  std::string md_path, json_path;
  std::vector<PaperFigure> figures;
  std::vector<Claim> claims;          // each claim with its verdict and evidence, ablations' too
};

// Throws InputError for a bad scenario folder or an output folder holding something else,
// ConfigError for a scenario that does not prepare, IoError when a file cannot be written.
PaperOutcome RunPaper(const PaperOptions& options, StudyObserver* observer = nullptr);

}  // namespace ppcbed
