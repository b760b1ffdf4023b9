// How the paper's report (paper_command, its claims and ablations) writes numbers.
#pragma once

#include <string>

#include "base/number_format.h"

namespace ppcbed {

// Three significant digits ("%.3g"); fixed decimals are FormatFixed's.
inline std::string General(double x) { return FormatSignificant(x, 3); }

}  // namespace ppcbed
