// BVH text out (bvh_export.hpp): world-aligned rest, ZXY Euler channels, continuous angles.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "poise/error.hpp"
#include "poise/importers/bvh_export.hpp"

namespace poise {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;

Eigen::Matrix3d rotX(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d rotY(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }

double nearest(double a, double to) { return a + 2.0 * kPi * std::round((to - a) / (2.0 * kPi)); }

// z, x, y (radians) with R = Rz(z) Rx(x) Ry(y), of the two solutions the one closer to `prev`,
// each angle within half a turn of prev's. z is solved last from the other two, so the
// product is exact even at the gimbal lock (x = +-90 degrees), where y keeps prev's value.
Eigen::Vector3d zxyAngles(const Eigen::Matrix3d& r, const Eigen::Vector3d& prev) {
  const double sx = std::max(-1.0, std::min(1.0, r(2, 1)));
  const double x1 = std::asin(sx);
  const bool locked = std::sqrt(std::max(0.0, 1.0 - sx * sx)) < 1e-9;
  const double y1 = locked ? prev[2] : std::atan2(-r(2, 0), r(2, 2));
  auto solve = [&](double x, double y) {
    x = nearest(x, prev[1]);
    y = nearest(y, prev[2]);
    const Eigen::Matrix3d m = r * rotY(y).transpose() * rotX(x).transpose();  // = Rz(z)
    return Eigen::Vector3d(nearest(std::atan2(m(1, 0), m(0, 0)), prev[0]), x, y);
  };
  const Eigen::Vector3d a = solve(x1, y1);
  if (locked) return a;
  const Eigen::Vector3d b = solve(kPi - x1, y1 + kPi);
  return (a - prev).cwiseAbs().sum() <= (b - prev).cwiseAbs().sum() ? a : b;
}

void put(std::string& out, double v, const char* format) {
  if (std::abs(v) < 5e-10) v = 0.0;  // no "-0.000000"
  char buf[48];
  std::snprintf(buf, sizeof buf, format, v);
  out += buf;
}

struct Joint {
  bool positions = false;  // Xposition Yposition Zposition channels
  bool end_site = false;   // written as an End Site of its parent
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
};

}  // namespace

std::string bvhText(const WrittenMotion& m) {
  const SourceSkeleton& sk = m.skeleton;
  const size_t nb = sk.bones.size();
  if (m.frames < 1 || nb == 0 || m.locals.size() != static_cast<size_t>(m.frames) * nb || !(m.dt > 0.0))
    throw Error(ErrorCode::InvalidArgument, "bvh export: no frames, or poses that do not match the skeleton");
  for (size_t b = 0; b < nb; ++b)
    if (sk.bones[b].parent >= static_cast<int>(b))
      throw Error(ErrorCode::InvalidArgument, "bvh export: bone '" + sk.bones[b].name + "' comes before its parent");

  const Eigen::Affine3d top = m.top.matrix();
  auto worlds = [&](auto local_of) {
    std::vector<Eigen::Affine3d> w(nb);
    for (size_t b = 0; b < nb; ++b) {
      const int p = sk.bones[b].parent;
      w[b] = (p < 0 ? top : w[p]) * local_of(b).matrix();
    }
    return w;
  };
  const std::vector<Eigen::Affine3d> rest = worlds([&](size_t b) { return sk.bones[b].rest; });
  std::vector<Eigen::Matrix3d> rest_rot(nb);
  for (size_t b = 0; b < nb; ++b) rest_rot[b] = rest[b].rotation();

  std::vector<std::vector<int>> children(nb);
  std::vector<int> roots;
  for (size_t b = 0; b < nb; ++b) (sk.bones[b].parent < 0 ? roots : children[sk.bones[b].parent]).push_back(static_cast<int>(b));

  // Per frame: world-aligned rotations (world rotation relative to rest) and local positions.
  std::vector<Eigen::Matrix3d> rot(static_cast<size_t>(m.frames) * nb);
  std::vector<Eigen::Vector3d> pos(rot.size());
  for (int f = 0; f < m.frames; ++f) {
    const std::vector<Eigen::Affine3d> w = worlds([&](size_t b) { return m.locals[f * nb + b]; });
    std::vector<Eigen::Matrix3d> g(nb);
    for (size_t b = 0; b < nb; ++b) {
      g[b] = w[b].rotation() * rest_rot[b].transpose();
      const int p = sk.bones[b].parent;
      rot[f * nb + b] = p < 0 ? g[b] : Eigen::Matrix3d(g[p].transpose() * g[b]);
      pos[f * nb + b] = p < 0 ? w[b].translation() : Eigen::Vector3d(g[p].transpose() * (w[b].translation() - w[p].translation()));
    }
  }

  double extent = 0.0;
  for (size_t b = 0; b < nb; ++b) extent = std::max(extent, (rest[b].translation() - rest[0].translation()).norm());
  // An offset that moves less than this over the clip is constant (in the file's units).
  const double tolerance = 1e-6 * std::max(extent, 1e-3);
  std::vector<Joint> joint(nb);
  for (size_t b = 0; b < nb; ++b) {
    const int p = sk.bones[b].parent;
    Joint& j = joint[b];
    j.offset = p < 0 ? rest[b].translation() : Eigen::Vector3d(rest[b].translation() - rest[p].translation());
    j.positions = p < 0;
    for (int f = 0; f < m.frames && !j.positions; ++f) j.positions = (pos[f * nb + b] - j.offset).norm() > tolerance;
    // Only an only child: BVH closes a joint with either child joints or one End Site.
    j.end_site = p >= 0 && children[b].empty() && children[p].size() == 1 && !j.positions &&
                 sk.bones[b].name == "EndSite_" + sk.bones[p].name;
  }

  std::string out = "HIERARCHY\n";
  std::vector<int> order;  // joints with channels, in file order
  auto vec = [&](const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) {
      out += ' ';
      put(out, v[i], "%.6f");
    }
    out += '\n';
  };
  auto write = [&](auto&& self, int b, int depth) -> void {
    const std::string tabs(depth, '\t');
    const Joint& j = joint[b];
    out += tabs + (sk.bones[b].parent < 0 ? "ROOT " : "JOINT ") + sk.bones[b].name + "\n" + tabs + "{\n";
    out += tabs + "\tOFFSET";
    vec(j.offset);
    out += tabs + (j.positions ? "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                               : "\tCHANNELS 3 Zrotation Xrotation Yrotation\n");
    order.push_back(b);
    for (int c : children[b]) {
      if (joint[c].end_site) {
        out += tabs + "\tEnd Site\n" + tabs + "\t{\n" + tabs + "\t\tOFFSET";
        vec(joint[c].offset);
        out += tabs + "\t}\n";
      } else {
        self(self, c, depth + 1);
      }
    }
    out += tabs + "}\n";
  };
  for (int r : roots) write(write, r, 0);

  out += "MOTION\nFrames: " + std::to_string(m.frames) + "\nFrame Time: ";
  put(out, m.dt, "%.9f");
  out += '\n';
  std::vector<Eigen::Vector3d> prev(nb, Eigen::Vector3d::Zero());
  for (int f = 0; f < m.frames; ++f) {
    bool first = true;
    auto value = [&](double v, const char* format) {
      if (!first) out += ' ';
      first = false;
      put(out, v, format);
    };
    for (int b : order) {
      if (joint[b].positions)
        for (int i = 0; i < 3; ++i) value(pos[f * nb + b][i], "%.6f");
      const Eigen::Vector3d a = zxyAngles(rot[f * nb + b], prev[b]);
      prev[b] = a;
      for (int i = 0; i < 3; ++i) value(a[i] * kDeg, "%.6f");
    }
    out += '\n';
  }
  return out;
}

}  // namespace poise
