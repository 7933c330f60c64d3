#include "poise/importers/range_blend.hpp"

#include <cmath>
#include <string>

#include "poise/error.hpp"

namespace poise {

namespace {

// The seam's offset (the range's pose over the source's at the seam frame), applied with
// weight w on top of the source's pose at another frame.
BoneTransform withOffset(const BoneTransform& source, const BoneTransform& range_at, const BoneTransform& source_at,
                         double w) {
  BoneTransform out = source;
  const Eigen::Quaterniond delta = (range_at.rotation * source_at.rotation.conjugate()).normalized();
  out.rotation = (Eigen::Quaterniond::Identity().slerp(w, delta) * source.rotation).normalized();
  out.translation = source.translation + w * (range_at.translation - source_at.translation);
  out.scale = source.scale + w * (range_at.scale - source_at.scale);
  return out;
}

}  // namespace

std::vector<BoneTransform> wholeClipWithRange(const SourceClip& clip, const std::vector<BoneTransform>& range,
                                              int first, double range_dt, int blend_frames) {
  const size_t nb = clip.skeleton.bones.size();
  if (nb == 0 || clip.frames < 1 || clip.local.size() != static_cast<size_t>(clip.frames) * nb)
    throw Error(ErrorCode::InvalidArgument, "whole-clip export: the clip has no frames");
  if (range.empty() || range.size() % nb != 0)
    throw Error(ErrorCode::InvalidArgument, "whole-clip export: the range's poses do not fit the skeleton");
  const int n = static_cast<int>(range.size() / nb);
  if (first < 0 || first + n > clip.frames)
    throw Error(ErrorCode::InvalidArgument, "whole-clip export: frames " + std::to_string(first) + ".." +
                                                std::to_string(first + n - 1) + " do not lie in the clip's " +
                                                std::to_string(clip.frames));
  if (!(std::abs(range_dt * clip.rate - 1.0) < 1e-6))
    throw Error(ErrorCode::InvalidArgument, "whole-clip export: the range is sampled at " +
                                                std::to_string(1.0 / range_dt) + " fps, the clip at " +
                                                std::to_string(clip.rate) + "; export the range alone");
  if (blend_frames < 0) throw Error(ErrorCode::InvalidArgument, "whole-clip export: negative blend width");

  std::vector<BoneTransform> out = clip.local;
  for (int t = 0; t < n; ++t)
    for (size_t b = 0; b < nb; ++b) out[static_cast<size_t>(first + t) * nb + b] = range[static_cast<size_t>(t) * nb + b];
  const int last = first + n - 1;
  for (int k = 1; k <= blend_frames; ++k) {
    const double w = 0.5 * (1.0 + std::cos(M_PI * k / (blend_frames + 1)));
    for (size_t b = 0; b < nb; ++b) {
      if (first - k >= 0)
        out[static_cast<size_t>(first - k) * nb + b] =
            withOffset(clip.at(first - k, static_cast<int>(b)), range[b], clip.at(first, static_cast<int>(b)), w);
      if (last + k < clip.frames)
        out[static_cast<size_t>(last + k) * nb + b] =
            withOffset(clip.at(last + k, static_cast<int>(b)), range[static_cast<size_t>(n - 1) * nb + b],
                       clip.at(last, static_cast<int>(b)), w);
    }
  }
  return out;
}

}  // namespace poise
