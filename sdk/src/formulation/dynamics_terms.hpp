// The nonlinear parts of Euler's equation per link and frame, divided by the link's mass and
// multiplied by dt^2 like Newton's (so both read in length units):
//   dt (h_t+1/2 - h_t-1/2) / m - dt^2/m * (sum of joint torques and moments of forces) = 0,
// with h_t+1/2 = R_t I R_t^T w_t+1/2 and w_t+1/2 = (2/dt) vec(q_t+1 q_t*). The joint torques
// enter linearly (LinearTerm); the moments r x f are the terms below.
#pragma once
#include "formulation/quat.hpp"

namespace poise::formulation {

// dt (h_t+1/2 - h_t-1/2) / m. Inputs: q_t-1, q_t, q_t+1 (12); `prev`/`next` map neighbours
// from the adjacent cycle. The dt of w cancels the leading dt.
struct AngularMomentumChange {
  Eigen::Matrix3d inertia_over_mass;  // I / m, body frame, scaled
  FrameMap prev, next;
  template <class T>
  V3<T> momentum(const Q4<T>& q0, const Q4<T>& q1) const {  // dt * h / m over [q0, q1]
    const V3<T> w = scale(2.0, vec(mul(q1, conj(q0))));
    const V3<T> wb = rotateInverse(q0, w);
    const Eigen::Matrix3d& I = inertia_over_mass;
    const V3<T> Iw{I(0, 0) * wb.x + I(0, 1) * wb.y + I(0, 2) * wb.z, I(1, 0) * wb.x + I(1, 1) * wb.y + I(1, 2) * wb.z,
                   I(2, 0) * wb.x + I(2, 1) * wb.y + I(2, 2) * wb.z};
    return rotate(q0, Iw);
  }
  template <class T>
  void operator()(const T* x, T* out) const {
    const Q4<T> qm = prev.orientation(load4(x)), q = load4(x + 4), qp = next.orientation(load4(x + 8));
    const V3<T> d = momentum(q, qp) - momentum(qm, q);
    out[0] = d.x;
    out[1] = d.y;
    out[2] = d.z;
  }
};

// -coef * (R(q) a) x f: the moment of a joint force about the link's COM. Inputs: q (4), f (3).
// coef = +-dt^2/m (sign: + on the child, - on the parent, which receives -f).
struct ForceMoment {
  Eigen::Vector3d anchor;  // body frame, scaled
  double coef;
  template <class T>
  void operator()(const T* x, T* out) const {
    const V3<T> m = cross(rotate(load4(x), constant<T>(anchor)), load3(x + 4));
    out[0] = -coef * m.x;
    out[1] = -coef * m.y;
    out[2] = -coef * m.z;
  }
};

// -coef * (R(q) b) x f_contact, with f = lambda n + sum beta_i d_i (n = +Y; d = +X, -X, +Z, -Z).
// Inputs: q (4), lambda, beta_1..4 (5).
struct ContactMoment {
  Eigen::Vector3d corner;  // body frame, scaled
  double coef;
  template <class T>
  void operator()(const T* x, T* out) const {
    const V3<T> f{x[5] - x[6], x[4], x[7] - x[8]};
    const V3<T> m = cross(rotate(load4(x), constant<T>(corner)), f);
    out[0] = -coef * m.x;
    out[1] = -coef * m.y;
    out[2] = -coef * m.z;
  }
};

}  // namespace poise::formulation
