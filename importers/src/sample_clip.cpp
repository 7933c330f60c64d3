// Sampling one animation of a SourceScene at a fixed rate into a SourceClip. Helper nodes
// folded into a bone (FBX pivots) are sampled too and multiplied into the bone's transform.
#include <algorithm>
#include <cmath>

#include "poise/error.hpp"
#include "poise/importers/import.hpp"

namespace poise {

namespace {

// Largest magnitude a key may have: beyond it float precision and the rig are meaningless,
// and it is how a corrupt file usually shows.
constexpr double kMaxKeyMagnitude = 1e7;

// Below any film, video or capture rate: keys this sparse are poses, not samples.
constexpr double kMinSourceRate = 12.0;

size_t keyBefore(const std::vector<double>& times, double t) {
  auto it = std::upper_bound(times.begin(), times.end(), t);
  return it == times.begin() ? 0 : static_cast<size_t>(it - times.begin() - 1);
}

// Interval [i, i+1] around t and the fraction through it (0 past either end).
double fraction(const std::vector<double>& times, size_t i, double t) {
  if (i + 1 >= times.size()) return 0.0;
  const double span = times[i + 1] - times[i];
  return span > 0.0 ? std::clamp((t - times[i]) / span, 0.0, 1.0) : 0.0;
}

// glTF Appendix C: Hermite spline with tangents scaled by the interval length.
template <class V>
V hermite(const V& p0, const V& m0, const V& p1, const V& m1, double s, double dt) {
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * dt * m0 + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * dt * m1;
}

Eigen::Vector3d sampleVector(const std::vector<double>& times, const std::vector<Eigen::Vector3d>& values,
                             const std::vector<Eigen::Vector3d>& in, const std::vector<Eigen::Vector3d>& out,
                             KeyInterpolation mode, double t, const Eigen::Vector3d& fallback) {
  if (values.empty() || times.size() != values.size()) return fallback;
  const size_t i = keyBefore(times, t);
  const double w = fraction(times, i, t);
  if (w <= 0.0 || mode == KeyInterpolation::Step) return values[i];
  if (mode == KeyInterpolation::CubicSpline && in.size() == values.size() && out.size() == values.size())
    return hermite(values[i], out[i], values[i + 1], in[i + 1], w, times[i + 1] - times[i]);
  return (1.0 - w) * values[i] + w * values[i + 1];
}

Eigen::Quaterniond sampleRotation(const NodeChannel& ch, double t, const Eigen::Quaterniond& fallback) {
  const auto& times = ch.rotation_times;
  const auto& values = ch.rotations;
  if (values.empty() || times.size() != values.size()) return fallback;
  const size_t i = keyBefore(times, t);
  const double w = fraction(times, i, t);
  if (w <= 0.0 || ch.rotation_interpolation == KeyInterpolation::Step) return values[i];
  if (ch.rotation_interpolation == KeyInterpolation::CubicSpline && ch.rotation_in.size() == values.size() &&
      ch.rotation_out.size() == values.size()) {
    const Eigen::Vector4d& a = values[i].coeffs();  // x y z w, as the tangents
    const Eigen::Vector4d v = hermite<Eigen::Vector4d>(a, ch.rotation_out[i], values[i + 1].coeffs(),
                                                       ch.rotation_in[i + 1], w, times[i + 1] - times[i]);
    Eigen::Quaterniond q(v[3], v[0], v[1], v[2]);
    return q.norm() > 0.0 ? q.normalized() : values[i];
  }
  return values[i].slerp(w, values[i + 1]).normalized();
}

BoneTransform sampleNode(const NodeChannel* ch, const BoneTransform& rest, double t) {
  if (!ch) return rest;
  BoneTransform out;
  out.translation = sampleVector(ch->position_times, ch->positions, ch->position_in, ch->position_out,
                                 ch->position_interpolation, t, rest.translation);
  out.rotation = sampleRotation(*ch, t, rest.rotation);
  out.scale = sampleVector(ch->scale_times, ch->scales, ch->scale_in, ch->scale_out, ch->scale_interpolation, t,
                           rest.scale);
  return out;
}


bool usable(const BoneTransform& b) {
  return b.translation.allFinite() && b.rotation.coeffs().allFinite() && b.scale.allFinite() &&
         b.translation.cwiseAbs().maxCoeff() < kMaxKeyMagnitude && b.scale.cwiseAbs().maxCoeff() < kMaxKeyMagnitude &&
         std::abs(b.rotation.norm() - 1.0) < 1e-3;
}

double firstKey(const SourceAnimation& anim) {
  double first = 1e300;
  for (const NodeChannel& ch : anim.channels)
    for (const auto* times : {&ch.position_times, &ch.rotation_times, &ch.scale_times})
      if (!times->empty()) first = std::min(first, times->front());
  return first == 1e300 ? 0.0 : first;
}

}  // namespace

double animationStart(const SourceAnimation& anim) {
  double first = firstKey(anim);
  for (const MorphChannel& ch : anim.morph_channels)
    if (!ch.times.empty() && anim.channels.empty()) first = std::min(first, ch.times.front());
  return std::max(0.0, first);
}

double sourceFrameRate(const SourceAnimation& anim) {
  std::vector<double> steps;
  auto add = [&steps](const std::vector<double>& times) {
    for (size_t k = 1; k < times.size(); ++k) {
      const double d = times[k] - times[k - 1];
      if (d > 1e-6 && std::isfinite(d)) steps.push_back(d);
    }
  };
  for (const NodeChannel& ch : anim.channels)
    for (const auto* times : {&ch.position_times, &ch.rotation_times, &ch.scale_times}) add(*times);
  for (const MorphChannel& ch : anim.morph_channels) add(ch.times);
  if (steps.empty()) return 0.0;
  std::sort(steps.begin(), steps.end());
  // Runs of intervals within 0.1 % of the run's first: the longest wins, the shorter
  // interval (the higher rate) on a tie.
  size_t best_begin = 0, best_count = 0;
  for (size_t i = 0; i < steps.size();) {
    size_t j = i;
    while (j < steps.size() && steps[j] <= steps[i] * 1.001) ++j;
    if (j - i > best_count) {
      best_begin = i;
      best_count = j - i;
    }
    i = j;
  }
  // Keys on no common grid (a few hand-set poses) are not a sampling of the motion: writing a
  // cleaned motion at their spacing would throw most of it away.
  if (2 * best_count < steps.size()) return 0.0;
  double sum = 0.0;
  for (size_t k = best_begin; k < best_begin + best_count; ++k) sum += steps[k];
  double rate = best_count / sum;
  const double whole = std::round(rate);
  if (whole > 0.0 && std::abs(rate - whole) <= 5e-4 * whole) rate = whole;
  return rate < kMinSourceRate ? 0.0 : std::min(rate, 1000.0);
}

int framesAt(const SourceAnimation& anim, double rate) {
  const double duration = anim.duration - animationStart(anim);
  if (!(rate > 0.0) || !std::isfinite(duration) || duration < 0.0 || duration > 3600.0) return 0;
  // Times often come as float (glTF): a last key a hair before its frame still counts.
  return 1 + static_cast<int>(std::floor(duration * rate + 1e-3));
}

void sampleMorphWeights(const MorphChannel& ch, double t, double* out) {
  const size_t n = static_cast<size_t>(ch.targets);
  if (ch.times.empty() || ch.weights.size() != ch.times.size() * n) {
    std::fill(out, out + n, 0.0);
    return;
  }
  const size_t i = keyBefore(ch.times, t);
  const double w = fraction(ch.times, i, t);
  for (size_t k = 0; k < n; ++k) {
    const double a = ch.weights[i * n + k];
    out[k] = w > 0.0 ? (1.0 - w) * a + w * ch.weights[(i + 1) * n + k] : a;
  }
}

int chooseAnimation(const SourceScene& scene, const ImportOptions& o) {
  const int n = static_cast<int>(scene.animations.size());
  if (n == 0) throw Error(ErrorCode::NoAnimation, "the file holds no animation (it has " +
                                                      std::to_string(scene.skeleton.bones.size()) + " nodes)");
  auto list = [&] {
    std::string names;
    for (int i = 0; i < n && i < 20; ++i) names += (i ? ", " : "") + std::to_string(i) + " '" + scene.animations[i].name + "'";
    return names + (n > 20 ? ", ..." : "");
  };
  if (!o.animation_name.empty()) {
    for (int i = 0; i < n; ++i)
      if (scene.animations[i].name == o.animation_name) return i;
    throw Error(ErrorCode::NoAnimation, "no animation named '" + o.animation_name + "'; the file has " + list());
  }
  if (o.animation_index < 0 || o.animation_index >= n)
    throw Error(ErrorCode::NoAnimation, "animation index " + std::to_string(o.animation_index) +
                                            " out of range (the file has " + std::to_string(n) + ": " + list() + ")");
  return o.animation_index;
}

SourceClip sampleClip(const SourceScene& scene, const ImportOptions& o) {
  if (!(o.sample_rate > 0.0) || !std::isfinite(o.sample_rate) || o.sample_rate > 1000.0)
    throw Error(ErrorCode::InvalidArgument, "sample rate must be in (0, 1000] frames per second");
  const SourceAnimation& anim = scene.animations[chooseAnimation(scene, o)];

  SourceClip clip;
  clip.source_path = scene.source_path;
  clip.animation_name = anim.name;
  clip.skeleton = scene.skeleton;
  clip.rate = o.sample_rate;
  clip.declared_unit = scene.declared_unit;
  clip.declared_unit_name = scene.declared_unit_name;
  for (const SourceBone& b : clip.skeleton.bones)
    if (!usable(b.rest)) throw Error(ErrorCode::ImportFailed, "node '" + b.name + "' has a non-finite or huge rest transform");

  // Every key of the animation, sampled or not: a NaN between two samples is still a broken
  // file, and says so rather than vanishing in the resampling.
  for (const NodeChannel& ch : anim.channels) {
    const std::string& name = scene.raw_nodes[ch.node].name;
    auto bad = [&](const char* what, double t) {
      throw Error(ErrorCode::ImportFailed, "bone '" + name + "' has a non-finite or huge " + what + " key at " +
                                               std::to_string(t) + " s");
    };
    for (size_t k = 0; k < ch.positions.size(); ++k)
      if (!ch.positions[k].allFinite() || ch.positions[k].cwiseAbs().maxCoeff() >= kMaxKeyMagnitude) bad("position", ch.position_times[k]);
    for (size_t k = 0; k < ch.rotations.size(); ++k)
      if (!ch.rotations[k].coeffs().allFinite() || std::abs(ch.rotations[k].norm() - 1.0) > 1e-3) bad("rotation", ch.rotation_times[k]);
    for (size_t k = 0; k < ch.scales.size(); ++k)
      if (!ch.scales[k].allFinite() || ch.scales[k].cwiseAbs().maxCoeff() >= kMaxKeyMagnitude) bad("scale", ch.scale_times[k]);
    for (const auto* times : {&ch.position_times, &ch.rotation_times, &ch.scale_times})
      for (double t : *times)
        if (!std::isfinite(t)) bad("time", t);
  }

  // Blender's glTF exports may start at the first frame's time rather than 0.
  const double start = animationStart(anim);
  clip.frames = framesAt(anim, o.sample_rate);
  if (clip.frames < 1) throw Error(ErrorCode::ImportFailed, "the animation's duration is not usable");

  // 20 million bone transforms (1.6 GB) is past any real clip (half an hour of a 100-bone
  // skeleton at 60 Hz is 10.8 million): a larger request is a broken or hostile file.
  if (static_cast<double>(clip.frames) * static_cast<double>(clip.skeleton.bones.size()) > 2e7)
    throw Error(ErrorCode::ImportFailed, "the animation is too long to sample (" + std::to_string(clip.frames) +
                                             " frames x " + std::to_string(clip.skeleton.bones.size()) + " bones)");
  std::vector<const NodeChannel*> channel_of(scene.raw_nodes.size(), nullptr);
  for (const NodeChannel& ch : anim.channels)
    if (ch.node >= 0 && ch.node < static_cast<int>(channel_of.size())) channel_of[ch.node] = &ch;

  const size_t nb = clip.skeleton.bones.size();
  clip.local.resize(static_cast<size_t>(clip.frames) * nb);
  for (size_t b = 0; b < nb; ++b) {
    const std::vector<int>& chain = scene.raw_chain[b];
    bool animated = false;
    for (int r : chain) animated = animated || channel_of[r];
    for (int f = 0; f < clip.frames; ++f) {
      BoneTransform& out = clip.local[f * nb + b];
      if (!animated) {
        out = clip.skeleton.bones[b].rest;
        continue;
      }
      const double t = start + f / o.sample_rate;
      if (chain.size() == 1) {
        out = sampleNode(channel_of[chain[0]], scene.raw_nodes[chain[0]].rest, t);
      } else {
        Eigen::Affine3d m = Eigen::Affine3d::Identity();
        for (int r : chain) m = m * sampleNode(channel_of[r], scene.raw_nodes[r].rest, t).matrix();
        out = BoneTransform::fromMatrix(m);
      }
      if (!usable(out))
        throw Error(ErrorCode::ImportFailed, "bone '" + clip.skeleton.bones[b].name + "' has non-finite or huge keys (frame " +
                                                 std::to_string(f) + ")");
    }
  }
  return clip;
}

SourceClip importClip(const std::string& path, const ImportOptions& options) {
  return sampleClip(readScene(path), options);
}

SourceClip importClipFromMemory(const void* data, size_t size, const std::string& hint, const ImportOptions& options) {
  return sampleClip(readSceneFromMemory(data, size, hint), options);
}

}  // namespace poise
