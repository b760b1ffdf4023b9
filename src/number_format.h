// Every number ppcbed writes as text goes through one of these: the shortest round-trip form
// for data (trace.csv, sweep.csv, resolved scenarios, messages) and printf-style forms for
// tables and figures. Non-finite values: "nan"/"inf" in data, a stated placeholder in tables.
#pragma once

#include <string>

namespace ppcbed {

// Shortest decimal text that reads back to the same double (std::to_chars); "nan", "inf", "-inf".
std::string FormatDouble(double x);

// "%.*f" with `digits` decimals; `missing` for a non-finite x.
std::string FormatFixed(double x, int digits, const std::string& missing = "–");

// "%.*g" with `digits` significant digits; `missing` for a non-finite x.
std::string FormatSignificant(double x, int digits, const std::string& missing = "–");

}  // namespace ppcbed
