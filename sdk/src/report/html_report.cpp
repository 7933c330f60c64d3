// The HTML report: the page template of sdk/src/report/viewer/ filled with an import map of
// embedded modules (three.js and the page's own scripts as data: URLs) and the data as JSON.
#include "poise/html_report.hpp"

#include <cmath>
#include <filesystem>

#include "poise/error.hpp"
#include "poise/json_writer.hpp"
#include "report/base64.hpp"
#include "report/viewer_assets.hpp"

namespace poise {
namespace {

std::string replaceAll(std::string s, std::string_view from, std::string_view to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

std::string asset(std::string_view name) {
  const std::string_view a = viewerAsset(name);
  if (a.empty()) throw Error(ErrorCode::Internal, "HTML report: embedded file '" + std::string(name) + "' is missing");
  return std::string(a);
}

std::string moduleUrl(const std::string& source) {
  return "data:text/javascript;base64," + base64Encode(source);
}

// Every module the page loads, by the bare name it is imported as. three.js refers to its
// own files relatively, which a data: URL cannot resolve: those imports become bare names.
std::string importMap() {
  const std::string utils = "three/addons/utils/";
  JsonWriter j;
  j.beginObject().key("imports").beginObject();
  j.field("three", moduleUrl(replaceAll(asset("three_module"), "'./three.core.js'", "'three/core'")));
  j.field("three/core", moduleUrl(asset("three_core")));
  j.field("three/addons/loaders/GLTFLoader.js",
          moduleUrl(replaceAll(asset("gltf_loader"), "'../utils/", "'" + utils)));
  j.field(utils + "BufferGeometryUtils.js", moduleUrl(asset("buffer_geometry_utils")));
  j.field(utils + "SkeletonUtils.js", moduleUrl(asset("skeleton_utils")));
  j.field("poise/plots.js", moduleUrl(asset("plots")));
  j.field("poise/scene.js", moduleUrl(asset("scene")));
  j.endObject().endObject();
  return j.str();
}

void pose(JsonWriter& j, const LinkPose& p) {
  // Millimetre and 1e-6 precision keep the page small; the report carries full precision.
  auto round = [](double v, double unit) { return std::round(v / unit) * unit; };
  j.beginArray();
  for (int i = 0; i < 3; ++i) j.value(round(p.p[i], 1e-5));
  j.value(round(p.q.w(), 1e-6)).value(round(p.q.x(), 1e-6)).value(round(p.q.y(), 1e-6)).value(round(p.q.z(), 1e-6));
  j.endArray();
}

void numbers(JsonWriter& j, std::string_view key, const std::vector<double>& v) {
  j.key(key).beginArray();
  for (double x : v) j.value(x);
  j.endArray();
}

std::string dataJson(const HtmlReportInput& in) {
  const Rig& rig = *in.rig;
  const LinkTrajectory& input = *in.input;
  JsonWriter j;
  j.beginObject();
  j.field("title", in.title);
  j.field("three_version", viewerThreeVersion());
  j.key("report").raw(in.report_json);
  j.key("links").beginArray();
  for (const RigLink& l : rig.links) {
    j.beginObject().field("name", l.name).field("parent", l.parent);
    j.field("shape", l.shape.kind == Shape::Kind::Box ? "box" : "capsule");
    j.field("size", l.shape.size).field("orientation", l.shape.orientation).endObject();
  }
  j.endArray();
  j.key("contacts").beginArray();
  for (const ContactPoint& c : rig.contacts)
    j.beginObject().field("name", c.name).field("link", c.link).field("point", c.body_point).endObject();
  j.endArray();
  j.field("body_weight_n", rig.total_mass * 9.81);
  j.field("dt", input.dt());
  j.key("input").beginArray();
  for (int t = 0; t < input.frames(); ++t) {
    j.beginArray();
    for (int l = 0; l < kLinkCount; ++l) pose(j, input.pose(t, l));
    j.endArray();
  }
  j.endArray();
  j.key("hand_of_god").beginObject().field("first_frame", in.cyclic ? 0 : 1);
  numbers(j, "input_bw", in.input_hand_of_god->force_bw);
  numbers(j, "output_bw", in.output_hand_of_god->force_bw);
  numbers(j, "input_torque_bwm", in.input_hand_of_god->torque_bwm);
  numbers(j, "output_torque_bwm", in.output_hand_of_god->torque_bwm);
  j.endObject();
  j.key("progress").beginArray();  // [step, iteration, objective, infeasibility]
  for (const CleanupProgress& p : in.progress)
    j.beginArray().value(p.step).value(p.iteration).value(p.objective).value(p.infeasibility).endArray();
  j.endArray();
  if (!in.input_glb.empty() && !in.output_glb.empty()) {
    j.key("mesh").beginObject().field("input_glb", base64Encode(in.input_glb));
    j.field("output_glb", base64Encode(in.output_glb)).endObject();
  } else {
    j.key("mesh").raw("null");
  }
  j.endObject();
  // JSON inside a <script> element must not close it: "</" only occurs in strings, where
  // "<\/" means the same.
  return replaceAll(j.str(), "</", "<\\/");
}

std::string htmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

}  // namespace

bool htmlReportAvailable() { return viewerHasThree(); }

std::string htmlReport(const HtmlReportInput& in) {
  if (!htmlReportAvailable())
    throw Error(ErrorCode::Unavailable,
                "HTML reports need three.js, which this build did not find (run tools/setup.sh: it installs the "
                "npm package into tools/report-viewer/node_modules; then re-run cmake and build)");
  if (!in.rig || !in.input || !in.input_hand_of_god || !in.output_hand_of_god)
    throw Error(ErrorCode::InvalidArgument, "HTML report: rig, input and hand of god are required");
  if (in.rig->links.size() != size_t(kLinkCount) || in.input->frames() < 1)
    throw Error(ErrorCode::InvalidArgument, "HTML report: the rig or the input motion is empty");
  const std::string page = asset("page");
  // One pass over the template, so that nothing substituted is searched again.
  const std::pair<std::string_view, std::string> fills[] = {
      {"@TITLE@", htmlEscape(in.title)},
      {"@IMPORTMAP@", importMap()},
      {"@DATA@", dataJson(in)},
      {"@VIEWER@", asset("viewer")},
  };
  std::string out;
  size_t at = 0;
  while (at < page.size()) {
    size_t best = std::string::npos;
    const std::pair<std::string_view, std::string>* fill = nullptr;
    for (const auto& f : fills) {
      const size_t p = page.find(f.first, at);
      if (p < best) best = p, fill = &f;
    }
    if (!fill) break;
    out.append(page, at, best - at).append(fill->second);
    at = best + fill->first.size();
  }
  if (at < page.size()) out.append(page, at, std::string::npos);
  return out;
}

void writeHtmlReport(const std::string& path, const HtmlReportInput& input, const InputFiles& inputs) {
  if (path.empty()) throw Error(ErrorCode::InvalidArgument, "HTML report: the path is empty");
  inputs.refuse(path, "the HTML report");  // before the page is built: it takes a while
  writeOutputFile(path, htmlReport(input), inputs, "the HTML report");
}

}  // namespace poise
