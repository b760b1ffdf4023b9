#include "math/compile_settings.h"

#include <pwd.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <sstream>

#include "base/input_error.h"
#include "base/number_format.h"

namespace ppcbed {
namespace fs = std::filesystem;
namespace {

std::mutex settings_mutex;
std::optional<CompileSettings> current;

std::optional<std::string> Variable(const char* name) {
  const char* value = std::getenv(name);  // the only place ppcbed reads these variables
  if (value == nullptr || *value == '\0') return std::nullopt;
  return std::string(value);
}

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

CompileSettings::Mode ParseMode(const std::string& value) {
  const std::string v = Lower(value);
  if (v == "off" || v == "0" || v == "no" || v == "false" || v == "never") return CompileSettings::Mode::kOff;
  if (v == "auto" || v == "default") return CompileSettings::Mode::kWhenItPays;
  if (v == "now" || v == "1" || v == "always") return CompileSettings::Mode::kNow;
  throw InputError("PPCBED_COMPILE: '" + value + "' is not one of off, auto, now (0/no/false mean off)");
}

std::vector<std::string> Words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

double PositiveNumber(const char* name, const std::string& value, double at_most) {
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(value.c_str(), &end);
  if (end == value.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(x) || !(x > 0) || x > at_most) {
    throw InputError(std::string(name) + ": '" + value + "' is not a number in (0, " + FormatDouble(at_most) + "]");
  }
  return x;
}

}  // namespace

fs::path DefaultCacheFolder() {
  if (auto xdg = Variable("XDG_CACHE_HOME")) return fs::path(*xdg) / "ppcbed";
  if (auto home = Variable("HOME")) return fs::path(*home) / ".cache" / "ppcbed";
  if (const passwd* account = getpwuid(geteuid()); account && account->pw_dir && *account->pw_dir) {
    return fs::path(account->pw_dir) / ".cache" / "ppcbed";
  }
  return {};
}

CompileSettings CompileSettings::Defaults() {
  CompileSettings settings;
  settings.cache_folder = DefaultCacheFolder();
  return settings;
}

CompileSettings CompileSettingsFromEnvironment() {
  CompileSettings settings = CompileSettings::Defaults();
  if (auto mode = Variable("PPCBED_COMPILE")) settings.mode = ParseMode(*mode);
  if (auto cc = Variable("PPCBED_CC")) {
    settings.compiler = Words(*cc);
    if (settings.compiler.empty()) throw InputError("PPCBED_CC: holds only spaces; give a compiler, e.g. cc");
  }
  if (auto dir = Variable("PPCBED_CACHE_DIR")) settings.cache_folder = *dir;
  if (auto mb = Variable("PPCBED_CACHE_MAX_MB")) {
    settings.cache_limit_bytes = static_cast<std::uintmax_t>(PositiveNumber("PPCBED_CACHE_MAX_MB", *mb, 1e6) * 1048576);
  }
  if (auto t = Variable("PPCBED_COMPILE_TIMEOUT")) {
    settings.timeout_seconds = PositiveNumber("PPCBED_COMPILE_TIMEOUT", *t, 86400);
  }
  return settings;
}

void SetCompileSettings(const CompileSettings& settings) {
  std::lock_guard<std::mutex> lock(settings_mutex);
  current = settings;
}

CompileSettings CurrentCompileSettings() {
  std::lock_guard<std::mutex> lock(settings_mutex);
  if (!current) current = CompileSettings::Defaults();
  return *current;
}

std::string ModeName(CompileSettings::Mode mode) {
  switch (mode) {
    case CompileSettings::Mode::kOff: return "off";
    case CompileSettings::Mode::kNow: return "now";
    case CompileSettings::Mode::kWhenItPays: break;
  }
  return "auto";
}

}  // namespace ppcbed
