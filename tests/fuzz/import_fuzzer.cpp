// libFuzzer harness over the import-from-memory entry point and everything after it: read,
// detect a bone map, sample, retarget and write a .glb in memory. The first byte picks the
// format hint, so one corpus exercises every reader. Only poise::Error may come out; any
// crash, sanitizer report or other exception is a finding. Run by tools/fuzz.sh, not in CI.
// BVH and binary FBX inputs are mostly mutated by structure (mutators.cpp), the rest by
// libFuzzer's byte mutations.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <random>
#include <string>

#include "mutators.hpp"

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

extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t max_size);

// The first byte stays the format selector: 0 bvh, 1 fbx (mod 5).
extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t max_size, unsigned seed) {
  std::minstd_rand rng(seed);
  if (size >= 2 && rng() % 4 != 0 && data[0] % 5 <= 1) {
    const std::string body(reinterpret_cast<const char*>(data) + 1, size - 1);
    const std::string out = data[0] % 5 == 0 ? poise::fuzz::mutateBvh(body, rng) : poise::fuzz::mutateFbx(body, rng);
    if (!out.empty() && out.size() + 1 <= max_size) {
      std::memcpy(data + 1, out.data(), out.size());
      return out.size() + 1;
    }
  }
  return LLVMFuzzerMutate(data, size, max_size);
}
