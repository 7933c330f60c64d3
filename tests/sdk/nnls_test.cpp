#include <gtest/gtest.h>

#include <Eigen/QR>
#include <random>

// A private header of poise_sdk (not installed): reached by path from the source tree.
#include "../../sdk/src/util/nnls.hpp"

using poise::nonnegativeLeastSquares;

namespace {

// Karush-Kuhn-Tucker conditions of min ||Ax - b||, x >= 0: x >= 0, the gradient A^T(Ax - b)
// is >= 0, and zero wherever x > 0. Together they certify the global optimum.
void expectOptimal(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x) {
  const Eigen::VectorXd gradient = A.transpose() * (A * x - b);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    EXPECT_GE(x[i], 0.0);
    EXPECT_GE(gradient[i], -1e-9);
    if (x[i] > 1e-9) {
      EXPECT_NEAR(gradient[i], 0.0, 1e-9);
    }
  }
}

}  // namespace

TEST(Nnls, InteriorSolutionIsTheLeastSquaresSolution) {
  Eigen::MatrixXd A(3, 2);
  A << 1, 0, 0, 1, 1, 1;
  const Eigen::VectorXd x_true = Eigen::Vector2d(0.5, 2.0);
  const Eigen::VectorXd x = nonnegativeLeastSquares(A, A * x_true);
  EXPECT_NEAR(x[0], 0.5, 1e-12);
  EXPECT_NEAR(x[1], 2.0, 1e-12);
}

TEST(Nnls, IdentityClampsNegativeComponents) {
  const Eigen::VectorXd x = nonnegativeLeastSquares(Eigen::MatrixXd::Identity(3, 3), Eigen::Vector3d(1, -2, 3));
  EXPECT_NEAR(x[0], 1.0, 1e-15);
  EXPECT_EQ(x[1], 0.0);
  EXPECT_NEAR(x[2], 3.0, 1e-15);
}

// MATLAB's lsqnonneg example: the unconstrained solution has a negative first component; the
// constrained optimum is [0, 0.6929] (rounded as published).
TEST(Nnls, ActiveConstraintOnTheLsqnonnegExample) {
  Eigen::MatrixXd C(4, 2);
  C << 0.0372, 0.2869, 0.6861, 0.7071, 0.6233, 0.6245, 0.6344, 0.6170;
  const Eigen::Vector4d d(0.8587, 0.1781, 0.0747, 0.8405);
  const Eigen::VectorXd unconstrained = C.colPivHouseholderQr().solve(d);
  ASSERT_LT(unconstrained[0], 0.0);
  const Eigen::VectorXd x = nonnegativeLeastSquares(C, d);
  EXPECT_EQ(x[0], 0.0);
  EXPECT_NEAR(x[1], 0.6929, 5e-5);
  expectOptimal(C, d, x);
}

// Random dense problems, wide ones (like the hand of god's 6 x 32) included: the result must
// be the certified optimum, and many have active constraints.
TEST(Nnls, RandomProblemsSatisfyKkt) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  int active = 0;
  for (const auto& [rows, cols] : {std::pair{6, 32}, std::pair{10, 4}, std::pair{6, 6}, std::pair{3, 12}}) {
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::MatrixXd A(rows, cols);
      for (Eigen::Index i = 0; i < A.size(); ++i) A.data()[i] = n(rng);
      Eigen::VectorXd b(rows);
      for (Eigen::Index i = 0; i < b.size(); ++i) b[i] = 3.0 * n(rng);
      const Eigen::VectorXd x = nonnegativeLeastSquares(A, b);
      expectOptimal(A, b, x);
      active += int((x.array() == 0.0).count());
    }
  }
  EXPECT_GT(active, 100);
}

TEST(Nnls, ZeroRightHandSideGivesZero) {
  const Eigen::VectorXd x = nonnegativeLeastSquares(Eigen::MatrixXd::Random(6, 8), Eigen::VectorXd::Zero(6));
  EXPECT_EQ(x.norm(), 0.0);
}
