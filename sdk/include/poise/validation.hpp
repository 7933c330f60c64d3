// Independent checks of a motion's physical validity. This code deliberately shares nothing
// with the optimizer's formulation: it recomputes everything from the trajectory, the forces
// and the rig, so a bug in the formulation cannot hide itself.
#pragma once
#include <vector>

#include "poise/rig.hpp"
#include "poise/solution.hpp"

namespace poise {

struct ResidualReport {
  // Maxima over frames where the dynamics are defined (t = 1..T-2, or all t when cyclic).
  double force_max_n = 0.0;          // Newton residual, N, worst link and frame
  double torque_max_nm = 0.0;        // Euler residual, N m
  double force_max_bw = 0.0;         // force_max_n / (total mass * |g|)
  double torque_max_bwm = 0.0;       // torque_max_nm / (total mass * |g| * 1 m)
  double joint_gap_max_mm = 0.0;     // distance between a joint's child and parent points
  double penetration_max_mm = 0.0;   // deepest foot corner below the ground
  double friction_cone_max_n = 0.0;  // how far a contact force lies outside the friction pyramid (|f_x|+|f_z| <= mu f_y)
                                     // (tangential magnitude - mu * normal, or a pulling normal)
  double complementarity_gap_max = 0.0;   // max over corners/frames of gap(m) * normal force(N)
  double complementarity_slip_max = 0.0;  // max of slip speed(m/s) * (mu*normal - |tangential|)(N)
  double complementarity_max_reference = 0.0;  // the larger of the two in reference units (docs/report.md)
  // Whole-body balance: sum over links of the Newton residuals (joint forces cancel).
  double whole_body_force_max_n = 0.0;
  // Per link (kLinkCount entries, indexed by Link): the worst Newton and Euler residual over
  // the dynamics frames, to tell which link is out of balance.
  std::vector<double> force_max_per_link_n;
  std::vector<double> torque_max_per_link_nm;
};

// Body-weight fractions are left at 0 when gravity is zero (no body weight to divide by).
// Throws poise::Error(InvalidArgument) when the force arrays do not match the trajectory.
ResidualReport checkResiduals(const Rig& rig, const Solution& solution, const PhysicsSettings& physics);

// The "hand of god" of a motion without forces (the raw input): per frame, the smallest
// external wrench at the pelvis that the whole body needs beyond what the foot corners
// within `contact_distance` of the ground can supply with forces inside the friction cone.
// "Smallest" is in the least-squares sense over the 6-vector (force in N, moment about the
// whole-body COM in N m); the cone is the 4-sided pyramid of docs/method.md.
struct HandOfGod {
  std::vector<double> force_bw;   // per frame (dynamics frames only), |residual force| / body weight
  std::vector<double> torque_bwm; // per frame, |residual moment about the COM| / (body weight * 1 m)
  double force_max_bw = 0.0;
  double force_mean_bw = 0.0;
  double torque_max_bwm = 0.0;
};

HandOfGod handOfGod(const Rig& rig, const LinkTrajectory& motion, const PhysicsSettings& physics,
                    double contact_distance = 0.05);

}  // namespace poise

namespace poise {

// Typical deviation of a result from its reference (chapter Table 4.7.5): RMS over frames and
// links of link COM distance and of orientation angle, and RMS over frames of the COM distance.
struct Deviation {
  double link_position_rms_mm = 0.0;
  double com_rms_mm = 0.0;
  double orientation_rms_deg = 0.0;
  // The same broken down, to see where a deviation comes from (a link, the stance, a cycle's
  // seam): per link the RMS over frames, per frame the RMS over links and the COM distance.
  std::vector<double> link_position_rms_mm_by_link, orientation_rms_deg_by_link;  // kLinkCount each
  std::vector<double> link_position_rms_mm_by_frame, orientation_rms_deg_by_frame, com_mm_by_frame;
};
Deviation deviationFrom(const Rig& rig, const LinkTrajectory& result, const LinkTrajectory& reference);

}  // namespace poise

namespace poise {

// Foot sliding and clearance of a motion (editing and synthesis reports) and how its feet bear
// their load. A corner is in contact at a frame when it is within `contact_height_m` of the
// ground.
struct FootMetrics {
  int contact_frames = 0;                    // corner-frames in contact at this and the previous frame
  double sliding_mm_per_contact_frame = 0.0; // mean horizontal corner displacement over those
  double sliding_max_mm = 0.0;               // largest such displacement in one frame
  // Per foot, the highest its lowest corner rises over the motion (swing height); the
  // smaller of the two feet's, mm.
  double clearance_min_mm = 0.0;
  // From the contact forces, over the foot-frames that bear at least a tenth of body weight:
  // how many, the mean share of the foot's load on its most loaded corner (0.25 = spread
  // evenly, 1 = one corner), and how many stand on one corner (share >= 0.9). A rigid box foot
  // balanced on one corner is what makes ragdoll playback tip (docs/ragdoll.md). Zero when the
  // forces do not match the frames.
  int stance_foot_frames = 0;
  double max_corner_share_mean = 0.0;
  int single_corner_frames = 0;
};
// Normal forces are along the ground's +Y, also on a slope edit (which turns gravity, not the
// ground); body weight is the rig's mass times |physics.gravity|.
FootMetrics footMetrics(const Rig& rig, const Solution& solution, const PhysicsSettings& physics,
                        double contact_height_m = 0.005);

}  // namespace poise
