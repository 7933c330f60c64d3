// Reading a motion file into a clip: the --anim, --map and --mass options and the import.
#pragma once
#include <string>
#include <vector>

#include "command_line.hpp"
#include "handles.hpp"

namespace poise_cli {

extern const OptionGroup kInputOptions;  // --anim, --map, --mass, --solve-fps

struct InputSettings {
  std::string anim;  // a name or, when no animation has that name, an index; empty: the first
  std::string map;   // bone map file; empty: detected
  double mass = 0.0;  // 0: from the stature
  double solve_fps = 60.0;  // the rate the clip is sampled and optimized at
  bool all_animations() const { return anim == "all"; }
};

// The options' values; false after a usage error.
bool readInputSettings(const Invocation& inv, InputSettings& out);

// The import def of the settings for this scene (anim must outlive the def: it may point into it).
poise_import_def importDef(const poise_scene* scene, const InputSettings& settings);

// Imports and retargets `path`; empty (the error printed) when that fails.
ClipHandle loadClip(poise_context* ctx, const std::string& path, const InputSettings& settings);

// --anim all: every animation of `path`, each its own clip, in the file's order; empty (the
// error printed) when reading or any of them fails.
std::vector<ClipHandle> loadAllClips(poise_context* ctx, const std::string& path, const InputSettings& settings);

// The clip's animation name (for output names and messages).
std::string animationName(const poise_clip* clip);

}  // namespace poise_cli
