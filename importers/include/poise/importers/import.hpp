// Reading animation files through assimp into a SourceClip sampled at a fixed rate.
#pragma once
#include <cstddef>
#include <string>

#include "poise/source_clip.hpp"

namespace poise {

struct ImportOptions {
  std::string animation_name;  // empty: use animation_index
  int animation_index = 0;
  double sample_rate = 60.0;   // frames per second of the sampled clip
};

// Throws poise::Error: FileNotFound, ImportFailed, NoAnimation, InvalidArgument.
SourceClip importClip(const std::string& path, const ImportOptions& options = {});
// `format_hint` is the file extension without the dot ("bvh", "glb", ...).
SourceClip importClipFromMemory(const void* data, size_t size, const std::string& format_hint,
                                const ImportOptions& options = {});

}  // namespace poise
