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

// A count in plain digits ("1000001", never "1e+06", which hides how far it is over a limit);
// FormatDouble beyond 1e15 or for a fraction.
std::string FormatCount(double x);

}  // namespace ppcbed
