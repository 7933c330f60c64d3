// The whole NLP's derivatives against central differences: the gradient, each sampled
// Jacobian column and Hessian column (of 0.7 f + lambda^T g) at a perturbed point. Shared by
// the cleanup and edit tests.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "nlp/problem.hpp"

namespace poise::test_clips {

// `columns` picks the variables to check, drawing from the same generator after the point
// and the multipliers are drawn.
inline void expectDerivativesMatchFiniteDifferences(
    const nlp::Problem& p, unsigned seed, const std::function<std::vector<int>(std::mt19937&, int)>& columns) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  std::vector<double> x = p.initial();
  for (double& v : x) v += u(rng);
  const int n = p.variableCount(), m = p.rowCount();
  std::vector<double> lambda(m);
  for (double& v : lambda) v = u(rng) * 20;
  std::vector<double> grad(n), jac(p.jacobianRows().size()), hess(p.hessianRows().size());
  p.gradient(x.data(), grad.data());
  p.jacobianValues(x.data(), jac.data());
  p.hessianValues(x.data(), 0.7, lambda.data(), hess.data());
  const double h = 1e-6;
  for (int c : columns(rng, n)) {
    std::vector<double> xp = x, xm = x;
    xp[c] += h;
    xm[c] -= h;
    const double dfd = (p.objective(xp.data()) - p.objective(xm.data())) / (2 * h);
    EXPECT_NEAR(grad[c], dfd, 1e-5 * (1 + std::abs(dfd))) << "gradient " << c;
    std::vector<double> gp(m), gm(m), col(m, 0.0);
    p.constraints(xp.data(), gp.data());
    p.constraints(xm.data(), gm.data());
    for (size_t k = 0; k < jac.size(); ++k)
      if (p.jacobianCols()[k] == c) col[p.jacobianRows()[k]] += jac[k];
    for (int r2 = 0; r2 < m; ++r2) EXPECT_NEAR(col[r2], (gp[r2] - gm[r2]) / (2 * h), 1e-5) << "J(" << r2 << "," << c << ")";
    // Hessian column c: d/dx_c of (0.7 grad f + J^T lambda).
    std::vector<double> lp(n, 0.0), lm(n, 0.0), jp(jac.size()), jm(jac.size()), fd(n), hc(n, 0.0);
    p.gradient(xp.data(), lp.data());
    p.gradient(xm.data(), lm.data());
    p.jacobianValues(xp.data(), jp.data());
    p.jacobianValues(xm.data(), jm.data());
    for (int i = 0; i < n; ++i) fd[i] = 0.7 * (lp[i] - lm[i]) / (2 * h);
    for (size_t k = 0; k < jac.size(); ++k)
      fd[p.jacobianCols()[k]] += lambda[p.jacobianRows()[k]] * (jp[k] - jm[k]) / (2 * h);
    for (size_t k = 0; k < hess.size(); ++k) {
      const int a = p.hessianRows()[k], b = p.hessianCols()[k];
      if (b == c) hc[a] += hess[k];
      else if (a == c) hc[b] += hess[k];
    }
    for (int i = 0; i < n; ++i) EXPECT_NEAR(hc[i], fd[i], 1e-4 * (1 + std::abs(fd[i]))) << "H(" << i << "," << c << ")";
  }
}

}  // namespace poise::test_clips
