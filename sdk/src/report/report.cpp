#include "poise/report.hpp"

#include "poise/json_writer.hpp"

namespace poise {

std::string reportJson(const ReportHeader& h, const Rig& rig, const LinkTrajectory& traj,
                       const RetargetQuality& quality) {
  JsonWriter w;
  w.beginObject();
  w.field("status", h.status).field("message", h.message);
  w.field("frames", traj.frames()).field("cyclic", h.cyclic);
  w.key("source").beginObject()
      .field("path", h.source_path).field("animation", h.animation)
      .field("bone_map", h.bone_map).field("unit", h.unit_name)
      .field("unit_scale_m", h.unit_scale).field("ground_offset_m", h.ground_offset_m)
      .endObject();
  w.key("retarget").beginObject()
      .field("joint_distance_max_mm", quality.max_mm)
      .field("joint_distance_rms_mm", quality.rms_mm);
  w.key("frame_max_mm").beginArray();
  for (double v : quality.frame_max_mm) w.value(v);
  w.endArray().key("frame_rms_mm").beginArray();
  for (double v : quality.frame_rms_mm) w.value(v);
  w.endArray().endObject();

  w.key("rig").beginObject();
  w.field("gravity", Eigen::Vector3d(-9.81 * rig.up));
  w.field("total_mass_kg", rig.total_mass).field("height_m", rig.height).field("dof", rig.dof());
  w.key("links").beginArray();
  for (const RigLink& l : rig.links) {
    w.beginObject().field("name", l.name)
        .field("parent", l.parent >= 0 ? std::string(rig.links[l.parent].name) : std::string())
        .field("mass_kg", l.mass).field("inertia", l.inertia)
        .field("shape", l.shape.kind == Shape::Kind::Box ? "box" : "capsule")
        .field("shape_size", l.shape.size).field("shape_orientation", l.shape.orientation)
        .endObject();
  }
  w.endArray().key("joints").beginArray();
  for (const RigJoint& j : rig.joints) {
    w.beginObject().field("child", rig.links[j.child].name).field("parent", rig.links[j.parent].name)
        .field("anchor_child", j.anchor_child).field("anchor_parent", j.anchor_parent).endObject();
  }
  w.endArray().key("contacts").beginArray();
  for (const ContactPoint& c : rig.contacts)
    w.beginObject().field("link", rig.links[c.link].name).field("name", c.name)
        .field("body_point", c.body_point).endObject();
  w.endArray().endObject();

  w.key("trajectory").beginObject().field("dt", traj.dt()).key("frames").beginArray();
  for (int t = 0; t < traj.frames(); ++t) {
    w.beginObject().key("links").beginArray();
    for (int l = 0; l < kLinkCount; ++l)
      w.beginObject().field("p", traj.pose(t, l).p).field("q", traj.pose(t, l).q).endObject();
    w.endArray().endObject();
  }
  w.endArray().endObject();
  w.endObject();
  return w.str();
}

}  // namespace poise
