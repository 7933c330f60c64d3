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

// The rate the source was sampled at: 1 / the most common interval between consecutive keys
// of any channel (bone or morph weight), the intervals within 0.1 % of each other counted as
// one and averaged, snapped to a whole rate within 0.05 % (float key times, assimp's BVH
// ticks). BVH: 1 / Frame Time; FBX: its key spacing (the frame rate when baked); keyframed
// glTF: its most common key spacing. At most 1000. 0 (no sampling rate: exports use the
// solve's) when no channel has two keys, when that interval is not the spacing of at least
// half of all intervals (keys on no common grid), or when it gives less than 12 Hz (keys that
// sparse are poses, not samples).
double sourceFrameRate(const SourceAnimation& anim);
// Time of the animation's first key, where sampling starts (0 when it would be negative).
double animationStart(const SourceAnimation& anim);
// Frames of the animation sampled at `rate` from its first key through its duration.
int framesAt(const SourceAnimation& anim, double rate);
// A morph channel's weights at time t (linear between keys, held past either end) into
// out[0 .. channel.targets).
void sampleMorphWeights(const MorphChannel& channel, double t, double* out);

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
