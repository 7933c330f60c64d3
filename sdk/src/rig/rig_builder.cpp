// Builds the 20-link rig from rest-pose landmarks: geometry from the landmarks, masses from
// anthropometric fractions, inertia from each link's solid shape.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "poise/error.hpp"
#include "poise/rig.hpp"
#include "rig/anthropometry.hpp"
#include "rig/shape_inertia.hpp"

namespace poise {

namespace {

constexpr const char* kNames[kLinkCount] = {
    "pelvis",     "spine_lower", "spine_upper", "chest",      "neck",       "head",
    "clavicle_l", "upper_arm_l", "forearm_l",   "hand_l",     "clavicle_r", "upper_arm_r",
    "forearm_r",  "hand_r",      "thigh_l",     "shin_l",     "foot_l",     "thigh_r",
    "shin_r",     "foot_r"};

constexpr int kParents[kLinkCount] = {
    -1,       kPelvis,    kSpineLower, kSpineUpper, kChest,     kNeck,  kChest,
    kClavicleL, kUpperArmL, kForearmL,  kChest,      kClavicleR, kUpperArmR, kForearmR,
    kPelvis,  kThighL,    kShinL,      kPelvis,     kThighR,    kShinR};

// Fraction of the foot's length that lies behind the ankle (heel), and the ankle's height
// above the sole as a fraction of stature (Winter's table: 0.039).
constexpr double kHeelFraction = 0.22;
constexpr double kAnkleHeightFraction = 0.039;
constexpr double kHipHeightFraction = 0.530;

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

// A right-handed frame whose x axis is `axis`; y is the reference direction (lateral or
// forward, whichever is less parallel to the axis) made orthogonal to it.
Eigen::Quaterniond frameAlong(const Eigen::Vector3d& axis, const Eigen::Vector3d& left,
                              const Eigen::Vector3d& forward) {
  const Eigen::Vector3d x = axis.normalized();
  Eigen::Vector3d ref = std::abs(x.dot(left)) < std::abs(x.dot(forward)) ? left : forward;
  Eigen::Vector3d y = (ref - ref.dot(x) * x).normalized();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = x.cross(y);
  return Eigen::Quaterniond(R);
}

// The distal end of a segment link: its chain child's joint, or the tip landmark.
Eigen::Vector3d distalPoint(const RigLandmarks& lm, int link) {
  switch (link) {
    case kHead: return lm.head_top;
    case kHandL: return lm.hand_tip[0];
    case kHandR: return lm.hand_tip[1];
    case kShinL: return lm.joint[kFootL];
    case kShinR: return lm.joint[kFootR];
    default: return lm.joint[link + 1];  // the next link in index order is the chain child
  }
}

void require(bool ok, const std::string& what) {
  if (!ok) throw Error(ErrorCode::InvalidArgument, "rig: " + what);
}

}  // namespace

const char* linkName(int link) {
  return (link >= 0 && link < kLinkCount) ? kNames[link] : "";
}
int linkParent(int link) { return (link >= 0 && link < kLinkCount) ? kParents[link] : -1; }
int findLink(std::string_view name) {
  for (int l = 0; l < kLinkCount; ++l)
    if (name == kNames[l]) return l;
  return -1;
}

Eigen::Vector3d Rig::restCom() const {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double m = 0.0;
  for (const RigLink& l : links) {
    c += l.mass * l.rest_com;
    m += l.mass;
  }
  return m > 0.0 ? Eigen::Vector3d(c / m) : c;
}

SegmentLengths SegmentLengths::standard(double h) {
  SegmentLengths s;
  s.ankle_height = kAnkleHeightFraction * h;
  s.shin = 0.246 * h;
  s.thigh = 0.245 * h;
  s.hip_separation = 0.100 * h;
  s.pelvis = 0.050 * h;
  s.spine_lower = 0.070 * h;
  s.spine_upper = 0.070 * h;
  s.chest = 0.100 * h;
  s.neck = 0.050 * h;
  s.head = 0.130 * h;
  s.clavicle = 0.110 * h;
  s.upper_arm = 0.186 * h;
  s.forearm = 0.146 * h;
  s.hand = 0.108 * h;
  s.foot = 0.152 * h;
  return s;
}

RigLandmarks landmarksFromSegments(const SegmentLengths& s) {
  using V = Eigen::Vector3d;
  RigLandmarks lm;
  const double hip_y = s.ankle_height + s.shin + s.thigh;
  const double toe_reach = (1.0 - kHeelFraction) * s.foot;
  const double arm_tilt = 10.0 * 3.14159265358979323846 / 180.0;  // arms slightly abducted
  lm.joint[kPelvis] = V(0, hip_y, 0);
  lm.joint[kSpineLower] = V(0, hip_y + s.pelvis, 0);
  lm.joint[kSpineUpper] = lm.joint[kSpineLower] + V(0, s.spine_lower, 0);
  lm.joint[kChest] = lm.joint[kSpineUpper] + V(0, s.spine_upper, 0);
  lm.joint[kNeck] = lm.joint[kChest] + V(0, s.chest, 0);
  lm.joint[kHead] = lm.joint[kNeck] + V(0, s.neck, 0);
  lm.head_top = lm.joint[kHead] + V(0, s.head, 0);
  for (int side = 0; side < 2; ++side) {
    const double x = side == 0 ? 1.0 : -1.0;  // left is +X
    const int o = side == 0 ? 0 : kClavicleR - kClavicleL;
    const int lo = side == 0 ? 0 : kThighR - kThighL;
    const V down_arm(x * std::sin(arm_tilt), -std::cos(arm_tilt), 0);
    lm.joint[kClavicleL + o] = lm.joint[kNeck] + V(x * 0.02 / 0.11 * s.clavicle, -0.2 * s.neck, 0);
    lm.joint[kUpperArmL + o] = lm.joint[kClavicleL + o] + V(x * s.clavicle, 0.1 * s.neck, 0);
    lm.joint[kForearmL + o] = lm.joint[kUpperArmL + o] + s.upper_arm * down_arm;
    lm.joint[kHandL + o] = lm.joint[kForearmL + o] + s.forearm * down_arm;
    lm.hand_tip[side] = lm.joint[kHandL + o] + s.hand * down_arm;
    lm.joint[kThighL + lo] = V(x * s.hip_separation / 2, hip_y, 0);
    lm.joint[kShinL + lo] = lm.joint[kThighL + lo] - V(0, s.thigh, 0);
    lm.joint[kFootL + lo] = lm.joint[kShinL + lo] - V(0, s.shin, 0);
    lm.toe_tip[side] = lm.joint[kFootL + lo] + V(0, -0.6 * s.ankle_height, toe_reach);
  }
  return lm;
}

Rig buildRig(const RigLandmarks& given, double total_mass) {
  RigLandmarks lm = given;
  require(std::isfinite(total_mass) && total_mass > 0.0, "total mass must be positive");
  for (const auto& p : lm.joint) require(finite(p), "non-finite landmark");
  require(finite(lm.head_top) && finite(lm.hand_tip[0]) && finite(lm.hand_tip[1]) &&
              finite(lm.toe_tip[0]) && finite(lm.toe_tip[1]),
          "non-finite landmark");
  const Eigen::Vector3d up = Eigen::Vector3d::UnitY();

  // Stature: sole (ankle height below the ankles) to the top of the head.
  const double ankle_y = 0.5 * (lm.joint[kFootL].y() + lm.joint[kFootR].y());
  // Stature: the larger of two estimates, from the head top and from the legs (hip joint to
  // ankle is ~49% of stature). Some skeletons' head end sites sit well below the crown (CMU's),
  // and the legs are the more reliable measure there.
  const double hip_y = 0.5 * (lm.joint[kThighL].y() + lm.joint[kThighR].y());
  const double height = std::max((lm.head_top.y() - ankle_y) / (1.0 - kAnkleHeightFraction),
                                 (hip_y - ankle_y) / (kHipHeightFraction - kAnkleHeightFraction));
  {
    std::ostringstream msg;
    msg << "implausible stature " << height << " m (expected 0.3 to 5 m): is the skeleton upright?";
    require(height > 0.3 && height < 5.0, msg.str());
  }
  // The rest pose stands on the floor: shift every landmark so the soles are at y = 0.
  const double shift = ankle_y - kAnkleHeightFraction * height;
  for (auto& p : lm.joint) p.y() -= shift;
  for (auto* p : {&lm.head_top, &lm.hand_tip[0], &lm.hand_tip[1], &lm.toe_tip[0], &lm.toe_tip[1]}) p->y() -= shift;
  const double min_len = 0.02 * height;  // keeps every shape solid even for coincident joints

  Eigen::Vector3d left = lm.joint[kThighL] - lm.joint[kThighR];
  left.y() = 0.0;
  require(left.norm() > 1e-3 * height, "hip joints coincide: cannot tell left from right");
  left.normalize();
  const Eigen::Vector3d forward = left.cross(up);

  Rig rig;
  rig.total_mass = total_mass;
  rig.height = height;
  rig.up = up;
  rig.root_point = lm.joint[kPelvis];
  rig.links.resize(kLinkCount);
  for (int l = 0; l < kLinkCount; ++l) {
    RigLink& link = rig.links[l];
    link.name = kNames[l];
    link.parent = kParents[l];
    link.mass = anthropometry::massFraction(l) * total_mass;
    const anthropometry::Section sec = anthropometry::section(l);
    Shape& shape = link.shape;
    shape.kind = sec.kind;

    if (l == kPelvis) {
      // A box around the hip joints, reaching up to the lumbar joint.
      const double hip_y = lm.joint[kPelvis].y();
      const double bottom = hip_y - 0.03 * height;
      const double top = std::max(lm.joint[kSpineLower].y(), hip_y + 0.06 * height);
      const double lateral = std::max(sec.width * height,
                                      (lm.joint[kThighL] - lm.joint[kThighR]).norm() + 0.06 * height);
      shape.size = Eigen::Vector3d(lateral, top - bottom, sec.depth * height);
      Eigen::Matrix3d R;
      R << left, up, forward;
      shape.orientation = Eigen::Quaterniond(R);
      link.rest_com = Eigen::Vector3d(lm.joint[kPelvis].x(), 0.5 * (top + bottom), lm.joint[kPelvis].z());
    } else if (l == kFootL || l == kFootR) {
      // A box from heel to toe tip, from the sole up to the ankle, in the sole's frame.
      const int side = l == kFootL ? 0 : 1;
      const Eigen::Vector3d ankle = lm.joint[l];
      Eigen::Matrix3d S;
      if (lm.sole[side]) {
        S = lm.sole[side]->normalized().toRotationMatrix();
      } else {
        Eigen::Vector3d reach = lm.toe_tip[side] - ankle;
        reach.y() = 0.0;
        const Eigen::Vector3d dir = reach.norm() > 0.05 * height ? Eigen::Vector3d(reach.normalized()) : forward;
        S << dir, up, dir.cross(up);
      }
      double toe = (lm.toe_tip[side] - ankle).dot(S.col(0));
      if (toe < 0.05 * height) toe = 0.118 * height;  // no usable toe landmark
      const double length = toe / (1.0 - kHeelFraction);
      const double box_height = kAnkleHeightFraction * height;
      shape.size = Eigen::Vector3d(length, box_height, sec.width * height);
      shape.orientation = Eigen::Quaterniond(S);
      link.rest_com = ankle + S.col(0) * ((0.5 - kHeelFraction) * length) - S.col(1) * (0.5 * box_height);
    } else {
      const Eigen::Vector3d a = lm.joint[l], b = distalPoint(lm, l);
      Eigen::Vector3d axis = b - a;
      double length = axis.norm();
      const bool degenerate = length < min_len;
      if (degenerate) {  // coincident joints in the source: keep a small solid along up
        axis = up;
        length = min_len;
      }
      shape.orientation = frameAlong(axis, left, forward);
      if (sec.kind == Shape::Kind::Capsule) {
        const double radius = std::min(sec.width * height, 0.45 * length);
        shape.size = Eigen::Vector3d(length, radius, 0.0);
      } else {
        shape.size = Eigen::Vector3d(length, sec.width * height, sec.depth * height);
      }
      link.rest_com = degenerate ? Eigen::Vector3d(a + 0.5 * length * up) : Eigen::Vector3d(0.5 * (a + b));
    }
    const Eigen::Matrix3d Rs = shape.orientation.toRotationMatrix();
    link.inertia = Rs * solidInertia(shape, link.mass) * Rs.transpose();
    link.inertia = 0.5 * (link.inertia + link.inertia.transpose()).eval();
  }

  rig.joints.resize(kJointCount);
  for (int j = 0; j < kJointCount; ++j) {
    RigJoint& joint = rig.joints[j];
    joint.child = j + 1;
    joint.parent = kParents[j + 1];
    joint.rest_position = lm.joint[j + 1];
    joint.anchor_child = joint.rest_position - rig.links[joint.child].rest_com;
    joint.anchor_parent = joint.rest_position - rig.links[joint.parent].rest_com;
  }

  // Four bottom corners per foot box: front/rear x outer/inner.
  for (int l : {kFootL, kFootR}) {
    const RigLink& foot = rig.links[l];
    const Eigen::Matrix3d Rs = foot.shape.orientation.toRotationMatrix();
    const Eigen::Vector3d half = 0.5 * foot.shape.size;
    // The shape's z axis is dir x up, which points to the character's right.
    const double outer_z = l == kFootL ? -1.0 : 1.0;
    const struct { const char* name; double x, z; } corners[4] = {
        {"front_outer", 1, outer_z}, {"front_inner", 1, -outer_z},
        {"rear_outer", -1, outer_z}, {"rear_inner", -1, -outer_z}};
    for (const auto& c : corners) {
      ContactPoint cp;
      cp.link = l;
      cp.name = std::string(kNames[l]) + "." + c.name;
      cp.body_point = Rs * Eigen::Vector3d(c.x * half.x(), -half.y(), c.z * half.z());
      rig.contacts.push_back(cp);
    }
  }
  return rig;
}

Rig defaultRig() { return buildRig(landmarksFromSegments(SegmentLengths::standard(1.75)), 70.0); }

}  // namespace poise
