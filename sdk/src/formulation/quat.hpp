// Quaternion and vector algebra on raw arrays of any scalar type (doubles or jets), for the
// formulation's templated functors. Quaternions are w, x, y, z. All are polynomials, so
// every term built from them has exact derivatives of every order.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace poise::formulation {

template <class T>
struct V3 {
  T x, y, z;
  V3 operator+(const V3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  V3 operator-(const V3& o) const { return {x - o.x, y - o.y, z - o.z}; }
};
template <class T>
struct Q4 {
  T w, x, y, z;
};

template <class T>
V3<T> scale(double s, const V3<T>& v) { return {s * v.x, s * v.y, s * v.z}; }
template <class T>
T dot(const V3<T>& a, const V3<T>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T>
V3<T> cross(const V3<T>& a, const V3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
V3<T> load3(const T* p) { return {p[0], p[1], p[2]}; }
template <class T>
Q4<T> load4(const T* p) { return {p[0], p[1], p[2], p[3]}; }
template <class T>
V3<T> constant(const Eigen::Vector3d& v) { return {T(v.x()), T(v.y()), T(v.z())}; }
template <class T>
Q4<T> constant(const Eigen::Quaterniond& q) { return {T(q.w()), T(q.x()), T(q.y()), T(q.z())}; }

template <class T>
Q4<T> mul(const Q4<T>& a, const Q4<T>& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
template <class T>
Q4<T> conj(const Q4<T>& q) { return {q.w, -q.x, -q.y, -q.z}; }
template <class T>
T dot4(const Q4<T>& a, const Q4<T>& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T>
V3<T> vec(const Q4<T>& q) { return {q.x, q.y, q.z}; }

// R(q) v for a unit q, written as v + 2w (u x v) + 2 u x (u x v): quadratic in q.
template <class T>
V3<T> rotate(const Q4<T>& q, const V3<T>& v) {
  const V3<T> u{q.x, q.y, q.z};
  const V3<T> t = scale(2.0, cross(u, v));
  return v + V3<T>{q.w * t.x, q.w * t.y, q.w * t.z} + cross(u, t);
}
template <class T>
V3<T> rotateInverse(const Q4<T>& q, const V3<T>& v) { return rotate(conj(q), v); }

// A constant rigid transform applied to a pose from a neighbouring cycle (identity inside the
// clip): p' = R(rot) p + shift, q' = rot * q.
struct FrameMap {
  Eigen::Quaterniond rot = Eigen::Quaterniond::Identity();
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  bool identity() const { return rot.w() == 1.0 && shift.isZero(0.0); }
  template <class T>
  V3<T> position(const V3<T>& p) const { return rotate(constant<T>(rot), p) + constant<T>(shift); }
  template <class T>
  Q4<T> orientation(const Q4<T>& q) const { return mul(constant<T>(rot), q); }
};

}  // namespace poise::formulation
