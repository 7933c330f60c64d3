// Inertia of uniform solid shapes about their centre, in the shape's own frame.
#pragma once
#include <Eigen/Core>

#include "poise/rig.hpp"

namespace poise {

Eigen::Matrix3d solidInertia(const Shape& shape, double mass);  // shape frame
double shapeVolume(const Shape& shape);

}  // namespace poise
