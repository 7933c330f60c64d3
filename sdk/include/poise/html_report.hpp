// The HTML report of a cleanup: one self-contained page (three.js, the page's scripts and the
// data all embedded; no network needed to open it) that plays the raw input beside the
// cleaned motion and draws the chapter's figures (docs/report.md, "The HTML report").
#pragma once
#include <string>
#include <vector>
#include "poise/cleanup.hpp"
#include "poise/motion.hpp"
#include "poise/output_file.hpp"
#include "poise/rig.hpp"
#include "poise/validation.hpp"

namespace poise {

struct HtmlReportInput {
  std::string title;                       // the clip's name
  std::string report_json;                 // the cleanup's JSON report, embedded whole
  const Rig* rig = nullptr;
  const LinkTrajectory* input = nullptr;   // the raw retargeted frames the cleanup started from
  const HandOfGod* input_hand_of_god = nullptr;
  const HandOfGod* output_hand_of_god = nullptr;
  bool cyclic = false;                     // hand of god covers every frame (else 1..T-2)
  std::vector<CleanupProgress> progress;   // every solver iteration, in order
  // The source character (.glb bytes, both in the rig's world: metres, Y up, the cleanup's
  // ground) playing the input and the cleaned motion; empty: the rig's boxes are drawn.
  std::string input_glb, output_glb;
};

// Whether this build embeds three.js (found at build time; tools/setup.sh installs it).
bool htmlReportAvailable();

// The page. Throws Error(Unavailable) when three.js was not embedded, InvalidArgument when
// the rig or the input is missing or does not match.
std::string htmlReport(const HtmlReportInput& input);

// htmlReport written by writeOutputFile: Error(IoFailed) when `path` is one of `inputs` or
// cannot be written.
void writeHtmlReport(const std::string& path, const HtmlReportInput& input, const InputFiles& inputs);

}  // namespace poise
