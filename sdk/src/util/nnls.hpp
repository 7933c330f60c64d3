// Nonnegative least squares: min ||A x - b|| subject to x >= 0 (Lawson & Hanson, "Solving
// Least Squares Problems", 1974, chapter 23). Small dense problems only.
#pragma once
#include <Eigen/Core>

namespace poise {

Eigen::VectorXd nonnegativeLeastSquares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b);

}  // namespace poise
