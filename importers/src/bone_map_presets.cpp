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
  // BVH end sites are EndSite_<parent>; the FBX conversions (Isaac Gym's) call them <parent>_end.
  m.links[kHead] = bones("Head", "EndSite_Head|Head_end");
  m.links[kClavicleL] = bones("LeftShoulder");
  m.links[kUpperArmL] = bones("LeftArm");
  m.links[kForearmL] = bones("LeftForeArm");
  m.links[kHandL] = bones("LeftHand", "EndSite_LFingers|LeftHandIndex1_end");
  m.links[kClavicleR] = bones("RightShoulder");
  m.links[kUpperArmR] = bones("RightArm");
  m.links[kForearmR] = bones("RightForeArm");
  m.links[kHandR] = bones("RightHand", "EndSite_RFingers|RightHandIndex1_end");
  m.links[kThighL] = bones("LeftUpLeg");
  m.links[kShinL] = bones("LeftLeg");
  m.links[kFootL] = bones("LeftFoot", "EndSite_LeftToeBase|LeftToeBase_end");
  m.links[kThighR] = bones("RightUpLeg");
  m.links[kShinR] = bones("RightLeg");
  m.links[kFootR] = bones("RightFoot", "EndSite_RightToeBase|RightToeBase_end");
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

BoneMap cmu3dsMax() {
  // CMU BVH conversions for 3ds Max: Hips, LHipJoint, LeftHip, LeftKnee, LeftAnkle, LeftToe;
  // lowerback, Chest, Chest2, lowerneck, Neck, Head; LeftCollar, LeftShoulder, LeftElbow,
  // LeftWrist. lowerneck (zero offset) merges into the chest, lhand/LFingers into the hand.
  BoneMap m;
  m.name = "cmu_3dsmax";
  m.links[kPelvis] = bones("Hips");
  m.links[kSpineLower] = bones("lowerback");
  m.links[kSpineUpper] = bones("Chest");
  m.links[kChest] = bones("Chest2");
  m.links[kNeck] = bones("Neck");
  m.links[kHead] = bones("Head", "EndSite_Head");
  m.links[kClavicleL] = bones("LeftCollar");
  m.links[kUpperArmL] = bones("LeftShoulder");
  m.links[kForearmL] = bones("LeftElbow");
  m.links[kHandL] = bones("LeftWrist", "EndSite_LFingers");
  m.links[kClavicleR] = bones("RightCollar");
  m.links[kUpperArmR] = bones("RightShoulder");
  m.links[kForearmR] = bones("RightElbow");
  m.links[kHandR] = bones("RightWrist", "EndSite_RFingers");
  m.links[kThighL] = bones("LeftHip");
  m.links[kShinL] = bones("LeftKnee");
  m.links[kFootL] = bones("LeftAnkle", "EndSite_LeftToe");
  m.links[kThighR] = bones("RightHip");
  m.links[kShinR] = bones("RightKnee");
  m.links[kFootR] = bones("RightAnkle", "EndSite_RightToe");
  return m;
}

BoneMap mixamo() {
  // Mixamo (names usually behind a "mixamorig:" namespace, which matching ignores): Hips,
  // Spine, Spine1, Spine2, Neck, Head, HeadTop_End; LeftShoulder, LeftArm, LeftForeArm,
  // LeftHand; LeftUpLeg, LeftLeg, LeftFoot, LeftToeBase, LeftToe_End.
  BoneMap m;
  m.name = "mixamo";
  m.links[kPelvis] = bones("Hips");
  m.links[kSpineLower] = bones("Spine");
  m.links[kSpineUpper] = bones("Spine1");
  m.links[kChest] = bones("Spine2");
  m.links[kNeck] = bones("Neck");
  m.links[kHead] = bones("Head", "HeadTop_End");
  m.links[kClavicleL] = bones("LeftShoulder");
  m.links[kUpperArmL] = bones("LeftArm");
  m.links[kForearmL] = bones("LeftForeArm");
  m.links[kHandL] = bones("LeftHand", "LeftHandMiddle4|LeftHandMiddle3|LeftHandIndex4");
  m.links[kClavicleR] = bones("RightShoulder");
  m.links[kUpperArmR] = bones("RightArm");
  m.links[kForearmR] = bones("RightForeArm");
  m.links[kHandR] = bones("RightHand", "RightHandMiddle4|RightHandMiddle3|RightHandIndex4");
  m.links[kThighL] = bones("LeftUpLeg");
  m.links[kShinL] = bones("LeftLeg");
  m.links[kFootL] = bones("LeftFoot", "LeftToe_End|LeftToeBase");
  m.links[kThighR] = bones("RightUpLeg");
  m.links[kShinR] = bones("RightLeg");
  m.links[kFootR] = bones("RightFoot", "RightToe_End|RightToeBase");
  return m;
}

BoneMap unrealMannequin() {
  // Unreal Engine mannequin (UE4 and UE5): pelvis, spine_01..03 (UE5 adds 04, 05),
  // neck_01, head; clavicle_l, upperarm_l, lowerarm_l, hand_l; thigh_l, calf_l, foot_l,
  // ball_l. The chest is the top spine bone present; ball_l (the toe) merges into the foot.
  BoneMap m;
  m.name = "unreal_mannequin";
  m.links[kPelvis] = bones("pelvis");
  m.links[kSpineLower] = bones("spine_01");
  m.links[kSpineUpper] = bones("spine_02");
  m.links[kChest] = bones("spine_05|spine_04|spine_03");
  m.links[kNeck] = bones("neck_01");
  m.links[kHead] = bones("head");
  m.links[kClavicleL] = bones("clavicle_l");
  m.links[kUpperArmL] = bones("upperarm_l");
  m.links[kForearmL] = bones("lowerarm_l");
  m.links[kHandL] = bones("hand_l", "middle_03_l|middle_02_l");
  m.links[kClavicleR] = bones("clavicle_r");
  m.links[kUpperArmR] = bones("upperarm_r");
  m.links[kForearmR] = bones("lowerarm_r");
  m.links[kHandR] = bones("hand_r", "middle_03_r|middle_02_r");
  m.links[kThighL] = bones("thigh_l");
  m.links[kShinL] = bones("calf_l");
  m.links[kFootL] = bones("foot_l", "ball_l");
  m.links[kThighR] = bones("thigh_r");
  m.links[kShinR] = bones("calf_r");
  m.links[kFootR] = bones("foot_r", "ball_r");
  return m;
}

BoneMap rigify() {
  // Blender Rigify, deform bones (DEF-) or the metarig: spine (the hips), spine.001-.003, the
  // neck spine.004(.005), head spine.006; shoulder.L, upper_arm.L, forearm.L, hand.L;
  // thigh.L, shin.L, foot.L, toe.L.
  BoneMap m;
  m.name = "blender_rigify";
  auto b = [](const std::string& n) { return "DEF-" + n + "|" + n; };
  m.links[kPelvis] = bones(b("spine").c_str());
  m.links[kSpineLower] = bones(b("spine.001").c_str());
  m.links[kSpineUpper] = bones(b("spine.002").c_str());
  m.links[kChest] = bones(b("spine.003").c_str());
  m.links[kNeck] = bones(b("spine.004").c_str());
  m.links[kHead] = bones(b("spine.006").c_str());
  for (int s = 0; s < 2; ++s) {
    const std::string x = s == 0 ? ".L" : ".R";
    const int o = s == 0 ? 0 : kClavicleR - kClavicleL;
    const int f = s == 0 ? 0 : kThighR - kThighL;
    m.links[kClavicleL + o] = bones(b("shoulder" + x).c_str());
    m.links[kUpperArmL + o] = bones(b("upper_arm" + x).c_str());
    m.links[kForearmL + o] = bones(b("forearm" + x).c_str());
    m.links[kHandL + o] = bones(b("hand" + x).c_str(), b("f_middle.03" + x).c_str());
    m.links[kThighL + f] = bones(b("thigh" + x).c_str());
    m.links[kShinL + f] = bones(b("shin" + x).c_str());
    m.links[kFootL + f] = bones(b("foot" + x).c_str(), b("toe" + x).c_str());
  }
  return m;
}

BoneMap blenderLR() {
  // Blender-style names with .L/.R (or _L/_R) suffixes, as in RobotExpressive: Hips,
  // Abdomen, Torso (or Spine, Chest), Neck, Head; Shoulder.L, UpperArm.L, LowerArm.L, Hand.L
  // (or the middle palm bone); UpperLeg.L, LowerLeg.L, Foot.L. Two spine bones for three
  // links: spine_upper's joint sits halfway up the lower one, as for Daz/Poser.
  BoneMap m;
  m.name = "blender_lr";
  // RobotExpressive's legs and Hips hang from Body, which is what its clips animate.
  m.links[kPelvis] = LinkBones{"Hips|Pelvis", "Body|Hips|Pelvis", "", "", 0.0};
  m.links[kSpineLower] = bones("Abdomen|Spine");
  m.links[kSpineUpper] = LinkBones{"Abdomen|Spine", "Abdomen|Spine", "", "Torso|Chest", 0.5};
  m.links[kChest] = bones("Torso|Chest");
  m.links[kNeck] = bones("Neck");
  m.links[kHead] = bones("Head", "Head_end|Head.end");
  for (int s = 0; s < 2; ++s) {
    const std::string d = s == 0 ? ".L" : ".R", u = s == 0 ? "_L" : "_R";
    auto n = [&](const std::string& base, const std::string& tail = "") { return base + d + tail + "|" + base + u + tail; };
    const int o = s == 0 ? 0 : kClavicleR - kClavicleL;
    const int f = s == 0 ? 0 : kThighR - kThighL;
    m.links[kClavicleL + o] = bones(n("Shoulder").c_str());
    m.links[kUpperArmL + o] = bones(n("UpperArm").c_str());
    m.links[kForearmL + o] = bones(n("LowerArm").c_str());
    m.links[kHandL + o] = bones((n("Palm2") + "|" + n("Hand")).c_str(), (n("Middle2", "_end") + "|" + n("Hand", "_end")).c_str());
    m.links[kThighL + f] = bones(n("UpperLeg").c_str());
    m.links[kShinL + f] = bones(n("LowerLeg").c_str());
    m.links[kFootL + f] = bones(n("Foot").c_str(), (n("Foot", "_end") + "|" + n("Toe")).c_str());
  }
  return m;
}

}  // namespace

const std::vector<BoneMap>& boneMapPresets() {
  // Order matters only where namings overlap: Mixamo shares names with CMU MotionBuilder
  // but lacks its LowerBack and Neck1, and has Spine2, which CMU lacks.
  static const std::vector<BoneMap> presets = {cmuMotionBuilder(), dazPoser(), cmu3dsMax(), mixamo(),
                                               unrealMannequin(), rigify(), blenderLR()};
  return presets;
}

}  // namespace poise
