// The HTML report of a cleanup result: the page itself is the core's (sdk/src/report/), the
// source character's meshes come from the glTF writer (importers).
#include <filesystem>

#include "capi_objects.hpp"
#include "poise/html_report.hpp"
#include "poise/importers/gltf_export.hpp"

using namespace poise;
using namespace poise::capi;

namespace {

// The motion on the source character as .glb bytes, in the rig's world: the cleanup's ground
// is kept (the exporter's ground shift cancels the retarget's offset), so the mesh stands
// where the boxes, contact arrows and plots say.
std::string characterGlb(const Clip& clip, const Result& r, const LinkTrajectory& motion) {
  GltfExportOptions o;
  o.animation_name = "poise";
  o.ground_shift = -clip.retarget.ground_offset;
  const auto locals = sourcePoseFromRig(clip.source, clip.retarget, motion, r.run.first_frame, o.ground_shift);
  return gltfBinary(clip.scene.get(), clip.source, locals, motion.frames(), motion.dt(), o);
}

}  // namespace

extern "C" {

POISE_API void poise_html_def_default(poise_html_def* def) {
  if (!def) return;
  std::memset(def, 0, sizeof *def);
  def->struct_size = sizeof *def;
  def->include_mesh = 1;
  def->title = nullptr;
}

POISE_API int32_t poise_html_report_available(void) { return htmlReportAvailable() ? 1 : 0; }

POISE_API poise_status poise_result_write_html(const poise_result* handle, const char* path, const poise_html_def* def) {
  if (!handle) return fail(nullptr, POISE_ERROR_INVALID_ARGUMENT, "poise_result_write_html: result is NULL");
  auto result = findHandle<Result>(handle, HandleKind::Result);
  if (!result) return fail(ownerContext(handle).get(), POISE_ERROR_INVALID_HANDLE, "poise_result_write_html: not a live result handle");
  auto ctx = findHandle<Context>(reinterpret_cast<const void*>(result->context), HandleKind::Context);
  return guarded(ctx.get(), "poise_result_write_html", [&]() -> poise_status {
    if (!path || !*path)
      return fail(ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_result_write_html: path is NULL or empty");
    poise_html_def d;
    poise_html_def_default(&d);
    if (def && !readDef(def, d, sizeof(poise_html_def)))
      return structSizeError(ctx.get(), "poise_result_write_html: def", def->struct_size, sizeof(poise_html_def), sizeof d);
    if (d.include_mesh != 0 && d.include_mesh != 1)
      return fail(ctx.get(), POISE_ERROR_INVALID_ARGUMENT, "poise_result_write_html: include_mesh must be 0 or 1");
    const Result& r = *result;
    const CleanupResult& c = r.run.solve;
    HtmlReportInput in = htmlReportInput(r.run, r.report_json);
    if (r.source) {
      const Clip& clip = *r.source;
      in.title = std::filesystem::path(clip.source.source_path).filename().string();
      if (d.include_mesh && clip.scene && !clip.scene->meshes.empty()) {
        in.input_glb = characterGlb(clip, r, c.reference);
        in.output_glb = characterGlb(clip, r, c.solution.trajectory);
      }
    }
    if (d.title && *d.title) in.title = d.title;
    if (in.title.empty()) in.title = "poise";
    writeHtmlReport(path, in, r.inputs);
    if (ctx) ctx->log(POISE_LOG_INFO, "wrote '" + std::string(path) + "'");
    return POISE_OK;
  });
}

}  // extern "C"
