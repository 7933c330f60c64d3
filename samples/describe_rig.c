/* Loads a clip and prints the rig Poise sized for it: the smallest complete use of the C API.
 * usage: sample_describe_rig FILE.bvh */
#include <stdio.h>

#include "poise.h"

int main(int argc, char** argv) {
  poise_context* ctx = NULL;
  poise_clip* clip = NULL;
  poise_rig_info rig;
  poise_status s;
  int32_t i;
  if (argc != 2) {
    fprintf(stderr, "usage: %s FILE\n", argv[0]);
    return 2;
  }
  if (poise_check_version(POISE_HEADER_VERSION) != POISE_OK) return 1;
  if (poise_context_create(NULL, &ctx) != POISE_OK) return 1;
  s = poise_clip_load(ctx, argv[1], NULL, &clip);
  if (s != POISE_OK) {
    fprintf(stderr, "%s: %s\n", poise_status_name(s), poise_last_error(ctx));
    poise_context_destroy(ctx);
    return 1;
  }
  rig.struct_size = sizeof rig;
  poise_clip_get_rig(clip, &rig);
  printf("rig: %d links, %.2f m, %.1f kg\n", rig.link_count, rig.height, rig.total_mass);
  for (i = 0; i < rig.link_count; ++i) {
    poise_link_info link;
    link.struct_size = sizeof link;
    if (poise_clip_get_link(clip, i, &link) == POISE_OK)
      printf("  %-12s %6.2f kg  Ixx %.4f Iyy %.4f Izz %.4f\n", link.name, link.mass, link.inertia[0],
             link.inertia[4], link.inertia[8]);
  }
  poise_clip_destroy(clip);
  poise_context_destroy(ctx);
  return 0;
}
