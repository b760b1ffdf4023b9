// Γ·x for the adaptation gain Γ (r × r, r ≤ 8) without the call into Eigen's general
// matrix-vector kernel, which took ~130 instructions an update for r = 2. The sums are the
// ones Eigen forms for a column-major Γ: each row from 0.0, the columns in turn, so the
// result is Eigen's bit for bit (tests/controllers/gamma_product_test.cc checks it).
#pragma once

#include <Eigen/Core>

namespace ppcbed::ppc {

inline void GammaTimes(const Eigen::MatrixXd& gamma, const double* x, double* out) {
  const Eigen::Index r = gamma.rows();
  for (Eigen::Index i = 0; i < r; ++i) {
    double sum = 0.0;
    for (Eigen::Index j = 0; j < r; ++j) sum += gamma(i, j) * x[j];
    out[i] = sum;
  }
}

}  // namespace ppcbed::ppc
