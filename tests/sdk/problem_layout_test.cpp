// The problem's layout and its objective table: the layout's row blocks are exactly the rows
// the term families fill, and the cost groups (so the report's objective_terms) are the
// table's terms that the options ask for, with their weights, summing to the objective.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "formulation/cleanup_problem.hpp"
#include "formulation/weighted_term.hpp"
#include "sdk/default_retarget.hpp"

using namespace poise;
using namespace poise::formulation;

namespace {

using poise::test_clips::defaultRetarget;
using poise::test_clips::window;

const Units kUnits{7.3, 0.61, 0.031};

// Every option that adds rows or terms, on top of `o`.
SolveSettings everything(SolveSettings o) {
  o.editing_objectives = true;
  o.weights.knee_direction = 1000.0;
  o.weights.foot_ground_velocity = 10.0;
  o.weights.foot_load_spread = 1e-5;
  o.weights.gap_angular_velocity = 0.1;
  o.min_foot_separation_m = 0.1;
  o.min_hand_hip_separation_m = 0.1;
  o.target_frames = {1, 1, 0, 0, 1, 1};
  return o;
}

void expectRowsTiled(const CleanupProblem& cp, bool relaxation) {
  const ProblemLayout& at = cp.layout();
  const nlp::Problem& p = cp.nlp();
  ASSERT_EQ(p.variableCount(), at.variableCount());
  ASSERT_EQ(p.rowCount(), at.rowCount());
  // Each row is some term's: no row of a block is left empty.
  std::vector<char> used(p.rowCount(), 0);
  for (int r : p.jacobianRows()) used[r] = 1;
  for (int r = 0; r < p.rowCount(); ++r) EXPECT_TRUE(used[r]) << "row " << r << " has no term";
  // The blocks follow each other without gaps.
  const int T = at.frames(), K = at.contacts();
  EXPECT_EQ(at.unitQuaternionRow(0, 0), 0);
  EXPECT_EQ(at.jointAlignmentRows(T - 1, kJointCount - 1) + 3, at.newtonRows(at.firstDynamicFrame(), 0));
  EXPECT_EQ(at.eulerRows(at.endDynamicFrame() - 1, kLinkCount - 1) + 3, at.gapRow(0, 0));
  const int last_contact_row = relaxation ? at.productRow(T - 1, K - 1, kPairsPerCorner - 1) : at.coneRow(T - 1, K - 1);
  EXPECT_EQ(last_contact_row + 1, at.separationRow(0, 0));
}

}  // namespace

TEST(ProblemLayout, RowBlocksAreTheRowsTheFamiliesFill) {
  const RetargetResult& r = defaultRetarget();
  const LinkTrajectory ref = window(r.reference, 10, 6);
  {
    SolveSettings o;
    expectRowsTiled(CleanupProblem(r.rig, ref, o, kUnits, CyclicOffset{}), false);
  }
  {
    SolveSettings o;
    o.method = ComplementarityMethod::Relaxation;
    o.physics.cyclic = true;
    const SolveSettings all = everything(o);
    const CyclicOffset off = cyclicOffsetFromReference(ref);
    CleanupProblem cp(r.rig, ref, all, kUnits, off, ProblemStart{nullptr, off});
    expectRowsTiled(cp, true);
    // Three separations, one row per frame each, bounded below by the squared distance.
    EXPECT_EQ(cp.layout().separationRow(2, 5) + 1, cp.layout().rowCount());
    EXPECT_DOUBLE_EQ(cp.nlp().rowLower()[cp.layout().separationRow(1, 3)], 0.01 / (kUnits.length * kUnits.length));
  }
  {
    SolveSettings o = everything(SolveSettings{});
    o.editing_objectives = false;
    expectRowsTiled(CleanupProblem(r.rig, ref, o, kUnits, CyclicOffset{}), false);
  }
}

// The cost groups are the complementarity penalty's and then the table's present terms in
// table order, each weighted by its SI weight in solver units.
TEST(ObjectiveTable, GroupsAreThePresentTermsInTableOrder) {
  const RetargetResult& r = defaultRetarget();
  const LinkTrajectory ref = window(r.reference, 10, 6);
  const std::vector<WeightedTerm>& table = weightedTerms();
  std::set<std::string> names;
  for (const WeightedTerm& term : table) EXPECT_TRUE(names.insert(term.name).second) << term.name;

  auto expectGroups = [&](const SolveSettings& o, const CleanupProblem& cp, size_t expected_terms) {
    const nlp::Problem& p = cp.nlp();
    ASSERT_EQ(p.groupCount(), static_cast<int>(expected_terms) + 1);
    EXPECT_EQ(p.groupName(0), "complementarity");
    int g = 1;
    for (const WeightedTerm& term : table) {
      if (g < p.groupCount() && p.groupName(g) == term.name) {
        EXPECT_EQ(p.groupWeight(g), term.solver_weight(o.weights.*term.weight, kUnits)) << term.name;
        ++g;
      }
    }
    EXPECT_EQ(g, p.groupCount()) << "a group that is not in the table, or out of its order";
  };
  {
    SolveSettings o;
    CleanupProblem cp(r.rig, ref, o, kUnits, CyclicOffset{});
    expectGroups(o, cp, 7);  // the tracking objective
  }
  {
    SolveSettings o = everything(SolveSettings{});
    o.physics.cyclic = true;
    const CyclicOffset off = cyclicOffsetFromReference(ref);
    CleanupProblem cp(r.rig, ref, o, kUnits, off, ProblemStart{nullptr, off});
    expectGroups(o, cp, table.size());
  }
}

// The report's per-term breakdown adds up to the objective.
TEST(ObjectiveTable, GroupObjectivesSumToTheObjective) {
  const RetargetResult& r = defaultRetarget();
  const LinkTrajectory ref = window(r.reference, 10, 6);
  SolveSettings o = everything(SolveSettings{});
  o.physics.cyclic = true;
  const CyclicOffset off = cyclicOffsetFromReference(ref);
  CleanupProblem cp(r.rig, ref, o, kUnits, off, ProblemStart{nullptr, off});
  cp.setPenalty(10.0);
  const nlp::Problem& p = cp.nlp();
  std::vector<double> x = p.initial();
  for (size_t i = 0; i < x.size(); ++i) x[i] += 0.01 * std::sin(1.3 * i);
  double sum = 0.0;
  for (int g = 0; g < p.groupCount(); ++g) sum += p.groupObjective(x.data(), g);
  EXPECT_NEAR(sum, p.objective(x.data()), 1e-12 * std::abs(p.objective(x.data())));
  EXPECT_GT(std::abs(sum), 0.0);
}
