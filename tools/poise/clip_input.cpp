#include "clip_input.hpp"

#include "context.hpp"

namespace poise_cli {

const OptionGroup kInputOptions = {
    "input",
    {{"--anim", nullptr, "NAME|INDEX", "the animation to use: its name or, when no animation has that name, its index"},
     {"--map", nullptr, "MAP.json", "a bone map file (docs/ARCHITECTURE.md, \"Bone map files\"); overrides detection"},
     {"--mass", nullptr, "KG", "the character's total mass (default: from the stature, 24 kg/m^2 x height^2)"}}};

bool readInputSettings(const Invocation& inv, InputSettings& out) {
  return readString(inv, "--anim", out.anim) && readString(inv, "--map", out.map) &&
         readNumber(inv, "--mass", out.mass);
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

}  // namespace poise_cli
