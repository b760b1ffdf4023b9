// How the paper's report (paper_command, its claims and ablations) writes numbers.
#pragma once

#include <string>

#include "number_format.h"

namespace ppcbed {

// Three significant digits ("%.3g").
inline std::string General(double x) { return FormatSignificant(x, 3); }
// `digits` decimals ("%.*f").
inline std::string Fixed(double x, int digits) { return FormatFixed(x, digits); }

}  // namespace ppcbed
