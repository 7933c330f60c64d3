#include "formulation/editing_objective.hpp"

#include <cmath>

#include "formulation/editing_terms.hpp"
#include "formulation/heading_frames.hpp"
#include "formulation/index_lists.hpp"
#include "formulation/relative_angular_velocity.hpp"
#include "poise/error.hpp"

namespace poise::formulation {

namespace {
using nlp::LinearLeastSquaresTerm;
using nlp::LinearTerm;
using nlp::makeAutoDiff;

// The position variables of every link at frame t.
std::vector<int> linkPositions(const ProblemLayout& at, int t) {
  std::vector<int> vars;
  for (int l = 0; l < kLinkCount; ++l) {
    const auto v = range(at.p(t, l), 3);
    vars.insert(vars.end(), v.begin(), v.end());
  }
  return vars;
}
}  // namespace

EditingFrames editingFrames(const ProblemData& d) {
  EditingFrames e;
  e.start_heading = headingFrames(d.rig, d.init, d.cyclic(), d.offset);
  e.target_heading = headingFrames(d.rig, d.ref, d.cyclic(), d.target_offset);
  const Eigen::Vector3d g = d.options.physics.gravity;
  if (!(std::abs(g.y()) > 0.1 * g.norm()))
    throw Error(ErrorCode::InvalidArgument, "editing objectives need gravity with a vertical component");
  int target_count = 0;
  while (e.first_target < d.frames() && !d.hasTarget(e.first_target)) ++e.first_target;
  for (int t = 0; t < d.frames(); ++t) target_count += d.hasTarget(t) ? 1 : 0;
  e.anchor_scale = std::sqrt(static_cast<double>(target_count));
  return e;
}

// Link COMs relative to the whole-body COM, in the heading frame.
void addRelativeLinkPositions(const TermSite& s, int t, int) {
  const ProblemData& d = s.data;
  const EditingFrames& e = *s.editing;
  const Units& u = d.units;
  const double L = u.length, total = d.rig.total_mass;
  const Eigen::Vector3d cbar = d.ref.com(d.rig, t);
  auto pos = std::make_unique<LinearLeastSquaresTerm>(3 * kLinkCount, 3 * kLinkCount);
  for (int l = 0; l < kLinkCount; ++l) {
    const double sq = std::sqrt(d.rig.links[l].mass / u.mass);
    const Eigen::Vector3d target =
        e.start_heading[t] * (e.target_heading[t].conjugate() * (d.ref.pose(t, l).p - cbar)) / L;
    for (int i = 0; i < 3; ++i) {
      const int row = 3 * l + i;
      pos->a(row, 3 * l + i) += sq;
      for (int k = 0; k < kLinkCount; ++k) pos->a(row, 3 * k + i) -= sq * d.rig.links[k].mass / total;
      pos->b(row) = sq * target[i];
    }
  }
  s.nlp.addCost(std::move(pos), linkPositions(d.layout, t), s.group);
}

// COM height; at the first frame with a target also its horizontal position, held at the
// start's: the relative terms leave the motion free to slide as a whole otherwise. That anchor
// weighs as much as the COM term over every target frame: at one frame's weight a cycle whose
// offset turns a little drifts sideways from increment to increment, a shift that costs less
// than it saves (docs/editing.md).
void addComHeight(const TermSite& s, int t, int) {
  const ProblemData& d = s.data;
  const EditingFrames& e = *s.editing;
  const double L = d.units.length, total = d.rig.total_mass;
  const bool anchor = t == e.first_target;
  auto com = std::make_unique<LinearLeastSquaresTerm>(anchor ? 3 : 1, 3 * kLinkCount);
  const Eigen::Vector3d c0 = d.init.com(d.rig, t) / L;
  for (int k = 0; k < kLinkCount; ++k) {
    com->a(0, 3 * k + 1) = d.rig.links[k].mass / total;
    if (anchor) {
      com->a(1, 3 * k + 0) = e.anchor_scale * d.rig.links[k].mass / total;
      com->a(2, 3 * k + 2) = e.anchor_scale * d.rig.links[k].mass / total;
    }
  }
  com->b(0) = d.ref.com(d.rig, t).y() / L;
  if (anchor) {
    com->b(1) = e.anchor_scale * c0.x();
    com->b(2) = e.anchor_scale * c0.z();
  }
  s.nlp.addCost(std::move(com), linkPositions(d.layout, t), s.group);
}

// COM projected along gravity onto the ground, relative to the midpoint of the feet, in the
// heading frame; the target's gravity is vertical.
void addComOverFeet(const TermSite& s, int t, int) {
  const ProblemData& d = s.data;
  const EditingFrames& e = *s.editing;
  const double L = d.units.length, total = d.rig.total_mass;
  const Eigen::Vector3d g = d.options.physics.gravity;
  const Eigen::Matrix3d Rt = e.start_heading[t].conjugate().toRotationMatrix();
  Eigen::Matrix3d proj = Eigen::Matrix3d::Identity();
  proj.col(1) -= g / g.y();  // c - (c_y / g_y) g
  proj.row(1).setZero();
  auto feet = std::make_unique<LinearLeastSquaresTerm>(2, 3 * kLinkCount);
  for (int k = 0; k < kLinkCount; ++k) {
    Eigen::Matrix3d C = d.rig.links[k].mass / total * proj;
    if (k == kFootL || k == kFootR) C -= 0.5 * Eigen::Vector3d(1, 0, 1).asDiagonal().toDenseMatrix();
    const Eigen::Matrix3d M = Rt * C;
    for (int c = 0; c < 3; ++c) {
      feet->a(0, 3 * k + c) = M(0, c);
      feet->a(1, 3 * k + c) = M(2, c);
    }
  }
  Eigen::Vector3d dm = d.ref.com(d.rig, t) - 0.5 * (d.ref.pose(t, kFootL).p + d.ref.pose(t, kFootR).p);
  dm.y() = 0.0;
  const Eigen::Vector3d target = e.target_heading[t].conjugate() * dm / L;
  feet->b(0) = target.x();
  feet->b(1) = target.z();
  s.nlp.addCost(std::move(feet), linkPositions(d.layout, t), s.group);
}

// The pelvis in the heading frame, every other link relative to its parent.
void addRelativeOrientations(const TermSite& s, int t, int) {
  const ProblemData& d = s.data;
  const EditingFrames& e = *s.editing;
  const ProblemLayout& at = d.layout;
  {
    const double m = d.rig.links[kPelvis].mass / d.units.mass;
    const Eigen::Quaterniond qt = e.start_heading[t] * e.target_heading[t].conjugate() * d.ref.pose(t, kPelvis).q;
    auto ori = std::make_unique<LinearTerm>(1, 4);
    const double qr[4] = {qt.w(), qt.x(), qt.y(), qt.z()};
    for (int i = 0; i < 4; ++i) ori->a(0, i) = -m * qr[i];
    ori->b(0) = m;
    s.nlp.addCost(std::move(ori), range(at.q(t, kPelvis), 4), s.group);
  }
  for (int j = 0; j < kJointCount; ++j) {
    const RigJoint& joint = d.rig.joints[j];
    const Eigen::Quaterniond r = d.ref.pose(t, joint.parent).q.conjugate() * d.ref.pose(t, joint.child).q;
    RelativeOrientation ro{d.rig.links[joint.child].mass / d.units.mass, r.normalized()};
    s.nlp.addCost(makeAutoDiff<8, 1>(ro), concat({range(at.q(t, joint.child), 4), range(at.q(t, joint.parent), 4)}),
                  s.group);
  }
}

// Angular velocities over [t, t+1], relative like the orientations.
void addRelativeAngularVelocities(const TermSite& s, int t, int) {
  const ProblemData& d = s.data;
  const EditingFrames& e = *s.editing;
  const ProblemLayout& at = d.layout;
  const int T = d.frames();
  if (!at.hasNextFrame(t) || !d.hasTarget(at.wrap(t + 1))) return;
  const Eigen::Quaterniond rot = d.offset.rotation(), rot_ref = d.target_offset.rotation();
  const std::vector<Eigen::Quaterniond>& Y = e.start_heading;
  const std::vector<Eigen::Quaterniond>& Yr = e.target_heading;
  // Target frame t+1: across the cycle boundary, frame 0 mapped by the targets' own offset.
  auto refNext = [&](int l) { return t + 1 < T ? d.ref.pose(t + 1, l).q : rot_ref * d.ref.pose(0, l).q; };
  const Eigen::Quaterniond ref_heading_next = t + 1 < T ? Yr[t + 1] : rot_ref * Yr[0];
  const Eigen::Quaterniond heading_next = t + 1 < T ? Y[t + 1] : rot * Y[0];
  const double inv_dt = 1.0 / d.dt;
  {
    const Eigen::Quaterniond s0 = Yr[t].conjugate() * d.ref.pose(t, kPelvis).q;
    const Eigen::Quaterniond s1 = ref_heading_next.conjugate() * refNext(kPelvis);
    HeadingAngularVelocity hv{inv_dt, shortWayVelocity(s1, s0, inv_dt), Y[t], heading_next, d.neighbourMap(t + 1)};
    s.nlp.addCost(makeAutoDiff<8, 1>(hv), concat({range(at.q(t, kPelvis), 4), range(at.q(at.wrap(t + 1), kPelvis), 4)}),
                  s.group);
  }
  for (int j = 0; j < kJointCount; ++j) {
    const RigJoint& joint = d.rig.joints[j];
    const Eigen::Quaterniond r0 = d.ref.pose(t, joint.parent).q.conjugate() * d.ref.pose(t, joint.child).q;
    const Eigen::Quaterniond r1 = refNext(joint.parent).conjugate() * refNext(joint.child);
    addRelativeAngularVelocity(d, s.nlp, t, joint, shortWayVelocity(r1, r0, inv_dt), s.group);
  }
}

}  // namespace poise::formulation
