// A bone map from the skeleton's shape alone, for skeletons whose bones have no usable names
// (CesiumMan's joints are "nodes[2]", "nodes[3]", ...). The hip bone is the first bone, parents
// first, with a spine (a chain that ends where two arms and a neck branch off) and two legs
// (chains that go down); left and right come from the rest pose: the side of each limb
// relative to the facing, which the toes give.
#include <algorithm>
#include <cmath>

#include "poise/error.hpp"
#include "poise/importers/bone_map.hpp"

namespace poise {

namespace {

// Bones below this length (in file units, relative to the skeleton's size) count as
// coincident with their parent: CMU's LHipJoint, 3ds Max's lhand.
constexpr double kCoincident = 1e-3;

struct Tree {
  const SourceSkeleton& skel;
  std::vector<int> parent;                 // nearest ancestor in the set, -1 at a root
  std::vector<std::vector<int>> kids;
  std::vector<Eigen::Vector3d> pos;        // rest world position, file space
  std::vector<int> height;                 // nodes on the longest path down, itself included
  double size = 1.0;                       // bounding box diagonal of the set

  Tree(const SourceSkeleton& s, const std::vector<char>& is_joint) : skel(s) {
    const size_t n = s.bones.size();
    bool any = false;
    for (size_t i = 0; i < is_joint.size() && i < n; ++i) any = any || is_joint[i];
    std::vector<Eigen::Affine3d> world(n);
    parent.assign(n, -1);
    kids.assign(n, {});
    pos.resize(n);
    std::vector<char> in(n, 1);
    tip_only.assign(n, 0);
    for (size_t i = 0; i < n; ++i) {
      const int p = s.bones[i].parent;
      world[i] = p < 0 ? s.bones[i].rest.matrix() : world[p] * s.bones[i].rest.matrix();
      pos[i] = world[i].translation();
      if (any) in[i] = i < is_joint.size() && is_joint[i];
    }
    // End sites (leaves below a joint, unanimated) mark head tops, finger and toe tips.
    if (any) {
      std::vector<int> child_count(n, 0);
      for (size_t i = 0; i < n; ++i)
        if (s.bones[i].parent >= 0) ++child_count[s.bones[i].parent];
      for (size_t i = 0; i < n; ++i) {
        const int p = s.bones[i].parent;
        if (!in[i] && p >= 0 && in[p] && child_count[i] == 0) in[i] = 1, tip_only[i] = 1;
      }
    }
    Eigen::AlignedBox3d box;
    for (size_t i = 0; i < n; ++i) {
      if (!in[i]) continue;
      box.extend(pos[i]);
      int p = s.bones[i].parent;
      while (p >= 0 && !in[p]) p = s.bones[p].parent;
      parent[i] = p;
      if (p >= 0) kids[p].push_back(static_cast<int>(i));
    }
    size = box.isEmpty() ? 1.0 : std::max(box.diagonal().norm(), 1e-12);
    height.assign(n, 0);
    for (size_t k = n; k-- > 0;) {
      if (!in[k]) continue;
      int h = 0;
      for (int c : kids[k]) h = std::max(h, height[c]);
      height[k] = h + 1;
    }
    members = in;
  }
  std::vector<char> members;
  std::vector<char> tip_only;  // an end site: marks where a chain ends, moves with its parent

  double len(int a, int b) const { return (pos[a] - pos[b]).norm(); }
  bool coincident(int a, int b) const { return len(a, b) < kCoincident * size; }

  // From n down the longest path (ties: the farther leaf).
  std::vector<int> chain(int n) const {
    std::vector<int> out{n};
    while (!kids[out.back()].empty()) {
      const int at = out.back();
      int best = -1;
      for (int c : kids[at])
        if (best < 0 || height[c] > height[best] || (height[c] == height[best] && len(c, at) > len(best, at))) best = c;
      out.push_back(best);
    }
    return out;
  }
  double chainLength(const std::vector<int>& c) const {
    double d = 0.0;
    for (size_t i = 1; i < c.size(); ++i) d += len(c[i - 1], c[i]);
    return d;
  }
  int farthestBelow(int n) const {
    int best = -1;
    double best_d = 0.0;
    std::vector<int> stack(kids[n].begin(), kids[n].end());
    while (!stack.empty()) {
      const int k = stack.back();
      stack.pop_back();
      if (len(k, n) > best_d) best_d = len(k, n), best = k;
      stack.insert(stack.end(), kids[k].begin(), kids[k].end());
    }
    return best;
  }
};

struct Leg {
  int thigh = -1, shin = -1, foot = -1, toe = -1;
  double length = 0.0;
};
struct Arm {
  int clavicle = -1, upper = -1, fore = -1, hand = -1, tip = -1;
  double length = 0.0;
};

// Thigh and shin are the two longest consecutive segments of the chain.
bool legFrom(const Tree& t, int start, Leg& leg) {
  const std::vector<int> c = t.chain(start);
  double best = 0.0;
  for (size_t i = 0; i + 2 < c.size(); ++i) {
    const double a = t.len(c[i], c[i + 1]), b = t.len(c[i + 1], c[i + 2]);
    if (a > 0 && b > 0 && a + b > best) {
      best = a + b;
      leg.thigh = c[i], leg.shin = c[i + 1], leg.foot = c[i + 2];
      leg.toe = i + 3 < c.size() ? c.back() : -1;
    }
  }
  leg.length = best;
  return best > 0.0;
}

// The hand is the first bone past the elbow that branches into fingers or ends the chain;
// a hand bone at the wrist's position (3ds Max's lhand) stands for the wrist.
bool armFrom(const Tree& t, int start, int chest, Arm& arm) {
  const std::vector<int> c = t.chain(start);
  size_t h = 0;
  for (h = 2; h < c.size(); ++h)
    if (t.kids[c[h]].size() != 1) break;
  if (h >= c.size()) return false;
  if (h > 2 && t.tip_only[c[h]]) --h;  // the chain ends in an end site: the hand is above it
  while (h > 2 && t.coincident(c[h], c[h - 1])) --h;
  arm.hand = c[h], arm.fore = c[h - 1], arm.upper = c[h - 2];
  arm.clavicle = h >= 3 ? c[h - 3] : chest;  // no clavicle bone: the chest's joint stands for it
  arm.tip = t.farthestBelow(arm.hand);
  arm.length = t.len(arm.upper, arm.fore) + t.len(arm.fore, arm.hand);
  return arm.length > 0.0;
}

std::string nameOf(const Tree& t, int b) { return b < 0 ? std::string() : t.skel.bones[b].name; }

BoneMap build(const Tree& t, int hip, const std::vector<int>& spine, const std::vector<int>& neck, Leg legs[2],
              Arm arms[2]) {
  BoneMap m;
  m.name = "topology";
  auto set = [&](int link, int joint, int end = -1) { m.links[link] = LinkBones{nameOf(t, joint), "", nameOf(t, end), "", 0.0}; };
  set(kPelvis, hip);
  const int k = static_cast<int>(spine.size());  // spine[k-1] is the chest
  set(kChest, spine[k - 1]);
  if (k >= 3) {
    set(kSpineLower, spine[0]);
    set(kSpineUpper, spine[(k - 1) / 2]);
  } else if (k == 2) {  // one bone for two links: the upper joint halfway up it (as Daz/Poser)
    set(kSpineLower, spine[0]);
    m.links[kSpineUpper] = LinkBones{nameOf(t, spine[0]), nameOf(t, spine[0]), "", nameOf(t, spine[1]), 0.5};
  } else {  // no bone between hips and chest: both joints on the line, lower one with the hips
    m.links[kSpineLower] = LinkBones{nameOf(t, hip), nameOf(t, hip), "", nameOf(t, spine[0]), 1.0 / 3.0};
    m.links[kSpineUpper] = LinkBones{nameOf(t, hip), nameOf(t, spine[0]), "", nameOf(t, spine[0]), 2.0 / 3.0};
  }
  const int n = static_cast<int>(neck.size());
  if (n >= 3) {
    set(kNeck, neck[n - 3]);
    set(kHead, neck[n - 2], neck[n - 1]);
  } else {
    set(kNeck, neck[0]);
    set(kHead, neck[1]);
  }
  for (int s = 0; s < 2; ++s) {
    const int ao = s == 0 ? 0 : kClavicleR - kClavicleL, lo = s == 0 ? 0 : kThighR - kThighL;
    set(kClavicleL + ao, arms[s].clavicle);
    set(kUpperArmL + ao, arms[s].upper);
    set(kForearmL + ao, arms[s].fore);
    set(kHandL + ao, arms[s].hand, arms[s].tip);
    set(kThighL + lo, legs[s].thigh);
    set(kShinL + lo, legs[s].shin);
    set(kFootL + lo, legs[s].foot, legs[s].toe);
  }
  return m;
}

bool similar(double a, double b) { return std::min(a, b) > 0.7 * std::max(a, b); }

}  // namespace

BoneMap topologyBoneMap(const SourceSkeleton& skeleton, const std::vector<char>& is_joint) {
  const Tree t(skeleton, is_joint);
  std::string closest = "no bone has three or more branches (two legs and a spine)";
  for (size_t h = 0; h < skeleton.bones.size(); ++h) {
    if (!t.members[h] || t.kids[h].size() < 3) continue;
    const int hip = static_cast<int>(h);
    for (int s : t.kids[hip]) {
      // The spine: single-child bones up to the first that branches three ways or more.
      std::vector<int> spine{s};
      while (t.kids[spine.back()].size() == 1) spine.push_back(t.kids[spine.back()][0]);
      const int chest = spine.back();
      if (t.kids[chest].size() < 3) continue;
      const Eigen::Vector3d up = (t.pos[chest] - t.pos[hip]).normalized();
      if (!up.allFinite()) continue;
      closest = "bone '" + nameOf(t, hip) + "' has a spine but no two legs, two arms and a head on it";
      // Neck: the branch of the chest that reaches highest; arms: the two longest others.
      int neck_kid = -1;
      double top = -1e300;
      for (int c : t.kids[chest]) {
        const auto ch = t.chain(c);
        const double height = (t.pos[ch.back()] - t.pos[chest]).dot(up);
        if (height > top) top = height, neck_kid = c;
      }
      std::vector<int> neck = t.chain(neck_kid);
      if (neck.size() < 2 || top <= 0.0) continue;
      std::vector<Arm> arms;
      for (int c : t.kids[chest]) {
        Arm a;
        if (c != neck_kid && armFrom(t, c, chest, a)) arms.push_back(a);
      }
      std::vector<Leg> legs;
      for (int c : t.kids[hip]) {
        Leg l;
        // Legs hang down along the spine's axis: a quadruped's hind legs do not.
        if (c != s && legFrom(t, c, l) && (t.pos[l.foot] - t.pos[hip]).dot(up) < -0.5 * l.length) legs.push_back(l);
      }
      if (arms.size() < 2 || legs.size() < 2) continue;
      auto longest = [](auto& v) {
        std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.length > b.length; });
      };
      longest(arms);
      longest(legs);
      if (!similar(arms[0].length, arms[1].length) || !similar(legs[0].length, legs[1].length)) {
        closest = "bone '" + nameOf(t, hip) + "': its limbs are not in left/right pairs";
        continue;
      }
      // Facing from the toes; without toes, glTF's convention (+Z forward).
      Eigen::Vector3d forward = Eigen::Vector3d::Zero();
      for (const Leg& l : {legs[0], legs[1]})
        if (l.toe >= 0) forward += t.pos[l.toe] - t.pos[l.foot];
      forward -= forward.dot(up) * up;
      if (forward.norm() < 1e-9) forward = Eigen::Vector3d::UnitZ() - up.z() * up;
      if (forward.norm() < 1e-9) forward = Eigen::Vector3d::UnitY() - up.y() * up;
      const Eigen::Vector3d left = up.cross(forward.normalized());
      Leg leg[2] = {legs[0], legs[1]};
      Arm arm[2] = {arms[0], arms[1]};
      if ((t.pos[leg[0].thigh] - t.pos[leg[1].thigh]).dot(left) < 0) std::swap(leg[0], leg[1]);
      if ((t.pos[arm[0].upper] - t.pos[arm[1].upper]).dot(left) < 0) std::swap(arm[0], arm[1]);
      return build(t, hip, spine, neck, leg, arm);
    }
  }
  throw Error(ErrorCode::NotHumanoid, closest);
}

}  // namespace poise
