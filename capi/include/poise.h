/*
 * poise.h - the C API of Poise, physically valid character animation.
 *
 * One header, C99 and C++. Every symbol is prefixed poise_. Conventions, fixed for all
 * versions:
 *
 *  Status codes. Every function returns poise_status (POISE_OK = 0, errors < 0) unless it
 *    is a pure query documented otherwise. No C++ exception ever crosses this boundary.
 *  Error messages. A call that fails records its message (naming the function) on the
 *    calling thread, read by poise_last_error(NULL), and also on the context the call
 *    concerns when that context is alive, read by poise_last_error(ctx): the ctx argument,
 *    or the context of the handle given, including a handle of that context that was
 *    destroyed or is of the wrong kind (a value that never was a handle has no context: the
 *    thread only). A call that succeeds clears the thread's message and its context's, so a
 *    message always belongs to the most recent call. Calls that return no poise_status
 *    (*_default, poise_version*, poise_status_name, poise_last_error itself) touch neither.
 *  Handles. Opaque and never reused: a destroyed or forged handle is detected and gets
 *    POISE_ERROR_INVALID_HANDLE, never a crash. Destroying NULL is a no-op returning POISE_OK.
 *  Structs. Blittable (fixed-width integers and doubles, fixed char arrays; no bool, no enums
 *    in structs) for P/Invoke. Input "def" structs and output "info" structs begin with
 *    struct_size, set by the caller to sizeof(the struct it was compiled with): an older,
 *    smaller struct still works (missing fields take their defaults / are not written); a
 *    struct larger than this library knows is refused with POISE_ERROR_STRUCT_SIZE. Always
 *    start from the *_default() function.
 *  Units. Metres, kilograms, seconds, radians; world Y up; the rig faces +Z.
 *  Files written. Every call that writes a file (reports, HTML pages, glTF exports) writes
 *    it atomically (a new temporary file beside it, then a rename: on failure whatever was at
 *    the path is left untouched) and never over one of the job's inputs: the clip's file and
 *    its bone map file, every clip a result was made from (both clips of a transition), and
 *    for a result read by poise_result_load_report that report and the source it names. An
 *    input is recognised through any path that reaches it (relative, `./`, `../`, a symlink,
 *    a hard link), also after the clip was destroyed or the process changed directory; such
 *    a call returns POISE_ERROR_IO naming the input and writes nothing.
 *    poise_clip_check_output asks the same question before a long solve.
 *  Memory. Strings and arrays returned as pointers stay owned by the handle they came from
 *    and valid until it is destroyed; caller-owned buffers are used where a function says so.
 *  Threading. A context and everything created from it (clips, results) may be used from
 *    one thread at a time: the calls on one context are not synchronized with each other
 *    (its last-error message is shared). Different contexts may be used from different
 *    threads at once, and give the same results as when used one after the other (tested:
 *    tests/capi/threading_test.cpp). Solves are serialized process-wide, because Debian's
 *    MUMPS is not thread-safe: a second thread's poise_clip_clean waits for the first to
 *    finish; so are ragdoll playbacks (poise_result_validate, poise_clip_validate: Bullet
 *    keeps process-wide state); import, retargeting and the residual check run in parallel.
 *    Callbacks (log, progress) run on the thread that made the call, before it returns. Functions marked "any thread"
 *    below take no context and may be called from any thread at any time. For parallel
 *    solves use one process per clip (what `poise batch` does).
 *  Per call below: "Owns:" says who owns what the call returns, "Threads:" any rule beyond
 *    the one above.
 *  Versions. POISE_HEADER_VERSION is what you compiled against; poise_version() is the
 *    library you run with. poise_check_version(POISE_HEADER_VERSION) says whether they fit:
 *    the same major and a library minor >= the header's; before 1.0 the same minor, because
 *    a 0.x minor may change the ABI (CHANGES.md says what changed for a caller).
 */
#ifndef POISE_H
#define POISE_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32)
#  if defined(POISE_BUILDING_LIBRARY)
#    define POISE_API __declspec(dllexport)
#  else
#    define POISE_API __declspec(dllimport)
#  endif
#else
#  define POISE_API __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Versions ---------------------------------------------------------------------- */

#define POISE_VERSION_MAJOR 0
#define POISE_VERSION_MINOR 2
#define POISE_VERSION_PATCH 0
#define POISE_MAKE_VERSION(major, minor, patch) \
  ((((uint32_t)(major)) << 22) | (((uint32_t)(minor)) << 12) | ((uint32_t)(patch)))
#define POISE_HEADER_VERSION \
  POISE_MAKE_VERSION(POISE_VERSION_MAJOR, POISE_VERSION_MINOR, POISE_VERSION_PATCH)
#define POISE_VERSION_GET_MAJOR(v) (((uint32_t)(v)) >> 22)
#define POISE_VERSION_GET_MINOR(v) ((((uint32_t)(v)) >> 12) & 0x3FFu)
#define POISE_VERSION_GET_PATCH(v) (((uint32_t)(v)) & 0xFFFu)

/* The library's version, in POISE_MAKE_VERSION form, and as "0.1.0".
 * Threads: any thread. Owns: the string is static. */
POISE_API uint32_t poise_version(void);
POISE_API const char* poise_version_string(void);

/* ---- Status codes ------------------------------------------------------------------ */

typedef int32_t poise_status;
#define POISE_OK                        0
#define POISE_ERROR_INVALID_ARGUMENT   -1  /* NULL where not allowed, NaN, out of range */
#define POISE_ERROR_INVALID_HANDLE     -2  /* destroyed, forged or wrong-type handle */
#define POISE_ERROR_STRUCT_SIZE        -3  /* struct_size too small or larger than known */
#define POISE_ERROR_VERSION_MISMATCH   -4  /* header and library are not compatible */
#define POISE_ERROR_FILE_NOT_FOUND     -5
#define POISE_ERROR_IMPORT_FAILED      -6  /* the file could not be parsed */
#define POISE_ERROR_NO_ANIMATION       -7  /* no animation, or not the one asked for */
#define POISE_ERROR_NOT_HUMANOID       -8  /* the skeleton does not map onto the rig */
#define POISE_ERROR_IO                 -9  /* an output could not be written */
#define POISE_ERROR_OUT_OF_RANGE      -10  /* index past the end */
#define POISE_ERROR_BUFFER_TOO_SMALL  -11  /* caller's buffer too small; size query tells */
#define POISE_ERROR_SOLVER_FAILED     -12
#define POISE_ERROR_CANCELLED         -13
#define POISE_ERROR_OUT_OF_MEMORY     -14
#define POISE_ERROR_UNAVAILABLE       -15  /* this build lacks the feature (since 0.1: HTML
                                              reports without three.js; the import worker
                                              not found or not started) */
#define POISE_ERROR_INTERNAL         -100  /* a bug in Poise: please report it */

/* Returns POISE_OK when a program compiled against header_version may use this library,
 * POISE_ERROR_VERSION_MISMATCH otherwise. Threads: any thread. */
POISE_API poise_status poise_check_version(uint32_t header_version);

/* A static English name of a status code, e.g. "POISE_ERROR_FILE_NOT_FOUND". Never NULL.
 * Threads: any thread. Owns: the string is static. */
POISE_API const char* poise_status_name(poise_status status);

/* ---- Context ----------------------------------------------------------------------- */

typedef struct poise_context poise_context;

#define POISE_LOG_ERROR   0
#define POISE_LOG_WARNING 1
#define POISE_LOG_INFO    2
#define POISE_LOG_DEBUG   3

/* Called with each message at or below the context's log level, on the thread whose call
 * logs it. `message` is valid only during the call. Errors are also logged (level ERROR)
 * with the text poise_last_error() then returns. */
typedef void (*poise_log_fn)(void* user_data, int32_t level, const char* message);

/* How a context reads animation files (poise_context_def.import_isolation).
 * CHILD_PROCESS (the default): the file is read by a helper program, poise-import-worker,
 *   started for each poise_clip_load*, poise_scene_load* call (posix_spawn; the reader is
 *   assimp, third-party code that hostile or broken files have crashed). A reader that
 *   crashes, aborts, hangs or runs out of memory ends that process only: the call returns
 *   POISE_ERROR_IMPORT_FAILED with a message saying so ("the file reader crashed (signal 11,
 *   Segmentation fault) ...; Poise's process was not affected", "... took longer than 120 s
 *   and was stopped") and the context stays usable. The worker may use at most 8 GiB of
 *   address space (half the physical memory when that is less) and 120 s per file (the
 *   environment variable POISE_IMPORT_TIMEOUT_S, in seconds, sets another limit). It is
 *   looked for beside libpoise.so, then in ../libexec/poise/ from it (where `cmake --install`
 *   puts it; POISE_IMPORT_WORKER, a path, overrides both); when it cannot be found or started
 *   the call returns POISE_ERROR_UNAVAILABLE naming where it looked. Cost: a process start
 *   and the scene copied through a socket per load, measured at 18-38 ms more CPU time per
 *   file (docs/benchmarks.md). Results are identical to IN_PROCESS.
 * IN_PROCESS: the reader runs inside the calling process (the only way before this field):
 *   no process start, but a crash in the reader takes the host process with it. */
#define POISE_IMPORT_CHILD_PROCESS 0
#define POISE_IMPORT_IN_PROCESS    1

typedef struct poise_context_def {
  uint32_t struct_size;  /* sizeof(poise_context_def) */
  int32_t log_level;     /* POISE_LOG_*; default POISE_LOG_WARNING */
  poise_log_fn log_callback;  /* may be NULL: no logging */
  void* log_user_data;
  /* Appended after the first layout (which ended here; struct_size >= 28): */
  int32_t import_isolation;  /* POISE_IMPORT_*; default POISE_IMPORT_CHILD_PROCESS */
  int32_t reserved;          /* 0 */
} poise_context_def;

/* Fills *def with defaults (struct_size included). NULL is ignored. Threads: any thread. */
POISE_API void poise_context_def_default(poise_context_def* def);

/* Creates a context. def may be NULL (defaults); it is read during the call only. An
 * import_isolation other than POISE_IMPORT_* is INVALID_ARGUMENT. On failure
 * *out is set to NULL and the message is poise_last_error(NULL) on this thread.
 * Owns: the caller owns the context until poise_context_destroy. Threads: any thread; the
 * new context may then be used from any one thread at a time. */
POISE_API poise_status poise_context_create(const poise_context_def* def, poise_context** out);

/* Destroys a context and every handle created from it (clips, results: their handles then
 * get POISE_ERROR_INVALID_HANDLE, and pointers they returned become invalid). NULL is a
 * no-op; a second destroy returns POISE_ERROR_INVALID_HANDLE. Threads: must not be called
 * while another thread uses the context or its clips and results; safe while other threads
 * use other contexts (including while they solve). */
POISE_API poise_status poise_context_destroy(poise_context* ctx);

/* The message of the most recent call concerning ctx when it failed, "" when it succeeded
 * (see "Error messages" above); for ctx == NULL or a ctx that is not a live context, the same
 * for the most recent call on this thread. Messages start with the name of the function that
 * failed. Never NULL. Owns: the context (or the thread) owns the string; valid until the next
 * call on the same context (or thread), or until ctx is destroyed. */
POISE_API const char* poise_last_error(const poise_context* ctx);

/* ---- Clips: import and retarget ------------------------------------------------------ */

typedef struct poise_clip poise_clip;

typedef struct poise_import_def {
  uint32_t struct_size;      /* sizeof(poise_import_def) */
  int32_t animation_index;   /* which animation of the file; default 0 */
  const char* animation_name;/* NULL or "" = use animation_index; copied during the call */
  double sample_rate;        /* frames per second of the sampled clip; default 60 */
  double total_mass;         /* kg of the character; 0 (the default since 0.3; 70 before) =
                                from the stature: 24 kg/m^2 x height^2 (a body-mass index
                                about the worldwide adult mean), 61 kg at 1.60 m */
  double unit_scale;         /* metres per file unit; 0 (default) = the file's declared unit
                                (glTF metres, FBX UnitScaleFactor) or, failing that, the
                                unit that gives a 1.7 m stature */
  /* Since 0.1 (struct_size >= 56): an explicit bone map overrides detection. The JSON format
   * is in docs/ARCHITECTURE.md ("Bone map files"). At most one of the two; both read during
   * the call only. */
  const char* bone_map_file; /* NULL or "": none */
  const char* bone_map_json; /* NULL or "": none; the JSON text itself */
} poise_import_def;

/* Fills *def with defaults. NULL is ignored. Threads: any thread. */
POISE_API void poise_import_def_default(poise_import_def* def);

/* Imports the animation file at `path` (FBX, glTF/GLB, BVH or COLLADA, through assimp),
 * maps its skeleton onto the rig (explicit map, else a naming preset, else the bone names
 * read with synonyms, sides and prefixes, else the skeleton's shape), samples the chosen
 * animation and retargets it onto a rig sized from the skeleton.
 * def may be NULL. The clip belongs to ctx; errors: FILE_NOT_FOUND, IMPORT_FAILED,
 * NO_ANIMATION, NOT_HUMANOID, INVALID_ARGUMENT. A file whose skeleton is not a humanoid gets
 * NOT_HUMANOID even when it also has no animation. The file is only read, by default in a
 * child process (POISE_IMPORT_CHILD_PROCESS above): a reader that crashes or exceeds its time
 * or memory limit gives IMPORT_FAILED, a missing import worker UNAVAILABLE.
 * Owns: path and def are read during the call only; the clip belongs to ctx (freed by
 * poise_clip_destroy or with the context). Threads: ctx's. */
POISE_API poise_status poise_clip_load(poise_context* ctx, const char* path,
                                       const poise_import_def* def, poise_clip** out);

/* The same from a buffer the caller owns (read during the call only). format_hint is
 * required: the file extension without the dot, any case, one of "bvh", "fbx", "glb",
 * "gltf", "dae", "zae"; NULL or another value is POISE_ERROR_INVALID_ARGUMENT. Bytes that are
 * clearly another format than the hint says ("glb" for BVH text) are POISE_ERROR_IMPORT_FAILED,
 * naming what they are. With POISE_IMPORT_CHILD_PROCESS the buffer is sent to the import
 * worker over a socket (one copy). Owns, Threads: as poise_clip_load. */
POISE_API poise_status poise_clip_load_memory(poise_context* ctx, const void* data, size_t size,
                                              const char* format_hint, const poise_import_def* def,
                                              poise_clip** out);

/* Destroys a clip (results made from it stay valid: they hold copies). NULL is a no-op; a
 * destroyed or forged handle gets POISE_ERROR_INVALID_HANDLE. Threads: its context's. */
POISE_API poise_status poise_clip_destroy(poise_clip* clip);

typedef struct poise_clip_info {
  uint32_t struct_size;      /* sizeof(poise_clip_info), set by the caller */
  int32_t frame_count;       /* frames of the reference trajectory */
  double frame_rate;         /* frames per second */
  double duration;           /* seconds, (frame_count - 1) / frame_rate */
  int32_t source_bone_count; /* nodes of the source skeleton */
  int32_t unmapped_bone_count;
  double unit_scale;         /* metres per file unit that was used */
  double ground_offset;      /* metres added to heights so the lowest foot corner is at 0 */
  double retarget_max_mm;    /* worst distance rig joint - source joint over the clip */
  double retarget_rms_mm;    /* RMS of the same over frames and joints */
  char bone_map[64];         /* name of the bone map used, NUL-terminated */
  char unit_name[16];        /* "cm", "cmu", "m", ... or "given" */
  char animation_name[128];  /* as in the file (truncated), NUL-terminated */
  /* Since 0.1 (struct_size >= 288): */
  int32_t animation_index;   /* which of the file's animations this clip is */
  int32_t animation_count;   /* animations in the file */
  int32_t mesh_count;        /* meshes the file carries (written back by the glTF export) */
  int32_t reserved;          /* 0 */
  /* Since 0.3 (struct_size >= 296): */
  int32_t warning_count;     /* warnings about the clip (poise_clip_get_warning), also logged */
  int32_t mass_from_stature; /* 1 when total_mass was 0 and the rig's mass follows its height */
  /* Since 0.3 (struct_size >= 320): the file's own sampling of this animation, which the export keeps by default
   * (poise_export_def.frame_rate). The rate is 1 / the most common interval between
   * consecutive keys (BVH: 1 / Frame Time; FBX and glTF: their key spacing), snapped to a
   * whole rate within 0.05 %; 0 (no sampling rate: exports use the solve's) when no channel
   * has two keys, when fewer than half of all key intervals have that spacing (keys on no
   * common grid) or when it is below 12 Hz (keys that sparse are poses, not samples).
   * frame_rate above is the solve's (poise_import_def.sample_rate). */
  double source_frame_rate;
  double source_duration;    /* seconds from the first key to the end */
  int32_t source_frame_count;/* frames at source_frame_rate (0 when that is 0) */
  int32_t reserved2;         /* 0 */
} poise_clip_info;

/* Fills the caller's *info (struct_size set by the caller). Owns: the caller's struct; the
 * strings are copied into it. Threads: the clip's context's. */
POISE_API poise_status poise_clip_get_info(const poise_clip* clip, poise_clip_info* info);

/* ---- The rig a clip was retargeted to --------------------------------------------- */

#define POISE_SHAPE_BOX     0
#define POISE_SHAPE_CAPSULE 1

typedef struct poise_rig_info {
  uint32_t struct_size;
  int32_t link_count;        /* 20 */
  int32_t joint_count;       /* 19 */
  int32_t contact_count;     /* 8: four bottom corners per foot */
  int32_t dof;               /* 63 */
  double total_mass;         /* kg */
  double height;             /* m, sole to top of head */
  double rest_com[3];        /* whole-body COM in the rest pose, m */
} poise_rig_info;

typedef struct poise_link_info {
  uint32_t struct_size;
  int32_t index;
  int32_t parent;            /* -1 for the pelvis */
  int32_t shape;             /* POISE_SHAPE_* */
  double mass;               /* kg */
  double inertia[9];         /* about the COM, body frame, row-major, kg m^2 */
  double shape_size[3];      /* box: extents x,y,z; capsule: length, radius, 0 (m) */
  double shape_orientation[4];  /* shape frame in body frame, w x y z */
  double rest_com[3];        /* m, world, rest pose (body frame = world axes at rest) */
  double joint_anchor_child[3];   /* joint to parent, in this link's frame (0 for pelvis) */
  double joint_anchor_parent[3];  /* the same joint in the parent's frame */
  char name[32];             /* "pelvis", "spine_lower", ..., NUL-terminated */
} poise_link_info;

typedef struct poise_contact_info {
  uint32_t struct_size;
  int32_t link;              /* foot link index */
  double body_point[3];      /* corner in the foot's body frame, m */
  char name[48];             /* "foot_l.front_outer", ... */
} poise_contact_info;

/* The rig, one link (0 <= link < link_count) and one contact corner (0 <= contact <
 * contact_count), into the caller's struct (struct_size set by the caller); an index out of
 * range gets POISE_ERROR_OUT_OF_RANGE. Owns: the caller's struct. Threads: the clip's
 * context's. */
POISE_API poise_status poise_clip_get_rig(const poise_clip* clip, poise_rig_info* info);
POISE_API poise_status poise_clip_get_link(const poise_clip* clip, int32_t link, poise_link_info* info);
POISE_API poise_status poise_clip_get_contact(const poise_clip* clip, int32_t contact,
                                              poise_contact_info* info);

/* The reference trajectory, into a caller-owned buffer of 7 doubles per link per frame:
 * [frame][link] = px py pz qw qx qy qz. capacity is in doubles. With buffer == NULL,
 * *required is set to the needed capacity and POISE_OK returned. required may be NULL;
 * when given it is set on every call. A capacity below the need: POISE_ERROR_BUFFER_TOO_SMALL, nothing written.
 * Owns: the caller's buffer. Threads: the clip's context's. */
POISE_API poise_status poise_clip_get_reference(const poise_clip* clip, double* buffer,
                                                size_t capacity, size_t* required);

/* Name of the i-th source bone no link uses (0 <= index < unmapped_bone_count).
 * Owns: the clip owns the string; valid until the clip (or its context) is destroyed.
 * Threads: the clip's context's. */
POISE_API poise_status poise_clip_get_unmapped_bone(const poise_clip* clip, int32_t index,
                                                    const char** name);

/* Which source bones a rig link follows (the mapping report). Names are NUL-terminated and
 * truncated to the array; bone indices are -1 when absent. */
typedef struct poise_link_bones {
  uint32_t struct_size;      /* sizeof(poise_link_bones), set by the caller */
  int32_t link;              /* 0..19 */
  int32_t joint_bone;        /* source bone at the link's proximal joint */
  int32_t driver_bone;       /* source bone whose rotation the link follows */
  int32_t end_bone;          /* leaf links: bone marking the far end (head top, toe, ...) */
  int32_t toward_bone;       /* the joint sits toward this bone by toward_fraction, or -1 */
  double toward_fraction;
  char link_name[32];
  char joint[128];
  char driver[128];
  char end[128];
  char toward[128];
} poise_link_bones;

POISE_API poise_status poise_clip_get_link_bones(const poise_clip* clip, int32_t link, poise_link_bones* info);

/* The bone map the clip used, as JSON in the bone-map file format (handle-owned, valid until
 * the clip is destroyed): save it, edit it, give it back through bone_map_file. */
POISE_API poise_status poise_clip_get_bone_map_json(const poise_clip* clip, const char** json);

/* Since 0.3: writes the same bone map JSON to path (atomically, never over the clip's file or
 * bone map file: POISE_ERROR_IO) as an editable template: loading the clip again with
 * bone_map_file = path maps it the same way. Threads: the clip's context's. */
POISE_API poise_status poise_clip_write_bone_map(const poise_clip* clip, const char* path);

/* Since 0.3: the i-th warning about the clip (0 <= index < warning_count), one sentence: a
 * stature outside 1.0-2.3 m (a unit or bone map problem, or not a human) or a retarget joint
 * distance RMS above 30 mm. The same sentences go to the context's log (POISE_LOG_WARNING)
 * when the clip is loaded and into the reports' source.warnings. Owns: the clip owns the
 * string; valid until the clip is destroyed. Threads: the clip's context's. */
POISE_API poise_status poise_clip_get_warning(const poise_clip* clip, int32_t index, const char** text);

/* Writes the JSON report of the clip's current state (rig, reference, retarget quality) to
 * path, atomically: on failure the file that was there is left untouched. Never over the
 * clip's file or bone map file ("Files written" above): POISE_ERROR_IO.
 * Threads: the clip's context's. */
POISE_API poise_status poise_clip_write_report(const poise_clip* clip, const char* path);

/* Since 0.1: POISE_OK when a file may be written at path for this clip (and the results made
 * from it alone), POISE_ERROR_IO naming the input when path reaches the clip's file or its
 * bone map file ("Files written" above). Nothing is written or created; for checking a
 * command's outputs before a long solve. Threads: the clip's context's. */
POISE_API poise_status poise_clip_check_output(const poise_clip* clip, const char* path);


/* ---- Scenes: a file as read, before retargeting ----------------------------------- */

/* A scene lists what a file holds (bones, animations, meshes) and whether and how its
 * skeleton maps onto the rig, without sampling or retargeting anything. */
typedef struct poise_scene poise_scene;

/* Reads a file (or a buffer, as poise_clip_load_memory), in a child process or not as the
 * context's import_isolation says (POISE_IMPORT_CHILD_PROCESS above). Errors: FILE_NOT_FOUND,
 * IMPORT_FAILED (also: the reader crashed or took too long), UNAVAILABLE (no import worker),
 * INVALID_ARGUMENT. The scene belongs to ctx. */
POISE_API poise_status poise_scene_load(poise_context* ctx, const char* path, poise_scene** out);
/* format_hint as poise_clip_load_memory's. */
POISE_API poise_status poise_scene_load_memory(poise_context* ctx, const void* data, size_t size,
                                               const char* format_hint, poise_scene** out);
POISE_API poise_status poise_scene_destroy(poise_scene* scene);

typedef struct poise_scene_info {
  uint32_t struct_size;      /* sizeof(poise_scene_info), set by the caller */
  int32_t bone_count;        /* nodes of the skeleton (assimp's FBX pivot helpers folded away) */
  int32_t animation_count;
  int32_t mesh_count;
  int32_t skinned_mesh_count;
  int32_t humanoid;          /* 1 when a bone map (preset or shape) fits */
  double declared_unit;      /* metres per unit the file declares; 0 when it declares none */
  char format[16];           /* "bvh", "fbx", "gltf", "collada", ... */
  char bone_map[64];         /* the detected map ("cmu_motionbuilder", ..., "names", "topology"), or "" */
  char not_humanoid[256];    /* when humanoid == 0: why, NUL-terminated */
} poise_scene_info;

POISE_API poise_status poise_scene_get_info(const poise_scene* scene, poise_scene_info* info);

typedef struct poise_animation_info {
  uint32_t struct_size;      /* sizeof(poise_animation_info), set by the caller */
  int32_t index;
  double duration;           /* seconds */
  int32_t channel_count;     /* animated nodes */
  int32_t reserved;
  char name[128];            /* as in the file (truncated), NUL-terminated */
  /* Since 0.3: the file's own sampling, as poise_clip_info.source_frame_rate. */
  double frame_rate;         /* 0 when no channel has two keys */
  int32_t frame_count;       /* frames at frame_rate from the first key through duration */
  int32_t morph_channel_count; /* morph target weight channels */
} poise_animation_info;

/* The index-th animation: pass its name or index to poise_scene_load_clip / poise_clip_load. */
POISE_API poise_status poise_scene_get_animation(const poise_scene* scene, int32_t index, poise_animation_info* info);

typedef struct poise_bone_info {
  uint32_t struct_size;      /* sizeof(poise_bone_info), set by the caller */
  int32_t index;
  int32_t parent;            /* -1 at the root */
  int32_t is_joint;          /* 1: a skin joint or animated node */
  char name[128];
} poise_bone_info;

POISE_API poise_status poise_scene_get_bone(const poise_scene* scene, int32_t index, poise_bone_info* info);

/* The same as poise_clip_load on the scene's file, without reading it again. The clip
 * belongs to the scene's context and outlives the scene. */
POISE_API poise_status poise_scene_load_clip(const poise_scene* scene, const poise_import_def* def, poise_clip** out);

/* ---- Export: glTF 2.0 binary on the source skeleton -------------------------------- */

typedef struct poise_result poise_result;

typedef struct poise_export_def {
  uint32_t struct_size;      /* sizeof(poise_export_def) */
  int32_t include_meshes;    /* 1 (default): write the file's meshes, skins, materials back */
  const poise_result* result;/* NULL (default): the clip's retargeted reference; else a
                                cleanup result of this clip (its optimized frames) */
  const char* animation_name;/* NULL: the clip's animation name (or "poise") */
  int32_t rig_skeleton;      /* 1: write the rig itself (a node and a box per link) instead
                                of the source skeleton, for debugging a mapping; default 0 */
  int32_t reserved;          /* 0 */
  /* Since 0.3 (struct_size >= 40; a 0.2 caller's 32 bytes get the defaults below): */
  int32_t keep_units;        /* 0 (default): joint translations in metres, Y up, with no
                                scaled parent (meshes and inverse bind matrices scaled to
                                match); 1: joints in the source's units under a root node
                                "poise_units" carrying the unit scale and up rotation (0.2) */
  int32_t root_motion;       /* POISE_ROOT_MOTION_*: where the travel goes; default HIPS */
  /* Since 0.3 (struct_size >= 48): frames per second of the written animation. 0 (default):
   * the source's own rate (poise_clip_info.source_frame_rate; the solve's rate when the file
   * has none). > 0 (at most 1000): resampled to that rate. At another rate than the solve's
   * the file's animation is sampled again at that rate: the reference is retargeted again
   * from it (an export of the reference at the source rate gives back the source's keys); a
   * cleanup result is resampled in time (positions linear, rotations slerp) while the bones
   * no link drives keep their source animation. Morph target weights are carried at the same
   * rate. */
  double frame_rate;
  /* Since 0.3 (struct_size >= 56): */
  int32_t range_only;        /* 0 (default): a result of a range of the clip (a cleanup,
                                an edit that keeps the cycle's length) is written as the
                                WHOLE clip at the clip's frame times: the source's animation
                                outside the range, the result inside, and for
                                seam_blend_frames frames outside each end of the range the
                                result's offset from the source at that end fading out
                                (rotations slerped, translations lerped, weight
                                0.5 (1 + cos(pi k / (seam_blend_frames + 1))) k frames from
                                the end), so the range is exactly the result and the frames
                                past the blend exactly the source. 1: the range's frames
                                alone, from time 0 (0.2's behaviour). The reference (result
                                NULL), a transition's result, an edit that changes the
                                cycle's length and rig_skeleton write their own frames
                                either way. */
  int32_t seam_blend_frames; /* 6 (default; 0.1 s at 60 fps); 0 cuts without a blend; 0..120 */
} poise_export_def;

/* Root motion of an export (poise_export_def.root_motion; docs/export.md). */
#define POISE_ROOT_MOTION_HIPS      0  /* as the source: the hips carry the travel */
#define POISE_ROOT_MOTION_ROOT_BONE 1  /* a new bone "root" on the floor under the hips, parent
                                          of the source's roots, carries the hips' floor
                                          projection and heading (yaw, averaged over 0.5 s):
                                          what Unreal's root motion extraction takes */
#define POISE_ROOT_MOTION_IN_PLACE  2  /* the hips' straight-line horizontal travel from the
                                          first frame to the last taken off, in proportion to
                                          time: sway, bob and turns stay, the cycle loops */

POISE_API void poise_export_def_default(poise_export_def* def);

/* Writes the motion onto the clip's SOURCE skeleton as a .glb at path: mapped bones follow
 * the rig links, the root follows the pelvis, other bones keep their source animation; in
 * metres, Y up; at the source's frame rate unless def->frame_rate says otherwise (since
 * 0.3), with the file's morph targets and this animation's morph target weights. The file
 * always has a skin over the skeleton (the meshes' own, or without a skinned mesh one with no
 * mesh, its inverse bind matrices from the rest pose), so importers such as Blender's build
 * one armature. Written to a temporary file and renamed when complete; never over an input
 * of the clip or of def->result ("Files written" above: POISE_ERROR_IO). The path must end in
 * .glb (any case): the file is glTF binary, and a name such as .fbx, .bvh or .gltf would have
 * the next tool read it as another format (POISE_ERROR_INVALID_ARGUMENT, nothing written).
 * Errors: INVALID_ARGUMENT, INVALID_HANDLE, IO. Since 0.3, poise_clip_export writes FBX and
 * BVH as well; this function stays glTF binary only. */
POISE_API poise_status poise_clip_export_gltf(const poise_clip* clip, const char* path, const poise_export_def* def);

/* Since 0.3: the same motion in the format the path's extension names, in any case: .glb (as
 * poise_clip_export_gltf), .fbx (binary FBX 7.5 through assimp's exporter: the skeleton as an
 * armature of LimbNodes with one animation stack, every bone keyed at every frame, the unit
 * in UnitScaleFactor, Y up, the frame rate in GlobalSettings; a source without a skinned mesh
 * gets a one-triangle placeholder mesh "poise_skeleton" bound to the root, since importers
 * build an armature only from skinned bones) or .bvh (text: the rest pose world-aligned, Z X Y
 * rotation channels on every joint, positions on the roots and on joints whose offset moves,
 * Y up). The motion is the one poise_clip_export_gltf writes for the same def: its frame rate
 * (def->frame_rate), a cleaned range in its whole clip (def->range_only), metres baked into the
 * joints or kept (def->keep_units: FBX's UnitScaleFactor then carries the unit; BVH, having
 * no scale, is in metres either way), def->root_motion. FBX and BVH hold no morph targets.
 * docs/export.md says what each format keeps and loses. Any other
 * extension: POISE_ERROR_INVALID_ARGUMENT naming the three, nothing written. def->rig_skeleton
 * writes .glb only. Written as poise_clip_export_gltf writes (temporary file, rename, never
 * over an input). Errors: INVALID_ARGUMENT, INVALID_HANDLE, IO. */
POISE_API poise_status poise_clip_export(const poise_clip* clip, const char* path, const poise_export_def* def);

/* Since 0.3: one animation of a multi-animation export (poise_export_gltf_multi). */
typedef struct poise_export_item {
  uint32_t struct_size;      /* sizeof(poise_export_item) */
  int32_t reserved;          /* 0 */
  const poise_clip* clip;    /* required */
  const poise_result* result;/* NULL: the clip's retargeted reference; else a cleanup result of
                                this clip */
  const char* animation_name;/* NULL or "": the clip's animation name (or "poise") */
} poise_export_item;

/* Fills *item with defaults (no clip). NULL is ignored. */
POISE_API void poise_export_item_default(poise_export_item* item);

/* Since 0.3: writes `count` animations into one .glb at path, in the order given, with
 * their names: for instance every animation of a file, each loaded as its own clip
 * (poise_scene_load_clip with each index) and optionally cleaned. All clips must come from
 * one file (the same skeleton: bone names and parents), which gives the nodes, meshes,
 * morph targets, materials and textures, once; each animation carries its own morph target
 * weights. `items` is an array of `count` structs of items[0].struct_size bytes each (set
 * each one's struct_size; start from poise_export_item_default). def may be NULL;
 * def->include_meshes and def->frame_rate apply to every animation; def->result and
 * def->animation_name must be NULL and def->rig_skeleton 0. Errors: INVALID_ARGUMENT (count
 * < 1, a NULL clip, clips of different skeletons, a result not cleaned from its item's clip,
 * two animations with one name, a path not ending in .glb, the def fields above), 
 * INVALID_HANDLE, IO (as poise_clip_export_gltf, never over an input of any item). The
 * context of errors is the first clip's. Threads: that context's. */
POISE_API poise_status poise_export_gltf_multi(const poise_export_item* items, int32_t count, const char* path,
                                               const poise_export_def* def);

/* ---- Cleanup: the physically valid motion ----------------------------------------- */

#define POISE_METHOD_PENALTY    0  /* exact penalty, rho 1e3 -> 1e5 -> 1e6 -> 1e7 (default) */
#define POISE_METHOD_RELAXATION 1  /* relaxation, alpha 1e-4 -> 1e-8 */

#define POISE_MAX_SCHEDULE 16

/* Objective weights, in this order in poise_solve_settings.weights (docs/method.md gives each
 * term). Every weight is >= 0; 0 switches its term off. poise_weight_name() gives each one's
 * name, the same the `poise` command's --weight NAME=W takes. Defaults: cleanup / edit /
 * transition. The array has room for POISE_MAX_WEIGHTS: a later version adds weights at the
 * end without changing the struct; the entries past POISE_WEIGHT_COUNT must be 0. */
#define POISE_WEIGHT_LINK_POSITION        0  /* 50 */
#define POISE_WEIGHT_COM_POSITION         1  /* 10 */
#define POISE_WEIGHT_LINK_ORIENTATION     2  /* 10 */
#define POISE_WEIGHT_ANGULAR_VELOCITY     3  /* 0.1 */
#define POISE_WEIGHT_TORQUE               4  /* 1e-5 */
#define POISE_WEIGHT_CONTACT_VARIABILITY  5  /* 2e-5 */
#define POISE_WEIGHT_TORQUE_VARIABILITY   6  /* 2e-6 */
#define POISE_WEIGHT_FOOT_LOAD_SPREAD     7  /* 0: spread of each foot's load over its corners */
#define POISE_WEIGHT_COM_OVER_FEET        8  /* 10: COM over the feet (editing terms only) */
#define POISE_WEIGHT_KNEE_DIRECTION       9  /* 0 / 0 / 1000 */
#define POISE_WEIGHT_FOOT_GROUND_VELOCITY 10 /* 0 / 10 / 10: foot velocity near the ground */
#define POISE_WEIGHT_GAP_ANGULAR_VELOCITY 11 /* 0 / 0 / 0.1: a transition gap's joint angular
                                                velocities against the initial blend's */
#define POISE_WEIGHT_COUNT                12 /* the weights this version has */
#define POISE_MAX_WEIGHTS                 32 /* the array's size */

/* The name of weight `index` ("link_position", ... "gap_angular_velocity"), or NULL outside
 * [0, POISE_WEIGHT_COUNT). Threads: any thread. Owns: the string is static. */
POISE_API const char* poise_weight_name(int32_t index);

typedef struct poise_progress {
  uint32_t struct_size;   /* sizeof the struct this library fills; read only what you know */
  int32_t step;           /* continuation step, 0-based (an edit: its increment) */
  int32_t step_count;
  int32_t iteration;      /* solver iteration within the step, from 1 */
  double objective;
  double infeasibility;   /* largest constraint violation, in the solver's scaled units */
  double fraction;        /* estimate of the whole solve done: never decreases, below 1 until
                             the last call, exactly 1 on it */
  /* Since 0.1 (struct_size >= 48): */
  int32_t done;           /* 1 on the last call, made when the solve ended, else 0 */
  int32_t reserved;       /* 0 */
} poise_progress;

/* Called on the thread that called the solve (poise_clip_clean, poise_result_edit,
 * poise_clip_transition): once after every solver iteration (iteration 1, 2, ... of each
 * continuation step; a step's starting point is not an iteration), so a solve that is not
 * cancelled makes as many such calls as poise_result_info.total_iterations; then, when the
 * solve ended without being cancelled (solved, failed, or stopped by a limit), one last call
 * with done = 1 and fraction = 1 whose return value is ignored. Return nonzero to cancel: the
 * solve stops at once (no further iteration, no further call, not even the last one; later
 * continuation steps do not run) and the call returns POISE_ERROR_CANCELLED with the best
 * point so far in its result, whose total_iterations counts the calls made (the cancelling
 * one included). `progress` is valid during the call only. The callback
 * may use other contexts but must not start a solve (the process-wide solve lock is held:
 * it would wait forever) nor destroy the clip or its context. To cancel from another
 * thread or a signal handler, set a flag the callback reads. */
typedef int32_t (*poise_progress_fn)(void* user_data, const poise_progress* progress);

/* The settings of a solve, one struct shared by cleanup, edit and transition (since 0.2). Each
 * job's *_def_default() fills its own defaults; poise_solve_settings_default() gives the
 * cleanup's. Every value is checked by the library: one out of range is refused with
 * POISE_ERROR_INVALID_ARGUMENT naming the field. */
typedef struct poise_solve_settings {
  int32_t method;                /* POISE_METHOD_*; default PENALTY */
  int32_t scaling;               /* 1 (default): characteristic units; 0: SI units */
  int32_t schedule_count;        /* 0: the method's default schedule (edits: rho 1e7 per warm
                                    increment; a cold one uses the start's) */
  int32_t max_iterations;        /* per continuation step, >= 1; default 3000 */
  double schedule[POISE_MAX_SCHEDULE]; /* rho (penalty) or alpha (relaxation) per step, > 0 */
  double weights[POISE_MAX_WEIGHTS];   /* POISE_WEIGHT_*; the rest 0 */
  double friction;               /* Coulomb coefficient, > 0; default 1.0 */
  double gravity[3];             /* m/s^2; default (0, -9.81, 0). Edits: the start's (slope_deg
                                    rotates it); a different value is refused */
  double orientation_limit_deg;  /* search limit per joint around the start, > 0; default 10 */
  double position_limit_m;       /* search cube half-side per link, > 0; default 0.2 */
  double max_seconds;            /* whole solve, wall clock, >= 0; 0 = no limit */
  double tolerance;              /* solver tolerance, (0, 1]; default 1e-8 */
  double unit_mass;              /* scaling: characteristic units to use instead of the fit, */
  double unit_length;            /*   all three > 0 to take effect; default 0 (fit them) */
  double unit_time;
  double foot_velocity_height_m; /* H of the foot-ground-velocity term, > 0; default 0.05 */
  double min_foot_separation_m;  /* constraint between the feet, [0, 1]; 0 = off (transitions 0.12) */
  double min_hand_hip_separation_m; /* between each hand and the pelvis, [0, 1]; idem */
  double reserved[8];            /* 0 */
} poise_solve_settings;

/* Fills *settings with the cleanup's defaults. NULL is ignored. Threads: any thread. */
POISE_API void poise_solve_settings_default(poise_solve_settings* settings);

typedef struct poise_cleanup_def {
  uint32_t struct_size;          /* sizeof(poise_cleanup_def) */
  int32_t cyclic;                /* 1: the motion repeats (all frames obey the dynamics) */
  int32_t offset_from_reference; /* cyclic: 1 (default) takes the offset between cycles from
                                    the range's last frame (the next cycle's first), which
                                    is then not optimized; 0 uses cyclic_yaw/translation */
  int32_t keep_ground;           /* 0 (default): move the range so its lowest foot corner
                                    touches the ground (the clip's own ground can sit under a
                                    T-pose far away); 1: keep the ground of the whole clip */
  double cyclic_yaw;             /* radians about +Y, when offset_from_reference = 0 */
  double cyclic_translation[3];  /* metres (horizontal), idem */
  double range_start;            /* seconds of the clip; range_end <= range_start = whole clip */
  double range_end;
  poise_solve_settings settings;
  poise_progress_fn progress;    /* may be NULL */
  void* progress_user_data;
  /* Since 0.3: in-place input, a walk or run exported "in place" (the hips do not travel, the
   * stance feet slide backwards as on a treadmill). Cleaned as it is it stays a moonwalk; so
   * the range is looked at first (POISE_IN_PLACE_* below, poise_result_get_in_place), and an
   * in-place range is cleaned as the travelling motion it stands for: the velocity of its
   * planted feet, reversed, is added to every frame (and to cyclic_translation when given),
   * so the stance feet are still. The result (its trajectory, checks and report) travels;
   * poise_clip_export_gltf takes the travel off again unless keep_travel. */
  int32_t in_place;              /* POISE_IN_PLACE_*; default AUTO */
  int32_t keep_travel;           /* 0 (default): exports of the result come back in place, as
                                    the input was; 1: they keep the travel added */
  /* Since 0.3: coarse to fine in time, >= 0. Every continuation step but the last is solved at
   * about this rate (frames per second, over the same span or cycle period), and its optimum,
   * interpolated to the solve's own rate, starts the last step there; the result is at the
   * solve's rate. 0 (default) = off: every step at the solve's rate. At 30 it ended at worse
   * optima than the single-rate solve (docs/solver.md, "Coarse to fine in time"). No effect on a clip solved at or below 4/3 of this rate, with fewer than 4
   * frames at it, or with a one-step schedule. */
  double coarse_fps;
} poise_cleanup_def;

/* poise_cleanup_def.in_place (since 0.3). AUTO: cleaned travelling when the range's planted
 * feet (each foot's lowest corner within 30 mm of the ground) move together at 0.25 m/s or
 * more while the hips move at most 0.3 times as fast (docs/method.md, "In-place input"); standing
 * and travelling clips are cleaned as they are. YES: always cleaned with the planted feet's
 * velocity taken out (a warning when the range does not look in place). NO: never (a warning
 * when it looks in place). */
#define POISE_IN_PLACE_AUTO 0
#define POISE_IN_PLACE_YES  1
#define POISE_IN_PLACE_NO   2

/* Fills *def with defaults (the chapter's method, schedules and weights). NULL is ignored.
 * Threads: any thread. */
POISE_API void poise_cleanup_def_default(poise_cleanup_def* def);

/* Optimizes the clip's reference into a physically valid motion and validates it.
 * Blocks until done. Solves are serialized process-wide (Debian's MUMPS is not thread-safe):
 * a second thread's call waits. Returns POISE_OK when the last continuation step reached the
 * solver's optimal status and every earlier one its optimal or acceptable status (an earlier
 * step only starts the next). A later step that fails in the solver (restoration failed,
 * diverging iterates) is first retried from the last optimum with a smaller increase of the
 * penalty, twice at most; the report's steps keep the failed attempt.
 * POISE_ERROR_SOLVER_FAILED when a step did not (iteration or time
 * limit, solver failure) and POISE_ERROR_CANCELLED when the progress callback stopped it: in
 * both cases *out still receives a result holding the best point found and its residuals.
 * Owns: def is read during the call only; the result belongs to the clip's context (freed
 * by poise_result_destroy or with the context) and does not depend on the clip staying
 * alive. Threads: the clip's context's; blocks; other threads' solves wait for this one. */
POISE_API poise_status poise_clip_clean(poise_clip* clip, const poise_cleanup_def* def, poise_result** out);

/* ---- Since 0.3: a long take cleaned in overlapping windows (docs/windows.md) ----------------
 * Three stages, each callable from its own process (a farm's task), all keyed by a work folder
 * that holds plan.json and every window's result: plan the take, solve window K (any order, in
 * parallel across processes), join. Every stage takes the same clip (same file, animation and
 * import settings) and the same cleanup def; a work folder planned for another take or other
 * settings is refused with POISE_ERROR_INVALID_ARGUMENT, never overwritten. A window already
 * solved is never solved again (resumable). Cyclic ranges and in-place input longer than one
 * window are refused (INVALID_ARGUMENT): clean them as one problem. */
typedef struct poise_windows_def {
  uint32_t struct_size;          /* sizeof(poise_windows_def) */
  int32_t reserved;              /* 0 */
  double window_seconds;         /* a range longer than this is cut into windows; 0 = never
                                    (one problem); default 2 */
  double overlap_seconds;        /* shared by two neighbouring windows, > 0; default 0.25 */
  const char* options;           /* the caller's text, kept in plan.json as "options" (the
                                    command line, for a later stage to rebuild its clip and
                                    def); NULL = "" */
} poise_windows_def;

typedef struct poise_windows_plan_info {
  uint32_t struct_size;          /* set by the caller */
  int32_t window_count;          /* 1: the range fits one window (nothing written: clean it
                                    with poise_clip_clean) */
  int32_t first_frame;           /* clip frame of the take's first frame */
  int32_t frames;                /* of the whole take */
  int32_t overlap_frames;
  int32_t reserved;              /* 0 */
  double window_seconds, overlap_seconds;
} poise_windows_plan_info;

typedef struct poise_window_info {
  uint32_t struct_size;          /* set by the caller */
  int32_t index, first_frame, frames;  /* first_frame: clip frame */
  int32_t done;                  /* 1: its record is written (solved, or failed after its retry) */
  int32_t ok;                    /* 1: solved or acceptable; its solution is used as it is */
  int32_t reused;                /* 1: this call found it solved and solved nothing */
  int32_t iterations;            /* both attempts' */
  int32_t attempts;              /* 1, or 2 when the first failed and it was retried */
  int32_t reserved;              /* 0 */
  double seconds;                /* solve time, both attempts */
  char status[32];               /* "pending", "solved", "acceptable", "max_iterations", ... */
  char host[64];                 /* where it was solved */
  char message[224];
  char first_failure[224];       /* why the first attempt failed, when retried */
  double peak_rss_mb;            /* peak resident memory of the process that solved it */
} poise_window_info;

/* Fills *def with defaults. NULL is ignored. Threads: any thread. */
POISE_API void poise_windows_def_default(poise_windows_def* def);

/* Plans the clip's range (def->range_start/end) in windows and, when there is more than one,
 * writes work_dir/plan.json (creating the folder; the same plan already there is kept with its
 * windows' results). *plan (struct_size set by the caller) receives the plan. Errors:
 * INVALID_ARGUMENT (a bad window or overlap, a window too short for its overlap, a cyclic or
 * in-place range longer than a window, a work folder of another plan), IO. Threads: the clip's
 * context's. */
POISE_API poise_status poise_clip_plan_windows(poise_clip* clip, const poise_cleanup_def* def,
                                               const poise_windows_def* windows, const char* work_dir,
                                               poise_windows_plan_info* plan);
/* The plan in work_dir, without a clip; and its "options" text into the caller's buffer
 * (NUL included in *required; buffer NULL: *required only). Errors: FILE_NOT_FOUND,
 * IMPORT_FAILED (not a plan), BUFFER_TOO_SMALL. Threads: any thread. */
POISE_API poise_status poise_windows_get_plan(const char* work_dir, poise_windows_plan_info* plan);
POISE_API poise_status poise_windows_get_options(const char* work_dir, char* buffer, size_t capacity,
                                                 size_t* required);
/* Window `index`'s state as its files say (status "pending" before it is solved). Threads: any. */
POISE_API poise_status poise_windows_get_window(const char* work_dir, int32_t index, poise_window_info* info);

/* Solves window `index` (0-based) of the plan in work_dir, unless it is solved already (then
 * reused = 1 and nothing is solved). A first attempt that does not reach a usable point is
 * retried once, started from the neighbouring windows' solutions where they are solved (else
 * from its own best point). Writes the window's result and its record atomically. POISE_OK when
 * the window is solved or acceptable, POISE_ERROR_SOLVER_FAILED otherwise (*info says why);
 * INVALID_ARGUMENT for an index outside the plan or a clip or def that is not the plan's. The
 * def's progress callback sees the window's solve. info may be NULL. Threads: the clip's
 * context's; blocks; solves are serialized process-wide as for poise_clip_clean. */
POISE_API poise_status poise_clip_solve_window(poise_clip* clip, const poise_cleanup_def* def, const char* work_dir,
                                               int32_t index, poise_window_info* info);

/* Joins the plan's windows into one result over the whole take, as poise_clip_clean returns
 * one: windows not solved yet are solved first, in this call; the overlaps are blended, each
 * seam re-solved between its held neighbours, and the whole take validated. Its report gains
 * "windows" and "seams" (docs/report.md); export it like any cleanup. POISE_OK when every
 * window and seam is solved (as for poise_clip_clean, an acceptable one is not), else
 * POISE_ERROR_SOLVER_FAILED with the result (its message names the windows that failed and why). Threads: as poise_clip_clean. */
POISE_API poise_status poise_clip_join_windows(poise_clip* clip, const poise_cleanup_def* def, const char* work_dir,
                                               poise_result** out);

/* Destroys a result. NULL is a no-op; a destroyed or forged handle gets
 * POISE_ERROR_INVALID_HANDLE. Threads: its context's. */
POISE_API poise_status poise_result_destroy(poise_result* result);

typedef struct poise_result_info {
  uint32_t struct_size;
  int32_t solved;                /* 1 when the last step reached the optimal status (above) */
  int32_t frame_count;           /* optimized frames */
  int32_t cyclic;
  int32_t step_count;
  int32_t total_iterations;
  int32_t variables, constraints, jacobian_nonzeros, hessian_nonzeros;
  double total_seconds;
  double scaling_mass, scaling_length, scaling_time;  /* units used (1,1,1 when off) */
  double force_max_bw;           /* independent check: max Newton residual / body weight */
  double torque_max_bwm;         /* max Euler residual / (body weight x 1 m) */
  double joint_gap_max_mm;
  double penetration_max_mm;
  double complementarity_max;    /* independent check, reference units (docs/report.md) */
  double friction_cone_max_n;
  double input_hand_of_god_max_bw;   /* the raw input's external wrench need */
  double input_hand_of_god_mean_bw;
  double output_hand_of_god_max_bw;
  double link_position_rms_mm;   /* deviation from the reference */
  double com_rms_mm;
  double orientation_rms_deg;
  double cyclic_yaw;             /* offset used between cycles */
  double cyclic_translation[3];
  char status[32];               /* "solved", "max_iterations", "time_limit", "cancelled", ... */
  char message[224];
  /* Appended after the first layout (which ended here, 456 bytes): */
  double input_hand_of_god_torque_max_bwm;  /* raw input's external moment need, bw x 1 m */
  double output_hand_of_god_mean_bw;
  double ground_shift_m;         /* vertical shift applied to the range (keep_ground = 0) */
  /* Since 0.3: the linear solver's (MUMPS's) own figures over all continuation steps
   * (docs/report.md, "solver"). factorizations is -1 (and the rest 0) when they were not
   * counted: a host that bound another copy of MUMPS's dmumps_c before libpoise's. */
  int32_t factorizations;        /* numeric factorizations of the KKT matrix (>= iterations) */
  int32_t max_front_size;        /* order of the largest frontal matrix, MUMPS INFOG(11) */
  double factorization_seconds;  /* wall clock inside the factorizations */
  double factorization_flops;    /* floating-point operations of elimination, RINFOG(3) summed */
  double factor_entries;         /* entries in the factors of one factorization (the largest), INFOG(29) */
} poise_result_info;

typedef struct poise_solver_step {
  uint32_t struct_size;
  int32_t iterations;
  double param;                  /* rho or alpha */
  double seconds;
  double objective;
  double complementarity_max;
  double eval_seconds;           /* function and derivative evaluations */
  double linear_solver_seconds;
  char solver_status[48];
  /* Since 0.3: the same figures as poise_result_info's, for this step alone. */
  int32_t factorizations;
  int32_t max_front_size;
  double factorization_seconds;
  double factorization_flops;
  double factor_entries;
} poise_solver_step;

/* Summary and one continuation step (0 <= step < step_count) into the caller's struct
 * (struct_size set by the caller). Owns: the caller's struct. Threads: the result's
 * context's. */
POISE_API poise_status poise_result_get_info(const poise_result* result, poise_result_info* info);
POISE_API poise_status poise_result_get_step(const poise_result* result, int32_t step, poise_solver_step* info);

/* Since 0.3: what a cleanup found and did about in-place input (poise_cleanup_def.in_place),
 * as the report's "in_place" section says it. Velocities are horizontal, m/s, world frame. */
typedef struct poise_in_place_info {
  uint32_t struct_size;          /* sizeof(poise_in_place_info), set by the caller */
  int32_t known;                 /* 1: a cleanup of this library; 0 (the rest 0): an edit, a
                                    transition, or a result read from a report */
  int32_t mode;                  /* POISE_IN_PLACE_* the cleanup was given */
  int32_t detected;              /* 1: the range looked in place */
  int32_t applied;               /* 1: it was cleaned with travel_velocity added */
  int32_t removed_on_export;     /* 1: exports take travel_velocity off again (not keep_travel) */
  int32_t stance_samples;        /* planted foot-frame pairs measured */
  int32_t reserved;              /* 0 */
  double travel_velocity[3];     /* added to the reference; 0 unless applied */
  double travel_speed;           /* its length */
  double stance_velocity[3];     /* the planted feet's common velocity in the input */
  double hips_velocity[3];       /* the pelvis' mean velocity in the input */
  double coherent_fraction;      /* share of the planted samples moving with stance_velocity */
  char reason[192];              /* why it is, or is not, in place */
} poise_in_place_info;

/* Errors: INVALID_ARGUMENT (info NULL), INVALID_HANDLE, STRUCT_SIZE. Threads: the result's
 * context's. */
POISE_API poise_status poise_result_get_in_place(const poise_result* result, poise_in_place_info* info);

/* The settings the result was solved with (a result read from a report: its method and
 * physics, the rest the defaults), e.g. to edit it with the same ones. Errors:
 * INVALID_ARGUMENT, INVALID_HANDLE. Threads: the result's context's. */
POISE_API poise_status poise_result_get_settings(const poise_result* result, poise_solve_settings* settings);

/* Optimized link poses, 7 doubles per link per frame (px py pz qw qx qy qz), caller-owned
 * buffer of `capacity` doubles; buffer == NULL: *required set, POISE_OK; a buffer smaller
 * than required gets POISE_ERROR_BUFFER_TOO_SMALL and is not written. Owns: the caller's
 * buffer. Threads: the result's context's (so for the two functions below). */
POISE_API poise_status poise_result_get_trajectory(const poise_result* result, double* buffer, size_t capacity,
                                                   size_t* required);
/* Joint wrenches on the child link, world frame, 6 doubles per joint per frame
 * (fx fy fz tx ty tz); same buffer rules. */
POISE_API poise_status poise_result_get_joint_wrenches(const poise_result* result, double* buffer,
                                                       size_t capacity, size_t* required);
/* Ground forces at the foot corners, world frame, 4 doubles per corner per frame
 * (fx fy fz gap_m); same buffer rules. */
POISE_API poise_status poise_result_get_contacts(const poise_result* result, double* buffer, size_t capacity,
                                                 size_t* required);

/* The JSON report of the cleanup (keys documented in docs/report.md), written atomically:
 * on failure the file that was there is left untouched. Never over any input of the result
 * ("Files written" above: its clips' files, or the report it was loaded from and the source
 * that report names), whether or not its clip still lives: POISE_ERROR_IO.
 * Threads: the result's context's. */
POISE_API poise_status poise_result_write_report(const poise_result* result, const char* path);

/* ---- Validation: the motion played on a Bullet ragdoll (docs/ragdoll.md) -------------------
 * The rig as a btMultiBody (floating pelvis, 19 spherical joints, the optimizer's masses,
 * inertias and shapes) on a ground plane with the same friction, driven per frame by joint PD
 * toward the target's joint rotations, plus the optimizer's joint torques as feedforward for a
 * cleaned motion; nothing ever pushes the root. Deterministic. */

typedef struct poise_validate_def {
  uint32_t struct_size;          /* sizeof(poise_validate_def) */
  int32_t substeps;              /* Bullet steps per frame; default 8, 1..1000 */
  int32_t cycles;                /* cyclic motions are played this many times; default 5 */
  int32_t self_collision;        /* 1 (default): links that are not parent and child collide,
                                    except pairs touching at rest or in the motion */
  int32_t solver_iterations;     /* Bullet constraint solver iterations; default 50 */
  int32_t reserved;              /* 0 */
  double pd_frequency_hz;        /* joint PD natural frequency; default 40 (gains: docs/ragdoll.md) */
  double pd_damping_ratio;       /* default 1 */
  /* Since 0.3: */
  int32_t controller;            /* POISE_CONTROLLER_PD (0, the default and the only one before
                                    0.3): runs CLEANED_FF, CLEANED_PD, INPUT_PD; or
                                    POISE_CONTROLLER_TRACKING: those and the tracking controller's
                                    CLEANED_TRACKING, INPUT_TRACKING (docs/ragdoll.md) */
  int32_t reserved_0_3;          /* 0 */
} poise_validate_def;

/* poise_validate_def.controller */
#define POISE_CONTROLLER_PD       0  /* joint PD, plus the optimizer's torques for a cleaned motion */
#define POISE_CONTROLLER_TRACKING 1  /* that plus a balance layer: whole-body momentum through the feet
                                        touching, contact forces in their friction cones, joint torques
                                        from the rig's inverse dynamics; never a force on the root */

/* The runs of a validation, in poise_validation_info and for poise_result_get_tracking_curve. */
#define POISE_RAGDOLL_CLEANED_FF 0  /* cleaned motion, PD + the optimizer's joint torques */
#define POISE_RAGDOLL_CLEANED_PD 1  /* cleaned motion, PD only */
#define POISE_RAGDOLL_INPUT_PD   2  /* raw retargeted input, PD only (it has no torques) */
/* Since 0.3, with POISE_CONTROLLER_TRACKING (in poise_validation_info.tracking_runs[run - 3]): */
#define POISE_RAGDOLL_CLEANED_TRACKING 3  /* cleaned motion, the tracking controller */
#define POISE_RAGDOLL_INPUT_TRACKING   4  /* raw input, the tracking controller (its feedforward: the
                                             rig's inverse dynamics of its motion) */

typedef struct poise_ragdoll_run {
  int32_t played;                /* 0: this run was not made (cleaned runs of poise_clip_validate) */
  int32_t feedforward;           /* 1: the optimizer's torques were applied */
  int32_t frames;                /* frames played, all cycles */
  int32_t fell;                  /* pelvis below half its target height or trunk tilted > 60 deg */
  double fell_at_s;              /* first such time from the start of playback; -1 if it did not fall */
  double tracking_rms_mm;        /* link COM distance from the target, RMS over frames and links */
  double tracking_max_mm;        /* worst link, worst frame */
  double root_drift_m;           /* pelvis distance from its target at the last frame */
} poise_ragdoll_run;

typedef struct poise_validation_info {
  uint32_t struct_size;          /* sizeof(poise_validation_info), set by the caller */
  int32_t reserved;
  poise_ragdoll_run runs[3];     /* indexed by POISE_RAGDOLL_* */
  /* Since 0.3: */
  poise_ragdoll_run tracking_runs[2]; /* [POISE_RAGDOLL_CLEANED_TRACKING - 3], [..._INPUT_TRACKING - 3];
                                         played 0 unless def.controller is TRACKING */
} poise_validation_info;

/* Fills *def with defaults. NULL is ignored. Threads: any thread. */
POISE_API void poise_validate_def_default(poise_validate_def* def);

/* Plays the cleaned motion (with and without feedforward) and the raw input it was optimized
 * against on the ragdoll; info (may be NULL) receives the three runs, and the result's report
 * gains its "bullet" section (replacing an earlier validation's). def NULL: defaults. Takes
 * a second or less (the default jump's three runs: 0.5 s). Owns: def and info are the caller's.
 * Threads: the result's context's. */
POISE_API poise_status poise_result_validate(poise_result* result, const poise_validate_def* def,
                                             poise_validation_info* info);

/* Plays the clip's raw retargeted input (the whole clip, open) on the ragdoll, PD only: "will
 * this file play without a hand of god?" before any cleanup. info gets runs[INPUT_PD]; the
 * clip's report (poise_clip_write_report) gains a "bullet" section. Threads: the clip's
 * context's. */
POISE_API poise_status poise_clip_validate(poise_clip* clip, const poise_validate_def* def,
                                           poise_validation_info* info);

/* Per-frame tracking error (mm, RMS over links) of one run (POISE_RAGDOLL_*) of the last
 * poise_result_validate, one double per frame played; buffer rules as poise_result_get_trajectory.
 * POISE_ERROR_INVALID_ARGUMENT when the result was not validated, run is unknown, or a tracking
 * run was asked of a validation made with POISE_CONTROLLER_PD. */
POISE_API poise_status poise_result_get_tracking_curve(const poise_result* result, int32_t run, double* buffer,
                                                       size_t capacity, size_t* required);

/* Reads a cleanup report written by poise_result_write_report (this version's: it carries the
 * rig's shapes and the reference) back into a result: the same motion, forces and physics, its
 * independent check recomputed, ready for poise_result_validate or the export-free calls above.
 * POISE_ERROR_FILE_NOT_FOUND, or POISE_ERROR_IMPORT_FAILED naming what is missing. Owns: the
 * result belongs to ctx. Threads: ctx's. */
POISE_API poise_status poise_result_load_report(poise_context* ctx, const char* path, poise_result** out);
/* ---- HTML report: see the result in a browser ---------------------------------------- */

typedef struct poise_html_def {
  uint32_t struct_size;      /* sizeof(poise_html_def) */
  int32_t include_mesh;      /* 1 (default): draw the source character when its file has meshes;
                                0: always the rig's boxes */
  const char* title;         /* NULL or "": the input file's name; copied during the call */
} poise_html_def;

/* Fills *def with defaults. NULL is ignored. Threads: any thread. */
POISE_API void poise_html_def_default(poise_html_def* def);

/* 1 when this library can write HTML reports (it embeds three.js, vendored at build time
 * from the npm package that tools/setup.sh installs), 0 otherwise. Threads: any thread. */
POISE_API int32_t poise_html_report_available(void);

/* Writes one self-contained HTML file (three.js, scripts and data embedded: it opens without
 * network access) that plays the raw retargeted input and the cleaned motion side by side or
 * overlaid, on the source character when its file has a mesh (else the rig's boxes), with
 * contact force arrows, the input's penetration and floating marked, plots of the contact gap
 * and normal force per foot corner, the hand of god of input and output, joint torques and
 * the solver's progress, and a table of the report's numbers (docs/report.md). Written
 * atomically; never over any input of the result, as poise_result_write_report
 * (POISE_ERROR_IO). def may be NULL. Errors:
 * INVALID_ARGUMENT, INVALID_HANDLE, STRUCT_SIZE, IO, UNAVAILABLE (built without three.js).
 * Owns: path and def are read during the call only. Threads: the result's context's. */
POISE_API poise_status poise_result_write_html(const poise_result* result, const char* path,
                                               const poise_html_def* def);
/* ---- Editing and transitions (docs/editing.md) ------------------------------------- */

/* Result kinds (poise_edit_info.kind). */
#define POISE_RESULT_CLEANUP    0
#define POISE_RESULT_EDIT       1
#define POISE_RESULT_TRANSITION 2

/* An edit of a solved cyclic motion: parameters are absolute, measured from the unedited
 * clip (slope 0, no heading change, the clip's stride and cycle length), and reached by
 * continuation in increments of at most the step sizes, each a warm-started solve. */
typedef struct poise_edit_def {
  uint32_t struct_size;          /* sizeof(poise_edit_def) */
  int32_t frames;                /* frames per cycle; 0 (default) = the clip's own; else 4..1000 */
  double slope_deg;              /* ground slope along the travel, uphill > 0; |.| < 60 */
  double heading_deg;            /* heading change per cycle (left > 0); |.| <= 360 */
  double stride_m;               /* horizontal travel per cycle; 0 (default) = the clip's own */
  double slope_step_deg;         /* increments: 5, 10, 0.05, 3 (the chapter's) */
  double heading_step_deg;
  double stride_step_m;
  int32_t frames_step;
  int32_t reserved0;             /* 0 */
  poise_solve_settings settings; /* each increment's; defaults: the cleanup's with foot ground
                                    velocity 10. To continue with the start's own settings,
                                    copy them in with poise_result_get_settings. The method
                                    and gravity must be the start's */
  poise_progress_fn progress;    /* step = increment; may be NULL */
  void* progress_user_data;
} poise_edit_def;

POISE_API void poise_edit_def_default(poise_edit_def* def);

/* Edits `start` (a cyclic cleanup result or an earlier edit, solved) into a new result of the
 * same clip: poise_result_get_info, _get_trajectory, _write_report and poise_clip_export_gltf
 * work on it as on a cleanup. Returns POISE_OK when every increment solved (an increment
 * that failed in the solver is retried halfway from the last solved one, twice at most:
 * poise_edit_increment.retried); POISE_ERROR_INVALID_ARGUMENT for bad parameters (NaN, out of range) or a start that is not
 * cyclic or not solved; POISE_ERROR_SOLVER_FAILED / POISE_ERROR_CANCELLED with a result
 * holding the best point as for poise_clip_clean. Threads: the start's context's; blocks. */
POISE_API poise_status poise_result_edit(const poise_result* start, const poise_edit_def* def, poise_result** out);

typedef struct poise_transition_def {
  uint32_t struct_size;          /* sizeof(poise_transition_def) */
  int32_t gap_frames;            /* frames without targets between the two; default 30 (1..600) */
  double a_start, a_end;         /* seconds of clip A whose frames are targets; end <= start: whole clip */
  double b_start, b_end;         /* idem for B */
  const poise_result* b_result;  /* NULL (default): B's frames from clip B; else from this result's
                                    optimized frames (e.g. an edited copy), b_start/b_end ignored */
  double blend_steepness;        /* sigmoid of the initial blend; default 10 */
  poise_solve_settings settings; /* defaults: the cleanup's with knee direction 1000, foot
                                    ground velocity 10, gap angular velocity 0.1 and both
                                    separations 0.12 m */
  poise_progress_fn progress;
  void* progress_user_data;
} poise_transition_def;

POISE_API void poise_transition_def_default(poise_transition_def* def);

/* Synthesizes a transition from clip A's range to clip B's (or to def->b_result's frames; B may
 * then be NULL): targets from A over its frames, none over the gap, B's after (turned and moved
 * to follow on), started from a sigmoid blend. A and B must share one rig (two animations or two
 * ranges of one file). The result belongs to clip A (export it with A). Status codes as for
 * poise_clip_clean. Threads: A's context's; blocks. */
POISE_API poise_status poise_clip_transition(poise_clip* a, const poise_clip* b, const poise_transition_def* def,
                                             poise_result** out);

typedef struct poise_edit_info {
  uint32_t struct_size;          /* set by the caller */
  int32_t kind;                  /* POISE_RESULT_* */
  int32_t frame_count;
  int32_t increment_count;       /* edits: increments solved or tried */
  int32_t base_frames;           /* edits: the clip's own cycle length */
  int32_t gap_frames;            /* transitions */
  int32_t contact_frames;        /* corner-frames in contact (foot metrics below) */
  double slope_deg, heading_deg, stride_m;  /* edits: reached (stride/frames resolved) */
  double base_stride_m;
  double foot_sliding_mm;        /* mean horizontal corner slide per contact frame, mm */
  double foot_sliding_max_mm;
  double foot_clearance_mm;      /* smaller of the two feet's highest lowest-corner height */
  double gravity[3];             /* the physics the result was solved and checked in */
  int64_t reserved[2];
  /* Appended after the first layout (which ended here): how the feet bear their load, from
     the contact forces, over the foot-frames bearing at least 0.1 body weight. */
  int32_t stance_foot_frames;
  int32_t single_corner_frames;  /* of those, frames with >= 90 % of the foot's load on one corner */
  double max_corner_share_mean;  /* mean share of the most loaded corner: 0.25 even, 1 one corner */
} poise_edit_info;

typedef struct poise_edit_increment {
  uint32_t struct_size;
  int32_t frames;
  int32_t iterations;
  int32_t retried;               /* 1: it failed in a way a smaller change may avoid (Ipopt's
                                    restoration or step computation failed, the iterates
                                    diverged or were declared infeasible) and was retried: the
                                    next increment is halfway to it from the last solved one,
                                    then it comes again; twice per gap at most (docs/editing.md).
                                    This field was reserved0, always 0, in the first layout. */
  double slope_deg, heading_deg, stride_m;
  double seconds;
  double objective;
  char status[32];
} poise_edit_increment;

/* Any result (a cleanup gets kind CLEANUP and its foot metrics). Threads: the result's
 * context's. */
POISE_API poise_status poise_result_get_edit(const poise_result* result, poise_edit_info* info);
POISE_API poise_status poise_result_get_increment(const poise_result* result, int32_t index,
                                                  poise_edit_increment* info);

#ifdef __cplusplus
}
#endif

#endif /* POISE_H */
