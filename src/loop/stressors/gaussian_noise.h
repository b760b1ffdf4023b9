// A seeded source of standard normal numbers whose sequence is fixed by the seed alone, on any
// compiler: std::mt19937_64 is specified bit for bit by the C++ standard, std::normal_distribution
// is not, so the normal deviates come from Box–Muller written here. Same seed, same numbers;
// traces of noisy runs are byte-identical across reruns, thread counts and shards.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace ppcbed {

class GaussianNoise {
 public:
  explicit GaussianNoise(std::uint64_t seed) : bits_(seed) {}

  // One N(0, 1) deviate. Uses both Box–Muller outputs, in order.
  double Next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    // u1 in (0, 1] so that log(u1) is finite; u2 in [0, 1).
    const double u1 = (static_cast<double>(bits_() >> 11) + 1.0) * 0x1p-53;
    const double u2 = static_cast<double>(bits_() >> 11) * 0x1p-53;
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * M_PI * u2;
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }

 private:
  std::mt19937_64 bits_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace ppcbed
