#include "validation/contact_distribution.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "util/nnls.hpp"

namespace poise::validation {

ContactForces distributeContactForces(const ContactForceProblem& p) {
  const int n = static_cast<int>(p.points.size());
  ContactForces out;
  out.forces.assign(n, Eigen::Vector3d::Zero());
  if (n == 0) return out;
  const Eigen::Vector3d normal = p.normal.normalized();
  const Eigen::Vector3d t1 = normal.unitOrthogonal(), t2 = normal.cross(t1);
  // Edges n +- mu t: on the cone's surface, so the pyramid between them lies inside it.
  const double mu = std::max(0.0, p.friction);
  const Eigen::Vector3d edges[4] = {(normal + mu * t1).normalized(), (normal - mu * t1).normalized(),
                                    (normal + mu * t2).normalized(), (normal - mu * t2).normalized()};
  const int m = 4 * n;
  const double reg = std::sqrt(std::max(0.0, p.regularization));
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6 + m, m);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(6 + m);
  for (int i = 0; i < n; ++i)
    for (int e = 0; e < 4; ++e) {
      const int c = 4 * i + e;
      A.block<3, 1>(0, c) = edges[e];
      A.block<3, 1>(3, c) = p.moment_weight * (p.points[i] - p.reference).cross(edges[e]);
      A(6 + c, c) = reg;
    }
  b.head<3>() = p.force;
  b.segment<3>(3) = p.moment_weight * p.moment;
  const Eigen::VectorXd beta = nonnegativeLeastSquares(A, b);
  for (int i = 0; i < n; ++i) {
    for (int e = 0; e < 4; ++e) out.forces[i] += beta[4 * i + e] * edges[e];
    out.force += out.forces[i];
    out.moment += (p.points[i] - p.reference).cross(out.forces[i]);
  }
  return out;
}

}  // namespace poise::validation
