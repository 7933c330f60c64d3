// Built-in bone maps, one per skeleton naming. Adding a naming means adding a table here.
#include "poise/importers/bone_map.hpp"

namespace poise {

namespace {

LinkBones bones(const char* joint, const char* end = "") { return LinkBones{joint, "", end, "", 0.0}; }

BoneMap cmuMotionBuilder() {
  // CMU BVH conversions for MotionBuilder (B. Hahne): Hips, LHipJoint, LeftUpLeg, ...
  // LHipJoint/RHipJoint and Neck have zero or small offsets and are merged into the pelvis
  // and the chest; the toes are merged into the foot.
  BoneMap m;
  m.name = "cmu_motionbuilder";
  m.links[kPelvis] = bones("Hips");
  m.links[kSpineLower] = bones("LowerBack");
  m.links[kSpineUpper] = bones("Spine");
  m.links[kChest] = bones("Spine1");
  m.links[kNeck] = bones("Neck1");
  m.links[kHead] = bones("Head", "EndSite_Head");
  m.links[kClavicleL] = bones("LeftShoulder");
  m.links[kUpperArmL] = bones("LeftArm");
  m.links[kForearmL] = bones("LeftForeArm");
  m.links[kHandL] = bones("LeftHand", "EndSite_LFingers");
  m.links[kClavicleR] = bones("RightShoulder");
  m.links[kUpperArmR] = bones("RightArm");
  m.links[kForearmR] = bones("RightForeArm");
  m.links[kHandR] = bones("RightHand", "EndSite_RFingers");
  m.links[kThighL] = bones("LeftUpLeg");
  m.links[kShinL] = bones("LeftLeg");
  m.links[kFootL] = bones("LeftFoot", "EndSite_LeftToeBase");
  m.links[kThighR] = bones("RightUpLeg");
  m.links[kShinR] = bones("RightLeg");
  m.links[kFootR] = bones("RightFoot", "EndSite_RightToeBase");
  return m;
}

BoneMap dazPoser() {
  // Daz/Poser BVH (CMU conversions for Daz): hip, abdomen, chest, neck, head, lCollar, lShldr,
  // lForeArm, lHand, lThigh, lShin, lFoot. Two spine bones for our three spine links: the
  // spine_upper joint sits halfway up the abdomen and follows it. lButtock merges into the
  // pelvis, fingers into the hand.
  BoneMap m;
  m.name = "daz_poser";
  m.links[kPelvis] = bones("hip");
  m.links[kSpineLower] = bones("abdomen");
  m.links[kSpineUpper] = LinkBones{"abdomen", "abdomen", "", "chest", 0.5};
  m.links[kChest] = bones("chest");
  m.links[kNeck] = bones("neck");
  m.links[kHead] = bones("head");
  m.links[kClavicleL] = bones("lCollar");
  m.links[kUpperArmL] = bones("lShldr");
  m.links[kForearmL] = bones("lForeArm");
  m.links[kHandL] = bones("lHand", "EndSite_lMid2");
  m.links[kClavicleR] = bones("rCollar");
  m.links[kUpperArmR] = bones("rShldr");
  m.links[kForearmR] = bones("rForeArm");
  m.links[kHandR] = bones("rHand", "EndSite_rMid2");
  m.links[kThighL] = bones("lThigh");
  m.links[kShinL] = bones("lShin");
  m.links[kFootL] = bones("lFoot", "EndSite_lFoot");
  m.links[kThighR] = bones("rThigh");
  m.links[kShinR] = bones("rShin");
  m.links[kFootR] = bones("rFoot", "EndSite_rFoot");
  return m;
}

}  // namespace

const std::vector<BoneMap>& boneMapPresets() {
  static const std::vector<BoneMap> presets = {cmuMotionBuilder(), dazPoser()};
  return presets;
}

}  // namespace poise
