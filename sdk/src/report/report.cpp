#include "poise/report.hpp"

#include <cmath>

#include "poise/json_writer.hpp"

namespace poise {

namespace {

// Everything needed to rebuild the rig (a report can be validated again without its source).
void writeRig(JsonWriter& w, const Rig& rig, const Eigen::Vector3d& gravity) {
  w.key("rig").beginObject();
  w.field("gravity", gravity);
  w.field("total_mass_kg", rig.total_mass).field("height_m", rig.height).field("dof", rig.dof());
  w.field("root_point", rig.root_point);
  w.key("links").beginArray();
  for (const RigLink& l : rig.links) {
    w.beginObject().field("name", l.name)
        .field("parent", l.parent >= 0 ? std::string(rig.links[l.parent].name) : std::string())
        .field("mass_kg", l.mass).field("inertia", l.inertia)
        .field("shape", l.shape.kind == Shape::Kind::Box ? "box" : "capsule")
        .field("shape_size", l.shape.size).field("shape_orientation", l.shape.orientation)
        .field("rest_com", l.rest_com)
        .endObject();
  }
  w.endArray().key("joints").beginArray();
  for (const RigJoint& j : rig.joints) {
    w.beginObject().field("child", rig.links[j.child].name).field("parent", rig.links[j.parent].name)
        .field("anchor_child", j.anchor_child).field("anchor_parent", j.anchor_parent)
        .field("rest_position", j.rest_position).endObject();
  }
  w.endArray().key("contacts").beginArray();
  for (const ContactPoint& c : rig.contacts)
    w.beginObject().field("link", rig.links[c.link].name).field("name", c.name)
        .field("body_point", c.body_point).endObject();
  w.endArray().endObject();
}

// Link poses per frame; `extra` adds per-frame fields after the links.
template <class Extra>
void writePoses(JsonWriter& w, const char* key, const LinkTrajectory& traj, Extra extra) {
  w.key(key).beginObject().field("dt", traj.dt()).key("frames").beginArray();
  for (int t = 0; t < traj.frames(); ++t) {
    w.beginObject().key("links").beginArray();
    for (int l = 0; l < kLinkCount; ++l)
      w.beginObject().field("p", traj.pose(t, l).p).field("q", traj.pose(t, l).q).endObject();
    w.endArray();
    extra(t);
    w.endObject();
  }
  w.endArray().endObject();
}
void writePoses(JsonWriter& w, const char* key, const LinkTrajectory& traj) {
  writePoses(w, key, traj, [](int) {});
}

void writeRun(JsonWriter& w, const RagdollRun& run) {
  w.key(run.name.c_str()).beginObject()
      .field("tracking_rms_mm", run.tracking_rms_mm).field("tracking_max_mm", run.tracking_max_mm)
      .field("root_drift_m", run.root_drift_m).field("fell", run.fell);
  if (run.fell)
    w.field("fell_at_s", run.fell_at_s);
  else
    w.key("fell_at_s").raw("null");
  w.field("feedforward", run.feedforward).field("frames", run.frames);
  w.key("error_mm").beginArray();
  for (double e : run.error_mm) w.value(e);
  w.endArray().endObject();
}

// The Bullet ragdoll playback (docs/ragdoll.md): the options, then one object per run.
void writeRagdoll(JsonWriter& w, const RagdollValidation& v) {
  w.key("bullet").beginObject();
  w.key("options").beginObject().field("substeps", v.options.substeps).field("cycles", v.options.cycles)
      .field("pd_frequency_hz", v.options.pd_frequency_hz).field("pd_damping_ratio", v.options.pd_damping_ratio)
      .field("self_collision", v.options.self_collision).field("solver_iterations", v.options.solver_iterations)
      .field("frame_rate_hz", v.frame_rate_hz)
      .field("controller", std::string(v.has_tracking ? "tracking" : "pd"))
      .field("balance_com_frequency_hz", v.options.balance_com_frequency_hz)
      .field("balance_orientation_frequency_hz", v.options.balance_orientation_frequency_hz)
      .endObject();
  if (v.has_cleaned) {
    writeRun(w, v.cleaned_ff);
    writeRun(w, v.cleaned_pd);
  }
  writeRun(w, v.input_pd);
  if (v.has_tracking) {
    if (v.has_cleaned) writeRun(w, v.cleaned_tracking);
    writeRun(w, v.input_tracking);
  }
  w.endObject();
}

void writeWarnings(JsonWriter& w, const std::vector<std::string>& warnings) {
  w.key("warnings").beginArray();
  for (const std::string& s : warnings) w.value(s);
  w.endArray();
}

}  // namespace

std::string reportJson(const ReportHeader& h, const Rig& rig, const LinkTrajectory& traj,
                       const RetargetQuality& quality, const RagdollValidation* ragdoll) {
  JsonWriter w;
  w.beginObject();
  w.field("status", h.status).field("message", h.message);
  w.field("frames", traj.frames()).field("cyclic", h.cyclic);
  w.key("source").beginObject()
      .field("path", h.source_path).field("animation", h.animation)
      .field("bone_map", h.bone_map).field("unit", h.unit_name)
      .field("unit_scale_m", h.unit_scale).field("ground_offset_m", h.ground_offset_m)
      .field("mass_from_stature", h.mass_from_stature);
  writeWarnings(w, h.warnings);
  w.endObject();
  w.key("retarget").beginObject()
      .field("joint_distance_max_mm", quality.max_mm)
      .field("joint_distance_rms_mm", quality.rms_mm);
  w.key("frame_max_mm").beginArray();
  for (double v : quality.frame_max_mm) w.value(v);
  w.endArray().key("frame_rms_mm").beginArray();
  for (double v : quality.frame_rms_mm) w.value(v);
  w.endArray().endObject();

  writeRig(w, rig, Eigen::Vector3d(-9.81 * rig.up));
  if (ragdoll) writeRagdoll(w, *ragdoll);
  writePoses(w, "trajectory", traj);
  w.endObject();
  return w.str();
}

}  // namespace poise

namespace poise {


// MUMPS's figures of a step or a whole solve; null where they were not counted.
static void writeLinearSolverWork(JsonWriter& w, const LinearSolverWork& work) {
  const double none = std::nan("");
  const bool c = work.counted();
  w.field("factorizations", c ? static_cast<double>(work.factorizations) : none)
      .field("factorization_seconds", c ? work.factorization_seconds : none)
      .field("factorization_flops", c ? work.factorization_flops : none)
      .field("factor_entries", c ? static_cast<double>(work.factor_entries) : none)
      .field("max_front_size", c ? static_cast<double>(work.max_front_size) : none);
}

std::string cleanupReportJson(const CleanupReport& r) {
  const CleanupResult& res = *r.result;
  const Rig& rig = *r.rig;
  const Solution& sol = res.solution;
  const LinkTrajectory& traj = sol.trajectory;
  const int contacts = static_cast<int>(rig.contacts.size());
  JsonWriter w;
  w.beginObject();
  w.field("status", solveStatusName(res.status)).field("message", res.message);
  w.field("frames", traj.frames()).field("cyclic", res.physics.cyclic);
  w.key("source").beginObject()
      .field("path", r.header.source_path).field("animation", r.header.animation)
      .field("bone_map", r.header.bone_map).field("unit", r.header.unit_name)
      .field("unit_scale_m", r.header.unit_scale).field("ground_offset_m", r.header.ground_offset_m)
      .field("retarget_joint_distance_rms_mm", r.quality.rms_mm)
      .field("mass_from_stature", r.header.mass_from_stature);
  writeWarnings(w, r.header.warnings);
  w.endObject();
  w.field("ground_shift_m", res.ground_shift_m);  // the range's own ground, over the clip's
  if (res.physics.cyclic)
    w.key("cyclic_offset").beginObject().field("yaw_deg", res.physics.offset.yaw * 180.0 / M_PI)
        .field("yaw_rad", res.physics.offset.yaw)
        .field("translation", res.physics.offset.translation).endObject();

  double eval = 0.0, linear = 0.0;
  w.key("solver").beginObject().field("method", r.header.method);
  w.key("steps").beginArray();
  for (const SolverStep& s : res.steps) {
    eval += s.eval_seconds;
    linear += s.linear_solver_seconds;
    w.beginObject().field("param", s.param).field("iterations", s.iterations).field("seconds", s.seconds)
        .field("objective", s.objective).field("complementarity_max", s.complementarity_max)
        .field("ipopt_status", s.ipopt_status).field("fps", s.fps).field("frames", s.frames);
    writeLinearSolverWork(w, s.linear_solver);
    w.endObject();
  }
  w.endArray();
  w.field("total_seconds", res.total_seconds).field("total_iterations", res.total_iterations);
  w.field("eval_seconds", eval).field("linear_solver_seconds", linear).field("blas_kernel", res.blas_kernel);
  writeLinearSolverWork(w, res.linearSolverWork());
  w.key("scaling").beginObject().field("enabled", res.scaling.enabled).field("mass_kg", res.scaling.mass_kg)
      .field("length_m", res.scaling.length_m).field("time_s", res.scaling.time_s).endObject();
  w.key("size").beginObject().field("variables", res.size.variables).field("constraints", res.size.constraints)
      .field("jacobian_nonzeros", res.size.jacobian_nonzeros).field("hessian_nonzeros", res.size.hessian_nonzeros)
      .endObject();
  w.key("objective_terms").beginObject();
  for (const auto& [name, value] : res.objective_terms) w.field(name, value);
  w.endObject().endObject();

  const ResidualReport& rr = r.residuals;
  w.key("residuals").beginObject()
      .field("force_max_bw", rr.force_max_bw).field("torque_max_bwm", rr.torque_max_bwm)
      .field("force_max_n", rr.force_max_n).field("torque_max_nm", rr.torque_max_nm)
      .field("joint_gap_max_mm", rr.joint_gap_max_mm).field("penetration_max_mm", rr.penetration_max_mm)
      .field("friction_cone_max_n", rr.friction_cone_max_n)
      .field("complementarity_max", rr.complementarity_max_reference)
      .field("complementarity_units", "reference units (8 kg, 0.5 m, 0.025 s: force x length or force x velocity)")
      .field("solver_complementarity_max", res.steps.empty() ? std::nan("") : res.steps.back().complementarity_max)
      .field("complementarity_gap_max_nm", rr.complementarity_gap_max)
      .field("complementarity_slip_max_w", rr.complementarity_slip_max)
      .field("hand_of_god_max_bw", r.output_hand_of_god.force_max_bw)
      .endObject();
  w.key("input_residuals").beginObject()
      .field("hand_of_god_max_bw", r.input_hand_of_god.force_max_bw)
      .field("hand_of_god_mean_bw", r.input_hand_of_god.force_mean_bw)
      .field("hand_of_god_torque_max_bwm", r.input_hand_of_god.torque_max_bwm).endObject();
  w.key("deviation").beginObject()
      .field("link_position_rms_mm", r.deviation.link_position_rms_mm)
      .field("com_rms_mm", r.deviation.com_rms_mm)
      .field("orientation_rms_deg", r.deviation.orientation_rms_deg);
  w.key("links").beginArray();
  for (size_t l = 0; l < r.deviation.link_position_rms_mm_by_link.size() && l < rig.links.size(); ++l)
    w.beginObject().field("name", rig.links[l].name)
        .field("position_rms_mm", r.deviation.link_position_rms_mm_by_link[l])
        .field("orientation_rms_deg", r.deviation.orientation_rms_deg_by_link[l]).endObject();
  w.endArray().key("frames").beginArray();
  for (size_t t = 0; t < r.deviation.com_mm_by_frame.size(); ++t)
    w.beginObject().field("link_position_rms_mm", r.deviation.link_position_rms_mm_by_frame[t])
        .field("com_mm", r.deviation.com_mm_by_frame[t])
        .field("orientation_rms_deg", r.deviation.orientation_rms_deg_by_frame[t]).endObject();
  w.endArray().endObject();

  w.key("feet").beginObject()
      .field("sliding_mm_per_contact_frame", r.feet.sliding_mm_per_contact_frame)
      .field("sliding_max_mm", r.feet.sliding_max_mm).field("contact_frames", r.feet.contact_frames)
      .field("clearance_min_mm", r.feet.clearance_min_mm)
      .field("stance_foot_frames", r.feet.stance_foot_frames)
      .field("max_corner_share_mean", r.feet.max_corner_share_mean)
      .field("single_corner_frames", r.feet.single_corner_frames).endObject();
  if (r.in_place) {
    const InPlaceSection& ip = *r.in_place;
    const InPlaceDetection& d = ip.detection;
    w.key("in_place").beginObject().field("mode", inPlaceModeName(ip.mode)).field("detected", d.detected)
        .field("applied", ip.applied).field("removed_on_export", ip.removedOnExport())
        .field("travel_velocity_m_s", ip.travel_velocity).field("travel_speed_m_s", ip.travel_velocity.norm())
        .field("stance_velocity_m_s", d.stance_velocity).field("hips_velocity_m_s", d.hips_velocity)
        .field("stance_samples", d.stance_samples).field("coherent_fraction", d.coherent_fraction)
        .field("reason", d.reason).endObject();
  }
  if (r.edit) {
    const EditSection& e = *r.edit;
    auto params = [&](const char* key, const EditParameters& p) {
      w.key(key).beginObject().field("slope_deg", p.slope_deg).field("heading_deg", p.heading_deg)
          .field("stride_m", p.stride_m).field("frames", p.frames).endObject();
    };
    w.key("edit").beginObject().field("kind", e.kind);
    if (e.kind == "edit") {
      params("parameters", e.params);
      params("base", e.base);
    } else {
      w.field("gap_frames", e.gap_frames).field("frames_a", e.frames_a).field("frames_b", e.frames_b);
    }
    w.key("increments").beginArray();
    for (const EditIncrement& i : e.increments) {
      w.beginObject().field("slope_deg", i.params.slope_deg).field("heading_deg", i.params.heading_deg)
          .field("stride_m", i.params.stride_m).field("frames", i.params.frames).field("iterations", i.iterations)
          .field("seconds", i.seconds).field("objective", i.objective).field("status", solveStatusName(i.status))
          .field("retried", i.retried).endObject();
    }
    w.endArray().endObject();
  }
  if (r.windows) {
    const WindowsSection& ws = *r.windows;
    w.key("window_settings").beginObject().field("window_s", ws.window_s).field("overlap_s", ws.overlap_s)
        .field("velocity_jump_max_m_s", ws.velocity_jump_max_m_s)
        .field("reference_velocity_jump_max_m_s", ws.reference_velocity_jump_max_m_s).endObject();
    w.key("windows").beginArray();
    for (const WindowRecord& x : ws.windows)
      w.beginObject().field("index", x.index).field("first_frame", x.first_frame).field("frames", x.frames)
          .field("status", x.status).field("iterations", x.iterations).field("seconds", x.seconds)
          .field("host", x.host).field("attempts", x.attempts).field("reused", x.reused)
          .field("message", x.message).field("first_failure", x.first_failure)
          .field("peak_rss_mb", x.peak_rss_mb).endObject();
    w.endArray();
    w.key("seams").beginArray();
    for (const SeamRecord& x : ws.seams)
      w.beginObject().field("frame", x.frame).field("force_max_bw", x.force_max_bw)
          .field("torque_max_bwm", x.torque_max_bwm).field("velocity_jump_m_s", x.velocity_jump_m_s)
          .field("status", x.status).field("iterations", x.iterations).field("seconds", x.seconds).endObject();
    w.endArray();
  }
  w.key("contacts").beginArray();
  for (int k = 0; k < contacts; ++k) {
    const ContactPoint& c = rig.contacts[k];
    w.beginObject().field("link", rig.links[c.link].name).field("name", c.name).key("frames").beginArray();
    for (int t = 0; t < traj.frames(); ++t) {
      const LinkPose& p = traj.pose(t, c.link);
      const Eigen::Vector3d x = p.p + p.q * c.body_point;
      const LinkPose& pr = r.reference->pose(t, c.link);
      const Eigen::Vector3d xr = pr.p + pr.q * c.body_point;
      w.beginObject().field("position", x).field("gap_mm", 1000.0 * x.y())
          .field("reference_gap_mm", 1000.0 * xr.y()).field("force", sol.contactForce(t, k, contacts)).endObject();
    }
    w.endArray().endObject();
  }
  w.endArray();
  writeRig(w, rig, res.physics.gravity);
  w.key("physics").beginObject().field("gravity", res.physics.gravity).field("friction", res.physics.friction)
      .field("cyclic", res.physics.cyclic).endObject();
  writePoses(w, "trajectory", traj, [&](int t) {
    w.key("joints").beginArray();
    for (int j = 0; j < kJointCount; ++j)
      w.beginObject().field("force", sol.jointForce(t, j)).field("torque", sol.jointTorque(t, j)).endObject();
    w.endArray();
  });
  writePoses(w, "reference", *r.reference);  // the frames optimized, as the solve saw them
  if (r.ragdoll) writeRagdoll(w, *r.ragdoll);
  w.endObject();
  return w.str();
}

}  // namespace poise
