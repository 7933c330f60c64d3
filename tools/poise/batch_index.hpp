// `poise batch`'s index.html: one sortable table over a library's reports, with a link to
// each clip's HTML report (or its JSON report when there is no page).
#pragma once
#include <string>
#include <vector>

namespace poise_cli {

struct IndexRow {
  std::string clip, status, error;
  bool ok = false;
  double wall_seconds, solve_seconds, iterations;  // NaN when unknown
  double input_hand_of_god_max_bw, output_hand_of_god_max_bw, output_force_residual_max_bw;
  double deviation_link_position_rms_mm;
  std::string link;  // relative to the index: "<clip>.report.html", "<clip>.report.json" or ""
  std::string motion;  // the cleaned motion, relative to the index ("<clip>.clean.glb"), or ""
};

// A self-contained page (no network): the table, sortable by clicking a column head.
std::string batchIndexHtml(const std::string& in_dir, const std::vector<IndexRow>& rows);

}  // namespace poise_cli
