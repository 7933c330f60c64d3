#include "nlp/problem.hpp"

#include <algorithm>
#include <cstdint>
#include <unordered_map>

#include "poise/error.hpp"

namespace poise::nlp {

namespace {
// Largest local size of any term; keeps the scratch buffers on the stack.
constexpr int kMaxLocal = 64;

uint64_t key(int r, int c) { return (static_cast<uint64_t>(r) << 32) | static_cast<uint32_t>(c); }

// Assigns slots to (row, col) pairs in first-seen order.
struct SlotMap {
  std::unordered_map<uint64_t, int> index;
  std::vector<int>* rows;
  std::vector<int>* cols;
  int slot(int r, int c) {
    auto [it, inserted] = index.emplace(key(r, c), static_cast<int>(rows->size()));
    if (inserted) {
      rows->push_back(r);
      cols->push_back(c);
    }
    return it->second;
  }
};
}  // namespace

int Problem::addVariables(int n, double init, double lower, double upper) {
  const int first = variableCount();
  x0_.insert(x0_.end(), n, init);
  x_lower_.insert(x_lower_.end(), n, lower);
  x_upper_.insert(x_upper_.end(), n, upper);
  return first;
}

void Problem::setBounds(int var, double lower, double upper) {
  x_lower_[var] = lower;
  x_upper_[var] = upper;
}
void Problem::setInitial(int var, double value) { x0_[var] = value; }

int Problem::addRows(int m, double lower, double upper) {
  const int first = rowCount();
  g_lower_.insert(g_lower_.end(), m, lower);
  g_upper_.insert(g_upper_.end(), m, upper);
  return first;
}
void Problem::setRowBounds(int row, double lower, double upper) {
  g_lower_[row] = lower;
  g_upper_[row] = upper;
}

void Problem::addConstraint(std::unique_ptr<Term> term, std::vector<int> vars, int row) {
  if (finalized_ || static_cast<int>(vars.size()) != term->inputs() || term->inputs() > kMaxLocal ||
      term->outputs() > kMaxLocal || row < 0 || row + term->outputs() > rowCount())
    throw Error(ErrorCode::Internal, "nlp: malformed constraint term");
  Instance in;
  in.term = std::move(term);
  in.vars = std::move(vars);
  in.row = row;
  constraints_.push_back(std::move(in));
}

int Problem::addCostGroup(const std::string& name, double weight) {
  groups_.push_back({name, weight});
  return groupCount() - 1;
}

void Problem::addCost(std::unique_ptr<Term> term, std::vector<int> vars, int group, double weight) {
  if (finalized_ || static_cast<int>(vars.size()) != term->inputs() || term->outputs() != 1 ||
      term->inputs() > kMaxLocal || group < 0 || group >= groupCount())
    throw Error(ErrorCode::Internal, "nlp: malformed cost term");
  Instance in;
  in.term = std::move(term);
  in.vars = std::move(vars);
  in.group = group;
  in.weight = weight;
  costs_.push_back(std::move(in));
}

namespace {
// Which local Jacobian and Hessian entries can be nonzero: the union over two random points
// (random weights for the Hessian). Every term is a polynomial in its inputs with fixed
// coefficients, so an entry that vanishes at random points is zero everywhere. Dropping
// those keeps them out of the KKT matrix that MUMPS factors.
struct Pattern {
  std::vector<char> jac, hess;
};
Pattern probe(const Term& term, uint32_t seed) {
  const int n = term.inputs(), m = term.outputs();
  Pattern p{std::vector<char>(static_cast<size_t>(m) * n, 0), std::vector<char>(static_cast<size_t>(n) * n, 0)};
  std::vector<double> x(n), w(m), f(m), J(static_cast<size_t>(m) * n), H(static_cast<size_t>(n) * n);
  if (term.piecewise()) {
    std::fill(p.jac.begin(), p.jac.end(), 1);
    std::fill(p.hess.begin(), p.hess.end(), 1);
    return p;
  }
  for (int trial = 0; trial < 2; ++trial) {
    for (int i = 0; i < n; ++i) x[i] = 0.3 + 0.7 * ((seed = seed * 1664525u + 1013904223u) >> 8) / 16777216.0;
    for (int r = 0; r < m; ++r) w[r] = 0.5 + ((seed = seed * 1664525u + 1013904223u) >> 8) / 16777216.0;
    term.jacobian(x.data(), f.data(), J.data());
    for (size_t i = 0; i < J.size(); ++i) p.jac[i] |= J[i] != 0.0;
    if (term.linear()) continue;
    term.hessian(x.data(), w.data(), H.data());
    for (size_t i = 0; i < H.size(); ++i) p.hess[i] |= H[i] != 0.0;
  }
  return p;
}
}  // namespace

void Problem::finalize() {
  SlotMap jac{{}, &jac_rows_, &jac_cols_};
  SlotMap hess{{}, &hess_rows_, &hess_cols_};
  uint32_t seed = 12345u;
  auto hessianSlots = [&](Instance& in, const Pattern& pattern) {
    const int n = in.term->inputs();
    in.hess_slot.assign(static_cast<size_t>(n) * n, -1);
    if (in.term->linear()) return;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        const int ra = in.vars[a], cb = in.vars[b];
        // Lower triangle once; a structural zero only if both halves of the pair are.
        if (ra >= cb && (pattern.hess[a * n + b] || pattern.hess[b * n + a])) in.hess_slot[a * n + b] = hess.slot(ra, cb);
      }
  };
  for (Instance& in : constraints_) {
    const int n = in.term->inputs(), m = in.term->outputs();
    const Pattern pattern = probe(*in.term, seed++);
    in.jac_slot.assign(static_cast<size_t>(m) * n, -1);
    for (int r = 0; r < m; ++r)
      for (int c = 0; c < n; ++c)
        if (pattern.jac[r * n + c]) in.jac_slot[r * n + c] = jac.slot(in.row + r, in.vars[c]);
    hessianSlots(in, pattern);
  }
  for (Instance& in : costs_) hessianSlots(in, probe(*in.term, seed++));
  finalized_ = true;
}

void Problem::gather(const Instance& in, const double* x, double* local) const {
  for (size_t i = 0; i < in.vars.size(); ++i) local[i] = x[in.vars[i]];
}

double Problem::objective(const double* x) const {
  double f = 0.0, local[kMaxLocal], out;
  for (const Instance& in : costs_) {
    gather(in, x, local);
    in.term->value(local, &out);
    f += groups_[in.group].weight * in.weight * out;
  }
  return f;
}

double Problem::groupObjective(const double* x, int group) const {
  double f = 0.0, local[kMaxLocal], out;
  for (const Instance& in : costs_) {
    if (in.group != group) continue;
    gather(in, x, local);
    in.term->value(local, &out);
    f += groups_[in.group].weight * in.weight * out;
  }
  return f;
}

void Problem::gradient(const double* x, double* grad) const {
  std::fill(grad, grad + variableCount(), 0.0);
  double local[kMaxLocal], J[kMaxLocal], out;
  for (const Instance& in : costs_) {
    gather(in, x, local);
    in.term->jacobian(local, &out, J);
    const double w = groups_[in.group].weight * in.weight;
    for (size_t i = 0; i < in.vars.size(); ++i) grad[in.vars[i]] += w * J[i];
  }
}

void Problem::constraints(const double* x, double* g) const {
  std::fill(g, g + rowCount(), 0.0);
  double local[kMaxLocal], out[kMaxLocal];
  for (const Instance& in : constraints_) {
    gather(in, x, local);
    in.term->value(local, out);
    for (int r = 0; r < in.term->outputs(); ++r) g[in.row + r] += out[r];
  }
}

void Problem::jacobianValues(const double* x, double* values) const {
  std::fill(values, values + jac_rows_.size(), 0.0);
  // Fixed local buffers (terms have at most kMaxLocal inputs and outputs): no allocation
  // per evaluation.
  double local[kMaxLocal], out[kMaxLocal], J[kMaxLocal * kMaxLocal];
  for (const Instance& in : constraints_) {
    gather(in, x, local);
    in.term->jacobian(local, out, J);
    for (size_t i = 0; i < in.jac_slot.size(); ++i)
      if (in.jac_slot[i] >= 0) values[in.jac_slot[i]] += J[i];
  }
}

void Problem::hessianValues(const double* x, double sigma, const double* lambda, double* values) const {
  std::fill(values, values + hess_rows_.size(), 0.0);
  double local[kMaxLocal], w[kMaxLocal], H[kMaxLocal * kMaxLocal];
  auto add = [&](const Instance& in) {
    const int n = in.term->inputs();
    gather(in, x, local);
    in.term->hessian(local, w, H);
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        const int s = in.hess_slot[a * n + b];
        if (s < 0) continue;
        // A pair of distinct local inputs that are the same global variable lands twice on
        // the diagonal slot; the local full matrix already holds both halves otherwise.
        values[s] += H[a * n + b];
      }
  };
  for (const Instance& in : constraints_) {
    if (in.term->linear()) continue;
    bool any = false;
    for (int r = 0; r < in.term->outputs(); ++r) {
      w[r] = lambda[in.row + r];
      any = any || w[r] != 0.0;
    }
    if (any) add(in);
  }
  for (const Instance& in : costs_) {
    if (in.term->linear()) continue;
    w[0] = sigma * groups_[in.group].weight * in.weight;
    if (w[0] != 0.0) add(in);
  }
}

}  // namespace poise::nlp
