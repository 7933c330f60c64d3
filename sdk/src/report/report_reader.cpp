#include "poise/report_reader.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "poise/json_value.hpp"
#include "poise/error.hpp"

namespace poise {

namespace {

[[noreturn]] void bad(const std::string& path, const std::string& what) {
  throw Error(ErrorCode::ImportFailed, "report '" + path + "': " + what);
}

struct Reader {
  const std::string& path;

  const JsonValue& need(const JsonValue& v, const std::string& key) const {
    if (!v.has(key)) bad(path, "no \"" + key + "\" (written by an older Poise, or not a cleanup report)");
    return v[key];
  }
  double number(const JsonValue& v, const std::string& what) const {
    if (!v.isNumber() || !std::isfinite(v.number())) bad(path, what + " is not a finite number");
    return v.number();
  }
  // An optional number: absent gives the fallback; present, it must be finite.
  double optional(const JsonValue& v, const std::string& what, double fallback) const {
    return v.type() == JsonValue::Type::Null ? fallback : number(v, what);
  }
  int count(const JsonValue& v, const std::string& what) const {
    const double x = optional(v, what, 0.0);
    if (x < 0 || x > 1e9) bad(path, what + " is out of range");
    return static_cast<int>(x);
  }
  Eigen::Vector3d vec(const JsonValue& v, const std::string& what) const {
    if (!v.isArray() || v.items().size() != 3) bad(path, what + " is not [x, y, z]");
    return Eigen::Vector3d(number(v[0], what), number(v[1], what), number(v[2], what));
  }
  Eigen::Quaterniond quat(const JsonValue& v, const std::string& what) const {
    if (!v.isArray() || v.items().size() != 4) bad(path, what + " is not [w, x, y, z]");
    Eigen::Quaterniond q(number(v[0], what), number(v[1], what), number(v[2], what), number(v[3], what));
    if (std::abs(q.norm() - 1.0) > 1e-3) bad(path, what + " is not a unit quaternion");
    return q.normalized();
  }
  Eigen::Matrix3d mat(const JsonValue& v, const std::string& what) const {
    if (!v.isArray() || v.items().size() != 3) bad(path, what + " is not a 3x3 matrix");
    Eigen::Matrix3d m;
    for (int r = 0; r < 3; ++r) m.row(r) = vec(v[r], what).transpose();
    return m;
  }
  const std::vector<JsonValue>& array(const JsonValue& v, size_t size, const std::string& what) const {
    if (!v.isArray() || (size && v.items().size() != size))
      bad(path, what + " should be an array" + (size ? " of " + std::to_string(size) : std::string()));
    return v.items();
  }

  int linkIndex(const JsonValue& v, const std::string& what) const {
    const int l = v.isString() ? findLink(v.string()) : -1;
    if (l < 0) bad(path, what + " names no rig link");
    return l;
  }

  Rig rig(const JsonValue& r) const {
    Rig rig;
    rig.total_mass = number(need(r, "total_mass_kg"), "rig.total_mass_kg");
    rig.height = number(need(r, "height_m"), "rig.height_m");
    if (r.has("root_point")) rig.root_point = vec(r["root_point"], "rig.root_point");
    const auto& links = array(need(r, "links"), kLinkCount, "rig.links");
    rig.links.resize(kLinkCount);
    for (int l = 0; l < kLinkCount; ++l) {
      const JsonValue& j = links[l];
      RigLink& out = rig.links[l];
      out.name = linkName(l);
      if (!j["name"].isString() || j["name"].string() != out.name) bad(path, "rig.links[" + std::to_string(l) + "] is not " + out.name);
      out.parent = linkParent(l);
      out.mass = number(need(j, "mass_kg"), out.name + ".mass_kg");
      out.inertia = mat(need(j, "inertia"), out.name + ".inertia");
      const std::string& kind = need(j, "shape").string();
      if (kind != "box" && kind != "capsule") bad(path, out.name + ".shape is neither box nor capsule");
      out.shape.kind = kind == "box" ? Shape::Kind::Box : Shape::Kind::Capsule;
      out.shape.size = vec(need(j, "shape_size"), out.name + ".shape_size");
      out.shape.orientation = quat(need(j, "shape_orientation"), out.name + ".shape_orientation");
      out.rest_com = vec(need(j, "rest_com"), out.name + ".rest_com");
      if (!(out.mass > 0.0 && out.mass < 1e4) || !(out.shape.size.minCoeff() >= 0.0 && out.shape.size.maxCoeff() < 10.0))
        bad(path, out.name + ": mass must be in (0, 1e4) kg and shape sizes in [0, 10) m");
      // A physical inertia: symmetric, positive definite, each moment at most the sum of the other two.
      const Eigen::Matrix3d& I = out.inertia;
      const Eigen::Vector3d m = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(0.5 * (I + I.transpose())).eigenvalues();
      if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-6 * (1.0 + I.cwiseAbs().maxCoeff()) || !(m.minCoeff() > 0.0) ||
          m(2) > (m(0) + m(1)) * (1.0 + 1e-6) || m(2) > 1e3)
        bad(path, out.name + ".inertia is not a physical inertia tensor");
    }
    const auto& joints = array(need(r, "joints"), kJointCount, "rig.joints");
    rig.joints.resize(kJointCount);
    for (int j = 0; j < kJointCount; ++j) {
      RigJoint& out = rig.joints[j];
      out.child = j + 1;
      out.parent = linkParent(j + 1);
      if (linkIndex(joints[j]["child"], "rig.joints[].child") != out.child) bad(path, "rig.joints are out of order");
      out.anchor_child = vec(need(joints[j], "anchor_child"), "anchor_child");
      out.anchor_parent = vec(need(joints[j], "anchor_parent"), "anchor_parent");
      out.rest_position = vec(need(joints[j], "rest_position"), "rest_position");
    }
    for (const JsonValue& c : array(need(r, "contacts"), 0, "rig.contacts")) {
      ContactPoint p;
      p.link = linkIndex(c["link"], "rig.contacts[].link");
      p.name = c["name"].string();
      p.body_point = vec(need(c, "body_point"), "body_point");
      rig.contacts.push_back(p);
    }
    return rig;
  }

  LinkTrajectory poses(const JsonValue& block, const std::string& what) const {
    const double dt = number(need(block, "dt"), what + ".dt");
    const auto& frames = array(need(block, "frames"), 0, what + ".frames");
    if (!(dt >= 1e-4 && dt <= 1.0) || frames.empty()) bad(path, what + " has no frames or a frame time outside 0.1 ms..1 s");
    LinkTrajectory traj(static_cast<int>(frames.size()), dt);
    for (int t = 0; t < traj.frames(); ++t) {
      const auto& links = array(frames[t]["links"], kLinkCount, what + ".frames[].links");
      for (int l = 0; l < kLinkCount; ++l) {
        traj.pose(t, l).p = vec(links[l]["p"], what + " p");
        traj.pose(t, l).q = quat(links[l]["q"], what + " q");
      }
    }
    return traj;
  }
};

}  // namespace

LoadedCleanup readCleanupReport(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw Error(ErrorCode::FileNotFound, "cannot open report '" + path + "'");
  std::stringstream text;
  text << file.rdbuf();
  JsonValue doc;
  try {
    doc = JsonValue::parse(text.str());
  } catch (const Error& e) {
    bad(path, e.what());
  }
  const Reader in{path};
  if (!doc.isObject()) bad(path, "not a JSON object");
  LoadedCleanup out;
  const JsonValue& source = doc["source"];
  out.header.source_path = source["path"].string();
  out.header.animation = source["animation"].string();
  out.header.bone_map = source["bone_map"].string();
  out.header.unit_name = source["unit"].string();
  out.header.unit_scale = in.optional(source["unit_scale_m"], "source.unit_scale_m", 1.0);
  out.header.ground_offset_m = in.optional(source["ground_offset_m"], "source.ground_offset_m", 0.0);
  out.retarget_rms_mm = in.optional(source["retarget_joint_distance_rms_mm"], "source.retarget_joint_distance_rms_mm", 0.0);
  out.header.mass_from_stature = source["mass_from_stature"].boolean();
  for (const JsonValue& w : source["warnings"].items()) out.header.warnings.push_back(w.string());
  out.header.method = in.need(in.need(doc, "solver"), "method").string();
  out.rig = in.rig(in.need(doc, "rig"));

  CleanupResult& res = out.result;
  const std::string status = in.need(doc, "status").string();
  const std::optional<SolveStatus> known = solveStatusFromName(status);
  if (!known) bad(path, "unknown status \"" + status + "\"");
  res.status = *known;
  res.message = doc["message"].string();
  res.ground_shift_m = in.optional(doc["ground_shift_m"], "ground_shift_m", 0.0);
  const JsonValue& physics = in.need(doc, "physics");
  res.physics.gravity = in.vec(in.need(physics, "gravity"), "physics.gravity");
  res.physics.friction = in.number(in.need(physics, "friction"), "physics.friction");
  res.physics.cyclic = doc["cyclic"].boolean();
  if (res.physics.cyclic && !doc.has("cyclic_offset")) bad(path, "cyclic without \"cyclic_offset\"");
  if (res.physics.cyclic) {
    const JsonValue& off = doc["cyclic_offset"];
    res.physics.offset.yaw = off.has("yaw_rad") ? in.number(off["yaw_rad"], "cyclic_offset.yaw_rad")
                                                : in.number(in.need(off, "yaw_deg"), "cyclic_offset.yaw_deg") * M_PI / 180.0;
    res.physics.offset.translation = in.vec(in.need(off, "translation"), "cyclic_offset.translation");
  }
  for (const JsonValue& s : in.array(in.need(in.need(doc, "solver"), "steps"), 0, "solver.steps")) {
    SolverStep step;
    step.param = in.optional(s["param"], "solver.steps[].param", 0.0);
    step.iterations = in.count(s["iterations"], "solver.steps[].iterations");
    step.seconds = in.optional(s["seconds"], "solver.steps[].seconds", 0.0);
    step.objective = in.optional(s["objective"], "solver.steps[].objective", 0.0);
    step.complementarity_max = in.optional(s["complementarity_max"], "solver.steps[].complementarity_max", 0.0);
    step.fps = in.optional(s["fps"], "solver.steps[].fps", 0.0);
    step.frames = static_cast<int>(in.optional(s["frames"], "solver.steps[].frames", 0.0));
    step.ipopt_status = s["ipopt_status"].string();
    // MUMPS's figures (reports since 0.3; absent or null: not counted).
    if (s["factorizations"].type() != JsonValue::Type::Null) {
      step.linear_solver.factorizations = in.count(s["factorizations"], "solver.steps[].factorizations");
      step.linear_solver.factorization_seconds =
          in.optional(s["factorization_seconds"], "solver.steps[].factorization_seconds", 0.0);
      step.linear_solver.factorization_flops =
          in.optional(s["factorization_flops"], "solver.steps[].factorization_flops", 0.0);
      step.linear_solver.factor_entries = static_cast<long long>(
          std::clamp(in.optional(s["factor_entries"], "solver.steps[].factor_entries", 0.0), 0.0, 1e15));
      step.linear_solver.max_front_size = in.count(s["max_front_size"], "solver.steps[].max_front_size");
    }
    res.steps.push_back(step);
    res.total_iterations += step.iterations;
    res.total_seconds += step.seconds;
  }

  const JsonValue& solver = doc["solver"];
  // The wall clock of the whole solve, which is more than its steps' (the checks, the set-up).
  res.total_seconds = in.optional(solver["total_seconds"], "solver.total_seconds", res.total_seconds);
  if (solver.has("scaling")) {
    const JsonValue& sc = solver["scaling"];
    res.scaling.enabled = sc["enabled"].boolean(true);
    res.scaling.mass_kg = in.optional(sc["mass_kg"], "solver.scaling.mass_kg", 1.0);
    res.scaling.length_m = in.optional(sc["length_m"], "solver.scaling.length_m", 1.0);
    res.scaling.time_s = in.optional(sc["time_s"], "solver.scaling.time_s", 1.0);
  }
  if (solver.has("size")) {
    const JsonValue& sz = solver["size"];
    res.size.variables = in.count(sz["variables"], "solver.size.variables");
    res.size.constraints = in.count(sz["constraints"], "solver.size.constraints");
    res.size.jacobian_nonzeros = in.count(sz["jacobian_nonzeros"], "solver.size.jacobian_nonzeros");
    res.size.hessian_nonzeros = in.count(sz["hessian_nonzeros"], "solver.size.hessian_nonzeros");
  }
  res.blas_kernel = solver["blas_kernel"].string();

  const JsonValue& traj = in.need(doc, "trajectory");
  Solution& sol = res.solution;
  sol.trajectory = in.poses(traj, "trajectory");
  const int T = sol.trajectory.frames();
  for (int t = 0; t < T; ++t) {
    const auto& joints = in.array(traj["frames"][t]["joints"], kJointCount, "trajectory.frames[].joints");
    for (int j = 0; j < kJointCount; ++j) {
      sol.joint_force.push_back(in.vec(joints[j]["force"], "joint force"));
      sol.joint_torque.push_back(in.vec(joints[j]["torque"], "joint torque"));
    }
  }
  const int contacts = static_cast<int>(out.rig.contacts.size());
  const auto& corners = in.array(in.need(doc, "contacts"), contacts, "contacts");
  sol.contact_force.assign(static_cast<size_t>(T) * contacts, Eigen::Vector3d::Zero());
  for (int k = 0; k < contacts; ++k) {
    const auto& frames = in.array(corners[k]["frames"], T, "contacts[].frames");
    for (int t = 0; t < T; ++t) sol.contact_force[t * contacts + k] = in.vec(frames[t]["force"], "contact force");
  }
  res.reference = in.poses(in.need(doc, "reference"), "reference");
  if (res.reference.frames() != T || std::abs(res.reference.dt() - sol.trajectory.dt()) > 1e-9)
    bad(path, "reference and trajectory differ in frames or frame time");
  return out;
}

}  // namespace poise
