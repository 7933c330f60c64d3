// One animation of an export at the rate asked for: the rig motion put back on the source
// skeleton (sourcePoseFromRig), resampled in time when the export's rate is not the solve's,
// and the morph weights of the source animation at the same times.
#include <algorithm>
#include <cmath>

#include "poise/error.hpp"
#include "poise/importers/gltf_export.hpp"
#include "poise/importers/import.hpp"

namespace poise {

namespace {

bool sameRate(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(a, b); }

// The clip's bones at `rate` without the scene: the nearest of the clip's own frames (a clip
// made by hand, or a caller that gave no scene).
SourceClip nearestFrames(const SourceClip& clip, double rate) {
  SourceClip out = clip;
  out.rate = rate;
  out.frames = 1 + static_cast<int>(std::floor((clip.frames - 1) / clip.rate * rate + 1e-3));
  const size_t nb = clip.skeleton.bones.size();
  out.local.resize(static_cast<size_t>(out.frames) * nb);
  for (int f = 0; f < out.frames; ++f) {
    const int src = std::min(clip.frames - 1, static_cast<int>(std::lround(f / rate * clip.rate)));
    for (size_t b = 0; b < nb; ++b) out.local[f * nb + b] = clip.at(src, static_cast<int>(b));
  }
  return out;
}

}  // namespace

ExportAnimation exportAnimation(const SourceScene* scene, const ExportMotion& m, double rate) {
  if (!m.clip || !m.retarget) throw Error(ErrorCode::InvalidArgument, "export: no clip");
  const SourceClip& clip = *m.clip;
  if (rate == 0.0) rate = clip.rate;
  if (!(rate > 0.0) || !std::isfinite(rate) || rate > 1000.0)
    throw Error(ErrorCode::InvalidArgument, "export: the frame rate must be in (0, 1000] frames per second");
  const bool has_animation = scene && m.animation_index >= 0 &&
                             m.animation_index < static_cast<int>(scene->animations.size()) &&
                             scene->skeleton.bones.size() == clip.skeleton.bones.size();
  const LinkTrajectory& motion = m.motion ? *m.motion : m.retarget->reference;
  if (motion.frames() < 1) throw Error(ErrorCode::InvalidArgument, "export: the motion has no frames");

  ExportAnimation out;
  out.name = m.name;
  out.dt = 1.0 / rate;
  int first = m.first_clip_frame;
  SourceClip at_rate;  // the clip sampled at `rate`, when that is not the clip's own
  if (sameRate(rate, clip.rate)) {
    out.locals = sourcePoseFromRig(clip, *m.retarget, motion, first, m.ground_shift);
    out.frames = motion.frames();
  } else {
    if (has_animation) {
      ImportOptions o;
      o.animation_index = m.animation_index;
      o.sample_rate = rate;
      at_rate = sampleClip(*scene, o);
      at_rate.source_path = clip.source_path;
      at_rate.to_rig_space = clip.to_rig_space;
      at_rate.unit_scale = clip.unit_scale;
      at_rate.unit_name = clip.unit_name;
    } else {
      at_rate = nearestFrames(clip, rate);
    }
    first = static_cast<int>(std::lround(m.first_clip_frame / clip.rate * rate));
    if (!m.motion && has_animation) {
      // The reference again from the source at this rate: the source's own keys come back
      // rather than an interpolation of the solve-rate frames.
      RetargetOptions ro;
      ro.unit_scale = clip.unit_scale;
      const RetargetResult again = retarget(at_rate, m.retarget->map, ro);
      at_rate.unit_name = clip.unit_name;
      out.locals = sourcePoseFromRig(at_rate, again, again.reference, 0, 0.0);
      out.frames = again.reference.frames();
      first = 0;
    } else {
      const LinkTrajectory resampled = resample(motion, 1.0 / rate);
      out.locals = sourcePoseFromRig(at_rate, *m.retarget, resampled, first, m.ground_shift);
      out.frames = resampled.frames();
    }
  }

  if (m.whole_clip) {
    // The range in its whole clip, at this rate: the source's frames around it, seams blended.
    const SourceClip& whole = sameRate(rate, clip.rate) ? clip : at_rate;
    const size_t nb = clip.skeleton.bones.size();
    const int n = std::min(out.frames, whole.frames - first);
    if (first < 0 || n < 1) throw Error(ErrorCode::InvalidArgument, "export: the range does not lie in its clip");
    out.locals.resize(static_cast<size_t>(n) * nb);
    out.locals = wholeClipWithRange(whole, out.locals, first, 1.0 / whole.rate, m.seam_blend_frames);
    out.frames = whole.frames;
    first = 0;
  }

  if (has_animation) {
    const SourceAnimation& anim = scene->animations[m.animation_index];
    const double start = animationStart(anim);
    for (const MorphChannel& ch : anim.morph_channels) {
      MorphTrack track;
      track.meshes = ch.meshes;
      track.targets = ch.targets;
      std::vector<double> w(static_cast<size_t>(ch.targets));
      for (int f = 0; f < out.frames; ++f) {
        sampleMorphWeights(ch, start + (first + f) / rate, w.data());
        for (double x : w) track.weights.push_back(static_cast<float>(x));
      }
      out.morphs.push_back(std::move(track));
    }
  }
  return out;
}

}  // namespace poise
