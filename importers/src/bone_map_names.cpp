// A bone map from what the bone names say, the way Unity's Humanoid auto-mapping reads them:
// a name is cut into words (separators, camelCase, digits), namespaces ("mixamorig:") and
// rig prefixes (Bip01, CC_Base_, DEF-) are dropped, a word l/L/left or r/R/right gives the
// side, and the remaining words, joined, are looked up in a table of synonyms per body part.
// Where names leave a choice (two "thigh" bones, "shoulder" as collar or upper arm, which bone
// is the chest) the skeleton's shape decides. Limb bones may hang anywhere in the tree (feet
// under IK control bones): retargeting reads world transforms, not the hierarchy.
#include <algorithm>
#include <cctype>

#include "poise/error.hpp"
#include "poise/importers/bone_map.hpp"

namespace poise {

namespace {

std::vector<std::string> words(const std::string& name) {
  std::vector<std::string> out;
  std::string cur;
  auto flush = [&] {
    if (!cur.empty()) out.push_back(cur);
    cur.clear();
  };
  const size_t colon = name.rfind(':');
  const std::string s = colon == std::string::npos ? name : name.substr(colon + 1);
  for (size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (!std::isalnum(c)) {
      flush();
      continue;
    }
    if (!cur.empty()) {
      const unsigned char p = static_cast<unsigned char>(s[i - 1]);
      const bool next_lower = i + 1 < s.size() && std::islower(static_cast<unsigned char>(s[i + 1]));
      if ((std::isdigit(c) != 0) != (std::isdigit(p) != 0)) flush();                   // Spine|1
      else if (std::isupper(c) && std::islower(p)) flush();                             // Up|Leg
      else if (std::isupper(c) && std::isupper(p) && next_lower) flush();               // L|Thigh
    }
    cur += static_cast<char>(std::tolower(c));
  }
  flush();
  return out;
}

bool oneOf(const std::string& w, std::initializer_list<const char*> list) {
  for (const char* x : list)
    if (w == x) return true;
  return false;
}

// Words that mark a helper rather than the deforming bone itself (twist bones, IK and FK
// controls, end markers, Rigify's ORG/MCH copies).
bool helperWord(const std::string& w) {
  return oneOf(w, {"ik", "fk", "mch", "org", "ctrl", "ctl", "control", "controller", "pole", "target", "tgt",
                   "twist", "roll", "helper", "end", "nub", "tip", "top", "site", "jiggle", "socket", "pivot",
                   "offset", "null", "dummy", "tweak", "bend", "goal", "effector", "corrective", "adjust"});
}
bool endWord(const std::string& w) { return oneOf(w, {"end", "nub", "tip", "top", "site"}); }
// Prefix words that say nothing about the part: Mixamo, 3ds Max Biped, Character Creator,
// Rigify's deform bones, generic bone/joint prefixes.
bool noiseWord(const std::string& w) {
  return oneOf(w, {"mixamorig", "bip", "biped", "cc", "base", "def", "deform", "bone", "bn", "jnt", "skel"});
}

struct Synonym {
  const char* word;
  BodyPart part;
  int rank;  // lower reads more surely as this part
};

// Sided words only; the unsided pelvis, spine, neck and head words are below.
const Synonym kLimbWords[] = {
    {"clavicle", BodyPart::Clavicle, 0}, {"collar", BodyPart::Clavicle, 1}, {"collarbone", BodyPart::Clavicle, 1},
    {"shoulder", BodyPart::Clavicle, 2},
    {"upperarm", BodyPart::UpperArm, 0}, {"uparm", BodyPart::UpperArm, 1},  {"arm", BodyPart::UpperArm, 2},
    {"shldr", BodyPart::UpperArm, 3},    {"shoulder", BodyPart::UpperArm, 4},
    {"forearm", BodyPart::Forearm, 0},   {"lowerarm", BodyPart::Forearm, 1}, {"lowarm", BodyPart::Forearm, 1},
    {"elbow", BodyPart::Forearm, 2},
    {"hand", BodyPart::Hand, 0},         {"wrist", BodyPart::Hand, 1},
    {"thigh", BodyPart::Thigh, 0},       {"upperleg", BodyPart::Thigh, 1},  {"upleg", BodyPart::Thigh, 1},
    {"hip", BodyPart::Thigh, 3},
    {"shin", BodyPart::Shin, 0},         {"calf", BodyPart::Shin, 1},        {"lowerleg", BodyPart::Shin, 1},
    {"lowleg", BodyPart::Shin, 1},       {"knee", BodyPart::Shin, 2},        {"leg", BodyPart::Shin, 3},
    {"foot", BodyPart::Foot, 0},         {"ankle", BodyPart::Foot, 1},
    {"toe", BodyPart::Toe, 0},           {"toes", BodyPart::Toe, 0},         {"toebase", BodyPart::Toe, 0},
    {"ball", BodyPart::Toe, 1},
};
const Synonym kTrunkWords[] = {
    {"pelvis", BodyPart::Pelvis, 0}, {"hips", BodyPart::Pelvis, 1},   {"hip", BodyPart::Pelvis, 2},
    {"spine", BodyPart::Spine, 0},   {"chest", BodyPart::Spine, 0},   {"upperchest", BodyPart::Spine, 0},
    {"abdomen", BodyPart::Spine, 0}, {"torso", BodyPart::Spine, 0},   {"waist", BodyPart::Spine, 0},
    {"lowerback", BodyPart::Spine, 0}, {"back", BodyPart::Spine, 0}, {"belly", BodyPart::Spine, 0},
    {"ribcage", BodyPart::Spine, 0}, {"thorax", BodyPart::Spine, 0},
    {"neck", BodyPart::Neck, 0},     {"head", BodyPart::Head, 0},
};

}  // namespace

BoneNameReading readBoneName(const std::string& name) {
  BoneNameReading r;
  std::string core;
  for (const std::string& w : words(name)) {
    if (w == "l" || w == "left") r.side = 1;
    else if (w == "r" || w == "right") r.side = 2;
    else if (helperWord(w)) r.helper = true, r.end = r.end || endWord(w);
    else if (!noiseWord(w) && !std::isdigit(static_cast<unsigned char>(w[0]))) core += w;
  }
  r.core = core;
  if (r.helper || core.empty()) return r;
  if (r.side != 0) {
    for (const Synonym& s : kLimbWords)
      if (core == s.word) r.parts.push_back({s.part, s.rank});
  } else {
    for (const Synonym& s : kTrunkWords)
      if (core == s.word) r.parts.push_back({s.part, s.rank});
  }
  return r;
}

int BoneNameReading::rankAs(BodyPart part) const {
  for (const auto& [p, rank] : parts)
    if (p == part) return rank;
  return -1;
}

namespace {

struct Skeleton {
  const SourceSkeleton& s;
  const std::vector<char>& is_joint;
  std::vector<BoneNameReading> read;
  std::vector<int> depth;
  std::vector<int> enter, leave;  // depth-first visit order: ancestry in constant time

  Skeleton(const SourceSkeleton& sk, const std::vector<char>& j) : s(sk), is_joint(j) {
    const int n = static_cast<int>(s.bones.size());
    std::vector<std::vector<int>> kids(static_cast<size_t>(n));
    for (int b = 0; b < n; ++b) {
      read.push_back(readBoneName(s.bones[b].name));
      const int p = s.bones[b].parent;
      depth.push_back(p >= 0 ? depth[p] + 1 : 0);
      if (p >= 0) kids[p].push_back(b);
    }
    enter.assign(n, 0);
    leave.assign(n, 0);
    int clock = 0;
    std::vector<std::pair<int, size_t>> stack;
    for (int r = 0; r < n; ++r) {
      if (s.bones[r].parent >= 0) continue;
      stack.push_back({r, 0});
      enter[r] = clock++;
      while (!stack.empty()) {
        auto& [b, next] = stack.back();
        if (next < kids[b].size()) {
          const int c = kids[b][next++];
          enter[c] = clock++;
          stack.push_back({c, 0});
        } else {
          leave[b] = clock++;
          stack.pop_back();
        }
      }
    }
  }
  int size() const { return static_cast<int>(s.bones.size()); }
  bool joint(int b) const { return is_joint.empty() || (b < static_cast<int>(is_joint.size()) && is_joint[b]); }
  bool below(int b, int ancestor) const {  // strictly
    return b != ancestor && enter[ancestor] < enter[b] && leave[b] < leave[ancestor];
  }
  int commonAncestor(int a, int b) const {
    for (int x = a; x >= 0; x = s.bones[x].parent)
      if (x == b || below(b, x)) return x;
    return -1;
  }
  // The best bone read as `part` on `side`, not in `used`; ties go to the bone below `above`
  // (the limb's previous bone), then to skin joints, then to the shallowest.
  int pick(BodyPart part, int side, const std::vector<int>& used, int above = -1) const {
    int best = -1;
    auto key = [&](int b) {
      return std::make_tuple(read[b].rankAs(part), above >= 0 && below(b, above) ? 0 : 1, joint(b) ? 0 : 1, depth[b], b);
    };
    for (int b = 0; b < size(); ++b) {
      if (read[b].side != side || read[b].rankAs(part) < 0) continue;
      if (std::find(used.begin(), used.end(), b) != used.end()) continue;
      if (best < 0 || key(b) < key(best)) best = b;
    }
    return best;
  }
  // The end marker among b's descendants nearest to b (HeadTop_End, Toe_End, EndSite_...).
  int endBelow(int b) const {
    int best = -1;
    for (int k = 0; k < size(); ++k)
      if (read[k].end && below(k, b) && (best < 0 || depth[k] < depth[best])) best = k;
    return best;
  }
  // The descendant farthest from b in the rest pose (a finger tip), or -1.
  int farthestBelow(int b, const std::vector<Eigen::Vector3d>& pos) const {
    int best = -1;
    for (int k = 0; k < size(); ++k)
      if (below(k, b) && (best < 0 || (pos[k] - pos[b]).norm() > (pos[best] - pos[b]).norm())) best = k;
    return best;
  }
};

[[noreturn]] void notHumanoid(const std::string& why) { throw Error(ErrorCode::NotHumanoid, why); }

}  // namespace

BoneMap namedBoneMap(const SourceSkeleton& skeleton, const std::vector<char>& is_joint) {
  const Skeleton k(skeleton, is_joint);
  std::vector<Eigen::Vector3d> pos(skeleton.bones.size());
  {
    std::vector<Eigen::Affine3d> world(skeleton.bones.size());
    for (size_t i = 0; i < skeleton.bones.size(); ++i) {
      const int p = skeleton.bones[i].parent;
      world[i] = p < 0 ? skeleton.bones[i].rest.matrix() : world[p] * skeleton.bones[i].rest.matrix();
      pos[i] = world[i].translation();
    }
  }
  auto name = [&](int b) { return b < 0 ? std::string() : skeleton.bones[b].name; };
  const char* side_name[3] = {"", "left", "right"};
  std::vector<int> used;

  struct Limbs {
    int clavicle = -1, upper = -1, fore = -1, hand = -1, thigh = -1, shin = -1, foot = -1, toe = -1;
  } limb[3];
  for (int side = 1; side <= 2; ++side) {
    Limbs& m = limb[side];
    m.clavicle = k.pick(BodyPart::Clavicle, side, used);
    if (m.clavicle >= 0) used.push_back(m.clavicle);
    m.upper = k.pick(BodyPart::UpperArm, side, used, m.clavicle);
    if (m.upper < 0 && m.clavicle >= 0 && k.read[m.clavicle].rankAs(BodyPart::UpperArm) >= 0)
      m.upper = m.clavicle, m.clavicle = -1;  // "shoulder" with no collar bone: the upper arm
    if (m.upper >= 0) used.push_back(m.upper);
    m.fore = k.pick(BodyPart::Forearm, side, used, m.upper);
    if (m.fore >= 0) used.push_back(m.fore);
    m.hand = k.pick(BodyPart::Hand, side, used, m.fore);
    if (m.hand >= 0) used.push_back(m.hand);
    m.thigh = k.pick(BodyPart::Thigh, side, used);
    if (m.thigh >= 0) used.push_back(m.thigh);
    m.shin = k.pick(BodyPart::Shin, side, used, m.thigh);
    if (m.shin >= 0) used.push_back(m.shin);
    m.foot = k.pick(BodyPart::Foot, side, used, m.shin);
    if (m.foot >= 0) used.push_back(m.foot);
    m.toe = k.pick(BodyPart::Toe, side, used, m.foot);
    if (m.toe >= 0) used.push_back(m.toe);
    std::string lacks;
    if (m.upper < 0) lacks += " upper arm";
    if (m.fore < 0) lacks += " forearm";
    if (m.hand < 0) lacks += " hand";
    if (m.thigh < 0) lacks += " thigh";
    if (m.shin < 0) lacks += " shin";
    if (m.foot < 0) lacks += " foot";
    if (!lacks.empty()) notHumanoid(std::string("no bone named as the ") + side_name[side] + lacks);
  }

  // The trunk. Where the arms attach: the clavicle's (or upper arm's) parent.
  const int arm_root = limb[1].clavicle >= 0 ? limb[1].clavicle : limb[1].upper;
  const int attach = skeleton.bones[arm_root].parent;
  int head = k.pick(BodyPart::Head, 0, used);
  if (head < 0 && attach >= 0) {
    // Rigify's spine.004-.006: the spine-named chain above the chest ends in the head.
    for (int b = attach;;) {
      int next = -1;
      for (int c : skeleton.children(b))
        if (k.read[c].rankAs(BodyPart::Spine) >= 0 || k.read[c].rankAs(BodyPart::Neck) >= 0) next = c;
      if (next < 0) break;
      head = b = next;
    }
  }
  if (head < 0) notHumanoid("no bone named as the head");
  // The pelvis: a pelvis-named bone above the head and the thighs; else where they meet.
  int pelvis = -1;
  std::vector<int> pelvis_names;
  for (int b = 0; b < k.size(); ++b)
    if (k.read[b].rankAs(BodyPart::Pelvis) >= 0) pelvis_names.push_back(b);
  std::stable_sort(pelvis_names.begin(), pelvis_names.end(), [&](int a, int b) {
    return k.read[a].rankAs(BodyPart::Pelvis) < k.read[b].rankAs(BodyPart::Pelvis);
  });
  for (int b : pelvis_names)
    if (pelvis < 0 && k.below(head, b) && (k.below(limb[1].thigh, b) || k.below(limb[2].thigh, b))) pelvis = b;
  if (pelvis < 0) {
    const int legs = k.commonAncestor(limb[1].thigh, limb[2].thigh);
    pelvis = legs >= 0 ? k.commonAncestor(legs, head) : -1;
  }
  if (pelvis < 0 || pelvis == head) notHumanoid("the head and the thighs hang from no common bone");

  // Between the pelvis and the head: the spine, then the neck.
  std::vector<int> path;  // bottom-up, both ends excluded
  for (int b = skeleton.bones[head].parent; b >= 0 && b != pelvis; b = skeleton.bones[b].parent) path.insert(path.begin(), b);
  size_t neck_at = path.size();
  for (size_t i = 0; i < path.size() && neck_at == path.size(); ++i)
    if (k.read[path[i]].rankAs(BodyPart::Neck) >= 0) neck_at = i;
  if (neck_at == path.size()) {  // no neck name (CC3's NeckTwist01): the bone above the chest
    const auto at = std::find(path.begin(), path.end(), attach);
    neck_at = at == path.end() ? path.size() - 1 : static_cast<size_t>(at - path.begin()) + 1;
  }
  if (path.empty() || neck_at == 0 || neck_at >= path.size())
    notHumanoid("no neck and spine bones between '" + name(pelvis) + "' and '" + name(head) + "'");
  const std::vector<int> spine(path.begin(), path.begin() + static_cast<long>(neck_at));

  BoneMap m;
  m.name = "names";
  auto set = [&](int link, int joint, int end = -1) { m.links[link] = LinkBones{name(joint), "", name(end), "", 0.0}; };
  set(kPelvis, pelvis);
  const int n = static_cast<int>(spine.size());
  set(kChest, spine[n - 1]);
  if (n >= 3) {
    set(kSpineLower, spine[0]);
    set(kSpineUpper, spine[(n - 1) / 2]);
  } else if (n == 2) {  // one bone for two links: the upper joint halfway up it (as Daz/Poser)
    set(kSpineLower, spine[0]);
    m.links[kSpineUpper] = LinkBones{name(spine[0]), name(spine[0]), "", name(spine[1]), 0.5};
  } else {  // the chest alone: both joints on the line from the pelvis, the lower one with it
    m.links[kSpineLower] = LinkBones{name(pelvis), name(pelvis), "", name(spine[0]), 1.0 / 3.0};
    m.links[kSpineUpper] = LinkBones{name(pelvis), name(spine[0]), "", name(spine[0]), 2.0 / 3.0};
  }
  set(kNeck, path[neck_at]);
  set(kHead, head, k.endBelow(head));
  for (int side = 1; side <= 2; ++side) {
    const Limbs& l = limb[side];
    const int ao = side == 1 ? 0 : kClavicleR - kClavicleL, lo = side == 1 ? 0 : kThighR - kThighL;
    set(kClavicleL + ao, l.clavicle >= 0 ? l.clavicle : spine[n - 1]);  // none: the chest's joint
    set(kUpperArmL + ao, l.upper);
    set(kForearmL + ao, l.fore);
    set(kHandL + ao, l.hand, k.farthestBelow(l.hand, pos));
    set(kThighL + lo, l.thigh);
    set(kShinL + lo, l.shin);
    const int toe_end = l.toe >= 0 ? k.endBelow(l.toe) : -1;
    set(kFootL + lo, l.foot, toe_end >= 0 ? toe_end : l.toe >= 0 ? l.toe : k.endBelow(l.foot));
  }
  return m;
}

}  // namespace poise
