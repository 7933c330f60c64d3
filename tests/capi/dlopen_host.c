/* A host that loads libpoise at run time (dlopen, as an engine plugin does) instead of linking
 * it: a short solve there still reports MUMPS's own figures, so the solver adapter's
 * interposed dmumps_c is bound ahead of MUMPS's in a dlopened library's scope too
 * (sdk/src/solver/mumps_counting.hpp).
 *   poise_capi_dlopen_host LIBPOISE CLIP */
#include <dlfcn.h>
#include <stdio.h>

#include "poise.h"

#define LOOKUP(name) name##_fn name = (name##_fn)dlsym(lib, #name)
typedef poise_status (*poise_context_create_fn)(const poise_context_def*, poise_context**);
typedef poise_status (*poise_context_destroy_fn)(poise_context*);
typedef poise_status (*poise_clip_load_fn)(poise_context*, const char*, const poise_import_def*, poise_clip**);
typedef void (*poise_cleanup_def_default_fn)(poise_cleanup_def*);
typedef poise_status (*poise_clip_clean_fn)(poise_clip*, const poise_cleanup_def*, poise_result**);
typedef poise_status (*poise_result_get_info_fn)(const poise_result*, poise_result_info*);
typedef poise_status (*poise_result_get_step_fn)(const poise_result*, int32_t, poise_solver_step*);

int main(int argc, char** argv) {
  void* lib;
  poise_context* ctx = NULL;
  poise_clip* clip = NULL;
  poise_result* result = NULL;
  poise_cleanup_def def;
  poise_result_info info;
  poise_solver_step step;
  int failed = 0;
  if (argc != 3) {
    fprintf(stderr, "usage: %s LIBPOISE CLIP\n", argv[0]);
    return 2;
  }
  lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
  if (!lib) {
    fprintf(stderr, "dlopen: %s\n", dlerror());
    return 1;
  }
  {
    LOOKUP(poise_context_create);
    LOOKUP(poise_context_destroy);
    LOOKUP(poise_clip_load);
    LOOKUP(poise_cleanup_def_default);
    LOOKUP(poise_clip_clean);
    LOOKUP(poise_result_get_info);
    LOOKUP(poise_result_get_step);
    if (!poise_context_create || !poise_context_destroy || !poise_clip_load || !poise_cleanup_def_default ||
        !poise_clip_clean || !poise_result_get_info || !poise_result_get_step) {
      fprintf(stderr, "missing symbols in %s\n", argv[1]);
      return 1;
    }
    if (poise_context_create(NULL, &ctx) != POISE_OK || poise_clip_load(ctx, argv[2], NULL, &clip) != POISE_OK) {
      fprintf(stderr, "could not load %s\n", argv[2]);
      return 1;
    }
    poise_cleanup_def_default(&def);
    def.range_start = 1.0;
    def.range_end = 1.1;
    def.settings.max_iterations = 8; /* a few iterations are enough to count */
    poise_clip_clean(clip, &def, &result);
    info.struct_size = sizeof info;
    step.struct_size = sizeof step;
    if (!result || poise_result_get_info(result, &info) != POISE_OK || poise_result_get_step(result, 0, &step)) {
      fprintf(stderr, "no result\n");
      return 1;
    }
    printf("%d iterations, %d factorizations, %.0f factor entries, %.3g flops, largest front %d\n",
           info.total_iterations, info.factorizations, info.factor_entries, info.factorization_flops,
           info.max_front_size);
    if (!(info.total_iterations > 0 && info.factorizations >= info.total_iterations)) failed = 1;
    if (!(info.factor_entries > 0 && info.factorization_flops > 0 && info.max_front_size > 0)) failed = 1;
    if (!(info.factorization_seconds > 0 && info.factorization_seconds <= info.total_seconds)) failed = 1;
    if (step.factorizations != info.factorizations || step.factor_entries != info.factor_entries) failed = 1;
    poise_context_destroy(ctx);
  }
  dlclose(lib);
  printf("%s\n", failed ? "0 passed, 1 failed" : "1 passed, 0 failed");
  return failed;
}
