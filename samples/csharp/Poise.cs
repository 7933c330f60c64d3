// P/Invoke bindings for poise.h: the file a Unity plugin drops into its Assets (Unity scripts
// run on Mono; the native library goes to Assets/Plugins as libpoise.so / poise.dll).
// Structs mirror the C header field by field (Sequential layout, the C alignment rules give
// the same offsets); samples/csharp/CleanClip.cs checks every size and several offsets
// against the C compiler's. Strings from the library are copied (PtrToStringAnsi) at once:
// the pointers are only valid as the header says.
using System;
using System.Runtime.InteropServices;

namespace Poise {

public static class Status {
  public const int Ok = 0, InvalidArgument = -1, InvalidHandle = -2, StructSize = -3, VersionMismatch = -4,
                   FileNotFound = -5, ImportFailed = -6, NoAnimation = -7, NotHumanoid = -8, Io = -9,
                   OutOfRange = -10, BufferTooSmall = -11, SolverFailed = -12, Cancelled = -13, OutOfMemory = -14,
                   Unavailable = -15, Internal = -100;
}

public static class Version {
  public const uint Major = 0, Minor = 2, Patch = 0;
  public const uint Header = (Major << 22) | (Minor << 12) | Patch;  // POISE_HEADER_VERSION
}

[UnmanagedFunctionPointer(CallingConvention.Cdecl)]
public delegate void LogFn(IntPtr userData, int level, IntPtr message);

[UnmanagedFunctionPointer(CallingConvention.Cdecl)]
public delegate int ProgressFn(IntPtr userData, ref Progress progress);

[StructLayout(LayoutKind.Sequential)]
public struct ContextDef {
  public uint struct_size;
  public int log_level;
  public IntPtr log_callback;   // Marshal.GetFunctionPointerForDelegate(a LogFn kept alive)
  public IntPtr log_user_data;
  public int import_isolation;  // ImportIsolation.*; default ChildProcess
  public int reserved;
}

// POISE_IMPORT_*: where a context's files are read (poise.h).
public static class ImportIsolation { public const int ChildProcess = 0, InProcess = 1; }

[StructLayout(LayoutKind.Sequential)]
public struct ImportDef {
  public uint struct_size;
  public int animation_index;
  public IntPtr animation_name;  // NULL or a NUL-terminated string the caller keeps alive
  public double sample_rate;
  public double total_mass;
  public double unit_scale;
  public IntPtr bone_map_file;   // NULL or a path (since 0.1, struct_size >= 56)
  public IntPtr bone_map_json;   // NULL or the bone map's JSON text
}

[StructLayout(LayoutKind.Sequential, CharSet = CharSet.Ansi)]
public struct ClipInfo {
  public uint struct_size;
  public int frame_count;
  public double frame_rate, duration;
  public int source_bone_count, unmapped_bone_count;
  public double unit_scale, ground_offset, retarget_max_mm, retarget_rms_mm;
  [MarshalAs(UnmanagedType.ByValTStr, SizeConst = 64)] public string bone_map;
  [MarshalAs(UnmanagedType.ByValTStr, SizeConst = 16)] public string unit_name;
  [MarshalAs(UnmanagedType.ByValTStr, SizeConst = 128)] public string animation_name;
  public int animation_index, animation_count, mesh_count, reserved;  // since 0.1 (>= 288)
  public int warning_count, mass_from_stature;  // since 0.3 (>= 296)
  public double source_frame_rate, source_duration;  // since 0.3 (>= 320)
  public int source_frame_count, reserved2;
}

[StructLayout(LayoutKind.Sequential)]
public struct RigInfo {
  public uint struct_size;
  public int link_count, joint_count, contact_count, dof;
  public double total_mass, height;
  [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)] public double[] rest_com;
}

[StructLayout(LayoutKind.Sequential, CharSet = CharSet.Ansi)]
public struct LinkInfo {
  public uint struct_size;
  public int index, parent, shape;
  public double mass;
  [MarshalAs(UnmanagedType.ByValArray, SizeConst = 9)] public double[] inertia;
  [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)] public double[] shape_size;
  [MarshalAs(UnmanagedType.ByValArray, SizeConst = 4)] public double[] shape_orientation;
  [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)] public double[] rest_com;
  [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)] public double[] joint_anchor_child;
  [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)] public double[] joint_anchor_parent;
  [MarshalAs(UnmanagedType.ByValTStr, SizeConst = 32)] public string name;
}

[StructLayout(LayoutKind.Sequential, CharSet = CharSet.Ansi)]
public struct ContactInfo {
  public uint struct_size;
  public int link;
  [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)] public double[] body_point;
  [MarshalAs(UnmanagedType.ByValTStr, SizeConst = 48)] public string name;
}

[StructLayout(LayoutKind.Sequential)]
public struct Progress {
  public uint struct_size;
  public int step, step_count, iteration;
  public double objective, infeasibility, fraction;
  public int done, reserved;
}

public static class Method { public const int Penalty = 0, Relaxation = 1; }

// Objective weights, indices into SolveSettings.weights; Names in the same order as
// poise_weight_name() gives them (CleanClip.cs checks that they agree).
public static class Weight {
  public const int LinkPosition = 0, ComPosition = 1, LinkOrientation = 2, AngularVelocity = 3, Torque = 4,
                   ContactVariability = 5, TorqueVariability = 6, FootLoadSpread = 7, ComOverFeet = 8,
                   KneeDirection = 9, FootGroundVelocity = 10, GapAngularVelocity = 11, Count = 12,
                   Max = 32;  // the array's size
  public static readonly string[] Names = {
      "link_position", "com_position", "link_orientation", "angular_velocity", "torque", "contact_variability",
      "torque_variability", "foot_load_spread", "com_over_feet", "knee_direction", "foot_ground_velocity",
      "gap_angular_velocity"};
}

// The settings of every solve (cleanup, edit, transition), nested in each def (since 0.2).
[StructLayout(LayoutKind.Sequential)]
public struct SolveSettings {
  public int method, scaling, schedule_count, max_iterations;
  [MarshalAs(UnmanagedType.ByValArray, SizeConst = 16)] public double[] schedule;
  [MarshalAs(UnmanagedType.ByValArray, SizeConst = 32)] public double[] weights;  // POISE_MAX_WEIGHTS
  public double friction;
  [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)] public double[] gravity;
  public double orientation_limit_deg, position_limit_m, max_seconds, tolerance;
  public double unit_mass, unit_length, unit_time;
  public double foot_velocity_height_m, min_foot_separation_m, min_hand_hip_separation_m;
  [MarshalAs(UnmanagedType.ByValArray, SizeConst = 8)] public double[] reserved;
}

[StructLayout(LayoutKind.Sequential)]
public struct CleanupDef {
  public uint struct_size;
  public int cyclic, offset_from_reference, keep_ground;
  public double cyclic_yaw;
  [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)] public double[] cyclic_translation;
  public double range_start, range_end;
  public SolveSettings settings;
  public IntPtr progress;            // Marshal.GetFunctionPointerForDelegate(a ProgressFn kept alive)
  public IntPtr progress_user_data;
  public int in_place, keep_travel;  // since 0.3: POISE_IN_PLACE_* (0 auto, 1 yes, 2 no); 1: exports keep the travel
  public double coarse_fps;          // since 0.3: coarse-to-fine rate, e.g. 30; 0 = off (default)
}

[StructLayout(LayoutKind.Sequential, CharSet = CharSet.Ansi)]
public struct ResultInfo {
  public uint struct_size;
  public int solved, frame_count, cyclic, step_count, total_iterations;
  public int variables, constraints, jacobian_nonzeros, hessian_nonzeros;
  public double total_seconds, scaling_mass, scaling_length, scaling_time;
  public double force_max_bw, torque_max_bwm, joint_gap_max_mm, penetration_max_mm, complementarity_max;
  public double friction_cone_max_n, input_hand_of_god_max_bw, input_hand_of_god_mean_bw, output_hand_of_god_max_bw;
  public double link_position_rms_mm, com_rms_mm, orientation_rms_deg, cyclic_yaw;
  [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)] public double[] cyclic_translation;
  [MarshalAs(UnmanagedType.ByValTStr, SizeConst = 32)] public string status;
  [MarshalAs(UnmanagedType.ByValTStr, SizeConst = 224)] public string message;
  public double input_hand_of_god_torque_max_bwm, output_hand_of_god_mean_bw, ground_shift_m;
  public int factorizations, max_front_size;  // since 0.3: MUMPS's figures (-1: not counted)
  public double factorization_seconds, factorization_flops, factor_entries;
}

[StructLayout(LayoutKind.Sequential, CharSet = CharSet.Ansi)]
public struct SolverStep {
  public uint struct_size;
  public int iterations;
  public double param, seconds, objective, complementarity_max, eval_seconds, linear_solver_seconds;
  [MarshalAs(UnmanagedType.ByValTStr, SizeConst = 48)] public string solver_status;
  public int factorizations, max_front_size;  // since 0.3
  public double factorization_seconds, factorization_flops, factor_entries;
}

// Ragdoll validation (poise_result_validate): run indices of ValidationInfo.runs.
public static class Ragdoll {
  public const int CleanedFeedforward = 0, CleanedPd = 1, InputPd = 2;
  public const int CleanedTracking = 3, InputTracking = 4;  // ValidationInfo.tracking_runs[run - 3]
}

// ValidateDef.controller (docs/ragdoll.md).
public static class Controller { public const int Pd = 0, Tracking = 1; }

[StructLayout(LayoutKind.Sequential)]
public struct ValidateDef {
  public uint struct_size;
  public int substeps, cycles, self_collision, solver_iterations, reserved;
  public double pd_frequency_hz, pd_damping_ratio;
  public int controller, reserved_0_3;  // since 0.3
}

[StructLayout(LayoutKind.Sequential)]
public struct RagdollRun {
  public int played, feedforward, frames, fell;
  public double fell_at_s, tracking_rms_mm, tracking_max_mm, root_drift_m;
}

[StructLayout(LayoutKind.Sequential)]
public struct ValidationInfo {
  public uint struct_size;
  public int reserved;
  [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)] public RagdollRun[] runs;
  [MarshalAs(UnmanagedType.ByValArray, SizeConst = 2)] public RagdollRun[] tracking_runs;  // since 0.3
}

// Export onto the source skeleton (docs/export.md); start from poise_export_def_default.
public static class RootMotion { public const int Hips = 0, RootBone = 1, InPlace = 2; }

[StructLayout(LayoutKind.Sequential)]
public struct ExportDef {
  public uint struct_size;
  public int include_meshes;
  public IntPtr result;              // NULL: the clip's reference; else a cleanup result of the clip
  public IntPtr animation_name;      // NULL or a UTF-8 string kept alive over the call
  public int rig_skeleton, reserved;
  public int keep_units, root_motion;  // since 0.3
  public double frame_rate;            // since 0.3; 0: the source's rate
  public int range_only, seam_blend_frames;  // since 0.3
}

// Motion editing and transitions (docs/editing.md).
[StructLayout(LayoutKind.Sequential)]
public struct EditDef {
  public uint struct_size;
  public int frames;
  public double slope_deg, heading_deg, stride_m;
  public double slope_step_deg, heading_step_deg, stride_step_m;
  public int frames_step, reserved0;
  public SolveSettings settings;
  public IntPtr progress;            // Marshal.GetFunctionPointerForDelegate(ProgressFn); keep it alive
  public IntPtr progress_user_data;
}

[StructLayout(LayoutKind.Sequential)]
public struct TransitionDef {
  public uint struct_size;
  public int gap_frames;
  public double a_start, a_end, b_start, b_end;
  public IntPtr b_result;            // IntPtr.Zero or a result (an edited copy of B)
  public double blend_steepness;
  public SolveSettings settings;
  public IntPtr progress;
  public IntPtr progress_user_data;
}

[StructLayout(LayoutKind.Sequential)]
public struct EditInfo {
  public uint struct_size;
  public int kind, frame_count, increment_count, base_frames, gap_frames, contact_frames;
  public double slope_deg, heading_deg, stride_m, base_stride_m;
  public double foot_sliding_mm, foot_sliding_max_mm, foot_clearance_mm;
  [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)] public double[] gravity;
  [MarshalAs(UnmanagedType.ByValArray, SizeConst = 2)] public long[] reserved;
  public int stance_foot_frames, single_corner_frames;  // since 0.1 (struct_size >= 144)
  public double max_corner_share_mean;
}

[StructLayout(LayoutKind.Sequential, CharSet = CharSet.Ansi)]
public struct EditIncrement {
  public uint struct_size;
  public int frames, iterations, retried;
  public double slope_deg, heading_deg, stride_m, seconds, objective;
  [MarshalAs(UnmanagedType.ByValTStr, SizeConst = 32)] public string status;
}

// A long take in windows (docs/windows.md): plan, solve window K (any process), join.
[StructLayout(LayoutKind.Sequential)]
public struct WindowsDef {
  public uint struct_size;
  public int reserved;
  public double window_seconds, overlap_seconds;
  public IntPtr options;  // const char*, kept in plan.json; IntPtr.Zero = ""
}

[StructLayout(LayoutKind.Sequential)]
public struct WindowsPlanInfo {
  public uint struct_size;
  public int window_count, first_frame, frames, overlap_frames, reserved;
  public double window_seconds, overlap_seconds;
}

[StructLayout(LayoutKind.Sequential, CharSet = CharSet.Ansi)]
public struct WindowInfo {
  public uint struct_size;
  public int index, first_frame, frames, done, ok, reused, iterations, attempts, reserved;
  public double seconds;
  [MarshalAs(UnmanagedType.ByValTStr, SizeConst = 32)] public string status;
  [MarshalAs(UnmanagedType.ByValTStr, SizeConst = 64)] public string host;
  [MarshalAs(UnmanagedType.ByValTStr, SizeConst = 224)] public string message;
  [MarshalAs(UnmanagedType.ByValTStr, SizeConst = 224)] public string first_failure;
  public double peak_rss_mb;
}

public static class Native {
  const string Lib = "poise";  // libpoise.so on Linux, poise.dll on Windows
  const CallingConvention C = CallingConvention.Cdecl;

  [DllImport(Lib, CallingConvention = C)] public static extern uint poise_version();
  [DllImport(Lib, CallingConvention = C)] public static extern IntPtr poise_version_string();
  [DllImport(Lib, CallingConvention = C)] public static extern int poise_check_version(uint header_version);
  [DllImport(Lib, CallingConvention = C)] public static extern IntPtr poise_status_name(int status);
  [DllImport(Lib, CallingConvention = C)] public static extern IntPtr poise_weight_name(int index);
  [DllImport(Lib, CallingConvention = C)] public static extern void poise_solve_settings_default(ref SolveSettings settings);

  [DllImport(Lib, CallingConvention = C)] public static extern void poise_context_def_default(ref ContextDef def);
  [DllImport(Lib, CallingConvention = C)] public static extern int poise_context_create(ref ContextDef def, out IntPtr ctx);
  [DllImport(Lib, CallingConvention = C)] public static extern int poise_context_destroy(IntPtr ctx);
  [DllImport(Lib, CallingConvention = C)] public static extern IntPtr poise_last_error(IntPtr ctx);

  [DllImport(Lib, CallingConvention = C)] public static extern void poise_import_def_default(ref ImportDef def);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_clip_load(IntPtr ctx, [MarshalAs(UnmanagedType.LPStr)] string path, ref ImportDef def,
                                           out IntPtr clip);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_clip_load_memory(IntPtr ctx, byte[] data, UIntPtr size,
                                                  [MarshalAs(UnmanagedType.LPStr)] string format_hint, ref ImportDef def,
                                                  out IntPtr clip);
  [DllImport(Lib, CallingConvention = C)] public static extern int poise_clip_destroy(IntPtr clip);
  [DllImport(Lib, CallingConvention = C)] public static extern int poise_clip_get_info(IntPtr clip, ref ClipInfo info);
  [DllImport(Lib, CallingConvention = C)] public static extern int poise_clip_get_rig(IntPtr clip, ref RigInfo info);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_clip_get_link(IntPtr clip, int link, ref LinkInfo info);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_clip_get_contact(IntPtr clip, int contact, ref ContactInfo info);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_clip_get_reference(IntPtr clip, double[] buffer, UIntPtr capacity, out UIntPtr required);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_clip_get_unmapped_bone(IntPtr clip, int index, out IntPtr name);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_clip_write_report(IntPtr clip, [MarshalAs(UnmanagedType.LPStr)] string path);
  [DllImport(Lib, CallingConvention = C)]  // since 0.3
  public static extern int poise_clip_write_bone_map(IntPtr clip, [MarshalAs(UnmanagedType.LPStr)] string path);
  [DllImport(Lib, CallingConvention = C)]  // since 0.3
  public static extern int poise_clip_get_warning(IntPtr clip, int index, out IntPtr text);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_clip_check_output(IntPtr clip, [MarshalAs(UnmanagedType.LPStr)] string path);

  [DllImport(Lib, CallingConvention = C)] public static extern void poise_export_def_default(ref ExportDef def);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_clip_export_gltf(IntPtr clip, [MarshalAs(UnmanagedType.LPStr)] string path,
                                                  ref ExportDef def);
  // Since 0.3: .glb, .fbx or .bvh by the path's extension.
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_clip_export(IntPtr clip, [MarshalAs(UnmanagedType.LPStr)] string path,
                                             ref ExportDef def);

  [DllImport(Lib, CallingConvention = C)] public static extern void poise_cleanup_def_default(ref CleanupDef def);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_clip_clean(IntPtr clip, ref CleanupDef def, out IntPtr result);
  [DllImport(Lib, CallingConvention = C)] public static extern void poise_windows_def_default(ref WindowsDef def);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_clip_plan_windows(IntPtr clip, ref CleanupDef def, ref WindowsDef windows, string work_dir, ref WindowsPlanInfo plan);
  [DllImport(Lib, CallingConvention = C)] public static extern int poise_windows_get_plan(string work_dir, ref WindowsPlanInfo plan);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_windows_get_options(string work_dir, byte[] buffer, UIntPtr capacity, out UIntPtr required);
  [DllImport(Lib, CallingConvention = C)] public static extern int poise_windows_get_window(string work_dir, int index, ref WindowInfo info);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_clip_solve_window(IntPtr clip, ref CleanupDef def, string work_dir, int index, ref WindowInfo info);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_clip_join_windows(IntPtr clip, ref CleanupDef def, string work_dir, out IntPtr result);
  [DllImport(Lib, CallingConvention = C)] public static extern int poise_result_destroy(IntPtr result);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_result_get_info(IntPtr result, ref ResultInfo info);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_result_get_step(IntPtr result, int step, ref SolverStep info);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_result_get_trajectory(IntPtr result, double[] buffer, UIntPtr capacity,
                                                       out UIntPtr required);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_result_get_joint_wrenches(IntPtr result, double[] buffer, UIntPtr capacity,
                                                           out UIntPtr required);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_result_get_contacts(IntPtr result, double[] buffer, UIntPtr capacity,
                                                     out UIntPtr required);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_result_write_report(IntPtr result, [MarshalAs(UnmanagedType.LPStr)] string path);
  // The HTML report; def may be IntPtr.Zero (defaults: the source character's mesh when it has one).
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_html_report_available();
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_result_write_html(IntPtr result, [MarshalAs(UnmanagedType.LPStr)] string path,
                                                   IntPtr def);

  // Bullet ragdoll playback of a result (def may be IntPtr.Zero through the second overload).
  [DllImport(Lib, CallingConvention = C)] public static extern void poise_validate_def_default(ref ValidateDef def);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_result_validate(IntPtr result, ref ValidateDef def, ref ValidationInfo info);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_clip_validate(IntPtr clip, ref ValidateDef def, ref ValidationInfo info);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_result_get_tracking_curve(IntPtr result, int run, double[] buffer, UIntPtr capacity,
                                                           out UIntPtr required);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_result_load_report(IntPtr ctx, [MarshalAs(UnmanagedType.LPStr)] string path,
                                                    out IntPtr result);

  // Editing and transitions: results are ordinary results (report, export, validate).
  [DllImport(Lib, CallingConvention = C)] public static extern void poise_edit_def_default(ref EditDef def);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_result_edit(IntPtr start, ref EditDef def, out IntPtr result);
  [DllImport(Lib, CallingConvention = C)] public static extern void poise_transition_def_default(ref TransitionDef def);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_clip_transition(IntPtr a, IntPtr b, ref TransitionDef def, out IntPtr result);
  [DllImport(Lib, CallingConvention = C)] public static extern int poise_result_get_edit(IntPtr result, ref EditInfo info);
  [DllImport(Lib, CallingConvention = C)]
  public static extern int poise_result_get_increment(IntPtr result, int index, ref EditIncrement info);

  // Copies a library string at once (its pointer is valid only as long as the header says).
  public static string Str(IntPtr p) { return p == IntPtr.Zero ? null : Marshal.PtrToStringAnsi(p); }
  public static string LastError(IntPtr ctx) { return Str(poise_last_error(ctx)); }
  public static string StatusName(int s) { return Str(poise_status_name(s)); }
}

}  // namespace Poise
