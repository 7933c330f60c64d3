#include "result_printing.hpp"

#include <cstdio>

namespace poise_cli {

void printClipSummary(const poise_clip* clip) {
  poise_clip_info info;
  info.struct_size = sizeof info;
  poise_rig_info rig;
  rig.struct_size = sizeof rig;
  if (poise_clip_get_info(clip, &info) || poise_clip_get_rig(clip, &rig)) return;
  std::printf("clip: %d frames at %.0f Hz (%.2f s), animation '%s'; source %g Hz, %d frames\n", info.frame_count,
              info.frame_rate, info.duration, info.animation_name, info.source_frame_rate, info.source_frame_count);
  std::printf("skeleton: %d bones, bone map %s, unit %s (%.5f m), %d bones merged or unused\n",
              info.source_bone_count, info.bone_map, info.unit_name, info.unit_scale, info.unmapped_bone_count);
  std::printf("rig: %d links, %d DOF, %.2f m, %.1f kg; retarget joint distance max %.1f mm, RMS %.1f mm\n",
              rig.link_count, rig.dof, rig.height, rig.total_mass, info.retarget_max_mm, info.retarget_rms_mm);
}

void printResult(const poise_result* result) {
  poise_result_info info;
  info.struct_size = sizeof info;
  poise_result_get_info(result, &info);
  // Factorizations are not counted in a result read from an older report (-1).
  char factorizations[48] = "";
  if (info.factorizations >= 0)
    std::snprintf(factorizations, sizeof factorizations, "%d factorizations, ", info.factorizations);
  std::printf("%s in %.1f s, %d iterations, %s%d steps: %s\n", info.status, info.total_seconds,
              info.total_iterations, factorizations, info.step_count, info.message);
  for (int32_t i = 0; i < info.step_count; ++i) {
    poise_solver_step st;
    st.struct_size = sizeof st;
    char step_factorizations[32] = "";
    if (poise_result_get_step(result, i, &st) != POISE_OK) continue;
    if (st.factorizations >= 0)
      std::snprintf(step_factorizations, sizeof step_factorizations, "%4d factorizations", st.factorizations);
    std::printf("  step %d: param %-8g %4d iterations %s %7.2f s  objective %-10.5g complementarity %.2g\n", i + 1,
                st.param, st.iterations, step_factorizations, st.seconds, st.objective, st.complementarity_max);
  }
  if (info.factorizations > 0)
    std::printf("linear solver: %d factorizations (%.2f per iteration), %.3f s each, %.3g M factor entries, "
                "%.3g GFLOP each, largest front %d\n",
                info.factorizations, info.factorizations / (info.total_iterations > 0 ? info.total_iterations : 1.0),
                info.factorization_seconds / info.factorizations, info.factor_entries / 1e6,
                info.factorization_flops / info.factorizations / 1e9, info.max_front_size);
  std::printf("residuals: force %.2g bw, torque %.2g bw m, joint gap %.3g mm, penetration %.3g mm, "
              "complementarity %.2g\n",
              info.force_max_bw, info.torque_max_bwm, info.joint_gap_max_mm, info.penetration_max_mm,
              info.complementarity_max);
  std::printf("hand of god: input max %.3f bw (mean %.3f), output max %.3g bw\n", info.input_hand_of_god_max_bw,
              info.input_hand_of_god_mean_bw, info.output_hand_of_god_max_bw);
  std::printf("deviation: link position %.1f mm, COM %.1f mm, orientation %.2f deg (RMS)\n",
              info.link_position_rms_mm, info.com_rms_mm, info.orientation_rms_deg);
  poise_in_place_info ip{};
  ip.struct_size = sizeof ip;
  if (poise_result_get_in_place(result, &ip) == POISE_OK && ip.applied)
    std::printf("in place: cleaned travelling at %.3f m/s (x %.3f, z %.3f), %s: %s\n", ip.travel_speed,
                ip.travel_velocity[0], ip.travel_velocity[2],
                ip.removed_on_export ? "the export takes it off again" : "the export keeps it (--keep-travel)",
                ip.reason);
  else if (ip.detected)
    std::printf("in place: detected but cleaned as it is (--in-place no): %s\n", ip.reason);
  poise_edit_info e;
  e.struct_size = sizeof e;
  if (poise_result_get_edit(result, &e) == POISE_OK) {
    for (int32_t i = 0; i < e.increment_count; ++i) {
      poise_edit_increment inc;
      inc.struct_size = sizeof inc;
      if (poise_result_get_increment(result, i, &inc) == POISE_OK)
        std::printf("  increment %d: slope %.1f deg, heading %.1f deg, stride %.3f m, %d frames: %d iterations "
                    "%.1f s, %s%s\n",
                    i + 1, inc.slope_deg, inc.heading_deg, inc.stride_m, inc.frames, inc.iterations, inc.seconds,
                    inc.status, inc.retried ? " (retried halfway, then again)" : "");
    }
    std::printf("feet: sliding %.2f mm per contact frame (max %.1f mm, %d corner-frames), clearance %.1f mm\n",
                e.foot_sliding_mm, e.foot_sliding_max_mm, e.contact_frames, e.foot_clearance_mm);
  }
}

}  // namespace poise_cli
