#include "clip_input.hpp"

#include "context.hpp"

namespace poise_cli {

const OptionGroup kInputOptions = {
    "input",
    {{"--anim", nullptr, "NAME|INDEX|all",
      "the animation to use: its name or, when no animation has that name, its index; all: every "
      "animation of the file, each solved on its own and written into one file (or --split-anims)"},
     {"--map", nullptr, "MAP.json", "a bone map file (docs/ARCHITECTURE.md, \"Bone map files\"); overrides detection"},
     {"--mass", nullptr, "KG", "the character's total mass (default: from the stature, 24 kg/m^2 x height^2)"},
     {"--solve-fps", nullptr, "N", "the rate the clip is sampled and optimized at (default 60); exports keep the "
                                   "source's rate unless --fps"}}};

bool readInputSettings(const Invocation& inv, InputSettings& out) {
  if (!(readString(inv, "--anim", out.anim) && readString(inv, "--map", out.map) &&
        readNumber(inv, "--mass", out.mass) && readNumber(inv, "--solve-fps", out.solve_fps)))
    return false;
  if (!(out.solve_fps > 0.0 && out.solve_fps <= 1000.0)) return badValue(inv, "--solve-fps must be in (0, 1000]");
  return true;
}

namespace {

// --anim: a name when the file has an animation by that name, else an index.
void chooseAnimation(const poise_scene* scene, const std::string& anim, poise_import_def& def) {
  if (anim.empty()) return;
  poise_scene_info info;
  info.struct_size = sizeof info;
  if (poise_scene_get_info(scene, &info) == POISE_OK) {
    for (int32_t i = 0; i < info.animation_count; ++i) {
      poise_animation_info ai;
      ai.struct_size = sizeof ai;
      if (poise_scene_get_animation(scene, i, &ai) == POISE_OK && anim == ai.name) {
        def.animation_index = i;
        return;
      }
    }
  }
  int index = -1;
  if (parseInteger(anim, index) && index >= 0) def.animation_index = index;
  else def.animation_name = anim.c_str();  // no such name: the library says what there is
}

}  // namespace

poise_import_def importDef(const poise_scene* scene, const InputSettings& settings) {
  poise_import_def def;
  poise_import_def_default(&def);
  def.total_mass = settings.mass;
  def.sample_rate = settings.solve_fps;
  if (!settings.map.empty()) def.bone_map_file = settings.map.c_str();
  chooseAnimation(scene, settings.anim, def);
  return def;
}

ClipHandle loadClip(poise_context* ctx, const std::string& path, const InputSettings& settings) {
  SceneHandle scene;
  if (poise_status s = poise_scene_load(ctx, path.c_str(), receive(scene))) {
    failWith(ctx, s);
    return nullptr;
  }
  const poise_import_def def = importDef(scene.get(), settings);
  ClipHandle clip;
  if (poise_status s = poise_scene_load_clip(scene.get(), &def, receive(clip))) {
    failWith(ctx, s);
    return nullptr;
  }
  return clip;
}

std::vector<ClipHandle> loadAllClips(poise_context* ctx, const std::string& path, const InputSettings& settings) {
  SceneHandle scene;
  if (poise_status s = poise_scene_load(ctx, path.c_str(), receive(scene))) {
    failWith(ctx, s);
    return {};
  }
  poise_scene_info info;
  info.struct_size = sizeof info;
  if (poise_status s = poise_scene_get_info(scene.get(), &info)) {
    failWith(ctx, s);
    return {};
  }
  InputSettings one = settings;
  one.anim.clear();
  std::vector<ClipHandle> clips;
  for (int32_t i = 0; i < info.animation_count; ++i) {
    poise_import_def def = importDef(scene.get(), one);
    def.animation_index = i;
    ClipHandle clip;
    if (poise_status s = poise_scene_load_clip(scene.get(), &def, receive(clip))) {
      failWith(ctx, s);
      return {};
    }
    clips.push_back(std::move(clip));
  }
  if (clips.empty()) {  // the library's own message for a file without animations
    poise_import_def def = importDef(scene.get(), one);
    ClipHandle clip;
    failWith(ctx, poise_scene_load_clip(scene.get(), &def, receive(clip)));
  }
  return clips;
}

std::string animationName(const poise_clip* clip) {
  poise_clip_info info;
  info.struct_size = sizeof info;
  if (poise_clip_get_info(clip, &info) != POISE_OK) return "";
  return info.animation_name;
}

}  // namespace poise_cli
