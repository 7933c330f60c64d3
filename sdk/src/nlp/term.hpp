// A term of the NLP: a small function of a few variables (gathered from anywhere in the
// global vector), with its local dense derivatives. Constraint terms add M values to M
// constraint rows; cost terms add one scalar to the objective.
#pragma once
#include <memory>
#include <type_traits>
#include <vector>

#include "nlp/jet.hpp"

namespace poise::nlp {

class Term {
 public:
  virtual ~Term() = default;
  virtual int inputs() const = 0;   // N
  virtual int outputs() const = 0;  // M (1 for costs)
  // f: M values.
  virtual void value(const double* x, double* f) const = 0;
  // f and J (M x N, row-major).
  virtual void jacobian(const double* x, double* f, double* J) const = 0;
  // H = sum_i w_i * d2 f_i / dx2 (N x N, full, symmetric).
  virtual void hessian(const double* x, const double* w, double* H) const = 0;
  // Linear terms have no Hessian; the assembler then reserves no entries for them.
  virtual bool linear() const { return false; }
  // Piecewise terms (a branch on values, e.g. a one-sided penalty) may vanish at the random
  // points the assembler probes for sparsity: every local entry is then kept.
  virtual bool piecewise() const { return false; }
};

// A functor declares itself piecewise with `static constexpr bool kPiecewise = true;`.
template <class F, class = void>
struct IsPiecewise : std::false_type {};
template <class F>
struct IsPiecewise<F, std::void_t<decltype(F::kPiecewise)>> : std::bool_constant<F::kPiecewise> {};

// Wraps a functor `template <class T> void operator()(const T* x, T* out) const` with N inputs
// and M outputs; derivatives come from (nested) jets, exact to rounding.
template <class F, int N, int M>
class AutoDiffTerm final : public Term {
 public:
  explicit AutoDiffTerm(F f) : f_(std::move(f)) {}
  int inputs() const override { return N; }
  int outputs() const override { return M; }
  bool piecewise() const override { return IsPiecewise<F>::value; }

  void value(const double* x, double* out) const override { f_(x, out); }

  void jacobian(const double* x, double* out, double* J) const override {
    using J1 = Jet<double, N>;
    J1 in[N], res[M];
    for (int i = 0; i < N; ++i) in[i] = J1(x[i], i);
    f_(in, res);
    for (int r = 0; r < M; ++r) {
      out[r] = res[r].a;
      for (int c = 0; c < N; ++c) J[r * N + c] = res[r].v[c];
    }
  }

  void hessian(const double* x, const double* w, double* H) const override {
    using J1 = Jet<double, N>;
    using J2 = Jet<J1, N>;
    J2 in[N], res[M];
    for (int i = 0; i < N; ++i) {
      in[i].a = J1(x[i], i);
      in[i].v[i] = J1(1.0);
    }
    f_(in, res);
    for (int i = 0; i < N * N; ++i) H[i] = 0.0;
    for (int r = 0; r < M; ++r) {
      if (w[r] == 0.0) continue;
      for (int a = 0; a < N; ++a)
        for (int b = 0; b < N; ++b) H[a * N + b] += w[r] * res[r].v[a].v[b];
    }
  }

 private:
  F f_;
};

template <int N, int M, class F>
std::unique_ptr<Term> makeAutoDiff(F f) {
  return std::make_unique<AutoDiffTerm<F, N, M>>(std::move(f));
}

// out = A x + b with a constant dense A (M x N): Newton's equations, slack definitions.
class LinearTerm final : public Term {
 public:
  LinearTerm(int m, int n) : m_(m), n_(n), A_(static_cast<size_t>(m) * n, 0.0), b_(m, 0.0) {}
  double& a(int r, int c) { return A_[r * n_ + c]; }
  double& b(int r) { return b_[r]; }

  int inputs() const override { return n_; }
  int outputs() const override { return m_; }
  bool linear() const override { return true; }
  void value(const double* x, double* f) const override {
    for (int r = 0; r < m_; ++r) {
      double s = b_[r];
      for (int c = 0; c < n_; ++c) s += A_[r * n_ + c] * x[c];
      f[r] = s;
    }
  }
  void jacobian(const double* x, double* f, double* J) const override {
    value(x, f);
    for (size_t i = 0; i < A_.size(); ++i) J[i] = A_[i];
  }
  void hessian(const double*, const double*, double* H) const override {
    for (int i = 0; i < n_ * n_; ++i) H[i] = 0.0;
  }

 private:
  int m_, n_;
  std::vector<double> A_, b_;
};

}  // namespace poise::nlp

namespace poise::nlp {

// A cost |A x - b|^2 with constant A (R x N): tracking and smoothness terms. Its Hessian
// 2 A^T A is constant and computed directly, not by jets.
class LinearLeastSquaresTerm final : public Term {
 public:
  LinearLeastSquaresTerm(int rows, int n) : r_(rows), n_(n), A_(static_cast<size_t>(rows) * n, 0.0), b_(rows, 0.0) {}
  double& a(int r, int c) { return A_[r * n_ + c]; }
  double& b(int r) { return b_[r]; }

  int inputs() const override { return n_; }
  int outputs() const override { return 1; }
  void value(const double* x, double* f) const override {
    double s = 0.0;
    for (int r = 0; r < r_; ++r) {
      const double e = residual(x, r);
      s += e * e;
    }
    f[0] = s;
  }
  void jacobian(const double* x, double* f, double* J) const override {
    value(x, f);
    for (int c = 0; c < n_; ++c) J[c] = 0.0;
    for (int r = 0; r < r_; ++r) {
      const double e = 2.0 * residual(x, r);
      for (int c = 0; c < n_; ++c) J[c] += e * A_[r * n_ + c];
    }
  }
  void hessian(const double*, const double* w, double* H) const override {
    for (int i = 0; i < n_ * n_; ++i) H[i] = 0.0;
    for (int r = 0; r < r_; ++r)
      for (int a = 0; a < n_; ++a) {
        const double ra = A_[r * n_ + a];
        if (ra == 0.0) continue;
        for (int c = 0; c < n_; ++c) H[a * n_ + c] += 2.0 * w[0] * ra * A_[r * n_ + c];
      }
  }

 private:
  double residual(const double* x, int r) const {
    double s = -b_[r];
    for (int c = 0; c < n_; ++c) s += A_[r * n_ + c] * x[c];
    return s;
  }
  int r_, n_;
  std::vector<double> A_, b_;
};

}  // namespace poise::nlp
