// Contact at a foot corner (Posa et al. 2014, with slacks so every complementarity product is
// bilinear in variables):
//   s_gap = height of the corner               s_gap _|_ lambda
//   s_i   = gamma + d_i . v   (i = 1..4)       s_i   _|_ beta_i
//   s_mu  = mu lambda - sum beta_i             s_mu  _|_ gamma
// The nonlinear parts are below; the slacks and gamma enter through LinearTerms.
#pragma once
#include "formulation/quat.hpp"

namespace poise::formulation {

// Tangent directions of the friction pyramid, in the order of the beta variables.
inline const Eigen::Vector3d kTangent[4] = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(),
                                            Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};

// Velocity (x_t - map(x_prev)) / dt of a body point b, from p_t, q_t, p_prev, q_prev (x[0..13]);
// `now` receives x_t.
template <class T>
V3<T> cornerVelocity(const T* x, const Eigen::Vector3d& corner, double inv_dt, const FrameMap& prev, V3<T>& now) {
  const V3<T> b = constant<T>(corner);
  now = load3(x) + rotate(load4(x + 3), b);
  const V3<T> before = prev.position(load3(x + 7) + rotate(load4(x + 10), b));
  return scale(inv_dt, now - before);
}

// -(p + R(q) b)_y. Inputs: p, q (7).
struct NegativeCornerHeight {
  Eigen::Vector3d corner;
  template <class T>
  void operator()(const T* x, T* out) const {
    const V3<T> c = load3(x) + rotate(load4(x + 3), constant<T>(corner));
    out[0] = -c.y;
  }
};

// -d_i . (x_t - x_prev) / dt for d = +X, -X, +Z, -Z. Inputs: p_t, q_t, p_prev, q_prev (14).
struct NegativeCornerSlip {
  Eigen::Vector3d corner;
  double inv_dt;
  FrameMap prev;
  template <class T>
  void operator()(const T* x, T* out) const {
    V3<T> now;
    const V3<T> v = cornerVelocity(x, corner, inv_dt, prev, now);
    out[0] = -v.x;
    out[1] = v.x;
    out[2] = -v.z;
    out[3] = v.z;
  }
};

// a * b: a complementarity product, as a penalty cost or a relaxed constraint. Inputs: a, b.
struct Product {
  template <class T>
  void operator()(const T* x, T* out) const { out[0] = x[0] * x[1]; }
};

}  // namespace poise::formulation
