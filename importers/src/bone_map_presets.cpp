// Built-in bone maps, one per skeleton naming. Adding a naming means adding a table here.
#include "poise/importers/bone_map.hpp"

namespace poise {

namespace {

BoneMap cmuMotionBuilder() {
  // CMU BVH conversions for MotionBuilder (B. Hahne): Hips, LHipJoint, LeftUpLeg, ...
  // LHipJoint/RHipJoint and Neck have zero or small offsets and are merged into the pelvis
  // and the chest; the toes are merged into the foot.
  BoneMap m;
  m.name = "cmu_motionbuilder";
  m.links[kPelvis] = {"Hips", "", ""};
  m.links[kSpineLower] = {"LowerBack", "", ""};
  m.links[kSpineUpper] = {"Spine", "", ""};
  m.links[kChest] = {"Spine1", "", ""};
  m.links[kNeck] = {"Neck1", "", ""};
  m.links[kHead] = {"Head", "", "EndSite_Head"};
  m.links[kClavicleL] = {"LeftShoulder", "", ""};
  m.links[kUpperArmL] = {"LeftArm", "", ""};
  m.links[kForearmL] = {"LeftForeArm", "", ""};
  m.links[kHandL] = {"LeftHand", "", "EndSite_LFingers"};
  m.links[kClavicleR] = {"RightShoulder", "", ""};
  m.links[kUpperArmR] = {"RightArm", "", ""};
  m.links[kForearmR] = {"RightForeArm", "", ""};
  m.links[kHandR] = {"RightHand", "", "EndSite_RFingers"};
  m.links[kThighL] = {"LeftUpLeg", "", ""};
  m.links[kShinL] = {"LeftLeg", "", ""};
  m.links[kFootL] = {"LeftFoot", "", "EndSite_LeftToeBase"};
  m.links[kThighR] = {"RightUpLeg", "", ""};
  m.links[kShinR] = {"RightLeg", "", ""};
  m.links[kFootR] = {"RightFoot", "", "EndSite_RightToeBase"};
  return m;
}

}  // namespace

const std::vector<BoneMap>& boneMapPresets() {
  static const std::vector<BoneMap> presets = {cmuMotionBuilder()};
  return presets;
}

}  // namespace poise
