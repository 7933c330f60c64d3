// Terms for motion editing and synthesis: angular terms relative to the parent link or to a
// heading frame, the knee-direction term, the foot-velocity-near-ground term (after Wampler et
// al. 2014) and the minimum-separation constraints. The COM-relative position and
// COM-over-feet terms are linear least squares, built in editing_objective.cpp.
#pragma once
#include "formulation/contact_terms.hpp"
#include "formulation/quat.hpp"
#include "nlp/jet.hpp"

namespace poise::formulation {

// m (1 - (q_a* q_c) . r): orientation of a link relative to its parent against the target
// relative rotation r. Inputs: q_c (4), q_a (4).
struct RelativeOrientation {
  double mass;
  Eigen::Quaterniond target;  // r = q_a_ref* q_c_ref
  template <class T>
  void operator()(const T* x, T* out) const {
    const Q4<T> rel = mul(conj(load4(x + 4)), load4(x));
    out[0] = mass - mass * dot4(rel, constant<T>(target));
  }
};

// |w_rel - w_target|^2, w_rel = (2/dt) vec(r_t+1 r_t*), r = q_a* q_c: the angular velocity of
// a link relative to its parent (the cyclic map, a rotation of both, cancels). Inputs: q_c,t,
// q_a,t, q_c,t+1, q_a,t+1 (16).
struct RelativeAngularVelocity {
  double inv_dt;
  Eigen::Vector3d target;
  template <class T>
  void operator()(const T* x, T* out) const {
    const Q4<T> r0 = mul(conj(load4(x + 4)), load4(x));
    const Q4<T> r1 = mul(conj(load4(x + 12)), load4(x + 8));
    const V3<T> e = scale(2.0 * inv_dt, vec(mul(r1, conj(r0)))) - constant<T>(target);
    out[0] = dot(e, e);
  }
};

// |w - w_target|^2 for the root in its heading frame: w = (2/dt) vec(s_t+1 s_t*) with
// s_t = Y_t* q_t (Y the heading rotation of the frame). Inputs: q_t, q_t+1 (8).
struct HeadingAngularVelocity {
  double inv_dt;
  Eigen::Vector3d target;
  Eigen::Quaterniond heading_now, heading_next;  // Y_t, Y_t+1 (Y_T includes the cyclic map)
  FrameMap next;
  template <class T>
  void operator()(const T* x, T* out) const {
    const Q4<T> s0 = mul(constant<T>(heading_now.conjugate()), load4(x));
    const Q4<T> s1 = mul(constant<T>(heading_next.conjugate()), next.orientation(load4(x + 4)));
    const V3<T> e = scale(2.0 * inv_dt, vec(mul(s1, conj(s0)))) - constant<T>(target);
    out[0] = dot(e, e);
  }
};

// The knee should bend towards the toes: phi = (n . f) / L^3 with n = k |u|^2 - (k . u) u the
// perpendicular from the hip-ankle line u to the knee k (both from the hip, scaled by |u|^2 to
// stay polynomial) and f the foot's heel-toe direction; cost phi^2 when phi < 0, else 0.
// Inputs: thigh p, q (7), shin p, q (7), foot q (4).
struct KneeDirection {
  static constexpr bool kPiecewise = true;
  Eigen::Vector3d hip;      // thigh frame
  Eigen::Vector3d knee;     // thigh frame
  Eigen::Vector3d ankle;    // shin frame
  Eigen::Vector3d heel_toe; // foot frame, unit
  double inv_length_cubed;  // 1 / L^3, L the leg's length (scaled)
  template <class T>
  void operator()(const T* x, T* out) const {
    const V3<T> pt = load3(x), ps = load3(x + 7);
    const Q4<T> qt = load4(x + 3), qs = load4(x + 10), qf = load4(x + 14);
    const V3<T> h = pt + rotate(qt, constant<T>(hip));
    const V3<T> k = pt + rotate(qt, constant<T>(knee)) - h;
    const V3<T> u = ps + rotate(qs, constant<T>(ankle)) - h;
    const T uu = dot(u, u), ku = dot(k, u);
    const V3<T> n{k.x * uu - ku * u.x, k.y * uu - ku * u.y, k.z * uu - ku * u.z};
    const T phi = inv_length_cubed * dot(n, rotate(qf, constant<T>(heel_toe)));
    out[0] = nlp::scalar(phi) < 0.0 ? phi * phi : T(0.0);
  }
};

// Foot velocity close to the ground: (1 - y/H)^2 |v_xz|^2 while the corner height y < H (0
// above), v = (x_t - x_t-1)/dt. Inputs: foot p_t, q_t, p_t-1, q_t-1 (14).
struct FootGroundVelocity {
  static constexpr bool kPiecewise = true;
  Eigen::Vector3d corner;  // body frame, scaled
  double inv_dt;
  double height;           // H, scaled
  FrameMap prev;
  template <class T>
  void operator()(const T* x, T* out) const {
    V3<T> now;
    const V3<T> v = cornerVelocity(x, corner, inv_dt, prev, now);
    if (nlp::scalar(now.y) >= height) {
      out[0] = T(0.0);
      return;
    }
    const T s = 1.0 - now.y * (1.0 / height);
    out[0] = s * s * (v.x * v.x + v.z * v.z);
  }
};

// |p_a - p_b|^2, bounded below by the squared minimum separation. Inputs: p_a, p_b (6).
struct SquaredDistance {
  template <class T>
  void operator()(const T* x, T* out) const {
    const V3<T> d = load3(x) - load3(x + 3);
    out[0] = dot(d, d);
  }
};

}  // namespace poise::formulation
