// glTF sampler interpolation, which assimp 5.2 drops: it hands every channel over as linear
// keys. Reads the file's own JSON (and, for .glb, its binary chunk) to mark STEP channels and
// to give CUBICSPLINE channels their keys and tangents (from the .glb's binary chunk or base64
// data URIs; a .gltf's external buffers are not read, and those channels stay linear).
#pragma once
#include <functional>
#include <string>

#include "poise/importers/source_scene.hpp"

namespace poise {

// `bytes` is the whole .gltf or .glb file; `raw_named` finds a raw node by assimp's name for
// it (its glTF name, or "nodes[i]" when unnamed). Unreadable input changes nothing.
void applyGltfInterpolation(const std::string& bytes, SourceScene& scene,
                            const std::function<int(const std::string&)>& raw_named);

}  // namespace poise
