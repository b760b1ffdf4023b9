// The paper's claims, evaluated on the runs of `ppcbed paper`: each a verdict and the
// numbers behind it, every number and parameter quoted from the runs (paper_runner.h).
#pragma once

#include <string>
#include <vector>

#include "study/paper/paper_runner.h"

namespace ppcbed {

struct Claim {
  std::string claim;
  bool holds = false;
  std::string evidence;
};

// E1 initial errors `e1_errors`; E2 scans of the proposed and the fixed-δ controller.
std::vector<Claim> EvaluateClaims(const std::vector<PaperRun>& runs, const std::vector<double>& e1_errors,
                                  const Scan& scan_sappc, const Scan& scan_gppc);

}  // namespace ppcbed
