/* Lists a file's animations, retargets one (by name or index) and writes it back on the file's
 * own skeleton as glTF binary: the C API path behind `poise retarget IN --anim A -o OUT.glb`.
 * usage: sample_retarget_to_gltf FILE OUT.glb [ANIMATION_INDEX] */
#include <stdio.h>
#include <stdlib.h>

#include "poise.h"

static int fail(poise_context* ctx, poise_status s) {
  fprintf(stderr, "%s: %s\n", poise_status_name(s), poise_last_error(ctx));
  poise_context_destroy(ctx); /* also destroys the scene and the clip */
  return 1;
}

int main(int argc, char** argv) {
  poise_context* ctx = NULL;
  poise_scene* scene = NULL;
  poise_clip* clip = NULL;
  poise_scene_info info;
  poise_import_def def;
  poise_status s;
  int32_t i;
  if (argc < 3 || argc > 4) {
    fprintf(stderr, "usage: %s FILE OUT.glb [ANIMATION_INDEX]\n", argv[0]);
    return 2;
  }
  if (poise_check_version(POISE_HEADER_VERSION) != POISE_OK) return 1;
  if (poise_context_create(NULL, &ctx) != POISE_OK) return 1;
  if ((s = poise_scene_load(ctx, argv[1], &scene)) != POISE_OK) return fail(ctx, s);
  info.struct_size = sizeof info;
  poise_scene_get_info(scene, &info);
  printf("%s: %s, %d bones, bone map %s\n", argv[1], info.format, info.bone_count,
         info.humanoid ? info.bone_map : "(none: not a humanoid)");
  for (i = 0; i < info.animation_count; ++i) {
    poise_animation_info a;
    a.struct_size = sizeof a;
    if (poise_scene_get_animation(scene, i, &a) == POISE_OK) printf("  %2d %-24s %.2f s\n", i, a.name, a.duration);
  }
  poise_import_def_default(&def);
  if (argc == 4) def.animation_index = atoi(argv[3]);
  if ((s = poise_scene_load_clip(scene, &def, &clip)) != POISE_OK) return fail(ctx, s);
  if ((s = poise_clip_export_gltf(clip, argv[2], NULL)) != POISE_OK) return fail(ctx, s);
  printf("wrote %s\n", argv[2]);
  poise_context_destroy(ctx);
  return 0;
}
