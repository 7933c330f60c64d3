// What a take cleaned in windows reports about its windows and seams (the report's "windows"
// and "seams", docs/report.md); the windows themselves are in poise/windows.hpp.
#pragma once
#include <string>
#include <vector>

namespace poise {

// What happened to one window (its record file), as the report's windows[] says it.
struct WindowRecord {
  int index = 0, first_frame = 0, frames = 0;
  bool done = false;        // a record exists
  bool ok = false;          // solved or acceptable: its solution is used as it is
  bool reused = false;      // this call found it done and solved nothing
  std::string status = "pending", message, host;
  int iterations = 0, attempts = 0;
  double seconds = 0.0;
  std::string first_failure;  // why the first attempt failed, when it was retried
  double peak_rss_mb = 0.0;   // the solving process's peak resident memory
};

// The report's seams[]: at each join, the largest residuals within kSeamReach frames of it and
// the largest jump in link velocity across it.
struct SeamRecord {
  int frame = 0;  // clip frame where the windows meet (the middle of their overlap)
  double force_max_bw = 0.0, torque_max_bwm = 0.0, velocity_jump_m_s = 0.0;
  std::string status;  // of the seam's re-solve
  int iterations = 0;
  double seconds = 0.0;
};
constexpr int kSeamReach = 3;

struct WindowsSection {
  double window_s = 0.0, overlap_s = 0.0;
  std::vector<WindowRecord> windows;
  std::vector<SeamRecord> seams;
  // The same velocity jump at its largest over every frame of the joined take, and over the
  // input motion (the reference): a seam's should not exceed the motion's own.
  double velocity_jump_max_m_s = 0.0;
  double reference_velocity_jump_max_m_s = 0.0;
};

}  // namespace poise
