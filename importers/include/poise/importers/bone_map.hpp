// Which source bones each rig link follows. A link's proximal joint sits at `joint`'s
// position; its orientation follows `driver`'s (default: the joint bone); leaf links take
// their far end (head top, hand tip, toe tip) from `end` when the skeleton has it. Source
// bones between mapped ones (CMU's Neck, LHipJoint, toes) are merged into the link above.
#pragma once
#include <array>
#include <string>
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

// The preset that maps every link of this skeleton; failing that, a map found from the
// skeleton's shape (bone_map_topology.cpp) over the bones flagged in `is_joint` (all bones when
// empty). Throws Error(NotHumanoid) naming the closest preset and what it lacks, and why the
// shape is not a humanoid's, when neither works.
BoneMap detectBoneMap(const SourceSkeleton& skeleton, const std::vector<char>& is_joint = {});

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
