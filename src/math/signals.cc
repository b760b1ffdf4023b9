#include "math/signals.h"

#include <cmath>
#include <stdexcept>

namespace ppcbed {

void SignalSpec::Validate(const std::string& what) const {
  auto finite = [&](double x, const char* key) {
    if (!std::isfinite(x)) {
      throw std::invalid_argument(what + "." + key + " must be finite (got " + std::to_string(x) + ")");
    }
  };
  if (type != "none" && type != "constant" && type != "sinusoid") {
    throw std::invalid_argument(what + ".type must be one of none, constant, sinusoid (got '" + type + "')");
  }
  finite(value, "value");
  finite(a, "a");
  finite(omega, "omega");
  finite(phi, "phi");
  finite(b, "b");
}

Signal::Signal(const SignalSpec& spec) : spec_(spec) {
  if (spec.type == "constant") {
    kind_ = Kind::kConstant;
  } else if (spec.type == "sinusoid") {
    kind_ = Kind::kSinusoid;
  } else if (spec.type == "none") {
    kind_ = Kind::kZero;
  } else {
    throw std::invalid_argument("unknown signal type '" + spec.type + "'");
  }
}

double Signal::Value(double t) const {
  switch (kind_) {
    case Kind::kZero: return 0.0;
    case Kind::kConstant: return spec_.value;
    case Kind::kSinusoid: return spec_.a * std::cos(spec_.omega * t + spec_.phi) + spec_.b;
  }
  return 0.0;
}

SignalSample Signal::Sample(double t) const {
  SignalSample s;
  switch (kind_) {
    case Kind::kZero: break;
    case Kind::kConstant: s.value[0] = spec_.value; break;
    case Kind::kSinusoid: {
      const double w = spec_.omega;
      const double c = std::cos(w * t + spec_.phi);
      const double sn = std::sin(w * t + spec_.phi);
      const double a = spec_.a;
      s.value[0] = a * c + spec_.b;
      s.value[1] = -a * w * sn;
      s.value[2] = -a * w * w * c;
      s.value[3] = a * w * w * w * sn;
      s.value[4] = a * w * w * w * w * c;
      break;
    }
  }
  return s;
}

}  // namespace ppcbed
