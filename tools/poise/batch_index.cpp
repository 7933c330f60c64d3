#include "batch_index.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>

namespace poise_cli {
namespace {

// HTML text escaping. The library's page writer has its own: the CLI links only the C API.
std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

// A file name as a relative URL: everything but unreserved characters percent-encoded.
std::string urlPath(const std::string& name) {
  std::string o;
  for (unsigned char c : name) {
    if (std::isalnum(c) || c == '.' || c == '-' || c == '_' || c == '~') {
      o += static_cast<char>(c);
    } else {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", c);
      o += buf;
    }
  }
  return o;
}

// A numeric cell: the shown text, and the exact value the sort compares (empty cells last).
std::string number(double v, const char* spec) {
  if (!std::isfinite(v)) return "<td data-v=\"\">-</td>";
  char text[32], exact[32];
  std::snprintf(text, sizeof text, spec, v);
  std::snprintf(exact, sizeof exact, "%.9g", v);
  return std::string("<td data-v=\"") + exact + "\">" + text + "</td>";
}

const char* kHead = R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>Poise batch</title>
<style>
body { font: 13px/1.4 system-ui, sans-serif; margin: 16px; color: #222; }
table { border-collapse: collapse; }
th, td { padding: 4px 10px; border-bottom: 1px solid #ddd; text-align: left; font-variant-numeric: tabular-nums; }
th { cursor: pointer; background: #f3f3f3; user-select: none; }
th.asc::after { content: " \25b2"; } th.desc::after { content: " \25bc"; }
tr.failed td { background: #fbeaea; } .error { color: #a33; font-size: 11px; }
</style></head><body>
)";

// Click a column head to sort by it; again to reverse. Numbers compare as numbers.
const char* kSortScript = R"(<script>
document.querySelectorAll('th').forEach((th, col) => th.addEventListener('click', () => {
  const body = th.closest('table').tBodies[0];
  const asc = !th.classList.contains('asc');
  document.querySelectorAll('th').forEach((h) => h.classList.remove('asc', 'desc'));
  th.classList.add(asc ? 'asc' : 'desc');
  const key = (tr) => { const td = tr.cells[col]; return td.dataset.v !== undefined ? td.dataset.v : td.textContent; };
  const rows = [...body.rows];
  rows.sort((a, b) => {
    const x = key(a), y = key(b);
    if (x === '' || y === '') return (x === '') - (y === '');
    const nx = Number(x), ny = Number(y);
    const c = Number.isNaN(nx) || Number.isNaN(ny) ? x.localeCompare(y) : nx - ny;
    return asc ? c : -c;
  });
  rows.forEach((r) => body.appendChild(r));
}));
</script>
)";

}  // namespace

std::string batchIndexHtml(const std::string& in_dir, const std::vector<IndexRow>& rows) {
  size_t ok = 0;
  for (const IndexRow& r : rows) ok += r.ok ? 1 : 0;
  std::string h = kHead;
  h += "<h1>Poise batch: " + escape(in_dir) + "</h1>\n<p>" + std::to_string(rows.size()) + " clips, " +
       std::to_string(ok) + " solved. Residual before: the raw input's hand of god (external force it needs "
       "beyond the feet); after: the cleaned motion's. bw = body weight.</p>\n";
  h += "<table><thead><tr><th>clip</th><th>status</th><th>wall s</th><th>solve s</th><th>iterations</th>"
       "<th>residual before (bw)</th><th>residual after (bw)</th><th>Newton residual (bw)</th>"
       "<th>link deviation RMS (mm)</th><th>report</th><th>motion</th></tr></thead>\n<tbody>\n";
  for (const IndexRow& r : rows) {
    h += std::string("<tr") + (r.ok ? "" : " class=\"failed\"") + "><td>" + escape(r.clip) + "</td><td>" +
         escape(r.status);
    if (!r.ok && !r.error.empty()) h += "<div class=\"error\">" + escape(r.error) + "</div>";
    h += "</td>" + number(r.wall_seconds, "%.1f") + number(r.solve_seconds, "%.1f") + number(r.iterations, "%.0f") +
         number(r.input_hand_of_god_max_bw, "%.3g") + number(r.output_hand_of_god_max_bw, "%.3g") +
         number(r.output_force_residual_max_bw, "%.2g") + number(r.deviation_link_position_rms_mm, "%.1f");
    h += r.link.empty() ? "<td>-</td>" : "<td><a href=\"" + urlPath(r.link) + "\">" + escape(r.link) + "</a></td>";
    h += r.motion.empty() ? "<td>-</td>"
                          : "<td><a href=\"" + urlPath(r.motion) + "\">" + escape(r.motion) + "</a></td>";
    h += "</tr>\n";
  }
  h += "</tbody></table>\n";
  h += kSortScript;
  h += "</body></html>\n";
  return h;
}

}  // namespace poise_cli
