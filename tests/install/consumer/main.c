/* Built against an installed Poise only: loads a clip given on the command line and prints
 * its rig, after checking that header and library agree. */
#include <stdio.h>

#include "poise.h"

int main(int argc, char** argv) {
  poise_context* ctx = NULL;
  poise_clip* clip = NULL;
  poise_rig_info rig;
  if (argc != 2) return 2;
  if (poise_check_version(POISE_HEADER_VERSION) != POISE_OK) return 3;
  if (poise_context_create(NULL, &ctx) != POISE_OK) return 4;
  if (poise_clip_load(ctx, argv[1], NULL, &clip) != POISE_OK) {
    fprintf(stderr, "%s\n", poise_last_error(ctx));
    return 5;
  }
  rig.struct_size = sizeof rig;
  if (poise_clip_get_rig(clip, &rig) != POISE_OK) return 6;
  printf("poise %s: %d links, %.1f kg\n", poise_version_string(), rig.link_count, rig.total_mass);
  poise_context_destroy(ctx);
  return rig.link_count == 20 ? 0 : 7;
}
