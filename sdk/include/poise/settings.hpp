// The settings of a solve, shared by cleanup, edit and transition: method and continuation,
// objective weights, physics, search limits and stopping rules (docs/method.md).
#pragma once
#include <string>
#include <vector>

#include "poise/solution.hpp"

namespace poise {

enum class ComplementarityMethod { ExactPenalty, Relaxation };

// Objective weights, unscaled (SI); the first seven are the chapter's Table 4.6.1 (docs/method.md).
struct ObjectiveWeights {
  double link_position = 50.0;       // sum m_l |p - p_ref|^2          (kg m^2)
  double com_position = 10.0;        // sum |c - c_ref|^2              (m^2)
  double link_orientation = 10.0;    // sum m_l (1 - S(q q_ref*))      (kg)
  double angular_velocity = 0.1;     // sum |w - w_ref|^2              (rad^2/s^2)
  double torque = 1e-5;              // sum |tau|^2                    (N^2 m^2)
  double contact_variability = 2e-5; // sum |f_t - f_t-1|^2            (N^2)
  double torque_variability = 2e-6;  // sum |tau_t - tau_t-1|^2        (N^2 m^2)
  // Editing and synthesis (chapter 4.6.3 end, 4.7.4; docs/editing.md). com_over_feet is used
  // with editing_objectives only; the other two whenever they are positive.
  double com_over_feet = 10.0;       // sum |P_g(c) - mid feet - target|^2, heading frame  (m^2)
  double knee_direction = 0.0;       // sum phi^2 for a knee bending against the foot (1)
  double foot_ground_velocity = 0.0; // sum (1 - y/H)^2 |v_xz|^2 per foot corner below H (s^2/m^2 . m^2/s^2)
  // sum over frames and feet of sum_c (lambda_c - mean lambda)^2, the spread of a foot's load
  // over its four corners (1/N^2). A foot standing on one corner is a valid support for the
  // optimizer but an unstable one for a rigid box foot in Bullet (docs/ragdoll.md).
  double foot_load_spread = 0.0;
  // Over frame pairs without targets (a transition's gap): sum over joints of |w_rel -
  // w_rel,start|^2, each link's angular velocity relative to its parent against the start's
  // (the transition's blend) (rad^2/s^2). Without it the gap is free to swing light links at
  // 60-100 rad/s, one radian a frame, where the finite-difference dynamics no longer match a
  // simulator's (docs/editing.md).
  double gap_angular_velocity = 0.0;
};

// The weights as one list, in the C API's POISE_WEIGHT_* order: the C API, the `poise`
// command and the tests all read it, so a new weight is added here once.
constexpr int kWeightCount = 12;
const char* weightName(int index);                        // "link_position", ...; null outside
double& weightAt(ObjectiveWeights& weights, int index);   // index in [0, kWeightCount)
double weightAt(const ObjectiveWeights& weights, int index);

// The settings of one solve: a cleanup, each edit increment and a transition all take this
// struct (the C API mirrors it as poise_solve_settings).
struct SolveSettings {
  ComplementarityMethod method = ComplementarityMethod::ExactPenalty;
  // rho per step: the chapter's 1e5, 1e6, 1e7 after a first step at 1e3, which finds the
  // contact schedule from a gentler start (docs/solver.md).
  std::vector<double> penalty_schedule = {1e3, 1e5, 1e6, 1e7};
  std::vector<double> relaxation_schedule = {1e-4, 1e-5, 1e-6, 1e-7, 1e-8}; // alpha per step
  ObjectiveWeights weights;
  PhysicsSettings physics;             // gravity, friction, cyclic and its offset
  bool offset_from_reference = true;   // cyclic: take the offset from the reference's ends
  // Move the frames to optimize vertically so that their lowest foot corner touches the
  // ground. Retargeting puts the ground under the whole clip's lowest corner, which can be a
  // T-pose or a stumble far from the range cleaned (CMU 02_01 and 02_03: stance feet 40-90 mm
  // up); the cleanup then starts from feet that float.
  bool ground_from_frames = true;
  bool scaling = true;                 // characteristic units (chapter 4.6.4)
  // Characteristic mass, length and time to use instead of the fit (when scaling is on);
  // zero = fit them.
  double unit_mass_kg = 0.0, unit_length_m = 0.0, unit_time_s = 0.0;
  double orientation_limit_deg = 10.0; // each joint within this of its initialization
  double position_limit_m = 0.20;      // each link COM inside this half-side cube
  int max_iterations = 3000;           // per continuation step
  double max_seconds = 0.0;            // whole cleanup, wall clock; 0 = none
  double tolerance = 1e-8;
  // Coarse to fine in time (cleanup, not transitions): the penalty or relaxation schedule's
  // steps but the last `fine_steps` are solved at about this rate, and their optimum,
  // interpolated to the solve's own rate, starts the rest (docs/solver.md). 0 = off (the
  // default: it ended at worse optima, docs/benchmarks.md); no
  // effect on clips at or below 4/3 of the rate, or too short.
  double coarse_fps = 0.0;
  int fine_steps = 1;

  // Motion editing and synthesis (docs/editing.md).
  // Position terms relative to the whole-body COM in a frame turned by the COM velocity's
  // heading, orientation and angular-velocity terms relative to each link's parent (the
  // pelvis: to the heading frame), COM height, and the COM-over-feet term. Off: the world-space
  // terms of physical processing.
  bool editing_objectives = false;
  // Frames that have target poses (transitions: none in the gap); empty = every frame. Frames
  // without targets get the wider search limits below.
  std::vector<char> target_frames;
  double free_orientation_limit_deg = 60.0;
  double free_position_limit_m = 0.6;
  // Minimum distance between the two foot COMs and between each hand COM and the pelvis COM
  // (constraints at every frame); 0 = off.
  double min_foot_separation_m = 0.0;
  double min_hand_hip_separation_m = 0.0;
  double foot_velocity_height_m = 0.05;  // H of the foot-velocity term
};

// Throws Error(InvalidArgument) naming the first setting out of range. Every job checks its
// settings here, before any work.
void validateSettings(const SolveSettings& settings);

}  // namespace poise
