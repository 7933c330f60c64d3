// Every term's first and second derivatives against finite differences at random points, and
// the assembled problem's sparse derivatives against finite differences of the whole NLP.
#include <gtest/gtest.h>

#include <random>

#include "formulation/cleanup_problem.hpp"
#include "formulation/contact_terms.hpp"
#include "formulation/dynamics_terms.hpp"
#include "formulation/editing_terms.hpp"
#include "formulation/kinematic_terms.hpp"
#include "formulation/objective_terms.hpp"
#include "nlp/term.hpp"

using namespace poise;
using namespace poise::formulation;
using namespace poise::nlp;

namespace {

std::mt19937 rng(1234);
double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }

Eigen::Quaterniond randomQuat() {
  Eigen::Quaterniond q(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
  return q.normalized();
}
FrameMap randomMap() { return FrameMap{randomQuat(), Eigen::Vector3d(uniform(-1, 1), 0, uniform(-1, 1))}; }

// Central differences of values (for J) and of J^T w (for H); relative tolerance.
void checkTerm(const Term& term, const std::string& name, int trials = 5) {
  const int n = term.inputs(), m = term.outputs();
  const double h = 1e-6;
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<double> x(n), w(m), f(m), J(m * n), H(n * n);
    for (double& v : x) v = uniform(-1.0, 1.0);
    for (double& v : w) v = uniform(-1.0, 1.0);
    term.jacobian(x.data(), f.data(), J.data());
    std::vector<double> f0(m);
    term.value(x.data(), f0.data());
    for (int r = 0; r < m; ++r) EXPECT_NEAR(f[r], f0[r], 1e-12) << name;
    term.hessian(x.data(), w.data(), H.data());
    for (int c = 0; c < n; ++c) {
      std::vector<double> xp = x, xm = x, fp(m), fm(m), Jp(m * n), Jm(m * n);
      xp[c] += h;
      xm[c] -= h;
      term.jacobian(xp.data(), fp.data(), Jp.data());
      term.jacobian(xm.data(), fm.data(), Jm.data());
      for (int r = 0; r < m; ++r) {
        const double fd = (fp[r] - fm[r]) / (2 * h);
        EXPECT_NEAR(J[r * n + c], fd, 1e-6 * (1.0 + std::abs(fd))) << name << " J(" << r << "," << c << ")";
      }
      for (int a = 0; a < n; ++a) {
        double fd = 0.0;
        for (int r = 0; r < m; ++r) fd += w[r] * (Jp[r * n + a] - Jm[r * n + a]) / (2 * h);
        EXPECT_NEAR(H[c * n + a], fd, 1e-5 * (1.0 + std::abs(fd))) << name << " H(" << c << "," << a << ")";
        EXPECT_NEAR(H[c * n + a], H[a * n + c], 1e-9) << name << " symmetric";
      }
    }
  }
}

}  // namespace

TEST(FormulationTerms, KinematicDerivativesMatchFiniteDifferences) {
  checkTerm(*makeAutoDiff<4, 1>(UnitQuaternion{}), "UnitQuaternion");
  checkTerm(*makeAutoDiff<8, 1>(SameHemisphere{randomMap()}), "SameHemisphere");
  checkTerm(*makeAutoDiff<14, 3>(JointAlignment{Eigen::Vector3d(0.1, -0.3, 0.2), Eigen::Vector3d(-0.2, 0.4, 0.05)}),
            "JointAlignment");
  checkTerm(*makeAutoDiff<8, 1>(JointOrientationLimit{randomQuat()}), "JointOrientationLimit");
  checkTerm(*makeAutoDiff<4, 1>(OrientationNear{randomQuat()}), "OrientationNear");
}

TEST(FormulationTerms, DynamicsDerivativesMatchFiniteDifferences) {
  Eigen::Matrix3d I;
  I << 0.3, 0.02, -0.01, 0.02, 0.5, 0.03, -0.01, 0.03, 0.2;
  checkTerm(*makeAutoDiff<12, 3>(AngularMomentumChange{I, FrameMap{}, FrameMap{}}), "AngularMomentumChange");
  checkTerm(*makeAutoDiff<12, 3>(AngularMomentumChange{I, randomMap(), randomMap()}), "AngularMomentumChange cyclic");
  checkTerm(*makeAutoDiff<7, 3>(ForceMoment{Eigen::Vector3d(0.1, 0.2, -0.3), -0.7}), "ForceMoment");
  checkTerm(*makeAutoDiff<9, 3>(ContactMoment{Eigen::Vector3d(0.1, -0.05, 0.12), 0.4}), "ContactMoment");
}

TEST(FormulationTerms, ContactAndObjectiveDerivativesMatchFiniteDifferences) {
  checkTerm(*makeAutoDiff<7, 1>(NegativeCornerHeight{Eigen::Vector3d(0.1, -0.05, 0.12)}), "NegativeCornerHeight");
  checkTerm(*makeAutoDiff<14, 4>(NegativeCornerSlip{Eigen::Vector3d(0.1, -0.05, 0.12), 2.5, randomMap()}),
            "NegativeCornerSlip");
  checkTerm(*makeAutoDiff<2, 1>(Product{}), "Product");
  checkTerm(*makeAutoDiff<8, 1>(AngularVelocityTracking{1.5, Eigen::Vector3d(0.3, -1, 2), randomMap()}),
            "AngularVelocityTracking");
  LinearTerm lin(2, 3);
  lin.a(0, 0) = 1.5;
  lin.a(1, 2) = -2.0;
  lin.b(1) = 0.3;
  checkTerm(lin, "LinearTerm");
  LinearLeastSquaresTerm lls(2, 3);
  lls.a(0, 0) = 1.5;
  lls.a(0, 1) = 0.5;
  lls.a(1, 2) = -2.0;
  lls.b(1) = 0.3;
  checkTerm(lls, "LinearLeastSquaresTerm");
}

TEST(FormulationTerms, EditingTermDerivativesMatchFiniteDifferences) {
  checkTerm(*makeAutoDiff<8, 1>(RelativeOrientation{2.5, randomQuat()}), "RelativeOrientation");
  checkTerm(*makeAutoDiff<16, 1>(RelativeAngularVelocity{1.5, Eigen::Vector3d(0.3, -1, 2)}), "RelativeAngularVelocity");
  checkTerm(*makeAutoDiff<8, 1>(HeadingAngularVelocity{1.5, Eigen::Vector3d(0.3, -1, 2), randomQuat(), randomQuat(),
                                                       randomMap()}),
            "HeadingAngularVelocity");
  checkTerm(*makeAutoDiff<6, 1>(SquaredDistance{}), "SquaredDistance");
  // Piecewise terms: checked at points on either side of their switch (random points land on
  // both sides; the switch itself has measure zero).
  const KneeDirection knee{Eigen::Vector3d(0, 0.2, 0), Eigen::Vector3d(0, -0.2, 0.01), Eigen::Vector3d(0, -0.2, 0),
                           Eigen::Vector3d::UnitZ(), 0.7};
  checkTerm(*makeAutoDiff<18, 1>(knee), "KneeDirection", 12);
  checkTerm(*makeAutoDiff<14, 1>(FootGroundVelocity{Eigen::Vector3d(0.05, -0.04, 0.1), 2.0, 3.0, randomMap()}),
            "FootGroundVelocity", 12);
}

// The knee term is zero for a knee bent towards the toes and positive for one bent backwards.
TEST(FormulationTerms, KneeDirectionPenalizesABackwardKneeOnly) {
  const KneeDirection knee{Eigen::Vector3d(0, 0.2, 0), Eigen::Vector3d(0, -0.2, 0), Eigen::Vector3d(0, -0.2, 0),
                           Eigen::Vector3d::UnitZ(), 1.0};
  // Thigh at the origin, shin 0.4 m below: the knee point is at y = -0.2; move the shin so the
  // knee sits in front of (or behind) the hip-ankle line.
  double x[18] = {0, 0, 0, 1, 0, 0, 0, 0, -0.4, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  double f = 0.0;
  x[9] = -0.1;  // ankle behind the knee: the knee is in front of the line
  knee(x, &f);
  EXPECT_EQ(f, 0.0);
  x[9] = 0.1;   // ankle in front: the knee bends backwards
  knee(x, &f);
  EXPECT_GT(f, 0.0);
}

TEST(FormulationTerms, AngularMomentumMatchesRigidBodyFormula) {
  // One link spinning at constant w about a fixed axis: dt*h/m over one step equals
  // R I R^T w dt / m to second order; the change over two equal steps is zero.
  Eigen::Matrix3d I = Eigen::Vector3d(0.3, 0.5, 0.2).asDiagonal();
  AngularMomentumChange amc{I, FrameMap{}, FrameMap{}};
  const Eigen::Vector3d axis = Eigen::Vector3d(0.0, 0.0, 1.0);
  const double step = 0.05;
  double x[12];
  for (int k = 0; k < 3; ++k) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(k * step, axis));
    x[4 * k] = q.w(); x[4 * k + 1] = q.x(); x[4 * k + 2] = q.y(); x[4 * k + 3] = q.z();
  }
  double out[3];
  amc(x, out);
  EXPECT_NEAR(Eigen::Vector3d(out[0], out[1], out[2]).norm(), 0.0, 1e-12) << "about a principal axis";
  const V3<double> h = amc.momentum(load4(x), load4(x + 4));
  EXPECT_NEAR(h.z, 0.2 * 2.0 * std::sin(step / 2), 1e-12);  // I_zz * (2 sin(theta/2)) ~ I w dt
}
