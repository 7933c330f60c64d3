// The report viewer's files, embedded into the library at build time (sdk/report_viewer.cmake):
// the page template, its scripts and, when the build found the npm package, three.js.
#pragma once
#include <string_view>

namespace poise {

// The file embedded under `name` ("page", "viewer", "plots", "scene", "three_core",
// "three_module", "gltf_loader", "buffer_geometry_utils", "skeleton_utils"), or empty.
std::string_view viewerAsset(std::string_view name);
// Whether three.js was found at build time, and its version ("" when not).
bool viewerHasThree();
const char* viewerThreeVersion();

}  // namespace poise
