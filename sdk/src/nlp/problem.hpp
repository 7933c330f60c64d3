// The NLP assembled from terms (in the manner of ifopt: variable sets, constraint rows, cost
// terms). Each term names the global variables it reads; at finalize() the sparsity of the
// Jacobian and of the Hessian of the Lagrangian is built once, with every term's local
// entries mapped to fixed slots, so evaluation is gather -> local derivatives -> scatter.
#pragma once
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "nlp/term.hpp"

namespace poise::nlp {

constexpr double kInf = std::numeric_limits<double>::infinity();

class Problem {
 public:
  // Variables: returns the index of the first of n new variables.
  int addVariables(int n, double init, double lower = -kInf, double upper = kInf);
  void setBounds(int var, double lower, double upper);
  void setInitial(int var, double value);

  // Constraint rows: returns the index of the first of m new rows, lower <= g <= upper.
  int addRows(int m, double lower, double upper);
  void setRowBounds(int row, double lower, double upper);

  // A term adding its M outputs to rows [row, row + M).
  void addConstraint(std::unique_ptr<Term> term, std::vector<int> vars, int row);
  // A term adding weight * output to the objective; `group` names it for reports and lets a
  // continuation change the weight of a whole group at once.
  void addCost(std::unique_ptr<Term> term, std::vector<int> vars, int group, double weight = 1.0);
  int addCostGroup(const std::string& name, double weight);
  void setGroupWeight(int group, double weight) { groups_[group].weight = weight; }
  double groupWeight(int group) const { return groups_[group].weight; }
  const std::string& groupName(int group) const { return groups_[group].name; }
  int groupCount() const { return static_cast<int>(groups_.size()); }

  void finalize();

  int variableCount() const { return static_cast<int>(x0_.size()); }
  int rowCount() const { return static_cast<int>(g_lower_.size()); }
  const std::vector<double>& initial() const { return x0_; }
  const std::vector<double>& lower() const { return x_lower_; }
  const std::vector<double>& upper() const { return x_upper_; }
  const std::vector<double>& rowLower() const { return g_lower_; }
  const std::vector<double>& rowUpper() const { return g_upper_; }

  // Sparsity, fixed after finalize(): (row, col) pairs; the Hessian's lower triangle.
  const std::vector<int>& jacobianRows() const { return jac_rows_; }
  const std::vector<int>& jacobianCols() const { return jac_cols_; }
  const std::vector<int>& hessianRows() const { return hess_rows_; }
  const std::vector<int>& hessianCols() const { return hess_cols_; }

  double objective(const double* x) const;
  double groupObjective(const double* x, int group) const;  // weighted
  void gradient(const double* x, double* grad) const;
  void constraints(const double* x, double* g) const;
  void jacobianValues(const double* x, double* values) const;
  // Hessian of sigma * objective + sum lambda_r g_r, lower triangle in hessianRows order.
  void hessianValues(const double* x, double sigma, const double* lambda, double* values) const;

 private:
  struct Instance {
    std::unique_ptr<Term> term;
    std::vector<int> vars;
    int row = -1;    // constraints
    int group = -1;  // costs
    double weight = 1.0;
    std::vector<int> jac_slot;   // M x N local entries -> global value index
    std::vector<int> hess_slot;  // N x N local entries (lower) -> global index, -1 if none
  };
  struct Group {
    std::string name;
    double weight;
  };

  void gather(const Instance& in, const double* x, double* local) const;

  std::vector<double> x0_, x_lower_, x_upper_, g_lower_, g_upper_;
  std::vector<Instance> constraints_, costs_;
  std::vector<Group> groups_;
  std::vector<int> jac_rows_, jac_cols_, hess_rows_, hess_cols_;
  bool finalized_ = false;
};

}  // namespace poise::nlp
