#include "base/number_format.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace ppcbed {

std::string FormatDouble(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buffer[32];
  auto result = std::to_chars(buffer, buffer + sizeof(buffer), x);
  return std::string(buffer, result.ptr);
}

std::string FormatFixed(double x, int digits, const std::string& missing) {
  if (!std::isfinite(x)) return missing;
  char buffer[400];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, x);
  return buffer;
}

std::string FormatSignificant(double x, int digits, const std::string& missing) {
  if (!std::isfinite(x)) return missing;
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*g", digits, x);
  return buffer;
}

std::string FormatCount(double x) {
  if (!(std::abs(x) < 1e15) || x != std::floor(x)) return FormatDouble(x);
  return std::to_string(static_cast<long long>(x));
}

}  // namespace ppcbed
