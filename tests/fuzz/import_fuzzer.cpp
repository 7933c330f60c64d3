// libFuzzer harness over the import-from-memory entry point and everything after it: read,
// detect a bone map, sample, retarget and write a .glb in memory. The first byte picks the
// format hint, so one corpus exercises every reader. Only poise::Error may come out; any
// crash, sanitizer report or other exception is a finding. Run by tools/fuzz.sh, not in CI.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "poise/error.hpp"
#include "poise/importers/bone_map.hpp"
#include "poise/importers/gltf_export.hpp"
#include "poise/importers/import.hpp"
#include "poise/importers/retarget.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const char* kHints[] = {"bvh", "fbx", "glb", "gltf", "dae"};
  if (size < 2) return 0;
  const std::string hint = kHints[data[0] % 5];
  try {
    const poise::SourceScene scene = poise::readSceneFromMemory(data + 1, size - 1, hint);
    const poise::BoneMap map = poise::detectBoneMap(scene.skeleton, scene.is_joint);
    poise::ImportOptions options;
    options.sample_rate = 30.0;  // fewer frames: more inputs per second
    poise::SourceClip clip = poise::sampleClip(scene, options);
    if (clip.frames > 2000) return 0;  // long but valid clips only slow the search
    const poise::RetargetResult r = poise::retarget(clip, map);
    const auto locals = poise::sourcePoseFromRig(clip, r, r.reference);
    (void)poise::gltfBinary(&scene, clip, locals, r.reference.frames(), r.reference.dt());
  } catch (const poise::Error&) {
    // the documented way to refuse input
  }
  return 0;
}
