// Kinematic constraints: unit quaternions, one hemisphere for successive quaternions, joint
// alignment, and the search-space limit on joint orientations.
#pragma once
#include "formulation/quat.hpp"

namespace poise::formulation {

// |q|^2 - 1 = 0. Inputs: q (4).
struct UnitQuaternion {
  template <class T>
  void operator()(const T* x, T* out) const {
    const Q4<T> q = load4(x);
    out[0] = dot4(q, q) - 1.0;
  }
};

// q_t . map(q_t+1) >= 0. Inputs: q_t (4), q_t+1 (4).
struct SameHemisphere {
  FrameMap next;
  template <class T>
  void operator()(const T* x, T* out) const {
    out[0] = dot4(load4(x), next.orientation(load4(x + 4)));
  }
};

// Child joint point - parent joint point = 0 (3 rows). Inputs: p_c, q_c, p_a, q_a (14).
struct JointAlignment {
  Eigen::Vector3d anchor_child, anchor_parent;  // body frames, scaled length
  template <class T>
  void operator()(const T* x, T* out) const {
    const V3<T> c = load3(x) + rotate(load4(x + 3), constant<T>(anchor_child));
    const V3<T> a = load3(x + 7) + rotate(load4(x + 10), constant<T>(anchor_parent));
    out[0] = c.x - a.x;
    out[1] = c.y - a.y;
    out[2] = c.z - a.z;
  }
};

// The joint's relative rotation stays near its initial one: (q_a* q_c) . r0 >= cos(limit/2)
// as a row bound. Inputs: q_c (4), q_a (4). For the root, q_a is absent: use RootOrientation.
struct JointOrientationLimit {
  Eigen::Quaterniond initial;  // q_a0* q_c0
  template <class T>
  void operator()(const T* x, T* out) const {
    const Q4<T> rel = mul(conj(load4(x + 4)), load4(x));
    out[0] = dot4(rel, constant<T>(initial));
  }
};

// Inputs: q (4): q . q0.
struct OrientationNear {
  Eigen::Quaterniond initial;
  template <class T>
  void operator()(const T* x, T* out) const { out[0] = dot4(load4(x), constant<T>(initial)); }
};

}  // namespace poise::formulation
