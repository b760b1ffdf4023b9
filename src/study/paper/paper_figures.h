// The paper's figures by number, from the runs of `ppcbed paper`: fig1 (E1: the errors from
// every initial error, |e| against P on a log scale, the inputs), fig2 (E2: the default state
// and the proposed controller's limit), fig3 (E3) and fig4 (E4: e in ±P, δ(t), the inputs), the
// proposed controller (sappc) beside the baseline (gppc) on shared axes, each as PDF, SVG and
// PNG with its caption: what it shows and the scenario files and engine it came from.
#pragma once

#include <string>
#include <vector>

#include "study/paper/paper_runner.h"

namespace ppcbed {

struct PaperFigure {
  std::string id;       // fig1 … fig4
  std::string caption;  // plain text (Unicode)
  std::vector<std::string> scenarios, files;
  std::vector<std::string> runs;  // the ids of the runs drawn (under <out>/runs/)
};

// Writes <out>/fig1.{pdf,svg,png} … from the runs' traces under <out>/runs/. Throws InputError
// naming a missing trace, IoError naming an unwritable figure.
std::vector<PaperFigure> WritePaperFigures(const std::string& out_dir, const std::vector<PaperRun>& runs);

}  // namespace ppcbed
