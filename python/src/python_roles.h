// The output roles (trace/output_layout.h) by their Python names, in one table: what
// Trace.roles says of a column and what a Python controller writes in its declarations.
#pragma once

#include <optional>
#include <string>

#include "trace/output_layout.h"

namespace ppcbed::python {

// "time", "state", "reference", "error", "command", "applied", "funnel", "funnel_index",
// "decay_rate" or "plain".
const char* RoleName(OutputRole role);
// The role of that name, or none.
std::optional<OutputRole> RoleNamed(const std::string& name);

}  // namespace ppcbed::python
