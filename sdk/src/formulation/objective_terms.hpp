// The nonlinear term of the tracking objective, angular velocity against the target's; the
// others are linear or linear least squares, built in tracking_objective.cpp.
#pragma once
#include "formulation/quat.hpp"

namespace poise::formulation {

// |w_t+1/2 - w_ref|^2 with w = (2/dt) vec(q_t+1 q_t*). Inputs: q_t, q_t+1 (8).
struct AngularVelocityTracking {
  double inv_dt;
  Eigen::Vector3d target;
  FrameMap next;
  template <class T>
  void operator()(const T* x, T* out) const {
    const V3<T> w = scale(2.0 * inv_dt, vec(mul(next.orientation(load4(x + 4)), conj(load4(x)))));
    const V3<T> e = w - constant<T>(target);
    out[0] = dot(e, e);
  }
};

}  // namespace poise::formulation
