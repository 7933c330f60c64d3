// A cleaned range put back into its whole clip: the export of a range's result writes the
// whole clip (the source's own animation outside the range, the cleaned motion inside) rather
// than the window alone. At each seam the cleaned pose's offset from the source fades out
// over a few frames OUTSIDE the range, so that the range keeps exactly the cleaned motion,
// frames farther out keep exactly the source's, and nothing jumps at the seam.
#pragma once
#include <vector>

#include "poise/source_clip.hpp"

namespace poise {

// Frames of each seam's blend: 6 frames (0.1 s at 60 fps) spread a seam offset of a few
// centimetres below the motion of neighbouring frames.
constexpr int kSeamBlendFrames = 6;

// The whole clip's local transforms (clip.frames x bones, row-major by frame). `range` holds
// range_frames = range.size() / bones frames for clip frames first .. first + range_frames - 1
// (as sourcePoseFromRig gives them), `range_dt` their frame time. Outside the range: the
// clip's frames, except the blend_frames next to each seam, which take the seam's offset
// (rotation: q_range * q_source^-1, slerped from it to the identity; translation: lerped to
// zero) on top of the source's frame, with a weight 0.5 (1 + cos(pi k / (blend_frames + 1)))
// at k frames from the seam (1 at the seam, 0 one frame past the blend, no kink at either
// end). blend_frames 0 cuts without a blend. Throws Error(InvalidArgument) when the range does
// not lie inside the clip or its frame time is not the clip's.
std::vector<BoneTransform> wholeClipWithRange(const SourceClip& clip, const std::vector<BoneTransform>& range,
                                              int first, double range_dt, int blend_frames = kSeamBlendFrames);

}  // namespace poise
