// In-engine check: the motion played on a Bullet ragdoll (btMultiBody) the way an engine would,
// with joint motors and no force or torque on the root. Answers "will this play on my ragdoll
// without a hand of god?" (docs/ragdoll.md).
#pragma once
#include <string>
#include <vector>

#include "poise/motion.hpp"
#include "poise/rig.hpp"
#include "poise/solution.hpp"

namespace poise {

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
};

// One playback: how closely the ragdoll's link COMs followed the target.
struct RagdollRun {
  std::string name;                 // "cleaned_ff", "cleaned_pd", "input_pd"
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
  bool has_cleaned = false;  // false when only the input was played
  double frame_rate_hz = 60.0;  // of the motion played
};

// Plays `target` on the ragdoll built from `rig`, in `physics` (gravity, friction, cyclic and
// its offset). `feedforward`, when given, supplies joint torques per frame of `target`
// (world frame, on the child). Deterministic: the same input gives the same numbers.
// Throws poise::Error(InvalidArgument) for a trajectory of fewer than 3 frames, non-finite
// values, torques that do not match the trajectory or bad options.
RagdollRun playRagdoll(const Rig& rig, const LinkTrajectory& target, const Solution* feedforward,
                       const PhysicsSettings& physics, const RagdollOptions& options, const std::string& name);

// The three runs of the validation: cleaned with and without feedforward, raw input PD only.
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
