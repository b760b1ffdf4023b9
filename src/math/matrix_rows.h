// Scenario matrices arrive as lists of rows (YamlSection::Rows/Matrix); Eigen wants a matrix.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace ppcbed {

inline Eigen::MatrixXd RowsToMatrix(const std::vector<std::vector<double>>& rows) {
  const Eigen::Index cols = rows.empty() ? 0 : static_cast<Eigen::Index>(rows.front().size());
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), cols);
  for (size_t i = 0; i < rows.size(); ++i) {
    for (size_t j = 0; j < rows[i].size(); ++j) m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rows[i][j];
  }
  return m;
}

}  // namespace ppcbed
