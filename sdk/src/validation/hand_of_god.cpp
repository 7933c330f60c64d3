// The "hand of god" of a force-free motion: the whole-body wrench its accelerations need,
// minus the best the foot corners near the ground can supply inside the friction pyramid.
// Its own finite differences (not residual_check's): the two files check each other in tests.
#include <algorithm>
#include <cmath>

#include "poise/error.hpp"
#include "poise/validation.hpp"
#include "util/nnls.hpp"

namespace poise {

namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitY();
// Horizontal unit tangents spanning the friction pyramid.
const Eigen::Vector3d kTangents[4] = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(),
                                      Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};

// Pose of frame t in -1..T; outside 0..T-1 through the cyclic offset.
LinkPose poseAt(const LinkTrajectory& motion, const CyclicOffset& offset, int t, int link) {
  const int frames = motion.frames();
  LinkPose p = t < 0 ? offset.applyInverse(motion.pose(frames - 1, link))
                     : t >= frames ? offset.apply(motion.pose(0, link)) : motion.pose(t, link);
  p.q.normalize();
  return p;
}

// Angular momentum about the COM over [a, b], world frame, the rotation taken the short way.
Eigen::Vector3d momentum(const Eigen::Matrix3d& inertia, const LinkPose& a, const LinkPose& b,
                         double dt) {
  Eigen::Quaterniond d = b.q * a.q.conjugate();
  if (d.w() < 0.0) d.coeffs() = -d.coeffs();
  const Eigen::Vector3d w = (2.0 / dt) * d.vec();
  const Eigen::Matrix3d R = a.q.toRotationMatrix();
  return R * (inertia * (R.transpose() * w));
}

}  // namespace

HandOfGod handOfGod(const Rig& rig, const LinkTrajectory& motion, const PhysicsSettings& physics,
                    double contact_distance) {
  if (rig.links.size() != size_t(kLinkCount))
    throw Error(ErrorCode::InvalidArgument, "hand of god: the rig needs one entry per link");
  const double dt = motion.dt();
  const double mu = physics.friction;
  const Eigen::Vector3d& g = physics.gravity;
  const double bw = rig.total_mass * g.norm();
  const double scale = bw > 0.0 ? 1.0 / bw : 0.0;

  HandOfGod out;
  const int first = physics.cyclic ? 0 : 1;
  const int last = physics.cyclic ? motion.frames() - 1 : motion.frames() - 2;
  for (int t = first; t <= last; ++t) {
    // Required external wrench: force, and moment about the whole-body COM.
    RigPose now(kLinkCount);
    Eigen::Vector3d com = Eigen::Vector3d::Zero();
    for (int l = 0; l < kLinkCount; ++l) {
      now[l] = poseAt(motion, physics.offset, t, l);
      com += rig.links[l].mass * now[l].p;
    }
    com /= rig.total_mass;
    Eigen::Matrix<double, 6, 1> wrench = Eigen::Matrix<double, 6, 1>::Zero();
    for (int l = 0; l < kLinkCount; ++l) {
      const RigLink& link = rig.links[l];
      const LinkPose prev = poseAt(motion, physics.offset, t - 1, l);
      const LinkPose next = poseAt(motion, physics.offset, t + 1, l);
      const Eigen::Vector3d f =
          link.mass * ((next.p - 2.0 * now[l].p + prev.p) / (dt * dt) - g);
      wrench.head<3>() += f;
      wrench.tail<3>() += (momentum(link.inertia, now[l], next, dt) -
                           momentum(link.inertia, prev, now[l], dt)) / dt +
                          (now[l].p - com).cross(f);
    }

    // Each corner within reach pushes along the 4 edge rays e = n + mu d of its pyramid, with
    // coefficients >= 0: together they span exactly the polyhedral friction cone.
    std::vector<Eigen::Matrix<double, 6, 1>> columns;
    for (const ContactPoint& c : rig.contacts) {
      const Eigen::Vector3d x = now[c.link].p + now[c.link].q * c.body_point;
      if (kUp.dot(x) > contact_distance) continue;
      for (const Eigen::Vector3d& d : kTangents) {
        const Eigen::Vector3d e = kUp + mu * d;
        Eigen::Matrix<double, 6, 1> column;
        column << e, (x - com).cross(e);
        columns.push_back(column);
      }
    }
    Eigen::Matrix<double, 6, 1> residual = wrench;
    if (!columns.empty()) {
      Eigen::MatrixXd A(6, Eigen::Index(columns.size()));
      for (size_t i = 0; i < columns.size(); ++i) A.col(Eigen::Index(i)) = columns[i];
      residual -= A * nonnegativeLeastSquares(A, wrench);
    }
    out.force_bw.push_back(residual.head<3>().norm() * scale);
    out.torque_bwm.push_back(residual.tail<3>().norm() * scale);
  }

  for (size_t i = 0; i < out.force_bw.size(); ++i) {
    out.force_max_bw = std::max(out.force_max_bw, out.force_bw[i]);
    out.torque_max_bwm = std::max(out.torque_max_bwm, out.torque_bwm[i]);
    out.force_mean_bw += out.force_bw[i] / double(out.force_bw.size());
  }
  return out;
}

}  // namespace poise
