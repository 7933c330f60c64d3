#include "util/nnls.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <limits>
#include <vector>

#include "poise/error.hpp"

namespace poise {

Eigen::VectorXd nonnegativeLeastSquares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
  if (A.rows() != b.size())
    throw Error(ErrorCode::InvalidArgument, "nnls: A and b have different row counts");
  const Eigen::Index n = A.cols();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  if (n == 0 || A.rows() == 0) return x;
  // Gradients below this are rounding noise (the tolerance of MATLAB's lsqnonneg).
  const double tol = 10.0 * std::numeric_limits<double>::epsilon() *
                     A.cwiseAbs().colwise().sum().maxCoeff() * double(std::max(A.rows(), n));
  std::vector<bool> passive(n, false);  // the variables free to be positive

  // Unconstrained least squares over the passive columns; the others stay at zero.
  auto solvePassive = [&]() {
    std::vector<Eigen::Index> index;
    for (Eigen::Index i = 0; i < n; ++i)
      if (passive[i]) index.push_back(i);
    Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
    if (index.empty()) return z;
    Eigen::MatrixXd Ap(A.rows(), Eigen::Index(index.size()));
    for (size_t i = 0; i < index.size(); ++i) Ap.col(Eigen::Index(i)) = A.col(index[i]);
    const Eigen::VectorXd zp = Ap.colPivHouseholderQr().solve(b);
    for (size_t i = 0; i < index.size(); ++i) z[index[i]] = zp[Eigen::Index(i)];
    return z;
  };

  Eigen::VectorXd w = A.transpose() * (b - A * x);  // minus the gradient
  for (Eigen::Index iteration = 0; iteration < 10 * n + 10; ++iteration) {
    // Free the variable whose increase lowers the objective fastest; none left: optimal (KKT).
    Eigen::Index enter = -1;
    double best = tol;
    for (Eigen::Index i = 0; i < n; ++i)
      if (!passive[i] && w[i] > best) best = w[enter = i];
    if (enter < 0) break;
    passive[enter] = true;
    Eigen::VectorXd z = solvePassive();
    if (z[enter] <= 0.0) {
      // Only rounding can make the entering variable non-positive: keep it out, try the next.
      passive[enter] = false;
      w[enter] = 0.0;
      continue;
    }
    // Step from x toward z until the first passive variable reaches zero, drop it, re-solve.
    for (;;) {
      double alpha = 1.0;
      for (Eigen::Index i = 0; i < n; ++i)
        if (passive[i] && z[i] <= 0.0) alpha = std::min(alpha, x[i] / (x[i] - z[i]));
      if (alpha >= 1.0) break;
      x += alpha * (z - x);
      for (Eigen::Index i = 0; i < n; ++i)
        if (passive[i] && x[i] <= tol) {
          passive[i] = false;
          x[i] = 0.0;
        }
      z = solvePassive();
    }
    x = z;
    w = A.transpose() * (b - A * x);
  }
  return x;
}

}  // namespace poise
