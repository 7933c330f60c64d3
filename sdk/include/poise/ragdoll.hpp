// In-engine check: the motion played on a Bullet ragdoll (btMultiBody) the way an engine would,
// with joint motors and no force or torque on the root. Answers "will this play on my ragdoll
// without a hand of god?" (docs/ragdoll.md).
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "poise/motion.hpp"
#include "poise/rig.hpp"
#include "poise/solution.hpp"

namespace poise {

// How the ragdoll follows the motion (docs/ragdoll.md): joint PD (with the optimizer's torques
// as feedforward for a cleaned motion), or that plus a balance layer that asks the feet touching
// the ground for the whole-body momentum rate the motion needs, with feedback on the centre of
// mass and root orientation. Neither ever pushes the root.
enum class RagdollController { Pd, Tracking };

struct RagdollOptions {
  // Frames are the motion's own (60 Hz from the importers); each is this many Bullet steps.
  int substeps = 8;
  int cycles = 5;            // cyclic motions are played this many times, chaining the offset
  // PD gains per joint: Kp = I w^2, Kd = 2 zeta w I, where I is the rest-pose inertia tensor
  // of everything beyond the joint about the joint point, in the child's frame, so every joint
  // and axis has about the same natural frequency w = 2 pi pd_frequency_hz and damping ratio.
  double pd_frequency_hz = 40.0;
  double pd_damping_ratio = 1.0;
  // Collisions between links that are not parent and child, except pairs already touching in
  // the rest pose or in some frame of the motion played; adjacent links never collide.
  bool self_collision = true;
  int solver_iterations = 50;  // Bullet's constraint solver iterations per step
  // Pd: the runs cleaned_ff, cleaned_pd, input_pd. Tracking: those and cleaned_tracking,
  // input_tracking.
  RagdollController controller = RagdollController::Pd;
  // The tracking controller's feedback (natural frequencies, critically damped): centre of mass
  // position/velocity and root orientation/angular velocity against the target.
  double balance_com_frequency_hz = 2.0;
  double balance_orientation_frequency_hz = 3.0;
  // A shove at the start of playback (m/s, world), added to every link's initial velocity: how
  // the controllers recover from a push (the tests use it; zero in every validation).
  Eigen::Vector3d push_velocity = Eigen::Vector3d::Zero();
};

// One playback: how closely the ragdoll's link COMs followed the target.
struct RagdollRun {
  std::string name;                 // "cleaned_ff", "cleaned_pd", "input_pd", "cleaned_tracking", ...
  bool feedforward = false;         // the optimizer's joint torques were applied
  int frames = 0;                   // frames played (all cycles)
  std::vector<double> error_mm;     // per frame played: RMS over links of |p_sim - p_target|
  double tracking_rms_mm = 0.0;     // RMS over frames and links
  double tracking_max_mm = 0.0;     // worst link, worst frame
  double root_drift_m = 0.0;        // pelvis COM distance from its target at the last frame
  bool fell = false;                // pelvis below half its target height or trunk tilted > 60 deg
  double fell_at_s = -1.0;          // time of the first such frame; -1 when it did not fall
};

struct RagdollValidation {
  RagdollOptions options;
  RagdollRun cleaned_ff;  // cleaned motion, PD + the optimizer's joint torques
  RagdollRun cleaned_pd;  // cleaned motion, PD only
  RagdollRun input_pd;    // raw retargeted input, PD only (it has no torques)
  // With RagdollController::Tracking: the same motions under the tracking controller (the raw
  // input's feedforward is the rig's inverse dynamics of its motion; it has no torques of its own).
  RagdollRun cleaned_tracking;
  RagdollRun input_tracking;
  bool has_cleaned = false;  // false when only the input was played
  bool has_tracking = false;  // the tracking runs were played
  double frame_rate_hz = 60.0;  // of the motion played
};

// Plays `target` on the ragdoll built from `rig`, in `physics` (gravity, friction, cyclic and
// its offset). `feedforward`, when given, supplies joint torques per frame of `target`
// (world frame, on the child). Deterministic: the same input gives the same numbers.
// Throws poise::Error(InvalidArgument) for a trajectory of fewer than 3 frames, non-finite
// values, torques that do not match the trajectory or bad options.
// `controller` picks the controller of this run (options.controller picks the runs of a
// validation).
RagdollRun playRagdoll(const Rig& rig, const LinkTrajectory& target, const Solution* feedforward,
                       const PhysicsSettings& physics, const RagdollOptions& options, const std::string& name,
                       RagdollController controller = RagdollController::Pd);

// The runs of the validation: cleaned with and without feedforward, raw input PD only; with the
// tracking controller also cleaned and raw under it.
RagdollValidation validateOnRagdoll(const Rig& rig, const Solution& cleaned, const LinkTrajectory& input,
                                    const PhysicsSettings& physics, const RagdollOptions& options);

// Only the raw input (PD only): for a motion that was not cleaned.
RagdollValidation validateInputOnRagdoll(const Rig& rig, const LinkTrajectory& input, const PhysicsSettings& physics,
                                         const RagdollOptions& options);

// Bullet is built here in double precision (bullet-float64). A header/library precision
// mismatch corrupts memory silently; this asks the library to compute something whose layout
// depends on it and returns an empty string when header and library agree, else what is wrong.
std::string bulletPrecisionCheck();
int bulletScalarBytes();  // sizeof(btScalar) as this build sees it

}  // namespace poise
