/* Prints the sizes and some field offsets of poise.h's structs as the C compiler lays them
 * out: the reference the C# bindings are checked against (CleanClip.cs). */
#include <stddef.h>
#include <stdio.h>

#include "poise.h"

#define SIZE(s) printf("%s %lu\n", #s, (unsigned long)sizeof(s))
#define OFFSET(s, f) printf("%s.%s %lu\n", #s, #f, (unsigned long)offsetof(s, f))

int main(void) {
  SIZE(poise_context_def);
  OFFSET(poise_context_def, log_user_data);
  OFFSET(poise_context_def, import_isolation);
  SIZE(poise_import_def);
  OFFSET(poise_import_def, unit_scale);
  OFFSET(poise_import_def, bone_map_json);
  SIZE(poise_clip_info);
  OFFSET(poise_clip_info, bone_map);
  OFFSET(poise_clip_info, animation_name);
  OFFSET(poise_clip_info, mesh_count);
  SIZE(poise_rig_info);
  OFFSET(poise_rig_info, rest_com);
  SIZE(poise_link_info);
  OFFSET(poise_link_info, joint_anchor_parent);
  OFFSET(poise_link_info, name);
  SIZE(poise_contact_info);
  OFFSET(poise_contact_info, name);
  SIZE(poise_progress);
  OFFSET(poise_progress, fraction);
  OFFSET(poise_progress, done);
  SIZE(poise_solve_settings);
  OFFSET(poise_solve_settings, max_iterations);
  OFFSET(poise_solve_settings, schedule);
  OFFSET(poise_solve_settings, weights);
  OFFSET(poise_solve_settings, friction);
  OFFSET(poise_solve_settings, gravity);
  OFFSET(poise_solve_settings, tolerance);
  OFFSET(poise_solve_settings, min_hand_hip_separation_m);
  OFFSET(poise_solve_settings, reserved);
  SIZE(poise_cleanup_def);
  OFFSET(poise_cleanup_def, cyclic_yaw);
  OFFSET(poise_cleanup_def, range_end);
  OFFSET(poise_cleanup_def, settings);
  OFFSET(poise_cleanup_def, progress);
  OFFSET(poise_cleanup_def, progress_user_data);
  OFFSET(poise_cleanup_def, in_place);
  OFFSET(poise_cleanup_def, coarse_fps);
  SIZE(poise_result_info);
  OFFSET(poise_result_info, total_seconds);
  OFFSET(poise_result_info, status);
  OFFSET(poise_result_info, message);
  OFFSET(poise_result_info, ground_shift_m);
  OFFSET(poise_result_info, factor_entries);
  SIZE(poise_solver_step);
  OFFSET(poise_solver_step, solver_status);
  OFFSET(poise_solver_step, factorizations);
  SIZE(poise_validate_def);
  OFFSET(poise_validate_def, pd_frequency_hz);
  OFFSET(poise_validate_def, controller);
  SIZE(poise_ragdoll_run);
  OFFSET(poise_ragdoll_run, tracking_rms_mm);
  SIZE(poise_validation_info);
  OFFSET(poise_validation_info, runs);
  OFFSET(poise_validation_info, tracking_runs);
  SIZE(poise_edit_def);
  OFFSET(poise_edit_def, frames_step);
  OFFSET(poise_edit_def, settings);
  OFFSET(poise_edit_def, progress);
  SIZE(poise_transition_def);
  OFFSET(poise_transition_def, b_result);
  OFFSET(poise_transition_def, blend_steepness);
  OFFSET(poise_transition_def, settings);
  OFFSET(poise_transition_def, progress);
  SIZE(poise_edit_info);
  OFFSET(poise_edit_info, slope_deg);
  OFFSET(poise_edit_info, gravity);
  OFFSET(poise_edit_info, max_corner_share_mean);
  SIZE(poise_export_def);
  OFFSET(poise_export_def, result);
  OFFSET(poise_export_def, keep_units);
  OFFSET(poise_export_def, frame_rate);
  OFFSET(poise_export_def, seam_blend_frames);
  SIZE(poise_windows_def);
  OFFSET(poise_windows_def, overlap_seconds);
  OFFSET(poise_windows_def, options);
  SIZE(poise_windows_plan_info);
  OFFSET(poise_windows_plan_info, overlap_seconds);
  SIZE(poise_window_info);
  OFFSET(poise_window_info, seconds);
  OFFSET(poise_window_info, host);
  OFFSET(poise_window_info, first_failure);
  OFFSET(poise_window_info, peak_rss_mb);
  SIZE(poise_edit_increment);
  OFFSET(poise_edit_increment, status);
  return 0;
}
