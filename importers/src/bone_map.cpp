#include <cctype>

#include "poise/error.hpp"
#include "poise/importers/bone_map.hpp"

namespace poise {

namespace {
std::string canonical(const std::string& name) {
  const size_t colon = name.rfind(':');
  std::string s = colon == std::string::npos ? name : name.substr(colon + 1);
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
}  // namespace

bool boneNamesMatch(const std::string& a, const std::string& b) { return canonical(a) == canonical(b); }

int findBone(const SourceSkeleton& skeleton, const std::string& name) {
  if (name.empty()) return -1;
  const size_t bar = name.find('|');
  if (bar != std::string::npos) {
    const int first = findBone(skeleton, name.substr(0, bar));
    return first >= 0 ? first : findBone(skeleton, name.substr(bar + 1));
  }
  const int exact = skeleton.find(name);
  if (exact >= 0) return exact;
  for (size_t i = 0; i < skeleton.bones.size(); ++i)
    if (boneNamesMatch(skeleton.bones[i].name, name)) return static_cast<int>(i);
  return -1;
}

ResolvedBoneMap resolveBoneMap(const SourceSkeleton& skeleton, const BoneMap& map) {
  ResolvedBoneMap r;
  for (int l = 0; l < kLinkCount; ++l) {
    const LinkBones& lb = map.links[l];
    r.joint[l] = findBone(skeleton, lb.joint);
    r.driver[l] = lb.driver.empty() ? r.joint[l] : findBone(skeleton, lb.driver);
    r.end[l] = findBone(skeleton, lb.end);
    r.toward[l] = findBone(skeleton, lb.joint_toward);
    r.fraction[l] = r.toward[l] >= 0 ? lb.joint_fraction : 0.0;
    if (!lb.joint_toward.empty() && r.toward[l] < 0) r.missing.push_back(lb.joint_toward);
    if (r.joint[l] < 0) r.missing.push_back(lb.joint.empty() ? std::string(linkName(l)) + " (unmapped)" : lb.joint);
    else if (r.driver[l] < 0) r.missing.push_back(lb.driver);
  }
  return r;
}

BoneMap detectBoneMap(const SourceSkeleton& skeleton, const std::vector<char>& is_joint) {
  const BoneMap* best = nullptr;
  ResolvedBoneMap best_resolved;
  for (const BoneMap& preset : boneMapPresets()) {
    ResolvedBoneMap r = resolveBoneMap(skeleton, preset);
    if (r.missing.empty()) return preset;
    if (!best || r.missing.size() < best_resolved.missing.size()) {
      best = &preset;
      best_resolved = std::move(r);
    }
  }
  std::string names_problem, shape_problem;
  try {
    return namedBoneMap(skeleton, is_joint);
  } catch (const Error& e) {
    if (e.code() != ErrorCode::NotHumanoid) throw;
    names_problem = e.what();
  }
  try {
    return topologyBoneMap(skeleton, is_joint);
  } catch (const Error& e) {
    if (e.code() != ErrorCode::NotHumanoid) throw;
    shape_problem = e.what();
  }
  std::string msg = "the skeleton is not a humanoid Poise recognises";
  if (best && best_resolved.missing.size() < kLinkCount) {
    msg += ": closest bone map '" + best->name + "' lacks";
    for (size_t i = 0; i < best_resolved.missing.size() && i < 6; ++i) msg += " " + best_resolved.missing[i];
    if (best_resolved.missing.size() > 6) msg += " ...";
  } else {
    msg += " (no bone names match any preset)";
  }
  msg += "; by names: " + names_problem + "; by shape: " + shape_problem + "; pass an explicit bone map (--map FILE)";
  throw Error(ErrorCode::NotHumanoid, msg);
}

}  // namespace poise
