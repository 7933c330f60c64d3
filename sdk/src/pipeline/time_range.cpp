#include <cmath>
#include <string>

#include "poise/error.hpp"
#include "poise/pipeline.hpp"

namespace poise {

LinkTrajectory framesInRange(const LinkTrajectory& clip, const TimeRange& range, const std::string& what) {
  if (!std::isfinite(range.start) || !std::isfinite(range.end))
    throw Error(ErrorCode::InvalidArgument, what + ": range must be finite");
  if (range.whole()) return clip;
  const double rate = 1.0 / clip.dt();
  const int first = static_cast<int>(std::lround(range.start * rate));
  const int last = std::min(clip.frames() - 1, static_cast<int>(std::lround(range.end * rate)));
  if (first < 0 || first > last)
    throw Error(ErrorCode::InvalidArgument, what + ": range " + std::to_string(range.start) + ":" +
                                                std::to_string(range.end) + " s lies outside the clip (0:" +
                                                std::to_string(clip.duration()) + " s)");
  LinkTrajectory out(last - first + 1, clip.dt());
  for (int t = first; t <= last; ++t) out.setFrame(t - first, clip.frame(t));
  return out;
}

int firstFrameOf(const LinkTrajectory& clip, const TimeRange& range) {
  return range.whole() ? 0 : static_cast<int>(std::lround(range.start / clip.dt()));
}

}  // namespace poise
