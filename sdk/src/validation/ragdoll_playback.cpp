// The playback controllers and their metrics (docs/ragdoll.md). Joint PD toward the target's
// relative orientations plus, for a cleaned motion, the optimizer's joint torques as
// feedforward; the tracking controller adds the balance layer (balance_layer.hpp). Nothing
// ever pushes the root.
#include <algorithm>
#include <Eigen/LU>
#include <cmath>
#include <mutex>

#include "poise/error.hpp"
#include "poise/ragdoll.hpp"
#include "validation/balance_layer.hpp"
#include "validation/bullet_ragdoll.hpp"

namespace poise {

namespace {

using validation::BulletRagdoll;
using validation::RagdollState;

// Rotation vector (axis times angle) of a unit quaternion, the short way round.
Eigen::Vector3d rotationVector(Eigen::Quaterniond q) {
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const double s = q.vec().norm();
  if (s < 1e-12) return 2.0 * q.vec();
  return 2.0 * std::atan2(s, q.w()) * q.vec() / s;
}

// Inertia tensor, about joint j's point, of everything beyond the joint, in the rest pose
// (where body frames are aligned with the world, so it is also the child's body frame).
Eigen::Matrix3d subtreeInertia(const Rig& rig, int j) {
  const Eigen::Vector3d pivot = rig.joints[j].rest_position;
  Eigen::Matrix3d total = Eigen::Matrix3d::Zero();
  for (int l = 0; l < kLinkCount; ++l) {
    int a = l;
    while (a >= 0 && a != rig.joints[j].child) a = rig.links[a].parent;
    if (a < 0) continue;
    const Eigen::Vector3d d = rig.links[l].rest_com - pivot;
    total += rig.links[l].inertia + rig.links[l].mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return total;
}

// The target, frame by frame over all cycles: H^c of frame t for cycle c.
struct Target {
  const LinkTrajectory& traj;
  const PhysicsSettings& physics;
  // H^c for c = -1..cycles+1, each one rotation and translation: applying H c times per
  // query would cost cycles^2 over a playback.
  std::vector<std::pair<Eigen::Quaterniond, Eigen::Vector3d>> powers;
  Target(const LinkTrajectory& t, const PhysicsSettings& ph, int cycles) : traj(t), physics(ph) {
    if (!physics.cyclic) return;
    const Eigen::Quaterniond r = physics.offset.rotation();
    Eigen::Quaterniond q = r.conjugate();
    Eigen::Vector3d p = -(r.conjugate() * physics.offset.translation);  // H^-1
    for (int c = -1; c <= cycles + 1; ++c) {
      powers.emplace_back(q.normalized(), p);
      p = r * p + physics.offset.translation;  // H o H^c
      q = r * q;
    }
  }
  LinkPose pose(int k, int l) const {
    if (!physics.cyclic) return traj.pose(std::clamp(k, 0, traj.frames() - 1), l);
    const int T = traj.frames();
    const int c = std::clamp(k >= 0 ? k / T : -((-k + T - 1) / T), -1, static_cast<int>(powers.size()) - 2);
    const LinkPose& base = traj.pose(k - c * T, l);
    const auto& [rot, shift] = powers[c + 1];
    LinkPose out;
    out.p = rot * base.p + shift;
    out.q = (rot * base.q).normalized();
    return out;
  }
  RigPose frame(int k) const {
    RigPose r(kLinkCount);
    for (int l = 0; l < kLinkCount; ++l) r[l] = pose(k, l);
    return r;
  }
};

void checkFinite(const LinkTrajectory& traj) {
  for (int t = 0; t < traj.frames(); ++t)
    for (int l = 0; l < kLinkCount; ++l) {
      const LinkPose& p = traj.pose(t, l);
      if (!p.p.allFinite() || !p.q.coeffs().allFinite() || std::abs(p.q.norm() - 1.0) > 1e-3)
        throw Error(ErrorCode::InvalidArgument, "ragdoll: the motion has non-finite or non-unit values at frame " +
                                                    std::to_string(t));
    }
}

}  // namespace

RagdollRun playRagdoll(const Rig& rig, const LinkTrajectory& target_traj, const Solution* feedforward,
                       const PhysicsSettings& physics, const RagdollOptions& options, const std::string& name,
                       RagdollController controller) {
  const int T = target_traj.frames();
  if (T < 3) throw Error(ErrorCode::InvalidArgument, "ragdoll: a motion of " + std::to_string(T) +
                                                         " frames cannot be played (3 or more needed)");
  // 1e-4..1 s: below, Bullet's stepSimulation treats a substep as zero and does nothing (a
  // false pass); above, nothing here is a motion.
  if (!(target_traj.dt() >= 1e-4 && target_traj.dt() <= 1.0))
    throw Error(ErrorCode::InvalidArgument, "ragdoll: the motion's frame time must be 0.1 ms to 1 s");
  if (static_cast<int>(rig.links.size()) != kLinkCount || static_cast<int>(rig.joints.size()) != kJointCount)
    throw Error(ErrorCode::InvalidArgument, "ragdoll: the rig must have 20 links and 19 joints");
  for (int j = 0; j < kJointCount; ++j)
    if (rig.joints[j].child != j + 1 || rig.joints[j].parent < 0 || rig.joints[j].parent > j ||
        rig.links[j + 1].parent != rig.joints[j].parent)
      throw Error(ErrorCode::InvalidArgument, "ragdoll: the rig's joints are not in the 20-link tree's order");
  if (options.substeps < 1 || options.substeps > 1000 || options.cycles < 1 || options.cycles > 1000 ||
      !(options.pd_frequency_hz >= 0.0) || !std::isfinite(options.pd_frequency_hz) ||
      !(options.pd_damping_ratio >= 0.0) || !std::isfinite(options.pd_damping_ratio) || !options.push_velocity.allFinite())
    throw Error(ErrorCode::InvalidArgument,
                "ragdoll: substeps and cycles must be 1..1000, PD frequency and damping finite and >= 0");
  if (!physics.gravity.allFinite() || !(physics.friction >= 0.0) || !std::isfinite(physics.friction))
    throw Error(ErrorCode::InvalidArgument, "ragdoll: gravity and friction must be finite");
  checkFinite(target_traj);
  if (feedforward &&
      static_cast<int>(feedforward->joint_torque.size()) != T * kJointCount)
    throw Error(ErrorCode::InvalidArgument, "ragdoll: the joint torques do not match the motion's frames");
  if (feedforward && controller == RagdollController::Tracking &&
      feedforward->contact_force.size() != static_cast<size_t>(T) * rig.contacts.size())
    throw Error(ErrorCode::InvalidArgument, "ragdoll: the contact forces do not match the motion's frames");
  if (!(options.balance_com_frequency_hz >= 0.0) || !std::isfinite(options.balance_com_frequency_hz) ||
      !(options.balance_orientation_frequency_hz >= 0.0) || !std::isfinite(options.balance_orientation_frequency_hz))
    throw Error(ErrorCode::InvalidArgument, "ragdoll: the balance frequencies must be finite and >= 0");

  // One playback at a time in the process: Bullet keeps process-wide state (its profiler,
  // contact thresholds, the broadphase's static counters) that we do not rely on being
  // thread-safe. A playback takes seconds, so contexts on other threads just wait.
  static std::mutex bullet_mutex;
  const std::lock_guard<std::mutex> lock(bullet_mutex);
  const double h = target_traj.dt();
  const Target target(target_traj, physics, options.cycles);
  // Cyclic: every frame has dynamics, play from frame 0 for `cycles` periods. Otherwise the
  // first and last frames have none (the optimizer leaves them free): play frames 1..T-1.
  const int first = physics.cyclic ? 0 : 1;
  if (physics.cyclic && static_cast<long long>(options.cycles) * T > 10'000'000)
    throw Error(ErrorCode::InvalidArgument, "ragdoll: cycles x frames over 10 million");
  const int last = physics.cyclic ? options.cycles * T : T - 1;

  // Joint-space targets: relative rotations (child in parent) per played frame.
  auto jointTarget = [&](int k) { return jointPoseFromLinks(rig, target.frame(k)); };
  // The optimizer's torques in each child's body frame at the target: the joint-local torque an
  // engine would store, which does not change from cycle to cycle.
  auto ffTorque = [&](int k, int j) -> Eigen::Vector3d {
    // Open motions: the end frames have no dynamics, so their torques are unconstrained.
    const int t = physics.cyclic ? ((k % T) + T) % T : std::clamp(k, 1, T - 2);
    return target_traj.pose(t, j + 1).q.conjugate() * feedforward->jointTorque(t, j);
  };
  // Tracking: the target's momentum and the joint torques that move it with no contact force
  // ("free"). A cleaned motion's are its own torques with the optimizer's contact forces taken
  // back out (tau_ff + J^T f, in the same cycle-invariant child frames); the raw input's, the
  // rig's inverse dynamics of its motion by finite differences.
  const bool tracking = controller == RagdollController::Tracking;
  validation::BalanceGains gains;
  gains.com_frequency_hz = options.balance_com_frequency_hz;
  gains.orientation_frequency_hz = options.balance_orientation_frequency_hz;
  auto reference = [&](int k) {
    const int at = physics.cyclic ? k : std::clamp(k, 1, T - 2);  // open: end frames have no dynamics
    validation::ReferenceMomentum r = validation::referenceMomentum(
        rig, target.frame(at - 1), target.frame(at), target.frame(at + 1), target_traj.dt(), physics.gravity);
    if (feedforward) {
      const int t = physics.cyclic ? ((k % T) + T) % T : at;
      const RigPose base = target_traj.frame(t);
      std::vector<Eigen::Vector3d> forces(rig.contacts.size());
      for (size_t c = 0; c < rig.contacts.size(); ++c)
        forces[c] = feedforward->contactForce(t, static_cast<int>(c), static_cast<int>(rig.contacts.size()));
      const std::vector<Eigen::Vector3d> contact = validation::contactJointTorques(rig, base, forces);
      for (int j = 0; j < kJointCount; ++j)
        r.free_torque[j] = ffTorque(k, j) + base[j + 1].q.conjugate() * contact[j];
    }
    return r;
  };

  // Gains are the subtree's inertia tensor times w^2 and 2 zeta w: a limb's twist axis, whose
  // moment is tens of times smaller than its swing axes', gets gains as much smaller (scalar
  // gains made explicit PD unstable about it at any useful stiffness).
  std::vector<Eigen::Matrix3d> kp(kJointCount), kd(kJointCount);
  const double w = 2.0 * M_PI * options.pd_frequency_hz;
  for (int j = 0; j < kJointCount; ++j) {
    const Eigen::Matrix3d inertia = subtreeInertia(rig, j);
    kp[j] = inertia * w * w;
    kd[j] = 2.0 * options.pd_damping_ratio * w * inertia;
  }

  BulletRagdoll ragdoll(rig, physics, options, &target_traj);
  // Initial state: the target at `first`, velocities by central differences.
  {
    const JointPose prev = jointTarget(first - 1), now = jointTarget(first), next = jointTarget(first + 1);
    RagdollState s;
    s.pose = now;
    s.root_velocity = (next.root_position - prev.root_position) / (2.0 * h) + options.push_velocity;
    s.root_omega = rotationVector(next.root_orientation * prev.root_orientation.conjugate()) / (2.0 * h);
    s.joint_omega.resize(kJointCount);
    for (int j = 0; j < kJointCount; ++j)
      s.joint_omega[j] = rotationVector(prev.rotation[j].conjugate() * next.rotation[j]) / (2.0 * h);
    ragdoll.setState(s);
  }

  RagdollRun run;
  run.name = name;
  run.feedforward = feedforward != nullptr;
  const int n = options.substeps;
  const double hs = h / n;
  std::vector<Eigen::Vector3d> torque(kJointCount);
  Eigen::PartialPivLU<Eigen::MatrixXd> implicit;
  double sum_sq = 0.0;
  long count = 0;
  bool blew_up = false;
  const Eigen::Vector3d up =
      physics.gravity.norm() > 0 ? Eigen::Vector3d(-physics.gravity.normalized()) : Eigen::Vector3d::UnitY();
  // Compares the ragdoll with the target frame k (its link poses `want`).
  auto record = [&](int k, const RigPose& want) {
    const RigPose sim = ragdoll.linkPoses();
    double frame_sq = 0.0;
    for (int l = 0; l < kLinkCount; ++l) {
      const double e = 1000.0 * (sim[l].p - want[l].p).norm();
      if (!std::isfinite(e) || e > 5e3) blew_up = true;  // 5 m off: fallen and flailing, stop
      frame_sq += e * e;
      run.tracking_max_mm = std::max(run.tracking_max_mm, e);
    }
    sum_sq += frame_sq;
    count += kLinkCount;
    run.error_mm.push_back(std::sqrt(frame_sq / kLinkCount));
    const double height = sim[kPelvis].p.y(), want_height = want[kPelvis].p.y();  // above the ground y = 0
    const double tilt = std::acos(std::clamp((sim[kChest].q * Eigen::Vector3d::UnitY()).dot(up), -1.0, 1.0));
    if (!run.fell && (height < 0.5 * want_height || tilt > M_PI / 3.0)) {
      run.fell = true;
      run.fell_at_s = (k - first) * h;
    }
    run.root_drift_m = (sim[kPelvis].p - want[kPelvis].p).norm();
  };
  RigPose want = target.frame(first);
  JointPose from = jointPoseFromLinks(rig, want);
  record(first, want);
  // Per frame: the target's relative angular velocity and the feedforward at both ends; per
  // substep only what changes within the frame.
  std::vector<Eigen::Vector3d> want_omega(kJointCount), ff_from(kJointCount), ff_to(kJointCount);
  validation::ReferenceMomentum ref_from, ref_to;
  if (tracking) ref_to = reference(first);
  Eigen::VectorXd rhs(3 * kJointCount), tau = Eigen::VectorXd::Zero(3 * kJointCount);
  for (int k = first; k < last && !blew_up; ++k) {
    want = target.frame(k + 1);
    const JointPose to = jointPoseFromLinks(rig, want);
    for (int j = 0; j < kJointCount; ++j) {
      want_omega[j] = rotationVector(from.rotation[j].conjugate() * to.rotation[j]) / h;
      if (feedforward && !tracking) {
        ff_from[j] = ffTorque(k, j);
        ff_to[j] = ffTorque(k + 1, j);
      }
    }
    if (tracking) {
      ref_from = std::move(ref_to);
      ref_to = reference(k + 1);
    }
    for (int s = 0; s < n; ++s) {
      const double a = static_cast<double>(s) / n, mid = (s + 0.5) / n;
      const RagdollState now = ragdoll.state();
      if (!now.pose.root_position.allFinite() || !now.root_velocity.allFinite()) {
        blew_up = true;  // never hand Bullet a non-finite state to step
        break;
      }
      // PD made implicit in its own effect ("stable PD", Tan et al. 2011): the torque is solved
      // so that it acts on the velocities it produces over this step, tau = Kp (e - hs v+) +
      // Kd (v* - v+), v+ = v + hs A tau with A the joint block of the inverse mass matrix.
      // Explicit PD diverged at any useful gain: the spine's light links between heavy
      // subtrees have effective inertias a hundred times below their joints' gains.
      for (int j = 0; j < kJointCount; ++j) {
        const Eigen::Quaterniond target_rotation = from.rotation[j].slerp(a, to.rotation[j]);
        // Error and velocities in the child's frame, where Bullet's joint torque lives too.
        const Eigen::Vector3d err = rotationVector(now.pose.rotation[j].conjugate() * target_rotation);
        rhs.segment<3>(3 * j) =
            kp[j] * err + kd[j] * (want_omega[j] - now.joint_omega[j]) - (hs * kp[j]) * now.joint_omega[j];
      }
      if (w > 0.0) {
        // Once per frame: the mass matrix changes little in 1/60 s, and this is most of the cost.
        if (s == 0) {
          const Eigen::MatrixXd inv_mass = ragdoll.jointInverseMass();
          Eigen::MatrixXd system = Eigen::MatrixXd::Identity(3 * kJointCount, 3 * kJointCount);
          for (int j = 0; j < kJointCount; ++j)
            system.middleRows<3>(3 * j) += hs * (hs * kp[j] + kd[j]) * inv_mass.middleRows<3>(3 * j);
          implicit.compute(system);
        }
        tau = implicit.solve(rhs);
      }
      for (int j = 0; j < kJointCount; ++j) {
        torque[j] = tau.segment<3>(3 * j);
        if (feedforward && !tracking) torque[j] += (1.0 - mid) * ff_from[j] + mid * ff_to[j];
      }
      if (tracking) {
        const validation::ReferenceMomentum ref = validation::blend(ref_from, ref_to, mid);
        const validation::BalanceCommand balance =
            validation::balanceCommand(rig, ragdoll.linkPoses(), now, ref, physics.gravity, physics.friction, gains);
        for (int j = 0; j < kJointCount; ++j) torque[j] += ref.free_torque[j] + balance.joint_torque[j];
      }
      ragdoll.step(hs, torque);
    }
    record(k + 1, want);
    from = to;
  }
  run.frames = static_cast<int>(run.error_mm.size());
  run.tracking_rms_mm = count > 0 ? std::sqrt(sum_sq / count) : 0.0;
  if (blew_up || !std::isfinite(run.tracking_rms_mm)) {  // Bullet diverged: say so rather than print NaN
    run.fell = true;
    if (run.fell_at_s < 0) run.fell_at_s = 0.0;
  }
  return run;
}

RagdollValidation validateOnRagdoll(const Rig& rig, const Solution& cleaned, const LinkTrajectory& input,
                                    const PhysicsSettings& physics, const RagdollOptions& options) {
  RagdollValidation v;
  v.options = options;
  v.has_cleaned = true;
  v.frame_rate_hz = 1.0 / cleaned.trajectory.dt();
  v.cleaned_ff = playRagdoll(rig, cleaned.trajectory, &cleaned, physics, options, "cleaned_ff");
  v.cleaned_pd = playRagdoll(rig, cleaned.trajectory, nullptr, physics, options, "cleaned_pd");
  v.input_pd = playRagdoll(rig, input, nullptr, physics, options, "input_pd");
  if (options.controller == RagdollController::Tracking) {
    v.has_tracking = true;
    v.cleaned_tracking = playRagdoll(rig, cleaned.trajectory, &cleaned, physics, options, "cleaned_tracking",
                                     RagdollController::Tracking);
    v.input_tracking = playRagdoll(rig, input, nullptr, physics, options, "input_tracking", RagdollController::Tracking);
  }
  return v;
}

RagdollValidation validateInputOnRagdoll(const Rig& rig, const LinkTrajectory& input, const PhysicsSettings& physics,
                                         const RagdollOptions& options) {
  RagdollValidation v;
  v.options = options;
  v.frame_rate_hz = 1.0 / input.dt();
  v.input_pd = playRagdoll(rig, input, nullptr, physics, options, "input_pd");
  if (options.controller == RagdollController::Tracking) {
    v.has_tracking = true;
    v.input_tracking = playRagdoll(rig, input, nullptr, physics, options, "input_tracking", RagdollController::Tracking);
  }
  return v;
}

}  // namespace poise
