// Evaluating the NLP allocates nothing: Ipopt calls the five evaluations several times per
// iteration, and a heap allocation per call (or per term) would be pure overhead. Its own
// binary, because it replaces the global operator new to count. Also checks that the
// sparsity handed to Ipopt has no duplicate entries and that the Hessian's is a lower
// triangle, so MUMPS never sums the same entry twice.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <set>
#include <utility>
#include <vector>

#include "formulation/cleanup_problem.hpp"
#include "sdk/default_retarget.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace poise;

namespace {
formulation::CleanupProblem makeProblem(bool cyclic) {
  const RetargetResult& r = test_clips::defaultRetarget();
  SolveSettings o;
  o.physics.cyclic = cyclic;
  o.editing_objectives = cyclic;  // the editing terms on one, the world terms on the other
  // The problem keeps a reference to its targets: they must outlive it.
  static const LinkTrajectory ref = test_clips::window(r.reference, 10, 6);
  return formulation::CleanupProblem(r.rig, ref, o, formulation::Units{8.0, 0.5, 0.025},
                                     cyclicOffsetFromReference(ref));
}
}  // namespace

TEST(NlpEvaluation, AllocatesNothing) {
  for (bool cyclic : {false, true}) {
    formulation::CleanupProblem cp = makeProblem(cyclic);
    cp.setPenalty(1e3);
    const nlp::Problem& p = cp.nlp();
    std::vector<double> x = p.initial(), grad(p.variableCount()), g(p.rowCount()),
                        lambda(p.rowCount(), 0.5), jac(p.jacobianRows().size()), hess(p.hessianRows().size());
    for (size_t i = 0; i < x.size(); ++i) x[i] += 1e-3 * static_cast<double>(i % 7);
    const long before = g_allocations.load();
    double f = 0.0;
    for (int round = 0; round < 2; ++round) {
      f += p.objective(x.data());
      p.gradient(x.data(), grad.data());
      p.constraints(x.data(), g.data());
      p.jacobianValues(x.data(), jac.data());
      p.hessianValues(x.data(), 1.0, lambda.data(), hess.data());
    }
    EXPECT_EQ(g_allocations.load() - before, 0) << (cyclic ? "cyclic, editing terms" : "open, world terms");
    EXPECT_TRUE(std::isfinite(f));
    // The counter counts: the vectors above were allocated through it.
    EXPECT_GT(before, 0);
  }
}

TEST(NlpEvaluation, SparsityHasNoDuplicatesAndTheHessianIsALowerTriangle) {
  formulation::CleanupProblem cp = makeProblem(true);
  const nlp::Problem& p = cp.nlp();
  std::set<std::pair<int, int>> jac, hess;
  for (size_t i = 0; i < p.jacobianRows().size(); ++i) {
    const int r = p.jacobianRows()[i], c = p.jacobianCols()[i];
    ASSERT_TRUE(r >= 0 && r < p.rowCount() && c >= 0 && c < p.variableCount());
    EXPECT_TRUE(jac.insert({r, c}).second) << "Jacobian entry (" << r << ", " << c << ") twice";
  }
  for (size_t i = 0; i < p.hessianRows().size(); ++i) {
    const int r = p.hessianRows()[i], c = p.hessianCols()[i];
    ASSERT_TRUE(c >= 0 && r < p.variableCount());
    EXPECT_GE(r, c) << "Hessian entry above the diagonal";
    EXPECT_TRUE(hess.insert({r, c}).second) << "Hessian entry (" << r << ", " << c << ") twice";
  }
  EXPECT_GT(jac.size(), 0u);
  EXPECT_GT(hess.size(), 0u);
}
