// The 20-link physics rig (docs/method.md): a floating pelvis and 19 ball joints.
//
// Conventions: metres, kilograms, seconds; world Y up; the character faces +Z, so its left is
// +X. Each link's body frame has its origin at the link's centre of mass and is aligned with
// the world axes in the rest pose (orientation = identity at rest).
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace poise {

constexpr int kLinkCount = 20;
constexpr int kJointCount = kLinkCount - 1;
constexpr int kRigDof = 6 + 3 * kJointCount;  // floating root + ball joints = 63

// Link indices. Joint j (0-based) connects link j+1 (child) to its parent.
enum Link : int {
  kPelvis = 0, kSpineLower, kSpineUpper, kChest, kNeck, kHead,
  kClavicleL, kUpperArmL, kForearmL, kHandL,
  kClavicleR, kUpperArmR, kForearmR, kHandR,
  kThighL, kShinL, kFootL,
  kThighR, kShinR, kFootR,
};

const char* linkName(int link);         // "pelvis", "spine_lower", ..., "foot_r"
int linkParent(int link);               // -1 for the pelvis
int findLink(std::string_view name);    // -1 when unknown

struct Shape {
  enum class Kind { Box, Capsule };
  Kind kind = Kind::Box;
  // Box: full extents along the shape's x, y, z axes. Capsule: x = total length along the
  // shape's x axis (caps included), y = radius, z unused.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  // Shape frame expressed in the link's body frame; the shape is centred on the COM.
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

struct RigLink {
  std::string name;
  int parent = -1;
  double mass = 0.0;                                    // kg
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();    // about the COM, body frame, kg m^2
  Shape shape;
  Eigen::Vector3d rest_com = Eigen::Vector3d::Zero();   // world COM in the rest pose
};

struct RigJoint {
  int child = -1;
  int parent = -1;
  Eigen::Vector3d anchor_child = Eigen::Vector3d::Zero();   // joint point, child body frame
  Eigen::Vector3d anchor_parent = Eigen::Vector3d::Zero();  // joint point, parent body frame
  Eigen::Vector3d rest_position = Eigen::Vector3d::Zero();  // world, rest pose
};

struct ContactPoint {
  int link = -1;           // kFootL or kFootR
  std::string name;        // "foot_l.front_outer", ...
  Eigen::Vector3d body_point = Eigen::Vector3d::Zero();  // body frame
};

struct Rig {
  std::vector<RigLink> links;          // kLinkCount, indexed by Link
  std::vector<RigJoint> joints;        // kJointCount; joints[j].child == j + 1
  std::vector<ContactPoint> contacts;  // 4 bottom corners per foot
  double total_mass = 0.0;
  // Stature: sole to crown, or the legs' length over its usual fraction of stature when that
  // is larger (skeletons whose head end sits below the crown). Shapes are sized from it.
  double height = 0.0;
  // The pelvis point that follows the source's root bone, world, rest pose. The rest pose
  // stands with the soles on y = 0.
  Eigen::Vector3d root_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();

  int dof() const { return kRigDof; }
  Eigen::Vector3d restCom() const;     // whole-body COM in the rest pose
};

// World positions, in the rest pose, of the points the rig is built from. Any humanoid source
// skeleton yields one of these (see importers/retarget); standardLandmarks gives a default.
struct RigLandmarks {
  // joint[l] is the proximal joint of link l; joint[kPelvis] is the root reference point
  // (between the hip joints), which the retarget pins to the source's root bone.
  std::array<Eigen::Vector3d, kLinkCount> joint{};
  Eigen::Vector3d head_top = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, 2> hand_tip{};  // [0] left, [1] right
  std::array<Eigen::Vector3d, 2> toe_tip{};
  // Orientation of each sole in the rest pose (x toward the toes, y out of the sole, z to the
  // character's right), for skeletons whose rest pose is not flat-footed (CMU's has the legs
  // splayed by ~20 degrees): the retarget measures it in a stance frame. Unset: level soles.
  std::array<std::optional<Eigen::Quaterniond>, 2> sole{};
};

// Segment lengths of a standing body, metres. standard(h) gives the usual anthropometric
// fractions of stature (Drillis & Contini, as tabulated by Winter).
struct SegmentLengths {
  double ankle_height, shin, thigh, hip_separation;
  double pelvis, spine_lower, spine_upper, chest, neck, head;
  double clavicle, upper_arm, forearm, hand;
  double foot;  // heel to toe tip
  static SegmentLengths standard(double height);
};

// A standing pose (arms hanging, slightly abducted) with the soles on y = 0, facing +Z.
RigLandmarks landmarksFromSegments(const SegmentLengths& lengths);

// Builds the rig: masses from de Leva (1996) segment fractions of total_mass, shapes sized
// from the landmarks and stature, inertia tensors of those solid shapes, contact corners.
// Throws poise::Error(InvalidArgument) for a degenerate or non-finite input.
Rig buildRig(const RigLandmarks& landmarks, double total_mass);

// The default rig: 1.75 m, 70 kg.
Rig defaultRig();

}  // namespace poise
