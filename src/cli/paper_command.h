// `ppcbed paper`: the paper's four experiments on both engines, one command. Runs E1–E4 with
// the proposed controller (sappc) and the baseline (gppc) — on MuJoCo where the plant is
// mechanical (E3/E4), on the reference ODE engine always (sampled like MuJoCo, and in
// continuous time) — scans E2's initial state for each controller's limit, compares the engines
// and evaluates the paper's claims. Writes <out>/paper.md, <out>/paper.json and every run
// under <out>/runs/<id>/.
#pragma once

#include "study/paper/paper_options.h"

namespace ppcbed {

// Returns the process exit code: 0 when every run completed, whatever its status; 130 when
// stopped (the runs so far are kept under runs/, no paper.md or paper.json is written).
int RunPaper(const PaperOptions& options);

}  // namespace ppcbed
