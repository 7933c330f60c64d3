// Animation files through assimp into a SourceClip sampled at a fixed rate: readScene
// (source_scene.hpp) reads the file, sampleClip samples one of its animations.
#pragma once
#include <cstddef>
#include <string>

#include "poise/importers/source_scene.hpp"
#include "poise/source_clip.hpp"

namespace poise {

struct ImportOptions {
  std::string animation_name;  // empty: use animation_index
  int animation_index = 0;
  double sample_rate = 60.0;   // frames per second of the sampled clip
};

// Index of the animation the options ask for. Throws Error(NoAnimation) naming what the file
// has when there is no such animation (or none at all).
int chooseAnimation(const SourceScene& scene, const ImportOptions& options);

// Samples the chosen animation at options.sample_rate from its first key: linear/slerp,
// STEP and glTF cubic-spline channels as the file says. Throws NoAnimation, InvalidArgument,
// ImportFailed (non-finite or out-of-range keys).
SourceClip sampleClip(const SourceScene& scene, const ImportOptions& options = {});

// readScene + sampleClip. Throws FileNotFound, ImportFailed, NoAnimation, InvalidArgument.
SourceClip importClip(const std::string& path, const ImportOptions& options = {});
// `format_hint` is the file extension without the dot ("bvh", "glb", ...).
SourceClip importClipFromMemory(const void* data, size_t size, const std::string& format_hint,
                                const ImportOptions& options = {});

}  // namespace poise
