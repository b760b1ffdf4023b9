#include "controllers/ppc/gamma_product.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

namespace ppcbed::ppc {
namespace {

// The shipped traces stay bit-identical only while GammaTimes forms Eigen's own sums: random
// Γ (dense, and diagonal as scenarios give it) and x over 40 binary orders of magnitude, and
// the signed zeros.
TEST(GammaProductTest, EqualsEigensProductBitForBit) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-20, 20);
  const auto draw = [&] { return std::ldexp(mantissa(random), exponent(random)); };
  for (int r = 1; r <= 8; ++r) {
    for (int trial = 0; trial < 20000; ++trial) {
      const bool diagonal = trial % 3 == 0;
      Eigen::MatrixXd gamma(r, r);
      Eigen::VectorXd x(r);
      for (int i = 0; i < r; ++i) {
        x[i] = trial % 7 == 0 ? -0.0 : draw();
        for (int j = 0; j < r; ++j) gamma(i, j) = diagonal && i != j ? 0.0 : draw();
      }
      const Eigen::VectorXd eigen = gamma * x;
      Eigen::VectorXd ours(r);
      GammaTimes(gamma, x.data(), ours.data());
      ASSERT_EQ(std::memcmp(eigen.data(), ours.data(), sizeof(double) * static_cast<size_t>(r)), 0)
          << "r = " << r << ", trial " << trial;
    }
  }
}

}  // namespace
}  // namespace ppcbed::ppc
