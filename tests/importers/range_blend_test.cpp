// A cleaned range exported in its whole clip (poise_export_def.range_only = 0): re-imported,
// the file has the whole clip's frames; outside the range and its seam blends they are the
// source's, inside the range the range's own export (range_only) frame for frame, and the
// seams move no more than the frames around them.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "poise/error.hpp"
#include "poise/importers/bone_map.hpp"
#include "poise/importers/gltf_export.hpp"
#include "poise/importers/import.hpp"
#include "poise/importers/retarget.hpp"
#include "poise/importers/range_blend.hpp"
#include "poise/pipeline.hpp"
#include "test_paths.hpp"

using namespace poise;

namespace {

std::string outPath(const std::string& name) {
  const std::string d = std::string(POISE_TEST_OUT) + "/range_blend";
  std::filesystem::create_directories(d);
  return d + "/" + name;
}

// World positions (metres, rig space) of every source bone at every frame of a file Poise
// wrote: bones from `first_bone` on (the export adds a top node only for several roots or
// kept units: extraBones says how many nodes precede the source's).
std::vector<std::vector<Eigen::Vector3d>> bonePositions(const SourceClip& clip, size_t first_bone) {
  std::vector<std::vector<Eigen::Vector3d>> out(clip.frames);
  for (int f = 0; f < clip.frames; ++f) {
    const auto w = clip.worldAt(f);
    for (size_t b = first_bone; b < w.size(); ++b) out[f].push_back(w[b].translation());
  }
  return out;
}

size_t extraBones(const SourceClip& written, const SourceClip& source) {
  return written.skeleton.bones.size() - source.skeleton.bones.size();
}

double farthestMm(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  double d = 0.0;
  for (size_t i = 0; i < a.size(); ++i) d = std::max(d, 1000.0 * (a[i] - b[i]).norm());
  return d;
}

struct Seams {
  double outside_mm = 0.0, inside_mm = 0.0;  // off the source / off the range-only export
  double worst_seam_ratio = 0.0;             // a seam step over the larger of its neighbours'
  double seam_offset_mm = 0.0;               // the range's end frames off the source's
};

// Compares the whole-clip export `whole` with the source and the range-only export `window`
// (frames first .. first + window.frames - 1), blend frames beside each seam.
Seams compare(const SourceClip& source, const SourceClip& whole, const SourceClip& window, int first, int blend) {
  const auto src = bonePositions(source, 0), all = bonePositions(whole, extraBones(whole, source)),
             win = bonePositions(window, extraBones(window, source));
  const int last = first + window.frames - 1;
  Seams s;
  for (int f = 0; f < whole.frames; ++f) {
    if (f < first - blend || f > last + blend) s.outside_mm = std::max(s.outside_mm, farthestMm(all[f], src[f]));
    if (f >= first && f <= last) s.inside_mm = std::max(s.inside_mm, farthestMm(all[f], win[f - first]));
  }
  // The step into the range's first frame and out of its last, per bone, against the steps
  // next to them (bones that hardly move around the seam are left out).
  s.seam_offset_mm = std::max(farthestMm(all[first], src[first]), farthestMm(all[last], src[last]));
  for (int seam : {first, last + 1}) {
    if (seam < 2 || seam + 1 >= whole.frames) continue;
    for (size_t b = 0; b < all[seam].size(); ++b) {
      const double step = (all[seam][b] - all[seam - 1][b]).norm();
      const double around = std::max((all[seam - 1][b] - all[seam - 2][b]).norm(), (all[seam + 1][b] - all[seam][b]).norm());
      if (around > 1e-3) s.worst_seam_ratio = std::max(s.worst_seam_ratio, step / around);
    }
  }
  return s;
}

}  // namespace

// An edit of frames 60..68 (the pelvis 5 cm to the side): blended, the seams are smooth; cut
// without a blend, the seam jumps by the edit.
TEST(RangeBlend, AnEditedWindowSitsInItsWholeClipWithSmoothSeams) {
  const SourceScene scene = readScene(defaultClip());
  SourceClip clip = sampleClip(scene);
  const RetargetResult r = retarget(clip, detectBoneMap(scene.skeleton, scene.is_joint));
  const int first = 60, n = 9;
  LinkTrajectory edited(n, r.reference.dt());
  for (int t = 0; t < n; ++t) {
    JointPose jp = jointPoseFromLinks(r.rig, r.reference.frame(first + t));
    jp.root_position.x() += 0.05;
    edited.setFrame(t, forwardKinematics(r.rig, jp));
  }
  GltfExportOptions o;
  exportGltf(outPath("window.glb"), &scene, clip, r, edited, first, o);
  o.whole_clip = true;
  exportGltf(outPath("whole.glb"), &scene, clip, r, edited, first, o);
  o.seam_blend_frames = 0;
  exportGltf(outPath("cut.glb"), &scene, clip, r, edited, first, o);
  const SourceClip window = importClip(outPath("window.glb")), whole = importClip(outPath("whole.glb")),
                   cut = importClip(outPath("cut.glb"));
  ASSERT_EQ(window.frames, n);
  ASSERT_EQ(whole.frames, clip.frames);
  ASSERT_EQ(cut.frames, clip.frames);

  const Seams blended = compare(clip, whole, window, first, kSeamBlendFrames);
  const Seams hard = compare(clip, cut, window, first, 0);
  std::printf("[range blend] outside %.4f mm, inside %.4f mm, seam step / neighbours: blended %.2f, cut %.2f\n",
              blended.outside_mm, blended.inside_mm, blended.worst_seam_ratio, hard.worst_seam_ratio);
  EXPECT_LT(blended.outside_mm, 0.1);
  EXPECT_LT(blended.inside_mm, 0.1);
  EXPECT_LE(blended.worst_seam_ratio, 1.5);
  EXPECT_LT(hard.outside_mm, 0.1);
  EXPECT_GT(hard.worst_seam_ratio, 2.0) << "a cut without a blend jumps: the check can fail";
  // The blend frames move towards the edit: the frame next to the seam is off the source.
  const auto src = bonePositions(clip, 0), all = bonePositions(whole, extraBones(whole, clip));
  EXPECT_GT(farthestMm(all[first - 1], src[first - 1]), 40.0);
}

TEST(RangeBlend, ARangeThatDoesNotFitTheClipIsRefused) {
  SourceClip clip = importClip(defaultClip());
  const size_t nb = clip.skeleton.bones.size();
  const std::vector<BoneTransform> range(3 * nb);
  EXPECT_NO_THROW(wholeClipWithRange(clip, range, clip.frames - 3, 1.0 / clip.rate));
  EXPECT_THROW(wholeClipWithRange(clip, range, clip.frames - 2, 1.0 / clip.rate), Error);
  EXPECT_THROW(wholeClipWithRange(clip, range, -1, 1.0 / clip.rate), Error);
  EXPECT_THROW(wholeClipWithRange(clip, range, 0, 0.5 / clip.rate), Error) << "another frame rate";
  EXPECT_THROW(wholeClipWithRange(clip, range, 0, 1.0 / clip.rate, -1), Error);
}

// The real thing: clean 1.0..1.15 s of the jump, export it in its whole clip and alone.
TEST(RangeBlend, ACleanedRangeComesBackInItsWholeClip) {
  const SourceScene scene = readScene(defaultClip());
  SourceClip clip = sampleClip(scene);
  const RetargetResult r = retarget(clip, detectBoneMap(scene.skeleton, scene.is_joint));
  const TimeRange range{1.0, 1.15};
  const poise::Run run = runCleanup(r.rig, r.reference, range, RunSource{}, SolveSettings{});
  ASSERT_TRUE(run.solve.solved());
  const LinkTrajectory& motion = run.solve.solution.trajectory;
  GltfExportOptions o;
  o.ground_shift = run.solve.ground_shift_m;
  exportGltf(outPath("clean_window.glb"), &scene, clip, r, motion, run.first_frame, o);
  o.whole_clip = true;
  exportGltf(outPath("clean_whole.glb"), &scene, clip, r, motion, run.first_frame, o);
  const SourceClip window = importClip(outPath("clean_window.glb")), whole = importClip(outPath("clean_whole.glb"));
  ASSERT_EQ(window.frames, motion.frames());
  ASSERT_EQ(whole.frames, clip.frames);
  const Seams s = compare(clip, whole, window, run.first_frame, kSeamBlendFrames);
  std::printf("[range blend] cleaned frames %d..%d of %d: outside %.4f mm, inside %.4f mm, seam ratio %.2f, "
              "range ends off the source by %.1f mm\n",
              run.first_frame, run.first_frame + motion.frames() - 1, clip.frames, s.outside_mm, s.inside_mm,
              s.worst_seam_ratio, s.seam_offset_mm);
  EXPECT_GT(s.seam_offset_mm, 1.0) << "the cleanup moved the range: the seams have something to blend";
  EXPECT_LT(s.outside_mm, 0.1);
  EXPECT_LT(s.inside_mm, 0.1);
  EXPECT_LE(s.worst_seam_ratio, 1.5);
}
