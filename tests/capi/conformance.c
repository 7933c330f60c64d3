/* C-API conformance test: compiled as C99 with -pedantic -Werror, linked against the shared
 * library only. Every check prints what failed; the last line is the plain "N passed, N failed". */
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <string.h>

#include "poise.h"

static int g_passed = 0, g_failed = 0;

#define CHECK(cond)                                                        \
  do {                                                                     \
    if (cond) {                                                            \
      ++g_passed;                                                          \
    } else {                                                               \
      ++g_failed;                                                          \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
    }                                                                      \
  } while (0)

#define CHECK_STATUS(call, expected)                                                   \
  do {                                                                                 \
    poise_status s_ = (call);                                                          \
    if (s_ == (expected)) {                                                            \
      ++g_passed;                                                                      \
    } else {                                                                           \
      ++g_failed;                                                                      \
      fprintf(stderr, "%s:%d: %s returned %s, expected %s\n", __FILE__, __LINE__, #call, \
              poise_status_name(s_), poise_status_name(expected));                     \
    }                                                                                  \
  } while (0)

/* The last error names the function that failed (and, where given, says what). */
#define CHECK_MESSAGE(ctx, text) CHECK(strstr(poise_last_error(ctx), (text)) != NULL)

static const char* default_clip(void) { return POISE_TEST_DATA "/cmu_01_01_jump.bvh"; }

static int file_starts_with(const char* path, const char* magic) {
  char head[8] = {0};
  size_t n;
  FILE* f = fopen(path, "rb");
  if (!f) return 0;
  n = fread(head, 1, strlen(magic), f);
  fclose(f);
  return n == strlen(magic) && memcmp(head, magic, n) == 0;
}

static long file_size(const char* path) {
  long n;
  FILE* f = fopen(path, "rb");
  if (!f) return -1;
  fseek(f, 0, SEEK_END);
  n = ftell(f);
  fclose(f);
  return n;
}

static unsigned char* read_file(const char* path, size_t* size);

static int g_log_calls = 0;
static void count_log(void* user, int32_t level, const char* message) {
  int* calls = (int*)user;
  (void)level;
  CHECK(message != NULL && message[0] != '\0');
  ++*calls;
}

static void test_versions(void) {
  CHECK(poise_version() == POISE_HEADER_VERSION);
  CHECK(strcmp(poise_version_string(), "0.2.0") == 0);
  CHECK_STATUS(poise_check_version(POISE_HEADER_VERSION), POISE_OK);
  CHECK_STATUS(poise_check_version(POISE_MAKE_VERSION(POISE_VERSION_MAJOR + 1, 0, 0)), POISE_ERROR_VERSION_MISMATCH);
  CHECK_STATUS(poise_check_version(POISE_MAKE_VERSION(POISE_VERSION_MAJOR, POISE_VERSION_MINOR + 1, 0)),
               POISE_ERROR_VERSION_MISMATCH);
  CHECK(strcmp(poise_status_name(POISE_ERROR_FILE_NOT_FOUND), "POISE_ERROR_FILE_NOT_FOUND") == 0);
  CHECK(poise_status_name(12345) != NULL);
}

static void test_abi_layout(void) {
  /* Sizes and offsets of the published structs: a change here is an ABI break. */
  CHECK(sizeof(poise_context_def) == 32);
  CHECK(offsetof(poise_context_def, log_callback) == 8);
  CHECK(offsetof(poise_context_def, import_isolation) == 24); /* 24 = the first layout's size */
  CHECK(sizeof(poise_import_def) == 56);
  CHECK(offsetof(poise_import_def, animation_name) == 8);
  CHECK(offsetof(poise_import_def, unit_scale) == 32);
  CHECK(offsetof(poise_import_def, bone_map_file) == 40); /* 40 = the first layout's size */
  CHECK(offsetof(poise_import_def, bone_map_json) == 48);
  CHECK(sizeof(poise_clip_info) == 320);
  CHECK(offsetof(poise_clip_info, warning_count) == 288); /* 288 = the 0.1 layout's size */
  CHECK(offsetof(poise_clip_info, source_frame_rate) == 296);
  CHECK(offsetof(poise_clip_info, source_frame_count) == 312);
  CHECK(offsetof(poise_clip_info, retarget_rms_mm) == 56);
  CHECK(offsetof(poise_clip_info, animation_name) == 144);
  CHECK(offsetof(poise_clip_info, animation_index) == 272); /* 272 = the first layout's size */
  CHECK(sizeof(poise_link_bones) == 576);
  CHECK(offsetof(poise_link_bones, toward_fraction) == 24);
  CHECK(offsetof(poise_link_bones, joint) == 64);
  CHECK(sizeof(poise_scene_info) == 368);
  CHECK(offsetof(poise_scene_info, declared_unit) == 24);
  CHECK(offsetof(poise_scene_info, not_humanoid) == 112);
  CHECK(sizeof(poise_animation_info) == 168);
  CHECK(offsetof(poise_animation_info, frame_rate) == 152); /* 152 = the 0.1 layout's size */
  CHECK(offsetof(poise_animation_info, name) == 24);
  CHECK(sizeof(poise_bone_info) == 144);
  CHECK(sizeof(poise_export_def) == 56);
  CHECK(offsetof(poise_export_def, keep_units) == 32); /* 32 = the 0.1 layout's size */
  CHECK(offsetof(poise_export_def, root_motion) == 36);
  CHECK(offsetof(poise_export_def, frame_rate) == 40);
  CHECK(offsetof(poise_export_def, range_only) == 48);
  CHECK(offsetof(poise_export_def, seam_blend_frames) == 52);
  CHECK(sizeof(poise_export_item) == 32);
  CHECK(offsetof(poise_export_item, animation_name) == 24);
  CHECK(offsetof(poise_export_def, rig_skeleton) == 24);
  CHECK(offsetof(poise_export_def, result) == 8);
  CHECK(sizeof(poise_rig_info) == 64);
  CHECK(offsetof(poise_rig_info, rest_com) == 40);
  CHECK(sizeof(poise_link_info) == 256);
  CHECK(offsetof(poise_link_info, mass) == 16);
  CHECK(offsetof(poise_link_info, name) == 224);
  CHECK(sizeof(poise_contact_info) == 80);
  CHECK(sizeof(poise_progress) == 48 && offsetof(poise_progress, done) == 40);
  CHECK(sizeof(poise_solve_settings) == 576);
  CHECK(offsetof(poise_solve_settings, schedule) == 16);
  CHECK(offsetof(poise_solve_settings, weights) == 144);
  CHECK(offsetof(poise_solve_settings, friction) == 400);
  CHECK(offsetof(poise_solve_settings, reserved) == 512);
  CHECK(offsetof(poise_cleanup_def, settings) == 64);
  CHECK(sizeof(poise_cleanup_def) == 672);
  CHECK(offsetof(poise_cleanup_def, progress) == 640);
  CHECK(offsetof(poise_cleanup_def, in_place) == 656); /* added in 0.3 */
  CHECK(offsetof(poise_cleanup_def, coarse_fps) == 664); /* added in 0.3 */
  CHECK(sizeof(poise_in_place_info) == 312);
  CHECK(sizeof(poise_result_info) == 512);
  CHECK(offsetof(poise_result_info, status) == 200);
  CHECK(offsetof(poise_result_info, input_hand_of_god_torque_max_bwm) == 456); /* added in 0.1.x */
  CHECK(offsetof(poise_result_info, output_hand_of_god_mean_bw) == 464);
  CHECK(offsetof(poise_result_info, ground_shift_m) == 472);
  CHECK(offsetof(poise_result_info, factorizations) == 480); /* added in 0.3 */
  CHECK(offsetof(poise_result_info, factor_entries) == 504);
  CHECK(sizeof(poise_solver_step) == 136);
  CHECK(offsetof(poise_solver_step, factorizations) == 104); /* added in 0.3 */
  CHECK(sizeof(poise_validate_def) == 48);
  CHECK(offsetof(poise_validate_def, controller) == 40); /* added in 0.3 */
  CHECK(offsetof(poise_validate_def, pd_frequency_hz) == 24);
  CHECK(sizeof(poise_ragdoll_run) == 48);
  CHECK(sizeof(poise_validation_info) == 8 + 5 * 48);
  CHECK(offsetof(poise_validation_info, tracking_runs) == 8 + 3 * 48); /* added in 0.3 */
  CHECK(sizeof(poise_html_def) == 16);
  CHECK(sizeof(poise_windows_def) == 32 && offsetof(poise_windows_def, options) == 24); /* added in 0.3 */
  CHECK(sizeof(poise_windows_plan_info) == 40);
  CHECK(sizeof(poise_window_info) == 600 && offsetof(poise_window_info, status) == 48);
  CHECK(offsetof(poise_html_def, title) == 8);
  CHECK(sizeof(poise_edit_def) == 656);
  CHECK(offsetof(poise_edit_def, settings) == 64);
  CHECK(offsetof(poise_edit_def, progress) == 640);
  CHECK(sizeof(poise_transition_def) == 648);
  CHECK(offsetof(poise_transition_def, b_result) == 40);
  CHECK(offsetof(poise_transition_def, settings) == 56);
  CHECK(offsetof(poise_transition_def, progress) == 632);
  CHECK(sizeof(poise_edit_info) == 144);
  CHECK(offsetof(poise_edit_info, stance_foot_frames) == 128); /* the first layout's size */
  CHECK(offsetof(poise_edit_info, slope_deg) == 32);
  CHECK(sizeof(poise_edit_increment) == 88);
  CHECK(offsetof(poise_edit_increment, status) == 56);
  CHECK(offsetof(poise_edit_increment, retried) == 12); /* was reserved0 */
}

static void test_context(void) {
  poise_context* ctx = (poise_context*)1;
  poise_context_def def;
  poise_context* forged = (poise_context*)(size_t)0xdeadbee0u;

  CHECK_STATUS(poise_context_create(NULL, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK(strstr(poise_last_error(NULL), "out is NULL") != NULL);

  poise_context_def_default(NULL); /* ignored, no crash */
  poise_context_def_default(&def);
  CHECK(def.struct_size == sizeof def);
  CHECK(def.log_level == POISE_LOG_WARNING);
  def.struct_size = 4;
  CHECK_STATUS(poise_context_create(&def, &ctx), POISE_ERROR_STRUCT_SIZE);
  CHECK(ctx == NULL);
  CHECK(strstr(poise_last_error(NULL), "struct_size") != NULL);
  def.struct_size = sizeof def + 8;
  CHECK_STATUS(poise_context_create(&def, &ctx), POISE_ERROR_STRUCT_SIZE);
  poise_context_def_default(&def);
  def.log_level = 17;
  CHECK_STATUS(poise_context_create(&def, &ctx), POISE_ERROR_INVALID_ARGUMENT);
  poise_context_def_default(&def);
  CHECK(def.import_isolation == POISE_IMPORT_CHILD_PROCESS);
  def.import_isolation = 2;
  CHECK_STATUS(poise_context_create(&def, &ctx), POISE_ERROR_INVALID_ARGUMENT);
  CHECK(strstr(poise_last_error(NULL), "import_isolation") != NULL);
  /* The first layout, without import_isolation: the default, whatever lies beyond it. */
  def.struct_size = (uint32_t)offsetof(poise_context_def, import_isolation);
  CHECK_STATUS(poise_context_create(&def, &ctx), POISE_OK);
  CHECK_STATUS(poise_context_destroy(ctx), POISE_OK);
  poise_context_def_default(&def);
  def.import_isolation = POISE_IMPORT_IN_PROCESS;
  CHECK_STATUS(poise_context_create(&def, &ctx), POISE_OK);
  CHECK_STATUS(poise_context_destroy(ctx), POISE_OK);

  CHECK_STATUS(poise_context_create(NULL, &ctx), POISE_OK);
  CHECK(ctx != NULL);
  CHECK(poise_last_error(ctx) != NULL && poise_last_error(ctx)[0] == '\0');
  CHECK_STATUS(poise_context_destroy(ctx), POISE_OK);
  CHECK_STATUS(poise_context_destroy(ctx), POISE_ERROR_INVALID_HANDLE); /* double destroy */
  CHECK_STATUS(poise_context_destroy(NULL), POISE_OK);
  CHECK_STATUS(poise_context_destroy(forged), POISE_ERROR_INVALID_HANDLE);
  CHECK(strstr(poise_last_error(forged), "not a live context") != NULL);
}

static void test_clip_errors(poise_context* ctx) {
  poise_clip* clip = (poise_clip*)1;
  poise_import_def def;
  poise_clip_info info;
  CHECK_STATUS(poise_clip_load(NULL, default_clip(), NULL, &clip), POISE_ERROR_INVALID_ARGUMENT);
  CHECK(clip == NULL);
  CHECK_STATUS(poise_clip_load(ctx, NULL, NULL, &clip), POISE_ERROR_INVALID_ARGUMENT);
  CHECK(strstr(poise_last_error(ctx), "path is NULL") != NULL);
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), NULL, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_clip_load(ctx, "/no/such/clip.bvh", NULL, &clip), POISE_ERROR_FILE_NOT_FOUND);
  CHECK(strstr(poise_last_error(ctx), "/no/such/clip.bvh") != NULL);
  CHECK(clip == NULL);
  CHECK_STATUS(poise_clip_load((poise_context*)(size_t)0x1230u, default_clip(), NULL, &clip),
               POISE_ERROR_INVALID_HANDLE);

  poise_import_def_default(&def);
  def.struct_size = 3;
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), &def, &clip), POISE_ERROR_STRUCT_SIZE);
  poise_import_def_default(&def);
  def.total_mass = -1.0;
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), &def, &clip), POISE_ERROR_INVALID_ARGUMENT);
  CHECK(strstr(poise_last_error(ctx), "total_mass") != NULL);
  poise_import_def_default(&def);
  def.animation_name = "NoSuchTake";
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), &def, &clip), POISE_ERROR_NO_ANIMATION);
  CHECK(strstr(poise_last_error(ctx), "NoSuchTake") != NULL);

  {
    static const char garbage[] = "HIERARCHY\nROOT Hips\n{\n OFFSET 1 2\n";
    CHECK_STATUS(poise_clip_load_memory(ctx, garbage, sizeof garbage - 1, "bvh", NULL, &clip),
                 POISE_ERROR_IMPORT_FAILED);
    CHECK_STATUS(poise_clip_load_memory(ctx, NULL, 10, "bvh", NULL, &clip), POISE_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(poise_clip_load_memory(ctx, garbage, sizeof garbage - 1, NULL, NULL, &clip),
                 POISE_ERROR_INVALID_ARGUMENT);
  }
  {
    /* A skeleton that is no humanoid. */
    static const char spider[] =
        "HIERARCHY\nROOT Body\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
        " JOINT Leg1\n {\n  OFFSET 1 0 0\n  CHANNELS 3 Zrotation Yrotation Xrotation\n  End Site\n  {\n   OFFSET 1 0 0\n  }\n }\n}\n"
        "MOTION\nFrames: 2\nFrame Time: 0.0333333\n0 1 0 0 0 0 0 0 0\n0 1 0 0 0 0 10 0 0\n";
    CHECK_STATUS(poise_clip_load_memory(ctx, spider, sizeof spider - 1, "bvh", NULL, &clip),
                 POISE_ERROR_NOT_HUMANOID);
    CHECK(strstr(poise_last_error(ctx), "humanoid") != NULL);
  }

  info.struct_size = sizeof info;
  CHECK_STATUS(poise_clip_get_info(NULL, &info), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_clip_get_info((poise_clip*)(size_t)0x7770u, &info), POISE_ERROR_INVALID_HANDLE);
  CHECK_STATUS(poise_clip_destroy(NULL), POISE_OK);
  CHECK_STATUS(poise_clip_destroy((poise_clip*)(size_t)0x7770u), POISE_ERROR_INVALID_HANDLE);
  /* A context handle is not a clip handle. */
  CHECK_STATUS(poise_clip_get_info((const poise_clip*)(const void*)ctx, &info), POISE_ERROR_INVALID_HANDLE);
}

static void test_clip(poise_context* ctx) {
  poise_clip* clip = NULL;
  poise_clip_info info;
  poise_rig_info rig;
  poise_link_info link;
  poise_contact_info contact;
  size_t need = 0;
  double* buffer;
  double mass = 0.0;
  int32_t i;
  const char* name = NULL;

  CHECK_STATUS(poise_clip_load(ctx, default_clip(), NULL, &clip), POISE_OK);
  if (!clip) return;

  memset(&info, 0, sizeof info);
  CHECK_STATUS(poise_clip_get_info(clip, NULL), POISE_ERROR_INVALID_ARGUMENT);
  info.struct_size = 0;
  CHECK_STATUS(poise_clip_get_info(clip, &info), POISE_ERROR_STRUCT_SIZE);
  CHECK(strstr(poise_last_error(ctx), "struct_size") != NULL);
  info.struct_size = sizeof info;
  CHECK_STATUS(poise_clip_get_info(clip, &info), POISE_OK);
  CHECK(info.frame_count == 108);
  CHECK(info.frame_rate == 60.0);
  CHECK(strcmp(info.bone_map, "cmu_motionbuilder") == 0);
  CHECK(strcmp(info.unit_name, "cmu") == 0);
  CHECK(info.retarget_rms_mm > 0.0 && info.retarget_rms_mm < 15.0);
  CHECK(info.unmapped_bone_count > 0);

  rig.struct_size = sizeof rig;
  CHECK_STATUS(poise_clip_get_rig(clip, &rig), POISE_OK);
  CHECK(rig.link_count == 20 && rig.joint_count == 19 && rig.contact_count == 8 && rig.dof == 63);
  /* No mass given: 24 kg/m^2 x stature^2; no warning for this ordinary clip. */
  CHECK(fabs(rig.total_mass - 24.0 * rig.height * rig.height) < 1e-9);
  CHECK(info.mass_from_stature == 1 && info.warning_count == 0);
  CHECK_STATUS(poise_clip_get_warning(clip, 0, &name), POISE_ERROR_OUT_OF_RANGE);
  CHECK_STATUS(poise_clip_get_warning(clip, 0, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK(rig.height > 1.4 && rig.height < 1.95);
  CHECK(rig.rest_com[1] > 0.5 * rig.height && rig.rest_com[1] < 0.6 * rig.height);

  for (i = 0; i < rig.link_count; ++i) {
    link.struct_size = sizeof link;
    CHECK_STATUS(poise_clip_get_link(clip, i, &link), POISE_OK);
    CHECK(link.index == i);
    CHECK(link.parent < i);
    CHECK(link.inertia[1] == link.inertia[3] && link.inertia[0] > 0.0);
    mass += link.mass;
  }
  CHECK(fabs(mass - rig.total_mass) < 1e-6);
  link.struct_size = sizeof link;
  CHECK_STATUS(poise_clip_get_link(clip, 0, &link), POISE_OK);
  CHECK(strcmp(link.name, "pelvis") == 0 && link.parent == -1);
  CHECK_STATUS(poise_clip_get_link(clip, 20, &link), POISE_ERROR_OUT_OF_RANGE);
  CHECK_STATUS(poise_clip_get_link(clip, -1, &link), POISE_ERROR_OUT_OF_RANGE);
  CHECK(strstr(poise_last_error(ctx), "-1") != NULL);
  {
    /* A caller whose struct ends earlier gets exactly the bytes it asked for... */
    unsigned char bytes[sizeof(poise_link_info)];
    poise_link_info* small = (poise_link_info*)(void*)bytes;
    memset(bytes, 0xAB, sizeof bytes);
    small->struct_size = (uint32_t)offsetof(poise_link_info, name);
    CHECK_STATUS(poise_clip_get_link(clip, 0, small), POISE_ERROR_STRUCT_SIZE);
    /* ... but only down to the first published layout; a larger one is refused. */
    small->struct_size = sizeof(poise_link_info) + 16;
    CHECK_STATUS(poise_clip_get_link(clip, 0, small), POISE_ERROR_STRUCT_SIZE);
  }

  contact.struct_size = sizeof contact;
  CHECK_STATUS(poise_clip_get_contact(clip, 0, &contact), POISE_OK);
  CHECK(strncmp(contact.name, "foot_l.", 7) == 0);
  CHECK_STATUS(poise_clip_get_contact(clip, 8, &contact), POISE_ERROR_OUT_OF_RANGE);

  CHECK_STATUS(poise_clip_get_reference(clip, NULL, 0, &need), POISE_OK);
  CHECK(need == (size_t)108 * 20 * 7);
  buffer = (double*)malloc(need * sizeof(double));
  CHECK_STATUS(poise_clip_get_reference(clip, buffer, need - 1, NULL), POISE_ERROR_BUFFER_TOO_SMALL);
  CHECK_STATUS(poise_clip_get_reference(clip, buffer, need, NULL), POISE_OK);
  {
    /* quaternions are unit */
    double w = buffer[3], x = buffer[4], y = buffer[5], z = buffer[6];
    double n = w * w + x * x + y * y + z * z;
    CHECK(n > 0.999999 && n < 1.000001);
  }
  free(buffer);

  CHECK_STATUS(poise_clip_get_unmapped_bone(clip, 0, &name), POISE_OK);
  CHECK(name != NULL && name[0] != '\0');
  CHECK_STATUS(poise_clip_get_unmapped_bone(clip, info.unmapped_bone_count, &name), POISE_ERROR_OUT_OF_RANGE);
  CHECK_STATUS(poise_clip_get_unmapped_bone(clip, 0, NULL), POISE_ERROR_INVALID_ARGUMENT);

  CHECK_STATUS(poise_clip_write_report(clip, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_clip_write_report(clip, "/no/such/dir/report.json"), POISE_ERROR_IO);
  CHECK(strstr(poise_last_error(ctx), "/no/such/dir/report.json") != NULL);

  CHECK_STATUS(poise_clip_destroy(clip), POISE_OK);
  CHECK_STATUS(poise_clip_destroy(clip), POISE_ERROR_INVALID_HANDLE);
  info.struct_size = sizeof info;
  CHECK_STATUS(poise_clip_get_info(clip, &info), POISE_ERROR_INVALID_HANDLE); /* stale */
}

static int32_t cancel_at_first(void* user, const poise_progress* p) {
  int* calls = (int*)user;
  ++*calls;
  return p->iteration >= 1; /* cancel */
}

/* What the progress callback saw, against poise.h's rules. */
typedef struct progress_log {
  int calls, done_calls, cancel_at_call;
  int bad_iteration, fraction_went_back, fraction_reached_one_early, done_not_last;
  int iterations_seen; /* calls with done == 0 */
  double last_fraction;
  int last_step, last_iteration, last_done;
} progress_log;

static int32_t record_progress(void* user, const poise_progress* p) {
  progress_log* log = (progress_log*)user;
  ++log->calls;
  if (log->last_done) log->done_not_last = 1;
  if (p->done) {
    ++log->done_calls;
    if (p->fraction != 1.0) log->fraction_reached_one_early = 1;
  } else {
    ++log->iterations_seen;
    if (p->iteration < 1) log->bad_iteration = 1;
    if (p->step == log->last_step && p->iteration != log->last_iteration + 1) log->bad_iteration = 1;
    if (p->fraction >= 1.0) log->fraction_reached_one_early = 1;
  }
  if (p->fraction < log->last_fraction) log->fraction_went_back = 1;
  log->last_fraction = p->fraction;
  log->last_step = p->step;
  log->last_iteration = p->iteration;
  log->last_done = p->done;
  return log->cancel_at_call > 0 && log->calls >= log->cancel_at_call;
}

/* Where a message goes and when it is cleared ("Error messages" in poise.h). */
static void test_error_messages(poise_context* ctx) {
  poise_clip* clip = NULL;
  poise_clip* other = NULL;
  poise_clip_info info;
  poise_cleanup_def def;
  poise_result* result = NULL;
  unsigned char* bytes;
  size_t size = 0;
  char expected[160];

  CHECK_STATUS(poise_clip_load(ctx, POISE_TEST_OUT "/no/such.bvh", NULL, &clip), POISE_ERROR_FILE_NOT_FOUND);
  CHECK_MESSAGE(ctx, "poise_clip_load");
  CHECK_MESSAGE(NULL, "poise_clip_load");
  CHECK(strcmp(poise_last_error(ctx), poise_last_error(NULL)) == 0);
  /* A success clears both. */
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), NULL, &clip), POISE_OK);
  CHECK(strcmp(poise_last_error(ctx), "") == 0 && strcmp(poise_last_error(NULL), "") == 0);
  if (!clip) return;
  info.struct_size = sizeof info;
  CHECK_STATUS(poise_clip_get_info(clip, &info), POISE_OK);
  /* The smallest and largest sizes accepted are named. */
  info.struct_size = 8;
  CHECK_STATUS(poise_clip_get_info(clip, &info), POISE_ERROR_STRUCT_SIZE);
  sprintf(expected, "takes %u (its first layout) to %u", (unsigned)offsetof(poise_clip_info, animation_index),
          (unsigned)sizeof info);
  CHECK_MESSAGE(ctx, expected);
  poise_cleanup_def_default(&def);
  def.struct_size = 8;
  CHECK_STATUS(poise_clip_clean(clip, &def, &result), POISE_ERROR_STRUCT_SIZE);
  sprintf(expected, "this library takes %u (its first layout) to %u (set it",
          (unsigned)offsetof(poise_cleanup_def, in_place), (unsigned)sizeof def);
  CHECK_MESSAGE(ctx, expected);
  /* A destroyed handle of a live context: its message reaches that context, not only the thread. */
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), NULL, &other), POISE_OK);
  CHECK_STATUS(poise_clip_destroy(other), POISE_OK);
  info.struct_size = sizeof info;
  CHECK_STATUS(poise_clip_get_info(other, &info), POISE_ERROR_INVALID_HANDLE);
  CHECK_MESSAGE(ctx, "poise_clip_get_info: not a live clip handle");
  CHECK_MESSAGE(NULL, "poise_clip_get_info: not a live clip handle");
  CHECK_STATUS(poise_clip_destroy(other), POISE_ERROR_INVALID_HANDLE);
  CHECK_MESSAGE(ctx, "poise_clip_destroy");
  /* A handle of the wrong kind belongs to its context too. */
  CHECK_STATUS(poise_result_get_info((const poise_result*)(const void*)clip, NULL), POISE_ERROR_INVALID_HANDLE);
  CHECK_MESSAGE(ctx, "poise_result_get_info");
  /* A value that never was a handle has no context: the thread only, ctx keeps its own. */
  CHECK_STATUS(poise_clip_get_info((poise_clip*)(size_t)0x9990u, &info), POISE_ERROR_INVALID_HANDLE);
  CHECK_MESSAGE(NULL, "poise_clip_get_info");
  CHECK_MESSAGE(ctx, "poise_result_get_info");
  CHECK_STATUS(poise_clip_get_info(clip, &info), POISE_OK);
  CHECK(strcmp(poise_last_error(ctx), "") == 0 && strcmp(poise_last_error(NULL), "") == 0);

  /* format_hint: required, one of the formats read, and not contradicted by the bytes. */
  bytes = read_file(default_clip(), &size);
  CHECK(bytes != NULL);
  if (bytes) {
    CHECK_STATUS(poise_clip_load_memory(ctx, bytes, size, NULL, NULL, &other), POISE_ERROR_INVALID_ARGUMENT);
    CHECK_MESSAGE(ctx, "format_hint");
    CHECK_STATUS(poise_clip_load_memory(ctx, bytes, size, "xyz", NULL, &other), POISE_ERROR_INVALID_ARGUMENT);
    CHECK_MESSAGE(ctx, "not one Poise reads");
    CHECK_STATUS(poise_clip_load_memory(ctx, bytes, size, "glb", NULL, &other), POISE_ERROR_IMPORT_FAILED);
    CHECK_MESSAGE(ctx, "holds BVH, not glTF binary");
    CHECK_STATUS(poise_clip_load_memory(ctx, bytes, size, "fbx", NULL, &other), POISE_ERROR_IMPORT_FAILED);
    CHECK(other == NULL);
    CHECK_STATUS(poise_clip_load_memory(ctx, bytes, size, "BVH", NULL, &other), POISE_OK);
    CHECK_STATUS(poise_clip_destroy(other), POISE_OK);
    free(bytes);
  }
  CHECK_STATUS(poise_clip_destroy(clip), POISE_OK);
}

/* One call per iteration, fraction rising to exactly 1 on a last call when the solve ends,
 * no last call after a cancel; total_iterations counts them. */
static void test_progress_contract(poise_context* ctx) {
  poise_clip* clip = NULL;
  poise_result* result = NULL;
  poise_cleanup_def def;
  poise_result_info info;
  progress_log log;
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), NULL, &clip), POISE_OK);
  if (!clip) return;
  poise_cleanup_def_default(&def);
  def.range_end = 0.2;
  def.settings.schedule_count = 1;
  def.settings.schedule[0] = 1e3;
  def.settings.max_iterations = 4; /* ends at a limit: the last call comes all the same */
  def.progress = record_progress;
  def.progress_user_data = &log;
  memset(&log, 0, sizeof log);
  log.last_step = -1;
  CHECK_STATUS(poise_clip_clean(clip, &def, &result), POISE_ERROR_SOLVER_FAILED);
  info.struct_size = sizeof info;
  CHECK(result && poise_result_get_info(result, &info) == POISE_OK);
  CHECK(log.iterations_seen == info.total_iterations && info.total_iterations > 0);
  CHECK(log.done_calls == 1 && log.last_done == 1 && log.last_fraction == 1.0);
  CHECK(!log.bad_iteration && !log.fraction_went_back && !log.fraction_reached_one_early && !log.done_not_last);
  {
    /* The default jump is not in place: looked at, and cleaned as it is. */
    poise_in_place_info ip;
    memset(&ip, 0xff, sizeof ip);
    ip.struct_size = sizeof ip;
    CHECK_STATUS(poise_result_get_in_place(result, &ip), POISE_OK);
    CHECK(ip.known == 1 && ip.mode == POISE_IN_PLACE_AUTO && ip.detected == 0 && ip.applied == 0);
    CHECK(ip.removed_on_export == 0 && ip.travel_speed == 0.0 && ip.stance_samples > 0 && ip.reason[0] != 0);
    CHECK_STATUS(poise_result_get_in_place(result, NULL), POISE_ERROR_INVALID_ARGUMENT);
    ip.struct_size = sizeof ip + 8;
    CHECK_STATUS(poise_result_get_in_place(result, &ip), POISE_ERROR_STRUCT_SIZE);
  }
  poise_result_destroy(result);
  result = NULL;
  {
    /* in_place and keep_travel are checked; a def of the 0.2 layout leaves them at their defaults. */
    poise_cleanup_def bad = def;
    bad.progress = NULL;
    bad.in_place = 3;
    CHECK_STATUS(poise_clip_clean(clip, &bad, &result), POISE_ERROR_INVALID_ARGUMENT);
    CHECK(result == NULL);
    bad.in_place = POISE_IN_PLACE_NO;
    bad.keep_travel = 2;
    CHECK_STATUS(poise_clip_clean(clip, &bad, &result), POISE_ERROR_INVALID_ARGUMENT);
    bad.struct_size = (uint32_t)offsetof(poise_cleanup_def, in_place);
    CHECK_STATUS(poise_clip_clean(clip, &bad, &result), POISE_ERROR_SOLVER_FAILED);
    poise_result_destroy(result);
    result = NULL;
  }

  /* Cancelled at the third call: three iterations ran, no last call. */
  memset(&log, 0, sizeof log);
  log.last_step = -1;
  log.cancel_at_call = 3;
  CHECK_STATUS(poise_clip_clean(clip, &def, &result), POISE_ERROR_CANCELLED);
  CHECK(result && poise_result_get_info(result, &info) == POISE_OK);
  CHECK(log.calls == 3 && log.done_calls == 0 && info.total_iterations == 3);
  poise_result_destroy(result);
  poise_clip_destroy(clip);
}

static void test_cleanup(poise_context* ctx) {
  poise_clip* clip = NULL;
  poise_result* result = (poise_result*)1;
  poise_cleanup_def def;
  poise_result_info info;
  poise_solver_step step;
  int calls = 0;
  size_t need = 0;
  double* buffer;

  CHECK_STATUS(poise_clip_load(ctx, default_clip(), NULL, &clip), POISE_OK);
  if (!clip) return;
  poise_cleanup_def_default(NULL);
  poise_cleanup_def_default(&def);
  CHECK(def.struct_size == sizeof def && def.settings.method == POISE_METHOD_PENALTY && def.settings.scaling == 1);
  CHECK(def.settings.weights[POISE_WEIGHT_LINK_POSITION] == 50.0 && def.settings.weights[POISE_WEIGHT_TORQUE] == 1e-5);
  CHECK(def.settings.friction == 1.0 && def.settings.gravity[1] == -9.81);
  CHECK(def.settings.weights[POISE_WEIGHT_FOOT_LOAD_SPREAD] == 0.0); /* cleanups keep the chapter's objective */

  CHECK_STATUS(poise_clip_clean(NULL, &def, &result), POISE_ERROR_INVALID_ARGUMENT);
  CHECK(result == NULL);
  CHECK_STATUS(poise_clip_clean(clip, &def, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_clip_clean((poise_clip*)(size_t)0x9990u, &def, &result), POISE_ERROR_INVALID_HANDLE);
  def.struct_size = 8;
  CHECK_STATUS(poise_clip_clean(clip, &def, &result), POISE_ERROR_STRUCT_SIZE);
  /* 0.2's first layout is the smallest read: a 0.1 caller's smaller def is refused. */
  poise_cleanup_def_default(&def);
  def.struct_size = (uint32_t)offsetof(poise_cleanup_def, in_place) - 8;
  CHECK_STATUS(poise_clip_clean(clip, &def, &result), POISE_ERROR_STRUCT_SIZE);
  poise_cleanup_def_default(&def);
  def.settings.method = 7;
  CHECK_STATUS(poise_clip_clean(clip, &def, &result), POISE_ERROR_INVALID_ARGUMENT);
  CHECK(strstr(poise_last_error(ctx), "method") != NULL);
  poise_cleanup_def_default(&def);
  def.settings.friction = -1.0;
  CHECK_STATUS(poise_clip_clean(clip, &def, &result), POISE_ERROR_INVALID_ARGUMENT);
  poise_cleanup_def_default(&def);
  def.range_start = 50.0;
  def.range_end = 60.0;
  CHECK_STATUS(poise_clip_clean(clip, &def, &result), POISE_ERROR_INVALID_ARGUMENT);
  CHECK(strstr(poise_last_error(ctx), "outside the clip") != NULL);
  poise_cleanup_def_default(&def);
  def.range_start = 0.0;
  def.range_end = 0.02; /* two frames: too short for the dynamics */
  CHECK_STATUS(poise_clip_clean(clip, &def, &result), POISE_ERROR_INVALID_ARGUMENT);
  CHECK(strstr(poise_last_error(ctx), "at least") != NULL);
  poise_cleanup_def_default(&def);
  def.settings.schedule_count = POISE_MAX_SCHEDULE + 1;
  CHECK_STATUS(poise_clip_clean(clip, &def, &result), POISE_ERROR_INVALID_ARGUMENT);
  poise_cleanup_def_default(&def);
  def.settings.weights[POISE_WEIGHT_FOOT_LOAD_SPREAD] = -1.0;
  CHECK_STATUS(poise_clip_clean(clip, &def, &result), POISE_ERROR_INVALID_ARGUMENT);
  CHECK(strstr(poise_last_error(ctx), "foot_load_spread") != NULL);
  def.settings.weights[POISE_WEIGHT_FOOT_LOAD_SPREAD] = strtod("nan", NULL);
  CHECK_STATUS(poise_clip_clean(clip, &def, &result), POISE_ERROR_INVALID_ARGUMENT);
  CHECK(result == NULL);

  /* A cancel from the progress callback stops within one iteration and keeps the best point. */
  poise_cleanup_def_default(&def);
  def.range_start = 0.0;
  def.range_end = 0.2;
  def.progress = cancel_at_first;
  def.progress_user_data = &calls;
  CHECK_STATUS(poise_clip_clean(clip, &def, &result), POISE_ERROR_CANCELLED);
  CHECK(calls == 1); /* iteration 1 asked to stop */
  CHECK(result != NULL);
  if (result) {
    info.struct_size = sizeof info;
    CHECK_STATUS(poise_result_get_info(result, &info), POISE_OK);
    CHECK(strcmp(info.status, "cancelled") == 0);
    CHECK(info.solved == 0);
    CHECK(info.frame_count == 13);
    CHECK(info.step_count == 1);
    CHECK(info.variables > 0 && info.hessian_nonzeros > 0);
    step.struct_size = sizeof step;
    CHECK_STATUS(poise_result_get_step(result, 0, &step), POISE_OK);
    CHECK(step.iterations == 1 && info.total_iterations == 1);
    CHECK_STATUS(poise_result_get_step(result, 1, &step), POISE_ERROR_OUT_OF_RANGE);
    CHECK_STATUS(poise_result_get_trajectory(result, NULL, 0, &need), POISE_OK);
    CHECK(need == (size_t)13 * 20 * 7);
    buffer = (double*)malloc(need * sizeof(double));
    CHECK_STATUS(poise_result_get_trajectory(result, buffer, need - 1, NULL), POISE_ERROR_BUFFER_TOO_SMALL);
    CHECK_STATUS(poise_result_get_trajectory(result, buffer, need, NULL), POISE_OK);
    free(buffer);
    CHECK_STATUS(poise_result_get_joint_wrenches(result, NULL, 0, &need), POISE_OK);
    CHECK(need == (size_t)13 * 19 * 6);
    CHECK_STATUS(poise_result_get_contacts(result, NULL, 0, &need), POISE_OK);
    CHECK(need == (size_t)13 * 8 * 4);
    CHECK_STATUS(poise_result_write_report(result, "/no/such/dir/r.json"), POISE_ERROR_IO);
    {
      /* The cleaned motion goes out through the same export as the reference. */
      poise_export_def ex;
      poise_export_def_default(&ex);
      ex.result = result;
      CHECK(ex.range_only == 0 && ex.seam_blend_frames == 6);
      CHECK_STATUS(poise_clip_export_gltf(clip, POISE_TEST_OUT "/conformance_clean.glb", &ex), POISE_OK);
      CHECK(file_starts_with(POISE_TEST_OUT "/conformance_clean.glb", "glTF"));
      /* A range's result comes back as the whole clip by default, as the range alone with
         range_only; a blend width outside 0..120 is refused and writes nothing. */
      {
        poise_clip* back = NULL;
        poise_clip_info bi;
        bi.struct_size = sizeof bi;
        CHECK_STATUS(poise_clip_load(ctx, POISE_TEST_OUT "/conformance_clean.glb", NULL, &back), POISE_OK);
        CHECK_STATUS(poise_clip_get_info(back, &bi), POISE_OK);
        CHECK(bi.frame_count == 108);
        CHECK_STATUS(poise_clip_destroy(back), POISE_OK);
        ex.range_only = 1;
        CHECK_STATUS(poise_clip_export_gltf(clip, POISE_TEST_OUT "/conformance_clean_range.glb", &ex), POISE_OK);
        CHECK_STATUS(poise_clip_load(ctx, POISE_TEST_OUT "/conformance_clean_range.glb", NULL, &back), POISE_OK);
        CHECK_STATUS(poise_clip_get_info(back, &bi), POISE_OK);
        CHECK(bi.frame_count == 13);
        CHECK_STATUS(poise_clip_destroy(back), POISE_OK);
        ex.range_only = 0;
        ex.seam_blend_frames = -1;
        remove(POISE_TEST_OUT "/conformance_clean_bad.glb");
        CHECK_STATUS(poise_clip_export_gltf(clip, POISE_TEST_OUT "/conformance_clean_bad.glb", &ex),
                     POISE_ERROR_INVALID_ARGUMENT);
        CHECK(strstr(poise_last_error(ctx), "seam_blend_frames") != NULL);
        CHECK(fopen(POISE_TEST_OUT "/conformance_clean_bad.glb", "rb") == NULL);
      }
    }
    CHECK_STATUS(poise_result_destroy(result), POISE_OK);
    CHECK_STATUS(poise_result_destroy(result), POISE_ERROR_INVALID_HANDLE);
    CHECK_STATUS(poise_result_get_info(result, &info), POISE_ERROR_INVALID_HANDLE);
  }
  CHECK_STATUS(poise_result_get_info(NULL, &info), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_result_destroy(NULL), POISE_OK);
  CHECK_STATUS(poise_clip_destroy(clip), POISE_OK);
}

static void test_scene(poise_context* ctx) {
  poise_scene* scene = NULL;
  poise_scene_info info;
  poise_animation_info anim;
  poise_bone_info bone;
  poise_clip* clip = NULL;
  static const char garbage[] = "\x01\x02 not a model at all";

  CHECK_STATUS(poise_scene_load(ctx, NULL, &scene), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_scene_load(ctx, "/no/such/file.fbx", &scene), POISE_ERROR_FILE_NOT_FOUND);
  CHECK(scene == NULL);
  CHECK_STATUS(poise_scene_load_memory(ctx, garbage, sizeof garbage - 1, "fbx", &scene), POISE_ERROR_IMPORT_FAILED);
  CHECK_STATUS(poise_scene_load(ctx, default_clip(), &scene), POISE_OK);
  if (!scene) return;
  info.struct_size = sizeof info;
  CHECK_STATUS(poise_scene_get_info(scene, &info), POISE_OK);
  CHECK(strcmp(info.format, "bvh") == 0);
  CHECK(info.animation_count == 1 && info.bone_count > 20 && info.humanoid == 1);
  CHECK(strcmp(info.bone_map, "cmu_motionbuilder") == 0);
  anim.struct_size = sizeof anim;
  CHECK_STATUS(poise_scene_get_animation(scene, 0, &anim), POISE_OK);
  CHECK(anim.duration > 1.7 && anim.duration < 1.8 && anim.channel_count > 20);
  CHECK_STATUS(poise_scene_get_animation(scene, 1, &anim), POISE_ERROR_OUT_OF_RANGE);
  bone.struct_size = sizeof bone;
  CHECK_STATUS(poise_scene_get_bone(scene, 0, &bone), POISE_OK);
  CHECK(bone.parent == -1 && strcmp(bone.name, "Hips") == 0);
  CHECK_STATUS(poise_scene_get_bone(scene, info.bone_count, &bone), POISE_ERROR_OUT_OF_RANGE);
  CHECK_STATUS(poise_scene_load_clip(scene, NULL, &clip), POISE_OK);
  CHECK_STATUS(poise_scene_destroy(scene), POISE_OK);
  CHECK_STATUS(poise_scene_destroy(scene), POISE_ERROR_INVALID_HANDLE);
  CHECK_STATUS(poise_scene_destroy(NULL), POISE_OK);
  if (clip) {
    poise_clip_info ci;
    ci.struct_size = sizeof ci;
    CHECK_STATUS(poise_clip_get_info(clip, &ci), POISE_OK); /* outlives its scene */
    CHECK(ci.frame_count == 108 && ci.animation_count == 1 && ci.animation_index == 0);
    CHECK_STATUS(poise_clip_destroy(clip), POISE_OK);
  }
  {
    /* A file with several animations: listed, then chosen by name or by index. */
    const char* robot = POISE_SHARED_DATA "/RobotExpressive.glb";
    if (file_size(robot) <= 0) {
      printf("conformance: skipping the multi-animation checks: needs %s (an example motion file: POISE_DATA_DIR)\n", robot);
    } else {
      poise_import_def def;
      poise_clip_info ci;
      CHECK_STATUS(poise_scene_load(ctx, robot, &scene), POISE_OK);
      info.struct_size = sizeof info;
      CHECK_STATUS(poise_scene_get_info(scene, &info), POISE_OK);
      CHECK(info.animation_count == 14 && info.skinned_mesh_count > 0 && info.declared_unit == 1.0);
      anim.struct_size = sizeof anim;
      CHECK_STATUS(poise_scene_get_animation(scene, 10, &anim), POISE_OK);
      CHECK(strcmp(anim.name, "Walking") == 0);
      poise_import_def_default(&def);
      def.animation_name = "Walking";
      CHECK_STATUS(poise_scene_load_clip(scene, &def, &clip), POISE_OK);
      ci.struct_size = sizeof ci;
      CHECK_STATUS(poise_clip_get_info(clip, &ci), POISE_OK);
      CHECK(ci.animation_index == 10 && strcmp(ci.animation_name, "Walking") == 0 && ci.animation_count == 14);
      CHECK(strcmp(ci.bone_map, "blender_lr") == 0);
      CHECK_STATUS(poise_clip_destroy(clip), POISE_OK);
      poise_import_def_default(&def);
      def.animation_index = 6;
      CHECK_STATUS(poise_scene_load_clip(scene, &def, &clip), POISE_OK);
      CHECK_STATUS(poise_clip_get_info(clip, &ci), POISE_OK);
      CHECK(strcmp(ci.animation_name, "Running") == 0);
      CHECK_STATUS(poise_clip_destroy(clip), POISE_OK);
      def.animation_index = 14;
      CHECK_STATUS(poise_scene_load_clip(scene, &def, &clip), POISE_ERROR_NO_ANIMATION);
      CHECK(strstr(poise_last_error(ctx), "Walking") != NULL); /* the message lists what there is */
      CHECK_STATUS(poise_scene_destroy(scene), POISE_OK);
    }
  }
}

static void test_bad_files(poise_context* ctx) {
  poise_clip* clip = NULL;
  poise_clip_info ci;
  char* bytes;
  long n = file_size(default_clip());
  FILE* f;
  /* One frame: a clip of one frame that retargets and exports. */
  CHECK_STATUS(poise_clip_load(ctx, POISE_TEST_DATA "/cmu_01_01_one_frame.bvh", NULL, &clip), POISE_OK);
  ci.struct_size = sizeof ci;
  CHECK_STATUS(poise_clip_get_info(clip, &ci), POISE_OK);
  CHECK(ci.frame_count == 1);
  CHECK_STATUS(poise_clip_export_gltf(clip, POISE_TEST_OUT "/conformance_one_frame.glb", NULL), POISE_OK);
  CHECK_STATUS(poise_clip_destroy(clip), POISE_OK);
  /* A NaN key, a skeleton without animation: each its own status, naming the problem. */
  CHECK_STATUS(poise_clip_load(ctx, POISE_TEST_DATA "/cmu_01_01_nan_key.bvh", NULL, &clip), POISE_ERROR_IMPORT_FAILED);
  CHECK(strstr(poise_last_error(ctx), "Hips") != NULL && strstr(poise_last_error(ctx), "non-finite") != NULL);
  CHECK(clip == NULL);
  CHECK_STATUS(poise_clip_load(ctx, POISE_TEST_DATA "/cmu_skeleton_no_animation.glb", NULL, &clip),
               POISE_ERROR_NO_ANIMATION);
  CHECK(strstr(poise_last_error(ctx), "no animation") != NULL);
  /* Truncated bytes from memory. */
  bytes = (char*)malloc((size_t)n);
  f = fopen(default_clip(), "rb");
  if (bytes && f && fread(bytes, 1, (size_t)n, f) == (size_t)n) {
    CHECK_STATUS(poise_clip_load_memory(ctx, bytes, (size_t)n / 3, "bvh", NULL, &clip), POISE_ERROR_IMPORT_FAILED);
    CHECK_STATUS(poise_clip_load_memory(ctx, bytes, (size_t)n, "bvh", NULL, &clip), POISE_OK);
    CHECK_STATUS(poise_clip_destroy(clip), POISE_OK);
  } else {
    CHECK(0);
  }
  if (f) fclose(f);
  free(bytes);
}

static void test_bone_maps_and_export(poise_context* ctx) {
  poise_clip* clip = NULL;
  poise_clip* again = NULL;
  poise_import_def def;
  poise_link_bones lb;
  poise_clip_info ci;
  poise_export_def ex;
  const char* json = NULL;
  const char* out = POISE_TEST_OUT "/conformance_reference.glb";
  long input_size = file_size(default_clip());

  CHECK_STATUS(poise_clip_load(ctx, default_clip(), NULL, &clip), POISE_OK);
  if (!clip) return;
  lb.struct_size = sizeof lb;
  CHECK_STATUS(poise_clip_get_link_bones(clip, 7, &lb), POISE_OK);
  CHECK(strcmp(lb.link_name, "upper_arm_l") == 0 && strcmp(lb.joint, "LeftArm") == 0 && lb.joint_bone > 0);
  CHECK_STATUS(poise_clip_get_link_bones(clip, 5, &lb), POISE_OK);
  CHECK(strcmp(lb.end, "EndSite_Head") == 0 && lb.toward_bone == -1);
  CHECK_STATUS(poise_clip_get_link_bones(clip, 20, &lb), POISE_ERROR_OUT_OF_RANGE);
  CHECK_STATUS(poise_clip_get_bone_map_json(clip, &json), POISE_OK);
  CHECK(json != NULL && strstr(json, "\"LeftArm\"") != NULL);

  /* The map written as a template and given back as a file maps the clip the same way. */
  CHECK_STATUS(poise_clip_write_bone_map(clip, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_clip_write_bone_map(clip, default_clip()), POISE_ERROR_IO); /* never over the input */
  CHECK(file_size(default_clip()) == input_size);
  CHECK_STATUS(poise_clip_write_bone_map(clip, POISE_TEST_OUT "/conformance_map.json"), POISE_OK);
  poise_import_def_default(&def);
  def.bone_map_file = POISE_TEST_OUT "/conformance_map.json";
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), &def, &again), POISE_OK);
  if (again) {
    size_t need = 0, need_again = 0;
    double *a, *b;
    CHECK_STATUS(poise_clip_get_reference(clip, NULL, 0, &need), POISE_OK);
    CHECK_STATUS(poise_clip_get_reference(again, NULL, 0, &need_again), POISE_OK);
    CHECK(need == need_again && need > 0);
    a = (double*)malloc(need * sizeof(double));
    b = (double*)malloc(need * sizeof(double));
    if (a && b && need == need_again) {
      CHECK_STATUS(poise_clip_get_reference(clip, a, need, NULL), POISE_OK);
      CHECK_STATUS(poise_clip_get_reference(again, b, need, NULL), POISE_OK);
      CHECK(memcmp(a, b, need * sizeof(double)) == 0);
    }
    free(a);
    free(b);
    CHECK_STATUS(poise_clip_destroy(again), POISE_OK);
  }
  /* A given mass wins over the stature; a stature outside 1.0-2.3 m warns (here the unit is
   * forced to 1.9 times CMU's, a 3 m figure). */
  poise_import_def_default(&def);
  def.total_mass = 80.0;
  def.unit_scale = 0.0254 / 0.45 * 1.9;
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), &def, &again), POISE_OK);
  if (again) {
    const char* warning = NULL;
    poise_rig_info big;
    big.struct_size = sizeof big;
    ci.struct_size = sizeof ci;
    CHECK_STATUS(poise_clip_get_info(again, &ci), POISE_OK);
    CHECK_STATUS(poise_clip_get_rig(again, &big), POISE_OK);
    CHECK(big.total_mass == 80.0 && ci.mass_from_stature == 0 && big.height > 2.3);
    CHECK(ci.warning_count == 1);
    CHECK_STATUS(poise_clip_get_warning(again, 0, &warning), POISE_OK);
    CHECK(warning != NULL && strstr(warning, "stature") != NULL && strstr(warning, "as given") != NULL);
    CHECK_STATUS(poise_clip_destroy(again), POISE_OK);
  }

  /* The map given back as JSON gives the same clip; broken maps get specific errors. */
  poise_import_def_default(&def);
  def.bone_map_json = json;
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), &def, &again), POISE_OK);
  ci.struct_size = sizeof ci;
  CHECK_STATUS(poise_clip_get_info(again, &ci), POISE_OK);
  CHECK(strcmp(ci.bone_map, "cmu_motionbuilder") == 0 && ci.frame_count == 108);
  CHECK_STATUS(poise_clip_destroy(again), POISE_OK);
  def.bone_map_json = "{\"links\": {";
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), &def, &again), POISE_ERROR_INVALID_ARGUMENT);
  CHECK(strstr(poise_last_error(ctx), "JSON") != NULL);
  def.bone_map_json = "{\"preset\": \"mixamo\"}";
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), &def, &again), POISE_ERROR_NOT_HUMANOID);
  CHECK(strstr(poise_last_error(ctx), "Spine2") != NULL);
  def.bone_map_json = "{\"preset\": \"cmu_motionbuilder\", \"links\": {\"hand_l\": \"NoSuchBone\"}}";
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), &def, &again), POISE_ERROR_NOT_HUMANOID);
  CHECK(strstr(poise_last_error(ctx), "NoSuchBone") != NULL);
  def.bone_map_json = NULL;
  def.bone_map_file = "/no/such/map.json";
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), &def, &again), POISE_ERROR_FILE_NOT_FOUND);
  def.bone_map_json = "{}";
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), &def, &again), POISE_ERROR_INVALID_ARGUMENT);
  /* A caller built against the first layout (no bone map fields) still works. */
  poise_import_def_default(&def);
  def.struct_size = 40;
  def.bone_map_file = "garbage that must not be read";
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), &def, &again), POISE_OK);
  CHECK_STATUS(poise_clip_destroy(again), POISE_OK);

  /* Export: written, re-importable; never over the input; bad paths are IO errors. */
  CHECK_STATUS(poise_clip_export_gltf(clip, NULL, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_clip_export_gltf(NULL, out, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_clip_export_gltf(clip, out, NULL), POISE_OK);
  /* glTF binary under another format's name would fool the next tool: refused, nothing written. */
  remove(POISE_TEST_OUT "/conformance_export.fbx");
  CHECK_STATUS(poise_clip_export_gltf(clip, POISE_TEST_OUT "/conformance_export.fbx", NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "does not end in .glb");
  CHECK(fopen(POISE_TEST_OUT "/conformance_export.fbx", "rb") == NULL);
  CHECK_STATUS(poise_clip_export_gltf(clip, POISE_TEST_OUT "/conformance_export.gltf", NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_clip_export_gltf(clip, POISE_TEST_OUT "/conformance_export", NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_clip_export_gltf(clip, POISE_TEST_OUT "/Conformance_Export.GLB", NULL), POISE_OK);
  CHECK(file_starts_with(out, "glTF"));
  /* poise_clip_export: the format the extension names; anything else refused, nothing written. */
  remove(POISE_TEST_OUT "/conformance_export.fbx");
  CHECK_STATUS(poise_clip_export(clip, POISE_TEST_OUT "/conformance_export.fbx", NULL), POISE_OK);
  CHECK(file_starts_with(POISE_TEST_OUT "/conformance_export.fbx", "Kaydara "));
  CHECK_STATUS(poise_clip_export(clip, POISE_TEST_OUT "/Conformance_Export.BVH", NULL), POISE_OK);
  CHECK(file_starts_with(POISE_TEST_OUT "/Conformance_Export.BVH", "HIERARCH"));
  CHECK_STATUS(poise_clip_export(clip, POISE_TEST_OUT "/conformance_export2.glb", NULL), POISE_OK);
  CHECK(file_starts_with(POISE_TEST_OUT "/conformance_export2.glb", "glTF"));
  remove(POISE_TEST_OUT "/conformance_export.gltf");
  CHECK_STATUS(poise_clip_export(clip, POISE_TEST_OUT "/conformance_export.gltf", NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, ".glb, .fbx or .bvh");
  CHECK(fopen(POISE_TEST_OUT "/conformance_export.gltf", "rb") == NULL);
  CHECK_STATUS(poise_clip_export(clip, POISE_TEST_OUT "/conformance_export", NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_clip_export(clip, NULL, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_clip_export(NULL, out, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_clip_export(clip, default_clip(), NULL), POISE_ERROR_IO);
  CHECK_STATUS(poise_clip_export_gltf(clip, default_clip(), NULL), POISE_ERROR_IO);
  CHECK(strstr(poise_last_error(ctx), "input") != NULL);
  CHECK(file_size(default_clip()) == input_size);
  CHECK_STATUS(poise_clip_export_gltf(clip, "/no/such/dir/out.glb", NULL), POISE_ERROR_IO);
  poise_export_def_default(&ex);
  ex.struct_size = 4;
  CHECK_STATUS(poise_clip_export_gltf(clip, out, &ex), POISE_ERROR_STRUCT_SIZE);
  poise_export_def_default(&ex);
  ex.result = (const poise_result*)(size_t)0x5550u;
  CHECK_STATUS(poise_clip_export_gltf(clip, out, &ex), POISE_ERROR_INVALID_HANDLE);
  /* Since 0.3: units and root motion; bad values refused; a 0.2 caller's 32 bytes still work. */
  poise_export_def_default(&ex);
  CHECK(ex.keep_units == 0 && ex.root_motion == POISE_ROOT_MOTION_HIPS);
  ex.root_motion = 3;
  CHECK_STATUS(poise_clip_export_gltf(clip, out, &ex), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "root_motion");
  ex.root_motion = POISE_ROOT_MOTION_ROOT_BONE;
  ex.keep_units = 2;
  CHECK_STATUS(poise_clip_export_gltf(clip, out, &ex), POISE_ERROR_INVALID_ARGUMENT);
  ex.keep_units = 1;
  CHECK_STATUS(poise_clip_export_gltf(clip, POISE_TEST_OUT "/conformance_root_bone.glb", &ex), POISE_OK);
  ex.root_motion = POISE_ROOT_MOTION_IN_PLACE;
  ex.keep_units = 0;
  CHECK_STATUS(poise_clip_export_gltf(clip, POISE_TEST_OUT "/conformance_in_place.glb", &ex), POISE_OK);
  poise_export_def_default(&ex);
  ex.struct_size = 32;
  ex.root_motion = 99; /* beyond a 0.2 struct: not read */
  CHECK_STATUS(poise_clip_export_gltf(clip, out, &ex), POISE_OK);
  poise_export_def_default(&ex);
  ex.rig_skeleton = 1;
  CHECK_STATUS(poise_clip_export_gltf(clip, POISE_TEST_OUT "/conformance_rig.glb", &ex), POISE_OK);
  CHECK(file_starts_with(POISE_TEST_OUT "/conformance_rig.glb", "glTF"));
  CHECK_STATUS(poise_clip_export_gltf(clip, default_clip(), &ex), POISE_ERROR_IO);
  CHECK_STATUS(poise_clip_load(ctx, out, NULL, &again), POISE_OK);
  CHECK_STATUS(poise_clip_get_info(again, &ci), POISE_OK);
  CHECK(ci.frame_count == 108 && strcmp(ci.bone_map, "cmu_motionbuilder") == 0 && strcmp(ci.unit_name, "m (glTF)") == 0);
  CHECK_STATUS(poise_clip_destroy(again), POISE_OK);
  CHECK_STATUS(poise_clip_destroy(clip), POISE_OK);
}

static void test_context_owns_clips(void) {
  poise_context* ctx = NULL;
  poise_clip* clip = NULL;
  poise_clip_info info;
  poise_context_def def;
  poise_context_def_default(&def);
  def.log_level = POISE_LOG_DEBUG;
  def.log_callback = count_log;
  def.log_user_data = &g_log_calls;
  CHECK_STATUS(poise_context_create(&def, &ctx), POISE_OK);
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), NULL, &clip), POISE_OK);
  CHECK(g_log_calls > 0);
  CHECK_STATUS(poise_context_destroy(ctx), POISE_OK);
  info.struct_size = sizeof info;
  CHECK_STATUS(poise_clip_get_info(clip, &info), POISE_ERROR_INVALID_HANDLE); /* died with its context */
  CHECK_STATUS(poise_clip_destroy(clip), POISE_ERROR_INVALID_HANDLE);
}


/* Messages go to the log callback too, at level ERROR, with the same text. */
static char g_logged_error[512];
static int g_logged_above_error = 0;
static void record_log(void* user, int32_t level, const char* message) {
  (void)user;
  if (level == POISE_LOG_ERROR) {
    strncpy(g_logged_error, message, sizeof g_logged_error - 1);
    g_logged_error[sizeof g_logged_error - 1] = '\0';
  } else {
    ++g_logged_above_error;
  }
}

static void test_context_more(void) {
  poise_context* ctx = NULL;
  poise_context_def def;
  poise_clip* clip = NULL;

  /* Before 1.0 another minor is another ABI (CHANGES.md): only this minor fits. */
  CHECK_STATUS(poise_check_version(POISE_MAKE_VERSION(POISE_VERSION_MAJOR, POISE_VERSION_MINOR, 7)), POISE_OK);
  CHECK_STATUS(poise_check_version(POISE_MAKE_VERSION(0, 1, 0)), POISE_ERROR_VERSION_MISMATCH);
  CHECK(poise_version_string() != NULL);
  CHECK(strcmp(poise_status_name(POISE_OK), "POISE_OK") == 0);
  CHECK(strcmp(poise_status_name(-99999), "POISE_ERROR_UNKNOWN") == 0);

  /* One byte short of the first published layout, and a negative level. */
  poise_context_def_default(&def);
  def.struct_size = (uint32_t)offsetof(poise_context_def, import_isolation) - 1;
  CHECK_STATUS(poise_context_create(&def, &ctx), POISE_ERROR_STRUCT_SIZE);
  CHECK_MESSAGE(NULL, "poise_context_create");
  poise_context_def_default(&def);
  def.log_level = -1;
  CHECK_STATUS(poise_context_create(&def, &ctx), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(NULL, "log_level");
  CHECK(ctx == NULL);

  /* log_level ERROR: only errors reach the callback, with the text poise_last_error gives. */
  poise_context_def_default(&def);
  def.log_level = POISE_LOG_ERROR;
  def.log_callback = record_log;
  CHECK_STATUS(poise_context_create(&def, &ctx), POISE_OK);
  if (!ctx) return;
  g_logged_error[0] = '\0';
  CHECK_STATUS(poise_clip_load(ctx, "/no/such/file.bvh", NULL, &clip), POISE_ERROR_FILE_NOT_FOUND);
  CHECK(strcmp(g_logged_error, poise_last_error(ctx)) == 0);
  CHECK_MESSAGE(ctx, "poise_clip_load");
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), NULL, &clip), POISE_OK);
  CHECK(g_logged_above_error == 0);
  /* A failure on one context leaves another context's message alone. */
  {
    poise_context* other = NULL;
    CHECK_STATUS(poise_context_create(NULL, &other), POISE_OK);
    CHECK_STATUS(poise_clip_get_link(clip, 99, NULL), POISE_ERROR_INVALID_ARGUMENT);
    CHECK(poise_last_error(other)[0] == '\0');
    CHECK_STATUS(poise_context_destroy(other), POISE_OK);
    /* A destroyed context's message falls back to this thread's: never NULL. */
    CHECK(poise_last_error(other) != NULL);
  }
  CHECK_STATUS(poise_context_destroy(ctx), POISE_OK);
  /* Every handle of a destroyed context is stale, including for destroy. */
  CHECK_STATUS(poise_clip_destroy(clip), POISE_ERROR_INVALID_HANDLE);
  CHECK_MESSAGE(NULL, "poise_clip_destroy");
}

static unsigned char* read_file(const char* path, size_t* size) {
  FILE* f = fopen(path, "rb");
  unsigned char* data;
  long n;
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  n = ftell(f);
  fseek(f, 0, SEEK_SET);
  data = (unsigned char*)malloc((size_t)n);
  if (data && fread(data, 1, (size_t)n, f) != (size_t)n) {
    free(data);
    data = NULL;
  }
  fclose(f);
  *size = (size_t)n;
  return data;
}

static int file_contains(const char* path, const char* needle) {
  size_t size = 0;
  unsigned char* data = read_file(path, &size);
  int found = 0;
  if (data) {
    unsigned char* grown = (unsigned char*)realloc(data, size + 1);
    if (grown) {
      grown[size] = 0;
      found = strstr((const char*)grown, needle) != NULL;
      data = grown;
    }
    free(data);
  }
  return found;
}

static int write_file(const char* path, const unsigned char* data, size_t size) {
  FILE* f = fopen(path, "wb");
  size_t n;
  if (!f) return 0;
  n = fwrite(data, 1, size, f);
  return fclose(f) == 0 && n == size;
}

/* Byte for byte what it was. */
static int file_equals(const char* path, const unsigned char* data, size_t size) {
  size_t n = 0;
  unsigned char* now = read_file(path, &n);
  int same = now && n == size && memcmp(now, data, size) == 0;
  free(now);
  return same;
}

/* No writer replaces an input of the job: the clip's file (alive or destroyed), the report a
 * result was read from and the source that report names, by any path that reaches them. */
static void test_writers_never_replace_inputs(poise_context* ctx) {
  const char* take = POISE_TEST_OUT "/guard_take.bvh";
  const char* aliases[3] = {POISE_TEST_OUT "/guard_take.bvh", POISE_TEST_OUT "/./guard_take.bvh",
                            POISE_TEST_OUT "/../test_out/guard_take.bvh"};
  const char* report = POISE_TEST_OUT "/guard_take.report.json";
  unsigned char* original;
  unsigned char* report_bytes;
  size_t size = 0, report_size = 0;
  poise_clip* clip = NULL;
  poise_result* result = NULL;
  poise_result* loaded = NULL;
  poise_cleanup_def def;
  poise_export_def ex;
  int i;

  original = read_file(default_clip(), &size);
  CHECK(original != NULL && write_file(take, original, size));
  CHECK_STATUS(poise_clip_load(ctx, take, NULL, &clip), POISE_OK);
  if (!clip || !original) return;
  for (i = 0; i < 3; ++i) {
    CHECK_STATUS(poise_clip_check_output(clip, aliases[i]), POISE_ERROR_IO);
    CHECK_MESSAGE(ctx, "it is the input file");
    CHECK_STATUS(poise_clip_write_report(clip, aliases[i]), POISE_ERROR_IO);
  }
  CHECK_STATUS(poise_clip_check_output(clip, report), POISE_OK);
  CHECK_STATUS(poise_clip_check_output(clip, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_clip_check_output(NULL, report), POISE_ERROR_INVALID_ARGUMENT);

  poise_cleanup_def_default(&def);
  def.range_end = 0.2;
  def.settings.max_iterations = 2; /* any result will do: the writers are under test */
  poise_clip_clean(clip, &def, &result);
  CHECK(result != NULL);
  if (!result) {
    poise_clip_destroy(clip);
    free(original);
    return;
  }
  poise_export_def_default(&ex);
  ex.result = result;
  for (i = 0; i < 3; ++i) {
    CHECK_STATUS(poise_result_write_report(result, aliases[i]), POISE_ERROR_IO);
    CHECK_MESSAGE(ctx, "poise_result_write_report");
    CHECK_STATUS(poise_result_write_html(result, aliases[i], NULL), POISE_ERROR_IO);
    CHECK_STATUS(poise_clip_export_gltf(clip, aliases[i], &ex), POISE_ERROR_IO);
  }
  CHECK_STATUS(poise_clip_destroy(clip), POISE_OK);
  for (i = 0; i < 3; ++i) CHECK_STATUS(poise_result_write_report(result, aliases[i]), POISE_ERROR_IO);
  CHECK_STATUS(poise_result_write_report(result, report), POISE_OK);
  CHECK_STATUS(poise_result_destroy(result), POISE_OK);

  report_bytes = read_file(report, &report_size);
  CHECK_STATUS(poise_result_load_report(ctx, report, &loaded), POISE_OK);
  if (loaded) {
    for (i = 0; i < 3; ++i) {
      CHECK_STATUS(poise_result_write_report(loaded, aliases[i]), POISE_ERROR_IO);
      CHECK_STATUS(poise_result_write_html(loaded, aliases[i], NULL), POISE_ERROR_IO);
    }
    CHECK_STATUS(poise_result_write_report(loaded, report), POISE_ERROR_IO);
    CHECK_MESSAGE(ctx, "guard_take.report.json");
    CHECK_STATUS(poise_result_write_report(loaded, POISE_TEST_OUT "/./guard_take.report.json"), POISE_ERROR_IO);
    CHECK_STATUS(poise_result_write_html(loaded, report, NULL), POISE_ERROR_IO);
    CHECK_STATUS(poise_result_destroy(loaded), POISE_OK);
  }
  CHECK(file_equals(take, original, size));
  CHECK(report_bytes != NULL && file_equals(report, report_bytes, report_size));
  free(report_bytes);
  free(original);
}

/* Bullet ragdoll validation: defaults, refusals, the three runs, the curve, and a result read
 * back from its report giving the same numbers. */
static void test_validation(poise_context* ctx) {
  poise_clip* clip = NULL;
  poise_result* result = NULL;
  poise_result* loaded = NULL;
  poise_cleanup_def def;
  poise_validate_def vd;
  poise_validation_info vi, again, tr;
  poise_result_info info;
  size_t n = 0;
  double curve[64];
  int i;
  const char* report = POISE_TEST_OUT "/conformance_validated.json";
  const char* clip_report = POISE_TEST_OUT "/conformance_retarget.json";

  CHECK_STATUS(poise_clip_load(ctx, default_clip(), NULL, &clip), POISE_OK);
  if (!clip) return;
  poise_validate_def_default(NULL);
  poise_validate_def_default(&vd);
  CHECK(vd.struct_size == sizeof vd && vd.substeps == 8 && vd.cycles == 5 && vd.self_collision == 1);
  CHECK(vd.pd_frequency_hz > 0.0 && vd.pd_damping_ratio > 0.0 && vd.solver_iterations > 0);
  CHECK(vd.controller == POISE_CONTROLLER_PD); /* 0.2's behaviour stays the default */

  poise_cleanup_def_default(&def);
  def.range_end = 0.2; /* 13 frames, a few iterations: a motion with torques to play */
  def.settings.max_iterations = 5;
  CHECK(poise_clip_clean(clip, &def, &result) == POISE_ERROR_SOLVER_FAILED);
  if (!result) return;
  vi.struct_size = sizeof vi;
  CHECK_STATUS(poise_result_get_tracking_curve(result, POISE_RAGDOLL_INPUT_PD, NULL, 0, &n),
               POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "not validated");
  CHECK_STATUS(poise_result_validate(NULL, &vd, &vi), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_result_validate((poise_result*)(size_t)0x9990u, &vd, &vi), POISE_ERROR_INVALID_HANDLE);
  CHECK_STATUS(poise_result_validate((poise_result*)(void*)clip, &vd, &vi), POISE_ERROR_INVALID_HANDLE);
  vd.struct_size = 4;
  CHECK_STATUS(poise_result_validate(result, &vd, &vi), POISE_ERROR_STRUCT_SIZE);
  poise_validate_def_default(&vd);
  vd.substeps = 0;
  CHECK_STATUS(poise_result_validate(result, &vd, &vi), POISE_ERROR_INVALID_ARGUMENT);
  poise_validate_def_default(&vd);
  vd.pd_frequency_hz = -1.0;
  CHECK_STATUS(poise_result_validate(result, &vd, &vi), POISE_ERROR_INVALID_ARGUMENT);
  poise_validate_def_default(&vd);
  vd.self_collision = 2;
  CHECK_STATUS(poise_result_validate(result, &vd, &vi), POISE_ERROR_INVALID_ARGUMENT);
  poise_validate_def_default(&vd);
  vi.struct_size = 3;
  CHECK_STATUS(poise_result_validate(result, &vd, &vi), POISE_ERROR_STRUCT_SIZE);
  vi.struct_size = sizeof vi;

  CHECK_STATUS(poise_result_validate(result, &vd, &vi), POISE_OK);
  CHECK(vi.runs[POISE_RAGDOLL_CLEANED_FF].played == 1 && vi.runs[POISE_RAGDOLL_CLEANED_FF].feedforward == 1);
  CHECK(vi.runs[POISE_RAGDOLL_CLEANED_PD].played == 1 && vi.runs[POISE_RAGDOLL_CLEANED_PD].feedforward == 0);
  CHECK(vi.runs[POISE_RAGDOLL_INPUT_PD].played == 1 && vi.runs[POISE_RAGDOLL_INPUT_PD].feedforward == 0);
  for (i = 0; i < 3; ++i) {
    CHECK(vi.runs[i].frames == 12); /* frames 1..12: an open motion's ends have no dynamics */
    CHECK(vi.runs[i].tracking_rms_mm >= 0.0 && vi.runs[i].tracking_rms_mm <= vi.runs[i].tracking_max_mm);
    CHECK(vi.runs[i].fell ? vi.runs[i].fell_at_s >= 0.0 : vi.runs[i].fell_at_s == -1.0);
  }
  CHECK_STATUS(poise_result_validate(result, NULL, NULL), POISE_OK); /* defaults, no info wanted */
  CHECK_STATUS(poise_result_get_tracking_curve(result, POISE_RAGDOLL_CLEANED_FF, NULL, 0, &n), POISE_OK);
  CHECK(n == 12);
  CHECK_STATUS(poise_result_get_tracking_curve(result, POISE_RAGDOLL_CLEANED_FF, curve, n - 1, NULL),
               POISE_ERROR_BUFFER_TOO_SMALL);
  CHECK_STATUS(poise_result_get_tracking_curve(result, POISE_RAGDOLL_CLEANED_FF, curve, 64, NULL), POISE_OK);
  CHECK(curve[0] >= 0.0 && curve[0] <= vi.runs[POISE_RAGDOLL_CLEANED_FF].tracking_max_mm);
  CHECK_STATUS(poise_result_get_tracking_curve(result, 3, curve, 64, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_result_get_tracking_curve(result, -1, curve, 64, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK(vi.tracking_runs[0].played == 0 && vi.tracking_runs[1].played == 0);

  /* The tracking controller (0.3): two more runs; an unknown controller is refused; a 0.2-sized
   * def (no controller field) and info (no tracking runs) still work, as PD. */
  poise_validate_def_default(&vd);
  vd.controller = 7;
  CHECK_STATUS(poise_result_validate(result, &vd, &vi), POISE_ERROR_INVALID_ARGUMENT);
  vd.controller = POISE_CONTROLLER_TRACKING;
  vd.struct_size = (uint32_t)offsetof(poise_validate_def, controller);
  memset(&tr, 0xab, sizeof tr);
  tr.struct_size = (uint32_t)offsetof(poise_validation_info, tracking_runs);
  CHECK_STATUS(poise_result_validate(result, &vd, &tr), POISE_OK);
  CHECK(tr.runs[POISE_RAGDOLL_CLEANED_FF].played == 1);
  CHECK(tr.tracking_runs[0].played == (int32_t)0xabababab); /* beyond the caller's struct: untouched */
  CHECK_STATUS(poise_result_get_tracking_curve(result, POISE_RAGDOLL_CLEANED_TRACKING, curve, 64, NULL),
               POISE_ERROR_INVALID_ARGUMENT); /* the short def read as PD */
  poise_validate_def_default(&vd);
  vd.controller = POISE_CONTROLLER_TRACKING;
  tr.struct_size = sizeof tr;
  CHECK_STATUS(poise_result_validate(result, &vd, &tr), POISE_OK);
  for (i = 0; i < 2; ++i) {
    CHECK(tr.tracking_runs[i].played == 1 && tr.tracking_runs[i].frames == 12);
    CHECK(tr.tracking_runs[i].tracking_rms_mm >= 0.0 &&
          tr.tracking_runs[i].tracking_rms_mm <= tr.tracking_runs[i].tracking_max_mm);
  }
  CHECK(tr.tracking_runs[POISE_RAGDOLL_CLEANED_TRACKING - 3].feedforward == 1);
  CHECK_STATUS(poise_result_get_tracking_curve(result, POISE_RAGDOLL_INPUT_TRACKING, curve, 64, &n), POISE_OK);
  CHECK(n == 12);
  CHECK_STATUS(poise_result_get_tracking_curve(result, 5, curve, 64, NULL), POISE_ERROR_INVALID_ARGUMENT);
  poise_validate_def_default(&vd);

  /* The report gains "bullet"; read back, it plays the same. */
  CHECK_STATUS(poise_result_write_report(result, report), POISE_OK);
  CHECK(file_contains(report, "\"bullet\"") && file_contains(report, "\"cleaned_ff\""));
  CHECK_STATUS(poise_result_load_report(NULL, report, &loaded), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_result_load_report(ctx, NULL, &loaded), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_result_load_report(ctx, report, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_result_load_report(ctx, "/no/such/report.json", &loaded), POISE_ERROR_FILE_NOT_FOUND);
  CHECK(loaded == NULL);
  CHECK_STATUS(poise_clip_write_report(clip, clip_report), POISE_OK);
  CHECK_STATUS(poise_result_load_report(ctx, clip_report, &loaded), POISE_ERROR_IMPORT_FAILED);
  CHECK(loaded == NULL);
  CHECK_STATUS(poise_result_load_report(ctx, default_clip(), &loaded), POISE_ERROR_IMPORT_FAILED); /* not JSON */
  CHECK_STATUS(poise_result_load_report(ctx, report, &loaded), POISE_OK);
  if (loaded) {
    info.struct_size = sizeof info;
    CHECK_STATUS(poise_result_get_info(loaded, &info), POISE_OK);
    CHECK(info.frame_count == 13 && info.solved == 0);
    again.struct_size = sizeof again;
    CHECK_STATUS(poise_result_validate(loaded, &vd, &again), POISE_OK);
    for (i = 0; i < 3; ++i) {
      double d = again.runs[i].tracking_rms_mm - vi.runs[i].tracking_rms_mm;
      CHECK(again.runs[i].frames == vi.runs[i].frames);
      CHECK(d < 1.0 && d > -1.0); /* the report's 9 digits, amplified a little by Bullet's contact solver */
    }
    CHECK_STATUS(poise_result_destroy(loaded), POISE_OK);
  }
  CHECK_STATUS(poise_result_destroy(result), POISE_OK);
  CHECK_STATUS(poise_result_validate(result, &vd, &vi), POISE_ERROR_INVALID_HANDLE);

  /* The raw input alone: the cleaned runs are not played. */
  CHECK_STATUS(poise_clip_validate(NULL, &vd, &vi), POISE_ERROR_INVALID_ARGUMENT);
  vd.cycles = 0;
  CHECK_STATUS(poise_clip_validate(clip, &vd, &vi), POISE_ERROR_INVALID_ARGUMENT);
  poise_validate_def_default(&vd);
  CHECK_STATUS(poise_clip_validate(clip, &vd, &vi), POISE_OK);
  CHECK(vi.runs[POISE_RAGDOLL_INPUT_PD].played == 1 && vi.runs[POISE_RAGDOLL_CLEANED_FF].played == 0);
  CHECK(vi.runs[POISE_RAGDOLL_INPUT_PD].frames > 100);
  CHECK_STATUS(poise_clip_write_report(clip, clip_report), POISE_OK);
  CHECK(file_contains(clip_report, "\"input_pd\""));
  CHECK_STATUS(poise_clip_destroy(clip), POISE_OK);
}

static void test_clip_load_more(poise_context* ctx) {
  poise_clip* clip = (poise_clip*)1;
  poise_clip* from_memory = NULL;
  poise_import_def def;
  poise_clip_info a, b;
  size_t size = 0;
  unsigned char* data = read_file(default_clip(), &size);
  CHECK(data != NULL);
  if (!data) return;

  /* From memory: argument errors, each named. */
  CHECK_STATUS(poise_clip_load_memory(NULL, data, size, "bvh", NULL, &clip), POISE_ERROR_INVALID_ARGUMENT);
  CHECK(clip == NULL);
  CHECK_MESSAGE(NULL, "poise_clip_load_memory: ctx is NULL");
  CHECK_STATUS(poise_clip_load_memory((poise_context*)(size_t)0x4560u, data, size, "bvh", NULL, &clip),
               POISE_ERROR_INVALID_HANDLE);
  CHECK_STATUS(poise_clip_load_memory(ctx, data, size, "bvh", NULL, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "poise_clip_load_memory: out is NULL");
  CHECK_STATUS(poise_clip_load_memory(ctx, data, 0, "bvh", NULL, &clip), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "poise_clip_load_memory");
  {
    static const unsigned char noise[64] = {0x00, 0xff, 0x13, 0x37};
    CHECK_STATUS(poise_clip_load_memory(ctx, noise, sizeof noise, "bvh", NULL, &clip), POISE_ERROR_IMPORT_FAILED);
    CHECK_MESSAGE(ctx, "poise_clip_load_memory");
    CHECK(clip == NULL);
  }
  poise_import_def_default(&def);
  def.struct_size = sizeof def + 4;
  CHECK_STATUS(poise_clip_load_memory(ctx, data, size, "bvh", &def, &clip), POISE_ERROR_STRUCT_SIZE);
  CHECK_MESSAGE(ctx, "poise_clip_load_memory: def->struct_size");

  /* Import options out of range are refused before any work, each by name. */
  poise_import_def_default(NULL); /* ignored, no crash */
  poise_import_def_default(&def);
  CHECK(def.struct_size == sizeof def && def.sample_rate == 60.0 && def.total_mass == 0.0);
  def.sample_rate = 0.0;
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), &def, &clip), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "poise_clip_load");
  poise_import_def_default(&def);
  def.total_mass = strtod("nan", NULL);
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), &def, &clip), POISE_ERROR_INVALID_ARGUMENT);
  poise_import_def_default(&def);
  def.unit_scale = -1.0;
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), &def, &clip), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "unit_scale");
  poise_import_def_default(&def);
  def.animation_index = 1; /* a BVH holds one animation */
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), &def, &clip), POISE_ERROR_NO_ANIMATION);
  CHECK_MESSAGE(ctx, "poise_clip_load");
  def.animation_index = -1;
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), &def, &clip), POISE_ERROR_NO_ANIMATION);
  CHECK(clip == NULL);

  /* The same bytes from memory and from the file give the same clip. */
  CHECK_STATUS(poise_clip_load_memory(ctx, data, size, "bvh", NULL, &from_memory), POISE_OK);
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), NULL, &clip), POISE_OK);
  free(data); /* the buffer is read during the call only */
  a.struct_size = sizeof a;
  b.struct_size = sizeof b;
  CHECK_STATUS(poise_clip_get_info(clip, &a), POISE_OK);
  CHECK_STATUS(poise_clip_get_info(from_memory, &b), POISE_OK);
  CHECK(a.frame_count == b.frame_count && a.retarget_rms_mm == b.retarget_rms_mm && a.unit_scale == b.unit_scale);
  CHECK(strcmp(a.bone_map, b.bone_map) == 0);
  CHECK_STATUS(poise_clip_destroy(from_memory), POISE_OK);
  CHECK_STATUS(poise_clip_destroy(clip), POISE_OK);
}

/* Every clip query: NULL handle, forged handle, wrong-type handle, stale handle, NULL
 * output, bad struct_size; each error names the function. */
static void test_clip_queries_refuse_bad_arguments(poise_context* ctx) {
  poise_clip* clip = NULL;
  poise_clip* forged = (poise_clip*)(size_t)0xabc0u;
  const poise_clip* not_a_clip = (const poise_clip*)(const void*)ctx;
  poise_clip_info info;
  poise_rig_info rig;
  poise_link_info link;
  poise_contact_info contact;
  const char* name = "untouched";
  double value = 0.0;
  size_t need = 0;
  const poise_clip* bad[3];
  poise_status expected[3] = {POISE_ERROR_INVALID_ARGUMENT, POISE_ERROR_INVALID_HANDLE, POISE_ERROR_INVALID_HANDLE};
  int i;

  bad[0] = NULL;
  bad[1] = forged;
  bad[2] = not_a_clip;
  info.struct_size = sizeof info;
  rig.struct_size = sizeof rig;
  link.struct_size = sizeof link;
  contact.struct_size = sizeof contact;
  for (i = 0; i < 3; ++i) {
    CHECK_STATUS(poise_clip_get_info(bad[i], &info), expected[i]);
    CHECK_MESSAGE(NULL, "poise_clip_get_info");
    CHECK_STATUS(poise_clip_get_rig(bad[i], &rig), expected[i]);
    CHECK_MESSAGE(NULL, "poise_clip_get_rig");
    CHECK_STATUS(poise_clip_get_link(bad[i], 0, &link), expected[i]);
    CHECK_MESSAGE(NULL, "poise_clip_get_link");
    CHECK_STATUS(poise_clip_get_contact(bad[i], 0, &contact), expected[i]);
    CHECK_MESSAGE(NULL, "poise_clip_get_contact");
    CHECK_STATUS(poise_clip_get_reference(bad[i], NULL, 0, &need), expected[i]);
    CHECK_MESSAGE(NULL, "poise_clip_get_reference");
    CHECK_STATUS(poise_clip_get_unmapped_bone(bad[i], 0, &name), expected[i]);
    CHECK_MESSAGE(NULL, "poise_clip_get_unmapped_bone");
    CHECK_STATUS(poise_clip_write_report(bad[i], POISE_TEST_OUT "/never.json"), expected[i]);
    CHECK_MESSAGE(NULL, "poise_clip_write_report");
    CHECK_STATUS(poise_clip_clean((poise_clip*)bad[i], NULL, NULL), expected[i]);
    CHECK_MESSAGE(NULL, "poise_clip_clean");
  }
  CHECK(strcmp(name, "untouched") == 0);
  CHECK_STATUS(poise_clip_destroy(forged), POISE_ERROR_INVALID_HANDLE);
  CHECK_STATUS(poise_clip_destroy((poise_clip*)(void*)ctx), POISE_ERROR_INVALID_HANDLE); /* wrong type */
  CHECK_STATUS(poise_context_destroy((poise_context*)(void*)forged), POISE_ERROR_INVALID_HANDLE);

  CHECK_STATUS(poise_clip_load(ctx, default_clip(), NULL, &clip), POISE_OK);
  if (!clip) return;
  CHECK_STATUS(poise_clip_get_rig(clip, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "poise_clip_get_rig: info is NULL");
  CHECK_STATUS(poise_clip_get_link(clip, 0, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "poise_clip_get_link: info is NULL");
  CHECK_STATUS(poise_clip_get_contact(clip, 0, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "poise_clip_get_contact: info is NULL");
  CHECK_STATUS(poise_clip_get_contact(clip, -1, &contact), POISE_ERROR_OUT_OF_RANGE);
  CHECK_MESSAGE(ctx, "poise_clip_get_contact: contact -1");
  CHECK_STATUS(poise_clip_get_unmapped_bone(clip, -1, &name), POISE_ERROR_OUT_OF_RANGE);
  CHECK(name == NULL);
  CHECK_MESSAGE(ctx, "poise_clip_get_unmapped_bone");
  CHECK_STATUS(poise_clip_write_report(clip, ""), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "poise_clip_write_report: path");
  /* struct_size: zero, one short, one too many; the caller's struct is not written. */
  rig.struct_size = 0;
  CHECK_STATUS(poise_clip_get_rig(clip, &rig), POISE_ERROR_STRUCT_SIZE);
  rig.struct_size = sizeof rig - 1;
  rig.link_count = -7;
  CHECK_STATUS(poise_clip_get_rig(clip, &rig), POISE_ERROR_STRUCT_SIZE);
  CHECK(rig.link_count == -7);
  CHECK_MESSAGE(ctx, "poise_clip_get_rig: info->struct_size");
  contact.struct_size = sizeof contact + 1;
  CHECK_STATUS(poise_clip_get_contact(clip, 0, &contact), POISE_ERROR_STRUCT_SIZE);
  CHECK_MESSAGE(ctx, "poise_clip_get_contact");
  info.struct_size = sizeof info + 8;
  CHECK_STATUS(poise_clip_get_info(clip, &info), POISE_ERROR_STRUCT_SIZE);
  /* A buffer too small is refused and not written; NULL required is allowed. */
  CHECK_STATUS(poise_clip_get_reference(clip, NULL, 0, NULL), POISE_OK);
  value = 42.0;
  CHECK_STATUS(poise_clip_get_reference(clip, &value, 1, &need), POISE_ERROR_BUFFER_TOO_SMALL);
  CHECK(value == 42.0 && need == (size_t)108 * 20 * 7);
  CHECK_MESSAGE(ctx, "poise_clip_get_reference: capacity 1");
  /* A report that cannot be written leaves what was at the path alone. */
  {
    FILE* f = fopen(POISE_TEST_OUT "/conformance_keep.json", "wb");
    char text[16] = {0};
    CHECK(f != NULL);
    if (f) {
      fputs("keep me", f);
      fclose(f);
    }
    CHECK_STATUS(poise_clip_write_report(clip, POISE_TEST_OUT "/conformance_keep.json/x.json"), POISE_ERROR_IO);
    CHECK_STATUS(poise_clip_write_report(clip, POISE_TEST_OUT), POISE_ERROR_IO); /* a folder */
    f = fopen(POISE_TEST_OUT "/conformance_keep.json", "rb");
    if (f) {
      CHECK(fread(text, 1, sizeof text - 1, f) == 7);
      fclose(f);
    }
    CHECK(strcmp(text, "keep me") == 0);
    CHECK_STATUS(poise_clip_write_report(clip, POISE_TEST_OUT "/conformance_keep.json"), POISE_OK);
    f = fopen(POISE_TEST_OUT "/conformance_keep.json", "rb");
    if (f) {
      CHECK(fread(text, 1, 1, f) == 1 && text[0] == '{');
      fclose(f);
    }
  }

  /* Stale: after destroy, every query says so, and says which call. */
  CHECK_STATUS(poise_clip_destroy(clip), POISE_OK);
  rig.struct_size = sizeof rig;
  CHECK_STATUS(poise_clip_get_rig(clip, &rig), POISE_ERROR_INVALID_HANDLE);
  CHECK_MESSAGE(NULL, "poise_clip_get_rig: not a live clip handle");
  CHECK_STATUS(poise_clip_get_link(clip, 0, &link), POISE_ERROR_INVALID_HANDLE);
  CHECK_STATUS(poise_clip_get_contact(clip, 0, &contact), POISE_ERROR_INVALID_HANDLE);
  CHECK_STATUS(poise_clip_get_reference(clip, NULL, 0, &need), POISE_ERROR_INVALID_HANDLE);
  CHECK_STATUS(poise_clip_get_unmapped_bone(clip, 0, &name), POISE_ERROR_INVALID_HANDLE);
  CHECK_STATUS(poise_clip_write_report(clip, POISE_TEST_OUT "/never.json"), POISE_ERROR_INVALID_HANDLE);
  CHECK_STATUS(poise_clip_clean(clip, NULL, NULL), POISE_ERROR_INVALID_HANDLE);
}

/* Cleanup options that make no sense are refused before any solving, each by name. */
static void test_cleanup_options_refused(poise_context* ctx) {
  poise_clip* clip = NULL;
  poise_result* result = (poise_result*)1;
  poise_cleanup_def def;
  const double nan = strtod("nan", NULL);
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), NULL, &clip), POISE_OK);
  if (!clip) return;

#define REFUSE(field_assignment, text)                                           \
  do {                                                                           \
    poise_cleanup_def_default(&def);                                             \
    def.range_end = 0.1;                                                         \
    field_assignment;                                                            \
    CHECK_STATUS(poise_clip_clean(clip, &def, &result), POISE_ERROR_INVALID_ARGUMENT); \
    CHECK(result == NULL);                                                       \
    CHECK_MESSAGE(ctx, "poise_clip_clean");                                      \
    CHECK_MESSAGE(ctx, text);                                                    \
  } while (0)

  REFUSE(def.settings.method = -1, "method");
  REFUSE(def.settings.schedule_count = -1, "schedule_count");
  REFUSE((def.settings.schedule_count = 2, def.settings.schedule[0] = 1e5, def.settings.schedule[1] = -1.0), "schedule");
  REFUSE(def.settings.weights[POISE_WEIGHT_TORQUE] = -1.0, "weights");
  REFUSE(def.settings.weights[POISE_WEIGHT_COM_POSITION] = nan, "weights");
  REFUSE(def.settings.friction = nan, "friction");
  REFUSE(def.settings.friction = 0.0, "friction");
  REFUSE(def.settings.gravity[1] = nan, "gravity");
  REFUSE((def.cyclic = 1, def.offset_from_reference = 0, def.cyclic_yaw = nan), "cyclic offset");
  REFUSE(def.range_start = nan, "range");
  REFUSE((def.range_start = -1.0, def.range_end = 0.5), "outside the clip");
  REFUSE(def.settings.orientation_limit_deg = 0.0, "settings.orientation_limit_deg");
  REFUSE(def.settings.position_limit_m = -0.1, "settings.position_limit_m");
  REFUSE(def.settings.max_iterations = 0, "max_iterations");
  REFUSE(def.settings.max_seconds = -1.0, "max_seconds");
  REFUSE(def.settings.max_seconds = nan, "max_seconds");
  REFUSE(def.settings.tolerance = 0.0, "tolerance");
  REFUSE(def.settings.tolerance = 2.0, "tolerance");
  REFUSE(def.keep_ground = 2, "keep_ground");
  REFUSE(def.settings.unit_mass = -8.0, "settings.unit_mass");
#undef REFUSE

  poise_cleanup_def_default(&def);
  def.struct_size = sizeof def + 8;
  CHECK_STATUS(poise_clip_clean(clip, &def, &result), POISE_ERROR_STRUCT_SIZE);
  CHECK_MESSAGE(ctx, "poise_clip_clean: def->struct_size");
  def.struct_size = 368 - 8; /* shorter than the first layout (368 bytes), the minimum */
  CHECK_STATUS(poise_clip_clean(clip, &def, &result), POISE_ERROR_STRUCT_SIZE);
  CHECK_STATUS(poise_clip_destroy(clip), POISE_OK);
}

/* A tiny solve, read through every result call; then the result's handle rules. */
/* The HTML report of a result whose clip is already destroyed: its options refused, never
 * over the input file, and the page itself (or, in a build without three.js, UNAVAILABLE). */
/* One settings struct for every job, checked by the library: every weight of the list
 * (poise_weight_name) and every range is refused with a message naming the field, before
 * any solve, by cleanup, edit and transition alike. */
static void test_solve_settings(poise_context* ctx) {
  poise_clip* clip = NULL;
  poise_result* result = NULL;
  poise_cleanup_def def;
  poise_transition_def tdef;
  poise_solve_settings plain;
  char field[96];
  int i;
  CHECK(poise_weight_name(-1) == NULL && poise_weight_name(POISE_WEIGHT_COUNT) == NULL);
  CHECK(strcmp(poise_weight_name(POISE_WEIGHT_LINK_POSITION), "link_position") == 0);
  CHECK(strcmp(poise_weight_name(POISE_WEIGHT_GAP_ANGULAR_VELOCITY), "gap_angular_velocity") == 0);
  poise_solve_settings_default(NULL);
  poise_solve_settings_default(&plain);
  poise_cleanup_def_default(&def);
  CHECK(memcmp(&plain, &def.settings, sizeof plain) == 0); /* the cleanup's defaults */
  poise_transition_def_default(&tdef);
  CHECK(tdef.settings.weights[POISE_WEIGHT_KNEE_DIRECTION] == 1000.0);
  CHECK(tdef.settings.weights[POISE_WEIGHT_GAP_ANGULAR_VELOCITY] == 0.1);
  CHECK(tdef.settings.min_foot_separation_m == 0.12);
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), NULL, &clip), POISE_OK);
  if (!clip) return;
  for (i = 0; i < POISE_WEIGHT_COUNT; ++i) {
    const char* name = poise_weight_name(i);
    CHECK(name != NULL && plain.weights[i] >= 0.0);
    if (!name) continue;
    snprintf(field, sizeof field, "settings.weights.%s", name);
    poise_cleanup_def_default(&def);
    def.settings.weights[i] = -1.0;
    CHECK_STATUS(poise_clip_clean(clip, &def, &result), POISE_ERROR_INVALID_ARGUMENT);
    CHECK(result == NULL);
    CHECK_MESSAGE(ctx, field);
    poise_transition_def_default(&tdef);
    tdef.settings.weights[i] = NAN;
    CHECK_STATUS(poise_clip_transition(clip, clip, &tdef, &result), POISE_ERROR_INVALID_ARGUMENT);
    CHECK_MESSAGE(ctx, field);
  }
  {
    struct {
      const char* name;
      double* value;
      double bad;
    } ranges[] = {{"settings.friction", &def.settings.friction, 0.0},
                  {"settings.tolerance", &def.settings.tolerance, 2.0},
                  {"settings.max_seconds", &def.settings.max_seconds, -1.0},
                  {"settings.orientation_limit_deg", &def.settings.orientation_limit_deg, 0.0},
                  {"settings.position_limit_m", &def.settings.position_limit_m, -0.2},
                  {"settings.foot_velocity_height_m", &def.settings.foot_velocity_height_m, 0.0},
                  {"settings.min_foot_separation_m", &def.settings.min_foot_separation_m, 1.5},
                  {"settings.unit_mass", &def.settings.unit_mass, -1.0},
                  {"settings.schedule", &def.settings.schedule[0], -1e3}};
    for (i = 0; i < (int)(sizeof ranges / sizeof ranges[0]); ++i) {
      poise_cleanup_def_default(&def);
      def.settings.schedule_count = 1;
      def.settings.schedule[0] = 1e7;
      *ranges[i].value = ranges[i].bad;
      CHECK_STATUS(poise_clip_clean(clip, &def, &result), POISE_ERROR_INVALID_ARGUMENT);
      CHECK_MESSAGE(ctx, ranges[i].name);
    }
  }
  /* Past POISE_WEIGHT_COUNT the array is room for later versions' weights: not silently ignored. */
  poise_cleanup_def_default(&def);
  for (i = POISE_WEIGHT_COUNT; i < POISE_MAX_WEIGHTS; ++i) CHECK(def.settings.weights[i] == 0.0);
  def.settings.weights[POISE_WEIGHT_COUNT] = 1.0;
  CHECK_STATUS(poise_clip_clean(clip, &def, &result), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "is not a weight of this version");
  /* Transitions take friction and gravity now: a bad one is refused there too. */
  poise_transition_def_default(&tdef);
  tdef.settings.friction = -1.0;
  CHECK_STATUS(poise_clip_transition(clip, clip, &tdef, &result), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "settings.friction");
  poise_cleanup_def_default(&def);
  def.settings.max_iterations = 0;
  CHECK_STATUS(poise_clip_clean(clip, &def, &result), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "settings.max_iterations");
  def.settings.max_iterations = 3000;
  def.settings.schedule_count = POISE_MAX_SCHEDULE + 1;
  CHECK_STATUS(poise_clip_clean(clip, &def, &result), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "settings.schedule_count");
  poise_clip_destroy(clip);
}

static void test_result_html(const poise_result* result, poise_context* ctx) {
  poise_html_def def;
  char head[16] = {0};
  FILE* f;
  poise_html_def_default(&def);
  CHECK(def.struct_size == sizeof def && def.include_mesh == 1 && def.title == NULL);
  CHECK_STATUS(poise_result_write_html(result, "", NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "poise_result_write_html: path");
  def.struct_size = sizeof def + 8;
  CHECK_STATUS(poise_result_write_html(result, POISE_TEST_OUT "/never.html", &def), POISE_ERROR_STRUCT_SIZE);
  CHECK_MESSAGE(ctx, "poise_result_write_html: def->struct_size");
  poise_html_def_default(&def);
  def.include_mesh = 2;
  CHECK_STATUS(poise_result_write_html(result, POISE_TEST_OUT "/never.html", &def), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "include_mesh");
  def.include_mesh = 1;
  def.title = "conformance <test>";
  if (!poise_html_report_available()) {
    CHECK_STATUS(poise_result_write_html(result, POISE_TEST_OUT "/conformance.html", &def), POISE_ERROR_UNAVAILABLE);
    CHECK_MESSAGE(ctx, "three.js");
    return;
  }
  CHECK_STATUS(poise_result_write_html(result, default_clip(), &def), POISE_ERROR_IO);
  CHECK_MESSAGE(ctx, "input file");
  f = fopen(default_clip(), "rb");
  CHECK(f != NULL);
  if (f) {
    CHECK(fread(head, 1, 9, f) == 9 && strcmp(head, "HIERARCHY") == 0);
    fclose(f);
  }
  CHECK_STATUS(poise_result_write_html(result, "/no/such/dir/r.html", NULL), POISE_ERROR_IO);
  CHECK_STATUS(poise_result_write_html(result, POISE_TEST_OUT "/conformance.html", &def), POISE_OK);
  f = fopen(POISE_TEST_OUT "/conformance.html", "rb");
  CHECK(f != NULL);
  if (f) {
    memset(head, 0, sizeof head);
    CHECK(fread(head, 1, 15, f) == 15 && strcmp(head, "<!DOCTYPE html>") == 0);
    fclose(f);
  }
}

static void test_result_calls(poise_context* ctx) {
  poise_clip* clip = NULL;
  poise_result* result = NULL;
  poise_cleanup_def def;
  poise_result_info info;
  poise_solver_step step;
  poise_clip_info clip_info;
  size_t need = 0;
  double value = 7.0;
  double* buffer;
  const poise_result* bad[3];
  poise_status expected[3] = {POISE_ERROR_INVALID_ARGUMENT, POISE_ERROR_INVALID_HANDLE, POISE_ERROR_INVALID_HANDLE};
  int i;

  CHECK_STATUS(poise_clip_load(ctx, default_clip(), NULL, &clip), POISE_OK);
  if (!clip) return;
  poise_cleanup_def_default(&def);
  def.range_end = 0.034; /* three frames: the smallest window with dynamics */
  def.settings.max_iterations = 3;
  CHECK_STATUS(poise_clip_clean(clip, &def, &result), POISE_ERROR_SOLVER_FAILED);
  CHECK_MESSAGE(ctx, "poise_clip_clean: max_iterations");
  CHECK(result != NULL);
  if (!result) return;
  /* The settings it was solved with come back as given (schedule: the method's default). */
  {
    poise_solve_settings got;
    poise_cleanup_def plain;
    poise_cleanup_def_default(&plain);
    memset(&got, 0x5a, sizeof got);
    CHECK_STATUS(poise_result_get_settings(result, &got), POISE_OK);
    CHECK(got.max_iterations == 3 && got.friction == def.settings.friction && got.method == POISE_METHOD_PENALTY);
    CHECK(memcmp(got.weights, def.settings.weights, sizeof got.weights) == 0);
    CHECK(got.schedule_count == 4 && got.schedule[0] == 1e3 && got.schedule[3] == 1e7);
    got.schedule_count = 0;
    got.max_iterations = plain.settings.max_iterations;
    memset(got.schedule, 0, sizeof got.schedule);
    CHECK(memcmp(&got, &plain.settings, sizeof got) == 0); /* everything else is the default */
    CHECK_STATUS(poise_result_get_settings(result, NULL), POISE_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(poise_result_get_settings(NULL, &got), POISE_ERROR_INVALID_ARGUMENT);
    CHECK_STATUS(poise_result_get_settings((const poise_result*)(size_t)0xfed0u, &got), POISE_ERROR_INVALID_HANDLE);
  }

  bad[0] = NULL;
  bad[1] = (const poise_result*)(size_t)0xfed0u;
  bad[2] = (const poise_result*)(const void*)clip;
  info.struct_size = sizeof info;
  step.struct_size = sizeof step;
  for (i = 0; i < 3; ++i) {
    CHECK_STATUS(poise_result_get_info(bad[i], &info), expected[i]);
    CHECK_MESSAGE(NULL, "poise_result_get_info");
    CHECK_STATUS(poise_result_get_step(bad[i], 0, &step), expected[i]);
    CHECK_MESSAGE(NULL, "poise_result_get_step");
    CHECK_STATUS(poise_result_get_trajectory(bad[i], NULL, 0, &need), expected[i]);
    CHECK_MESSAGE(NULL, "poise_result_get_trajectory");
    CHECK_STATUS(poise_result_get_joint_wrenches(bad[i], NULL, 0, &need), expected[i]);
    CHECK_MESSAGE(NULL, "poise_result_get_joint_wrenches");
    CHECK_STATUS(poise_result_get_contacts(bad[i], NULL, 0, &need), expected[i]);
    CHECK_MESSAGE(NULL, "poise_result_get_contacts");
    CHECK_STATUS(poise_result_write_report(bad[i], POISE_TEST_OUT "/never.json"), expected[i]);
    CHECK_MESSAGE(NULL, "poise_result_write_report");
    CHECK_STATUS(poise_result_write_html(bad[i], POISE_TEST_OUT "/never.html", NULL), expected[i]);
    CHECK_MESSAGE(NULL, "poise_result_write_html");
  }
  CHECK_STATUS(poise_result_destroy((poise_result*)(size_t)0xfed0u), POISE_ERROR_INVALID_HANDLE);
  CHECK_MESSAGE(NULL, "poise_result_destroy");
  CHECK_STATUS(poise_result_destroy((poise_result*)(void*)clip), POISE_ERROR_INVALID_HANDLE); /* wrong type */
  CHECK_STATUS(poise_clip_destroy((poise_clip*)(void*)result), POISE_ERROR_INVALID_HANDLE);

  /* NULL outputs, indices out of range, bad struct sizes, small buffers. */
  CHECK_STATUS(poise_result_get_info(result, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "poise_result_get_info: info is NULL");
  CHECK_STATUS(poise_result_get_step(result, 0, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "poise_result_get_step: info is NULL");
  CHECK_STATUS(poise_result_get_step(result, -1, &step), POISE_ERROR_OUT_OF_RANGE);
  CHECK_MESSAGE(ctx, "poise_result_get_step: step -1");
  step.struct_size = sizeof step + 4;
  CHECK_STATUS(poise_result_get_step(result, 0, &step), POISE_ERROR_STRUCT_SIZE);
  CHECK_MESSAGE(ctx, "poise_result_get_step: info->struct_size");
  info.struct_size = 4;
  CHECK_STATUS(poise_result_get_info(result, &info), POISE_ERROR_STRUCT_SIZE);
  CHECK_MESSAGE(ctx, "poise_result_get_info: info->struct_size");
  CHECK_STATUS(poise_result_get_trajectory(result, &value, 1, NULL), POISE_ERROR_BUFFER_TOO_SMALL);
  CHECK_MESSAGE(ctx, "poise_result_get_trajectory: capacity 1");
  CHECK_STATUS(poise_result_get_joint_wrenches(result, &value, 1, NULL), POISE_ERROR_BUFFER_TOO_SMALL);
  CHECK_STATUS(poise_result_get_contacts(result, &value, 1, NULL), POISE_ERROR_BUFFER_TOO_SMALL);
  CHECK(value == 7.0);
  CHECK_STATUS(poise_result_write_report(result, ""), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "poise_result_write_report: path");

  /* A caller built against the first layout of poise_result_info (456 bytes, ending at
   * message) still works, and no byte past its struct is written. */
  {
    unsigned char bytes[sizeof(poise_result_info) + 8];
    poise_result_info* old = (poise_result_info*)(void*)bytes;
    size_t k;
    int untouched = 1;
    memset(bytes, 0xCD, sizeof bytes);
    old->struct_size = 456;
    CHECK_STATUS(poise_result_get_info(result, old), POISE_OK);
    CHECK(old->struct_size == 456);
    CHECK(old->frame_count == 3 && strcmp(old->status, "max_iterations") == 0);
    for (k = 456; k < sizeof bytes; ++k) untouched &= bytes[k] == 0xCD;
    CHECK(untouched);
    old->struct_size = 455;
    CHECK_STATUS(poise_result_get_info(result, old), POISE_ERROR_STRUCT_SIZE);
  }

  info.struct_size = sizeof info;
  CHECK_STATUS(poise_result_get_info(result, &info), POISE_OK);
  CHECK(info.frame_count == 3 && info.solved == 0 && info.total_iterations > 0);
  CHECK(info.input_hand_of_god_max_bw >= info.input_hand_of_god_mean_bw);
  CHECK(info.input_hand_of_god_torque_max_bwm >= 0.0);
  CHECK(info.output_hand_of_god_mean_bw >= 0.0 && info.output_hand_of_god_mean_bw <= info.output_hand_of_god_max_bw);
  CHECK(info.ground_shift_m > -0.5 && info.ground_shift_m < 0.5);

  /* The result holds copies: it outlives its clip, and each array fills its size query. */
  CHECK_STATUS(poise_clip_destroy(clip), POISE_OK);
  clip_info.struct_size = sizeof clip_info;
  CHECK_STATUS(poise_clip_get_info(clip, &clip_info), POISE_ERROR_INVALID_HANDLE);
  CHECK_STATUS(poise_result_get_step(result, info.step_count - 1, &step), POISE_ERROR_STRUCT_SIZE);
  step.struct_size = sizeof step;
  CHECK_STATUS(poise_result_get_step(result, info.step_count - 1, &step), POISE_OK);
  CHECK(step.iterations >= 0 && step.param > 0.0);
  CHECK_STATUS(poise_result_get_contacts(result, NULL, 0, &need), POISE_OK);
  CHECK(need == (size_t)3 * 8 * 4);
  buffer = (double*)malloc(need * sizeof(double));
  CHECK_STATUS(poise_result_get_contacts(result, buffer, need, NULL), POISE_OK);
  free(buffer);
  CHECK_STATUS(poise_result_get_joint_wrenches(result, NULL, 0, &need), POISE_OK);
  buffer = (double*)malloc(need * sizeof(double));
  CHECK_STATUS(poise_result_get_joint_wrenches(result, buffer, need, NULL), POISE_OK);
  free(buffer);
  CHECK_STATUS(poise_result_write_report(result, POISE_TEST_OUT "/conformance_result.json"), POISE_OK);
  test_result_html(result, ctx);

  /* Stale after destroy, double destroy refused. */
  CHECK_STATUS(poise_result_destroy(result), POISE_OK);
  CHECK_STATUS(poise_result_get_step(result, 0, &step), POISE_ERROR_INVALID_HANDLE);
  CHECK_MESSAGE(NULL, "poise_result_get_step: not a live result handle");
  CHECK_STATUS(poise_result_get_trajectory(result, NULL, 0, &need), POISE_ERROR_INVALID_HANDLE);
  CHECK_STATUS(poise_result_write_report(result, POISE_TEST_OUT "/never.json"), POISE_ERROR_INVALID_HANDLE);
  CHECK_STATUS(poise_result_write_html(result, POISE_TEST_OUT "/never.html", NULL), POISE_ERROR_INVALID_HANDLE);
  CHECK_STATUS(poise_result_destroy(result), POISE_ERROR_INVALID_HANDLE);
}

/* Results die with their context. */
static void test_context_owns_results(void) {
  poise_context* ctx = NULL;
  poise_clip* clip = NULL;
  poise_result* result = NULL;
  poise_cleanup_def def;
  poise_result_info info;
  CHECK_STATUS(poise_context_create(NULL, &ctx), POISE_OK);
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), NULL, &clip), POISE_OK);
  poise_cleanup_def_default(&def);
  def.range_end = 0.034;
  def.settings.max_iterations = 1;
  CHECK_STATUS(poise_clip_clean(clip, &def, &result), POISE_ERROR_SOLVER_FAILED);
  CHECK(result != NULL);
  CHECK_STATUS(poise_context_destroy(ctx), POISE_OK);
  info.struct_size = sizeof info;
  CHECK_STATUS(poise_result_get_info(result, &info), POISE_ERROR_INVALID_HANDLE);
  CHECK_STATUS(poise_result_destroy(result), POISE_ERROR_INVALID_HANDLE);
}

/* Editing and transitions: every refusal has its code; nothing here solves to the end (a
 * cancel from the callback ends the one transition solve at once). */
/* A transition of 0.05 s of A, a 5-frame gap and B's [b_start, b_end], cancelled at its
 * first iteration. */
static void tiny_cancelled_transition(poise_transition_def* d, int* calls, double b_start, double b_end) {
  poise_transition_def_default(d);
  d->a_end = 0.05;
  d->b_start = b_start;
  d->b_end = b_end;
  d->gap_frames = 5;
  d->progress = cancel_at_first;
  *calls = 0;
  d->progress_user_data = calls;
}

static void test_edit_and_transition(poise_context* ctx) {
  poise_clip* clip = NULL;
  poise_result* open_result = NULL;
  poise_result* out = (poise_result*)1;
  poise_cleanup_def cdef;
  poise_edit_def def;
  poise_transition_def tdef;
  poise_edit_info info;
  poise_edit_increment inc;
  int calls = 0;

  CHECK_STATUS(poise_clip_load(ctx, default_clip(), NULL, &clip), POISE_OK);
  if (!clip) return;
  poise_edit_def_default(NULL);
  poise_edit_def_default(&def);
  CHECK(def.struct_size == sizeof def && def.slope_step_deg == 5.0 && def.heading_step_deg == 10.0);
  CHECK(def.stride_step_m == 0.05 && def.frames_step == 3 && def.frames == 0 && def.stride_m == 0.0);
  /* Edits and transitions weigh foot velocity near the ground by default (docs/editing.md). */
  CHECK(def.settings.weights[POISE_WEIGHT_FOOT_GROUND_VELOCITY] == 10.0 && def.settings.foot_velocity_height_m == 0.05);
  poise_transition_def_default(NULL);
  poise_transition_def_default(&tdef);
  CHECK(tdef.struct_size == sizeof tdef && tdef.gap_frames == 30);
  CHECK(tdef.settings.weights[POISE_WEIGHT_KNEE_DIRECTION] > 0.0 && tdef.settings.min_foot_separation_m > 0.0);
  CHECK(tdef.settings.weights[POISE_WEIGHT_FOOT_GROUND_VELOCITY] == 10.0);
  /* The load-spread term is off by default (docs/ragdoll.md: it did not stop the falls). */
  CHECK(def.settings.weights[POISE_WEIGHT_FOOT_LOAD_SPREAD] == 0.0 && tdef.settings.weights[POISE_WEIGHT_FOOT_LOAD_SPREAD] == 0.0);
  /* The gap's relative angular velocities are held to the blend's (docs/editing.md). */
  CHECK(tdef.settings.weights[POISE_WEIGHT_GAP_ANGULAR_VELOCITY] == 0.1);

  /* A non-cyclic, unsolved start (cancelled at once). */
  poise_cleanup_def_default(&cdef);
  cdef.range_end = 0.1;
  cdef.progress = cancel_at_first;
  cdef.progress_user_data = &calls;
  CHECK_STATUS(poise_clip_clean(clip, &cdef, &open_result), POISE_ERROR_CANCELLED);
  if (!open_result) {
    poise_clip_destroy(clip);
    return;
  }
  CHECK_STATUS(poise_result_edit(NULL, &def, &out), POISE_ERROR_INVALID_ARGUMENT);
  CHECK(out == NULL);
  CHECK_STATUS(poise_result_edit((const poise_result*)(size_t)0x5550u, &def, &out), POISE_ERROR_INVALID_HANDLE);
  CHECK_STATUS(poise_result_edit(open_result, &def, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_result_edit(open_result, &def, &out), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "not cyclic");
  def.struct_size = 4;
  CHECK_STATUS(poise_result_edit(open_result, &def, &out), POISE_ERROR_STRUCT_SIZE);
  def.struct_size = sizeof def + 8;
  CHECK_STATUS(poise_result_edit(open_result, &def, &out), POISE_ERROR_STRUCT_SIZE);
  poise_edit_def_default(&def);
  def.slope_deg = strtod("nan", NULL);
  CHECK_STATUS(poise_result_edit(open_result, &def, &out), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "finite");
  poise_edit_def_default(&def);
  def.slope_deg = 80.0;
  CHECK_STATUS(poise_result_edit(open_result, &def, &out), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "slope");
  poise_edit_def_default(&def);
  def.stride_m = -0.5;
  CHECK_STATUS(poise_result_edit(open_result, &def, &out), POISE_ERROR_INVALID_ARGUMENT);
  poise_edit_def_default(&def);
  def.frames = 2;
  CHECK_STATUS(poise_result_edit(open_result, &def, &out), POISE_ERROR_INVALID_ARGUMENT);
  poise_edit_def_default(&def);
  def.heading_step_deg = 0.0;
  CHECK_STATUS(poise_result_edit(open_result, &def, &out), POISE_ERROR_INVALID_ARGUMENT);
  poise_edit_def_default(&def);
  def.settings.weights[POISE_WEIGHT_FOOT_GROUND_VELOCITY] = -1.0;
  CHECK_STATUS(poise_result_edit(open_result, &def, &out), POISE_ERROR_INVALID_ARGUMENT);
  poise_edit_def_default(&def);
  def.settings.schedule_count = POISE_MAX_SCHEDULE + 1;
  CHECK_STATUS(poise_result_edit(open_result, &def, &out), POISE_ERROR_INVALID_ARGUMENT);
  CHECK(out == NULL);
  poise_edit_def_default(&def);
  def.settings.weights[POISE_WEIGHT_FOOT_LOAD_SPREAD] = -1.0;
  CHECK_STATUS(poise_result_edit(open_result, &def, &out), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "foot_load_spread");
  /* An edit continues its start's solve: another method or gravity is refused, not ignored. */
  poise_edit_def_default(&def);
  def.settings.method = POISE_METHOD_RELAXATION;
  CHECK_STATUS(poise_result_edit(open_result, &def, &out), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "settings.method must be the start's");
  poise_edit_def_default(&def);
  def.settings.gravity[1] = -1.62;
  CHECK_STATUS(poise_result_edit(open_result, &def, &out), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "settings.gravity must be the start's");
  /* A 0.1 caller's smaller def is refused by its size, before anything else. */
  poise_edit_def_default(&def);
  CHECK_STATUS(poise_result_edit(open_result, &def, &out), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "not cyclic");
  def.struct_size = 312; /* 0.1's edit def */
  CHECK_STATUS(poise_result_edit(open_result, &def, &out), POISE_ERROR_STRUCT_SIZE);

  /* Every result answers get_edit; a cleanup is kind CLEANUP without increments. */
  info.struct_size = sizeof info;
  CHECK_STATUS(poise_result_get_edit(open_result, &info), POISE_OK);
  CHECK(info.kind == POISE_RESULT_CLEANUP && info.increment_count == 0 && info.frame_count == 7);
  CHECK(info.gravity[1] < -9.0);
  CHECK_STATUS(poise_result_get_edit(open_result, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_result_get_edit(NULL, &info), POISE_ERROR_INVALID_ARGUMENT);
  CHECK(info.stance_foot_frames >= info.single_corner_frames && info.single_corner_frames >= 0);
  CHECK(info.stance_foot_frames == 0 ? info.max_corner_share_mean == 0.0
                                     : info.max_corner_share_mean >= 0.25 && info.max_corner_share_mean <= 1.0);
  info.struct_size = sizeof info + 4;
  CHECK_STATUS(poise_result_get_edit(open_result, &info), POISE_ERROR_STRUCT_SIZE);
  {
    /* The first layout (128 bytes) is filled and nothing past it written. */
    unsigned char bytes[sizeof(poise_edit_info) + 8];
    poise_edit_info* old = (poise_edit_info*)(void*)bytes;
    size_t k;
    int untouched = 1;
    memset(bytes, 0xCD, sizeof bytes);
    old->struct_size = 128;
    CHECK_STATUS(poise_result_get_edit(open_result, old), POISE_OK);
    CHECK(old->kind == POISE_RESULT_CLEANUP && old->frame_count == 7);
    for (k = 128; k < sizeof bytes; ++k) untouched &= bytes[k] == 0xCD;
    CHECK(untouched);
  }
  inc.struct_size = sizeof inc;
  CHECK_STATUS(poise_result_get_increment(open_result, 0, &inc), POISE_ERROR_OUT_OF_RANGE);
  CHECK_STATUS(poise_result_get_increment(open_result, -1, &inc), POISE_ERROR_OUT_OF_RANGE);
  CHECK_STATUS(poise_result_get_increment((const poise_result*)(size_t)0x5550u, 0, &inc), POISE_ERROR_INVALID_HANDLE);

  /* Transitions. */
  CHECK_STATUS(poise_clip_transition(NULL, clip, &tdef, &out), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_clip_transition((poise_clip*)(size_t)0x5550u, clip, &tdef, &out), POISE_ERROR_INVALID_HANDLE);
  CHECK_STATUS(poise_clip_transition(clip, clip, &tdef, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_clip_transition(clip, NULL, &tdef, &out), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "clip B is NULL");
  tdef.gap_frames = 0;
  CHECK_STATUS(poise_clip_transition(clip, clip, &tdef, &out), POISE_ERROR_INVALID_ARGUMENT);
  poise_transition_def_default(&tdef);
  tdef.blend_steepness = strtod("nan", NULL);
  CHECK_STATUS(poise_clip_transition(clip, clip, &tdef, &out), POISE_ERROR_INVALID_ARGUMENT);
  poise_transition_def_default(&tdef);
  tdef.settings.min_foot_separation_m = -0.1;
  CHECK_STATUS(poise_clip_transition(clip, clip, &tdef, &out), POISE_ERROR_INVALID_ARGUMENT);
  poise_transition_def_default(&tdef);
  tdef.settings.weights[POISE_WEIGHT_GAP_ANGULAR_VELOCITY] = -1.0;
  CHECK_STATUS(poise_clip_transition(clip, clip, &tdef, &out), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "gap_angular_velocity");
  tdef.settings.weights[POISE_WEIGHT_GAP_ANGULAR_VELOCITY] = strtod("nan", NULL);
  CHECK_STATUS(poise_clip_transition(clip, clip, &tdef, &out), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "gap_angular_velocity");
  /* 0.1's transition def (312 bytes) is refused by its size. */
  tdef.struct_size = 312;
  CHECK_STATUS(poise_clip_transition(clip, clip, &tdef, &out), POISE_ERROR_STRUCT_SIZE);
  poise_transition_def_default(&tdef);
  tdef.a_start = 50.0;
  tdef.a_end = 60.0;
  CHECK_STATUS(poise_clip_transition(clip, clip, &tdef, &out), POISE_ERROR_INVALID_ARGUMENT);
  poise_transition_def_default(&tdef);
  tdef.b_result = (const poise_result*)(size_t)0x5550u;
  CHECK_STATUS(poise_clip_transition(clip, NULL, &tdef, &out), POISE_ERROR_INVALID_HANDLE);
  tdef.struct_size = 2;
  CHECK_STATUS(poise_clip_transition(clip, clip, &tdef, &out), POISE_ERROR_STRUCT_SIZE);
  CHECK(out == NULL);
  /* A real one, cancelled at its first iterations: a result of kind TRANSITION. */
  tiny_cancelled_transition(&tdef, &calls, 0.3, 0.35);
  CHECK_STATUS(poise_clip_transition(clip, clip, &tdef, &out), POISE_ERROR_CANCELLED);
  CHECK(out != NULL);
  if (out) {
    info.struct_size = sizeof info;
    CHECK_STATUS(poise_result_get_edit(out, &info), POISE_OK);
    CHECK(info.kind == POISE_RESULT_TRANSITION && info.gap_frames == 5 && info.frame_count == 4 + 5 + 4);
    CHECK_STATUS(poise_result_write_report(out, POISE_TEST_OUT "/conformance_transition.json"), POISE_OK);
    CHECK_STATUS(poise_result_destroy(out), POISE_OK);
  }
  tdef.struct_size = 295;
  out = NULL;
  CHECK_STATUS(poise_clip_transition(clip, clip, &tdef, &out), POISE_ERROR_STRUCT_SIZE);
  CHECK(out == NULL);
  {
    /* Two animations of one file (their rigs differ in the soles, measured per animation)
     * are accepted; another character is refused. */
    const char* robot = POISE_SHARED_DATA "/RobotExpressive.glb";
    if (file_size(robot) <= 0) {
      printf("conformance: skipping the two-animation transition: needs %s (an example motion file: POISE_DATA_DIR)\n", robot);
    } else {
      poise_import_def idef;
      poise_clip* idle = NULL;
      poise_clip* walking = NULL;
      poise_import_def_default(&idef);
      idef.animation_name = "Idle";
      CHECK_STATUS(poise_clip_load(ctx, robot, &idef, &idle), POISE_OK);
      idef.animation_name = "Walking";
      CHECK_STATUS(poise_clip_load(ctx, robot, &idef, &walking), POISE_OK);
      if (idle && walking) {
        tiny_cancelled_transition(&tdef, &calls, 0.0, 0.05);
        CHECK_STATUS(poise_clip_transition(idle, walking, &tdef, &out), POISE_ERROR_CANCELLED);
        CHECK(out != NULL);
        if (out) CHECK_STATUS(poise_result_destroy(out), POISE_OK);
        out = NULL;
        tiny_cancelled_transition(&tdef, &calls, 0.3, 0.35);
        CHECK_STATUS(poise_clip_transition(idle, clip, &tdef, &out), POISE_ERROR_INVALID_ARGUMENT);
        CHECK_MESSAGE(ctx, "different rigs");
        CHECK(out == NULL);
      }
      if (idle) CHECK_STATUS(poise_clip_destroy(idle), POISE_OK);
      if (walking) CHECK_STATUS(poise_clip_destroy(walking), POISE_OK);
    }
  }
  CHECK_STATUS(poise_result_destroy(open_result), POISE_OK);
  CHECK_STATUS(poise_clip_destroy(clip), POISE_OK);
}

/* The bad files again, read inside this process: assimp and the guards under memcheck too
 * (the default reads in a child process, which valgrind does not follow). */
static void test_bad_files_in_process(void) {
  poise_context_def def;
  poise_context* local = NULL;
  poise_context_def_default(&def);
  def.import_isolation = POISE_IMPORT_IN_PROCESS;
  CHECK_STATUS(poise_context_create(&def, &local), POISE_OK);
  if (!local) return;
  test_bad_files(local);
  CHECK_STATUS(poise_context_destroy(local), POISE_OK);
}

/* `--memcheck` (the valgrind run, tests/CMakeLists.txt) leaves out the four groups whose time
 * is repeated solves and ragdoll playbacks, each of which costs minutes under memcheck: the
 * progress contract, the windows of a take, the ragdoll validation and the edits and
 * transitions. They run in the normal and the sanitizer builds. */
/* Since 0.3: the source's own rate in the infos, and every animation of a file in one export. */
static void test_rates_and_multi_export(poise_context* ctx) {
  poise_scene* scene = NULL;
  poise_animation_info anim;
  poise_clip* clips[3] = {NULL, NULL, NULL};
  poise_clip* bvh = NULL;
  poise_clip_info ci;
  poise_export_item items[3];
  poise_export_def ex;
  const char* out = POISE_TEST_OUT "/conformance_multi.glb";
  int i;

  CHECK_STATUS(poise_clip_load(ctx, default_clip(), NULL, &bvh), POISE_OK);
  if (!bvh) return;
  ci.struct_size = sizeof ci;
  CHECK_STATUS(poise_clip_get_info(bvh, &ci), POISE_OK);
  CHECK(ci.frame_rate == 60.0 && ci.source_frame_rate == 120.0 && ci.source_frame_count == 216);
  CHECK(ci.source_duration > 1.79 && ci.source_duration < 1.8);
  ci.struct_size = 288; /* a 0.1 caller: the new fields are not written */
  CHECK_STATUS(poise_clip_get_info(bvh, &ci), POISE_OK);

  CHECK_STATUS(poise_scene_load(ctx, POISE_TEST_DATA "/multi_anim_morph.glb", &scene), POISE_OK);
  if (!scene) return;
  anim.struct_size = sizeof anim;
  CHECK_STATUS(poise_scene_get_animation(scene, 1, &anim), POISE_OK);
  CHECK(strcmp(anim.name, "Nod") == 0 && anim.frame_rate == 24.0 && anim.frame_count == 13 && anim.morph_channel_count == 1);
  anim.struct_size = 152; /* the 0.1 layout still works */
  CHECK_STATUS(poise_scene_get_animation(scene, 1, &anim), POISE_OK);
  for (i = 0; i < 3; ++i) {
    poise_import_def def;
    poise_import_def_default(&def);
    def.animation_index = i;
    CHECK_STATUS(poise_scene_load_clip(scene, &def, &clips[i]), POISE_OK);
    poise_export_item_default(&items[i]);
    items[i].clip = clips[i];
  }
  CHECK_STATUS(poise_scene_destroy(scene), POISE_OK);
  if (!clips[0] || !clips[1] || !clips[2]) return;

  CHECK_STATUS(poise_export_gltf_multi(items, 3, out, NULL), POISE_OK);
  CHECK(file_starts_with(out, "glTF"));
  CHECK_STATUS(poise_scene_load(ctx, out, &scene), POISE_OK);
  if (scene) {
    poise_scene_info si;
    si.struct_size = sizeof si;
    CHECK_STATUS(poise_scene_get_info(scene, &si), POISE_OK);
    CHECK(si.animation_count == 3 && si.mesh_count == 1);
    for (i = 0; i < 3; ++i) {
      static const char* const names[3] = {"Wave", "Nod", "Squat"};
      static const double rates[3] = {30.0, 24.0, 25.0};
      anim.struct_size = sizeof anim;
      CHECK_STATUS(poise_scene_get_animation(scene, i, &anim), POISE_OK);
      CHECK(strcmp(anim.name, names[i]) == 0 && anim.frame_rate == rates[i] && anim.morph_channel_count == 1);
    }
    CHECK_STATUS(poise_scene_destroy(scene), POISE_OK);
  }
  /* An explicit rate and names of the caller's. */
  poise_export_def_default(&ex);
  ex.frame_rate = 50.0;
  items[0].animation_name = "first";
  CHECK_STATUS(poise_export_gltf_multi(items, 2, POISE_TEST_OUT "/conformance_multi50.glb", &ex), POISE_OK);

  /* Refused: nothing, a NULL clip, two of one name, clips of two files, per-item fields in
     the def, a bad struct size, a rate out of range, a name that is not .glb, an input. */
  CHECK_STATUS(poise_export_gltf_multi(NULL, 1, out, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_export_gltf_multi(items, 0, out, NULL), POISE_ERROR_INVALID_ARGUMENT);
  items[1].clip = NULL;
  CHECK_STATUS(poise_export_gltf_multi(items, 2, out, NULL), POISE_ERROR_INVALID_ARGUMENT);
  items[1].clip = clips[1];
  items[1].animation_name = "first";
  CHECK_STATUS(poise_export_gltf_multi(items, 2, out, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "first");
  items[1].animation_name = NULL;
  items[2].clip = bvh;
  CHECK_STATUS(poise_export_gltf_multi(items, 3, out, NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_MESSAGE(ctx, "skeleton");
  items[2].clip = clips[2];
  poise_export_def_default(&ex);
  ex.rig_skeleton = 1;
  CHECK_STATUS(poise_export_gltf_multi(items, 3, out, &ex), POISE_ERROR_INVALID_ARGUMENT);
  poise_export_def_default(&ex);
  ex.frame_rate = 5000.0;
  CHECK_STATUS(poise_export_gltf_multi(items, 3, out, &ex), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_clip_export_gltf(bvh, out, &ex), POISE_ERROR_INVALID_ARGUMENT);
  ex.frame_rate = 0.0;
  ex.struct_size = 8;
  CHECK_STATUS(poise_export_gltf_multi(items, 3, out, &ex), POISE_ERROR_STRUCT_SIZE);
  items[0].struct_size = 4;
  CHECK_STATUS(poise_export_gltf_multi(items, 3, out, NULL), POISE_ERROR_STRUCT_SIZE);
  items[0].struct_size = sizeof items[0];
  items[2].struct_size = 0;
  CHECK_STATUS(poise_export_gltf_multi(items, 3, out, NULL), POISE_ERROR_STRUCT_SIZE);
  items[2].struct_size = sizeof items[2];
  CHECK_STATUS(poise_export_gltf_multi(items, 3, POISE_TEST_OUT "/conformance_multi.fbx", NULL), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_export_gltf_multi(items, 3, POISE_TEST_DATA "/multi_anim_morph.glb", NULL), POISE_ERROR_IO);
  /* A 0.1 export def (32 bytes) exports at the source's rate. */
  poise_export_def_default(&ex);
  ex.struct_size = 32;
  CHECK_STATUS(poise_clip_export_gltf(bvh, POISE_TEST_OUT "/conformance_source_rate.glb", &ex), POISE_OK);
  for (i = 0; i < 3; ++i) CHECK_STATUS(poise_clip_destroy(clips[i]), POISE_OK);
  CHECK_STATUS(poise_clip_destroy(bvh), POISE_OK);
  poise_export_item_default(NULL);
}

/* The window stages (since 0.3): plan, the state of a window, a window solve that fails and is
 * retried, the join of a take whose windows did not all solve; all cheap (one iteration a step). */
static void test_windows(poise_context* ctx) {
  const char* dir = POISE_TEST_OUT "/conformance_windows";
  poise_clip* clip = NULL;
  poise_cleanup_def def;
  poise_windows_def w;
  poise_windows_plan_info plan, again;
  poise_window_info info;
  poise_result* result = NULL;
  char options[32];
  size_t need = 0;
  remove(POISE_TEST_OUT "/conformance_windows/plan.json");
  remove(POISE_TEST_OUT "/conformance_windows/window_0.json");
  remove(POISE_TEST_OUT "/conformance_windows/window_1.json");
  remove(POISE_TEST_OUT "/conformance_windows/window_2.json");
  CHECK_STATUS(poise_clip_load(ctx, default_clip(), NULL, &clip), POISE_OK);
  if (!clip) return;
  poise_cleanup_def_default(&def);
  def.range_start = 0.9;
  def.range_end = 1.7;
  def.settings.max_iterations = 1;
  poise_windows_def_default(&w);
  CHECK(w.struct_size == sizeof w && w.window_seconds == 2.0 && w.overlap_seconds == 0.25);
  memset(&plan, 0, sizeof plan);
  plan.struct_size = sizeof plan;
  /* 0.8 s fits one default window: nothing is planned. */
  CHECK_STATUS(poise_clip_plan_windows(clip, &def, &w, dir, &plan), POISE_OK);
  CHECK(plan.window_count == 1 && plan.frames == 49);
  again.struct_size = sizeof again;
  CHECK_STATUS(poise_windows_get_plan(dir, &again), POISE_ERROR_FILE_NOT_FOUND);
  w.window_seconds = 0.2; /* 13 frames cannot hold two 6-frame overlaps and the seams' margins */
  w.overlap_seconds = 0.1;
  CHECK_STATUS(poise_clip_plan_windows(clip, &def, &w, dir, &plan), POISE_ERROR_INVALID_ARGUMENT);
  w.window_seconds = 0.35;
  w.options = "my options";
  CHECK_STATUS(poise_clip_plan_windows(clip, &def, &w, dir, &plan), POISE_OK);
  CHECK(plan.window_count == 3 && plan.first_frame == 54 && plan.frames == 49 && plan.overlap_frames == 6);
  CHECK_STATUS(poise_windows_get_plan(dir, &again), POISE_OK);
  CHECK(again.window_count == 3 && again.frames == 49);
  CHECK_STATUS(poise_windows_get_options(dir, NULL, 0, &need), POISE_OK);
  CHECK(need == 11);
  CHECK_STATUS(poise_windows_get_options(dir, options, 4, &need), POISE_ERROR_BUFFER_TOO_SMALL);
  CHECK_STATUS(poise_windows_get_options(dir, options, sizeof options, &need), POISE_OK);
  CHECK(strcmp(options, "my options") == 0);
  memset(&info, 0, sizeof info);
  info.struct_size = sizeof info;
  CHECK_STATUS(poise_windows_get_window(dir, 0, &info), POISE_OK);
  CHECK(info.done == 0 && info.first_frame == 54 && strcmp(info.status, "pending") == 0);
  CHECK_STATUS(poise_windows_get_window(dir, 3, &info), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_clip_solve_window(clip, &def, dir, 3, &info), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_clip_solve_window(clip, &def, NULL, 0, &info), POISE_ERROR_INVALID_ARGUMENT);
  /* Another range in the same folder is refused, the plan kept. */
  def.range_end = 1.65;
  CHECK_STATUS(poise_clip_plan_windows(clip, &def, &w, dir, &plan), POISE_ERROR_INVALID_ARGUMENT);
  CHECK_STATUS(poise_clip_solve_window(clip, &def, dir, 0, &info), POISE_ERROR_INVALID_ARGUMENT);
  def.range_end = 1.7;
  /* One iteration a step: the window fails, is retried once, and says why. */
  CHECK_STATUS(poise_clip_solve_window(clip, &def, dir, 0, &info), POISE_ERROR_SOLVER_FAILED);
  CHECK(info.done == 1 && info.ok == 0 && info.attempts == 2 && info.reused == 0 && info.iterations > 0);
  CHECK(strcmp(info.status, "max_iterations") == 0 && info.first_failure[0] != 0 && info.host[0] != 0);
  CHECK_STATUS(poise_windows_get_window(dir, 0, &info), POISE_OK);
  CHECK(info.done == 1 && info.ok == 0 && info.attempts == 2);
  /* The join solves the others, re-solves the seams and still returns the whole take. */
  CHECK_STATUS(poise_clip_join_windows(clip, &def, dir, &result), POISE_ERROR_SOLVER_FAILED);
  CHECK(result != NULL);
  if (result) {
    poise_result_info ri;
    ri.struct_size = sizeof ri;
    CHECK_STATUS(poise_result_get_info(result, &ri), POISE_OK);
    CHECK(ri.frame_count == 49 && ri.solved == 0 && strstr(ri.message, "window 0") != NULL);
    poise_result_destroy(result);
  }
  CHECK_STATUS(poise_clip_join_windows(clip, &def, dir, NULL), POISE_ERROR_INVALID_ARGUMENT);
  poise_clip_destroy(clip);
}

int main(int argc, char** argv) {
  poise_context* ctx = NULL;
  const int memcheck = argc > 1 && strcmp(argv[1], "--memcheck") == 0;
  test_versions();
  test_abi_layout();
  test_context();
  CHECK_STATUS(poise_context_create(NULL, &ctx), POISE_OK);
  test_clip_errors(ctx);
  test_clip(ctx);
  test_scene(ctx);
  test_bone_maps_and_export(ctx);
  test_rates_and_multi_export(ctx);
  test_bad_files(ctx);
  test_bad_files_in_process();
  test_cleanup(ctx);
  if (!memcheck) test_progress_contract(ctx);
  test_error_messages(ctx);
  test_clip_load_more(ctx);
  test_clip_queries_refuse_bad_arguments(ctx);
  test_cleanup_options_refused(ctx);
  if (!memcheck) test_windows(ctx);
  test_solve_settings(ctx);
  test_result_calls(ctx);
  if (!memcheck) test_validation(ctx);
  test_writers_never_replace_inputs(ctx);
  if (!memcheck) test_edit_and_transition(ctx);
  CHECK_STATUS(poise_context_destroy(ctx), POISE_OK);
  test_context_owns_clips();
  test_context_more();
  test_context_owns_results();
  printf("conformance: %d passed, %d failed\n", g_passed, g_failed);
  return g_failed == 0 ? 0 : 1;
}
