// Which source bones each rig link follows. A link's proximal joint sits at `joint`'s
// position; its orientation follows `driver`'s (default: the joint bone); leaf links take
// their far end (head top, hand tip, toe tip) from `end` when the skeleton has it. Source
// bones between mapped ones (CMU's Neck, LHipJoint, toes) are merged into the link above.
#pragma once
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "poise/rig.hpp"
#include "poise/source_clip.hpp"

namespace poise {

struct LinkBones {
  std::string joint;
  std::string driver;  // empty: same as joint
  std::string end;     // optional, leaf links only
  // Skeletons with fewer spine bones than the rig (Daz/Poser: abdomen, chest) place a link's
  // joint part of the way from `joint` toward `joint_toward`.
  std::string joint_toward;
  double joint_fraction = 0.0;
};

struct BoneMap {
  std::string name;
  std::array<LinkBones, kLinkCount> links;
};

const std::vector<BoneMap>& boneMapPresets();

// Bone names compare case-insensitively, ignoring a namespace prefix such as "mixamorig:".
bool boneNamesMatch(const std::string& a, const std::string& b);
// A name in a map may list alternatives, "Hand.L|Palm2.L": the first one present wins.
int findBone(const SourceSkeleton& skeleton, const std::string& name);

// Source bone indices a map resolves to on a skeleton; -1 where absent.
struct ResolvedBoneMap {
  std::array<int, kLinkCount> joint{};
  std::array<int, kLinkCount> driver{};
  std::array<int, kLinkCount> end{};
  std::array<int, kLinkCount> toward{};          // -1 when the joint is the bone itself
  std::array<double, kLinkCount> fraction{};
  std::vector<std::string> missing;  // required bones (joint/driver) not found
};
ResolvedBoneMap resolveBoneMap(const SourceSkeleton& skeleton, const BoneMap& map);

// The preset that maps every link of this skeleton; failing that, a map read from the bone
// names with synonyms (bone_map_names.cpp); failing that, a map found from the skeleton's shape
// (bone_map_topology.cpp) over the bones flagged in `is_joint` (all bones when empty). Throws
// Error(NotHumanoid) naming the closest preset and what it lacks, what the names lack, and why
// the shape is not a humanoid's, when none works.
BoneMap detectBoneMap(const SourceSkeleton& skeleton, const std::vector<char>& is_joint = {});

// What a bone's name says (bone_map_names.cpp): the words left once the namespace, rig
// prefixes (Bip01, CC_Base_, DEF-), digits and side words are dropped, joined ("upperarm"), and
// the body parts they can stand for, with a rank (0 = surely; "shoulder" is rank 2 as a
// clavicle, 4 as an upper arm). side: 0 none, 1 left, 2 right. helper: a twist, IK/FK or
// control bone or an end marker, never a limb itself; end: an end marker (Head_end, Toe_End).
enum class BodyPart { Pelvis, Spine, Neck, Head, Clavicle, UpperArm, Forearm, Hand, Thigh, Shin, Foot, Toe };
struct BoneNameReading {
  std::string core;
  int side = 0;
  bool helper = false;
  bool end = false;
  std::vector<std::pair<BodyPart, int>> parts;
  int rankAs(BodyPart part) const;  // -1 when the name cannot be this part
};
BoneNameReading readBoneName(const std::string& name);

// The humanoid read from the names: each limb bone by name and side wherever it hangs (feet
// under IK controls are fine), the pelvis, spine and neck from the chain between the pelvis and
// the head. Names that fit several bones go to the one below the limb's previous bone, then to
// skin joints (`is_joint`), then to the shallowest. Throws NotHumanoid saying what is missing.
BoneMap namedBoneMap(const SourceSkeleton& skeleton, const std::vector<char>& is_joint = {});

// The humanoid found from the tree and the rest pose alone (no names): two leg chains going
// down and a spine going up from one bone, two arms and a neck branching off the spine's top;
// left and right from the rest pose relative to the facing (toes). Throws NotHumanoid.
BoneMap topologyBoneMap(const SourceSkeleton& skeleton, const std::vector<char>& is_joint = {});

// Explicit maps as JSON (format in docs/ARCHITECTURE.md, "Bone map files"). Throws
// InvalidArgument naming the problem; FileNotFound for a missing file.
BoneMap boneMapFromJson(const std::string& text);
BoneMap loadBoneMapFile(const std::string& path);
std::string boneMapToJson(const BoneMap& map);

}  // namespace poise
