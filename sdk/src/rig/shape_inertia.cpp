#include "rig/shape_inertia.hpp"

#include <cmath>

namespace poise {

namespace {
constexpr double kPi = 3.14159265358979323846;

void capsuleParts(const Shape& s, double& radius, double& cylinder) {
  radius = s.size.y();
  cylinder = std::max(0.0, s.size.x() - 2.0 * radius);
}
}  // namespace

double shapeVolume(const Shape& s) {
  if (s.kind == Shape::Kind::Box) return s.size.x() * s.size.y() * s.size.z();
  double r, h;
  capsuleParts(s, r, h);
  return kPi * r * r * h + 4.0 / 3.0 * kPi * r * r * r;
}

Eigen::Matrix3d solidInertia(const Shape& s, double m) {
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  if (s.kind == Shape::Kind::Box) {
    const double a2 = s.size.x() * s.size.x(), b2 = s.size.y() * s.size.y(),
                 c2 = s.size.z() * s.size.z();
    I.diagonal() << m * (b2 + c2) / 12.0, m * (a2 + c2) / 12.0, m * (a2 + b2) / 12.0;
    return I;
  }
  // Capsule along x: a cylinder of length h with two hemispherical caps of radius r. The caps'
  // transverse term uses the parallel-axis theorem about the capsule's centre.
  double r, h;
  capsuleParts(s, r, h);
  const double vc = kPi * r * r * h, vs = 4.0 / 3.0 * kPi * r * r * r;
  const double mc = m * vc / (vc + vs), ms = m * vs / (vc + vs);
  const double axial = mc * r * r / 2.0 + ms * 2.0 * r * r / 5.0;
  const double transverse = mc * (h * h / 12.0 + r * r / 4.0) +
                            ms * (2.0 * r * r / 5.0 + h * h / 4.0 + 3.0 * h * r / 8.0);
  I.diagonal() << axial, transverse, transverse;
  return I;
}

}  // namespace poise
