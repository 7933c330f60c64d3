// Forward-mode dual numbers with an N-vector of derivatives (after Ceres' Jet). Nesting
// Jet<Jet<double, N>, N> gives exact second derivatives: the inner jet carries the gradient,
// the outer one differentiates it again.
#pragma once
#include <array>
#include <cmath>

namespace poise::nlp {

template <class S, int N>
struct Jet {
  S a{};                   // value
  std::array<S, N> v{};    // derivatives

  Jet() = default;
  Jet(double value) : a(value) {}  // NOLINT: constants promote implicitly
  Jet(const S& value, int k) : a(value) { v[k] = S(1.0); }

  Jet& operator+=(const Jet& o) {
    a += o.a;
    for (int i = 0; i < N; ++i) v[i] += o.v[i];
    return *this;
  }
  Jet& operator-=(const Jet& o) {
    a -= o.a;
    for (int i = 0; i < N; ++i) v[i] -= o.v[i];
    return *this;
  }
  Jet& operator*=(const Jet& o) { return *this = *this * o; }
};

template <class S, int N>
Jet<S, N> operator+(Jet<S, N> x, const Jet<S, N>& y) { return x += y; }
template <class S, int N>
Jet<S, N> operator-(Jet<S, N> x, const Jet<S, N>& y) { return x -= y; }
template <class S, int N>
Jet<S, N> operator-(const Jet<S, N>& x) {
  Jet<S, N> r;
  r.a = -x.a;
  for (int i = 0; i < N; ++i) r.v[i] = -x.v[i];
  return r;
}
template <class S, int N>
Jet<S, N> operator*(const Jet<S, N>& x, const Jet<S, N>& y) {
  Jet<S, N> r;
  r.a = x.a * y.a;
  for (int i = 0; i < N; ++i) r.v[i] = x.a * y.v[i] + x.v[i] * y.a;
  return r;
}
template <class S, int N>
Jet<S, N> operator*(double s, const Jet<S, N>& x) {
  Jet<S, N> r;
  r.a = s * x.a;
  for (int i = 0; i < N; ++i) r.v[i] = s * x.v[i];
  return r;
}
template <class S, int N>
Jet<S, N> operator*(const Jet<S, N>& x, double s) { return s * x; }
template <class S, int N>
Jet<S, N> operator+(const Jet<S, N>& x, double s) {
  Jet<S, N> r = x;
  r.a += s;
  return r;
}
template <class S, int N>
Jet<S, N> operator+(double s, const Jet<S, N>& x) { return x + s; }
template <class S, int N>
Jet<S, N> operator-(const Jet<S, N>& x, double s) { return x + (-s); }
template <class S, int N>
Jet<S, N> operator-(double s, const Jet<S, N>& x) { return (-x) + s; }
template <class S, int N>
Jet<S, N> operator/(const Jet<S, N>& x, double s) { return (1.0 / s) * x; }

// The value part of a (possibly nested) jet, for branching on values.
inline double scalar(double x) { return x; }
template <class S, int N>
double scalar(const Jet<S, N>& x) { return scalar(x.a); }

}  // namespace poise::nlp
