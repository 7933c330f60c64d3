// The tracking controller's contact forces (docs/ragdoll.md): the ground forces on the corners
// actually touching that best produce a wanted whole-body wrench, each inside its friction cone
// (linearized as a four-sided pyramid inscribed in it), by non-negative least squares on the
// pyramid's edge weights (util/nnls.hpp).
#pragma once
#include <Eigen/Core>
#include <vector>

namespace poise::validation {

struct ContactForceProblem {
  std::vector<Eigen::Vector3d> points;                  // world, the touching corners
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();    // the ground's, unit
  double friction = 1.0;                                // Coulomb coefficient
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();  // moments are about this point (the COM)
  Eigen::Vector3d force = Eigen::Vector3d::Zero();      // wanted total force
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();     // wanted total moment about `reference`
  // Residual weight of the moment rows against the force rows (1/m): a moment error of 1 N m
  // counts as much as a force error of moment_weight N.
  double moment_weight = 3.0;
  // Tikhonov weight on the edge weights: picks the least-norm (most evenly spread) of the
  // distributions that produce the wrench, and keeps the problem well posed for one corner.
  double regularization = 1e-3;
};

struct ContactForces {
  std::vector<Eigen::Vector3d> forces;  // per point, world; inside the pyramid
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // what they add up to
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // about the reference
};

ContactForces distributeContactForces(const ContactForceProblem& problem);

}  // namespace poise::validation
