#include "solver/ipopt_adapter.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <dlfcn.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <string>

#include "poise/error.hpp"
#include "solver/mumps_counting.hpp"

namespace poise::solver {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Debian's MUMPS keeps global state: one solve at a time per process (docs/solver.md).
std::mutex& solveMutex() {
  static std::mutex m;
  return m;
}

class ProblemTnlp final : public Ipopt::TNLP {
 public:
  ProblemTnlp(const nlp::Problem& p, const IpoptStart& start, const IterationCallback& cb, double max_seconds,
              IpoptResult& result)
      : p_(p), start_(start), cb_(cb), max_seconds_(max_seconds), result_(result), t0_(Clock::now()) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = p_.variableCount();
    m = p_.rowCount();
    nnz_jac = static_cast<Ipopt::Index>(p_.jacobianRows().size());
    nnz_h = static_cast<Ipopt::Index>(p_.hessianRows().size());
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index m, Ipopt::Number* gl,
                       Ipopt::Number* gu) override {
    // Ipopt reads +-1e19 as infinite.
    auto clip = [](double v) { return std::clamp(v, -1e19, 1e19); };
    for (int i = 0; i < n; ++i) {
      xl[i] = clip(p_.lower()[i]);
      xu[i] = clip(p_.upper()[i]);
    }
    for (int r = 0; r < m; ++r) {
      gl[r] = clip(p_.rowLower()[r]);
      gu[r] = clip(p_.rowUpper()[r]);
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* zl,
                          Ipopt::Number* zu, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override {
    if (init_x) {
      const auto& src = start_.x.size() == static_cast<size_t>(n) ? start_.x : p_.initial();
      std::copy(src.begin(), src.end(), x);
    }
    if (init_z) {
      for (int i = 0; i < n; ++i) {
        zl[i] = start_.z_lower.size() == static_cast<size_t>(n) ? start_.z_lower[i] : 0.0;
        zu[i] = start_.z_upper.size() == static_cast<size_t>(n) ? start_.z_upper[i] : 0.0;
      }
    }
    if (init_lambda)
      for (int r = 0; r < m; ++r) lambda[r] = start_.lambda.size() == static_cast<size_t>(m) ? start_.lambda[r] : 0.0;
    return true;
  }

  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    const auto t = Clock::now();
    f = p_.objective(x);
    result_.eval_seconds += since(t);
    return std::isfinite(f);
  }
  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* g) override {
    const auto t = Clock::now();
    p_.gradient(x, g);
    result_.eval_seconds += since(t);
    return true;
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    const auto t = Clock::now();
    p_.constraints(x, g);
    result_.eval_seconds += since(t);
    return true;
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index nele, Ipopt::Index* rows,
                  Ipopt::Index* cols, Ipopt::Number* values) override {
    const auto t = Clock::now();
    if (!values) {
      std::copy(p_.jacobianRows().begin(), p_.jacobianRows().end(), rows);
      std::copy(p_.jacobianCols().begin(), p_.jacobianCols().end(), cols);
    } else {
      p_.jacobianValues(x, values);
    }
    (void)nele;
    result_.eval_seconds += since(t);
    return true;
  }
  bool eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number sigma, Ipopt::Index, const Ipopt::Number* lambda,
              bool, Ipopt::Index, Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override {
    const auto t = Clock::now();
    if (!values) {
      std::copy(p_.hessianRows().begin(), p_.hessianRows().end(), rows);
      std::copy(p_.hessianCols().begin(), p_.hessianCols().end(), cols);
    } else {
      p_.hessianValues(x, sigma, lambda, values);
    }
    result_.eval_seconds += since(t);
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number obj, Ipopt::Number inf_pr,
                             Ipopt::Number inf_du, Ipopt::Number mu, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    if (max_seconds_ > 0.0 && since(t0_) > max_seconds_) {
      result_.time_limit = true;
      return false;
    }
    if (cb_ && !cb_({iter, obj, inf_pr, inf_du, mu})) {
      result_.cancelled = true;
      return false;
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number* zl,
                         const Ipopt::Number* zu, Ipopt::Index m, const Ipopt::Number*, const Ipopt::Number* lambda,
                         Ipopt::Number obj, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    result_.solution.x.assign(x, x + n);
    result_.solution.z_lower.assign(zl, zl + n);
    result_.solution.z_upper.assign(zu, zu + n);
    result_.solution.lambda.assign(lambda, lambda + m);
    result_.objective = obj;
  }

 private:
  const nlp::Problem& p_;
  const IpoptStart& start_;
  const IterationCallback& cb_;
  double max_seconds_;
  IpoptResult& result_;
  Clock::time_point t0_;
};

const char* statusName(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "Unknown";
}

// MUMPS orders the KKT matrix with SCOTCH, whose pseudo-random generator Debian's build seeds
// from the clock: the same clip then took 144, 173 or 212 iterations to different optima
// from run to run. Seeded before every solve, four separate runs of that clip repeated their
// first 25 iterations exactly; but two runs of the walk side by side still took 144 and 155
// iterations, and a second solve in one process differs in the last digits (docs/solver.md;
// the threading test compares with PORD). SCOTCH is
// reached through the symbols MUMPS already loaded (its headers are not installed); when they
// are absent nothing happens. SCOTCH_Num is passed as a long: right for 32- and 64-bit builds.
void reseedScotch() {
  using SeedFn = void (*)(long);
  using ResetFn = void (*)();
  static const auto seed = reinterpret_cast<SeedFn>(dlsym(RTLD_DEFAULT, "SCOTCH_randomSeed"));
  static const auto reset = reinterpret_cast<ResetFn>(dlsym(RTLD_DEFAULT, "SCOTCH_randomReset"));
  if (seed) seed(1);
  if (reset) reset();
}

}  // namespace

IpoptResult solveWithIpopt(const nlp::Problem& problem, const IpoptStart& start, const IpoptSettings& s,
                           const IterationCallback& on_iteration) {
  std::lock_guard<std::mutex> lock(solveMutex());
  IpoptResult result;
  const auto t0 = Clock::now();
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::OptionsList& o = *app->Options();
  // Only MUMPS exists in Debian's build; other linear solvers fail or abort (docs/solver.md),
  // so the choice is not exposed.
  o.SetStringValue("linear_solver", "mumps");
  o.SetStringValue("hessian_approximation", "exact");
  o.SetIntegerValue("max_iter", s.max_iterations);
  o.SetNumericValue("tol", s.tolerance);
  o.SetNumericValue("constr_viol_tol", s.constraint_tolerance);
  // POISE_IPOPT_PRINT_LEVEL overrides the print level: a debugging aid for solver traces.
  const char* env_level = std::getenv("POISE_IPOPT_PRINT_LEVEL");
  o.SetIntegerValue("print_level", env_level ? std::atoi(env_level) : s.print_level);
  o.SetStringValue("sb", "yes");  // no banner
  o.SetStringValue("mu_strategy", "adaptive");
  // Ipopt relaxes bounds by 1e-8 by default. With complementarity products in the objective
  // that makes the exact penalty unbounded below (a product of a slightly negative and a huge
  // factor), so bounds are honoured exactly.
  o.SetNumericValue("bound_relax_factor", 0.0);
  if (s.warm_start) {
    o.SetStringValue("warm_start_init_point", "yes");
    o.SetNumericValue("warm_start_bound_push", 1e-9);
    o.SetNumericValue("warm_start_mult_bound_push", 1e-9);
    o.SetNumericValue("mu_init", 1e-6);
  }
  // POISE_WARM_ADAPTIVE=1 keeps the adaptive rule there too, to measure the difference.
  if (s.monotone_mu && !std::getenv("POISE_WARM_ADAPTIVE")) o.SetStringValue("mu_strategy", "monotone");
  const int ordering = s.mumps_ordering == "amd" ? 0 : s.mumps_ordering == "amf" ? 2 : s.mumps_ordering == "scotch" ? 3
                       : s.mumps_ordering == "qamd" ? 6 : 4;  // 4 = PORD
  o.SetIntegerValue("mumps_pivot_order", ordering);
  // Ipopt's default MUMPS scaling (77, "automatic") made each factorization of the 45-frame
  // jog cost 0.75 s; the iterative row/column scaling (8) 0.45 s, same iterates (docs/solver.md).
  o.SetIntegerValue("mumps_scaling", 8);
  // Experiment hooks for the benchmark: POISE_MUMPS_ORDERING (MUMPS ICNTL(7) value) and
  // POISE_MUMPS_SCALING (ICNTL(8)) override the defaults.
  if (const char* v = std::getenv("POISE_MUMPS_ORDERING")) o.SetIntegerValue("mumps_pivot_order", std::atoi(v));
  if (const char* v = std::getenv("POISE_MUMPS_SCALING")) o.SetIntegerValue("mumps_scaling", std::atoi(v));
  // POISE_IPOPT_NUMERIC="name=value,name=value": numeric Ipopt options for solver experiments.
  // POISE_IPOPT_STRING="name=value,...": string options the same way (mu_strategy=monotone).
  const struct { const char* name; bool numeric; } hooks[] = {{"POISE_IPOPT_NUMERIC", true},
                                                              {"POISE_IPOPT_STRING", false}};
  for (const auto& hook : hooks) {
    const char* v = std::getenv(hook.name);
    if (!v) continue;
    const bool numeric = hook.numeric;
    std::string spec(v);
    size_t pos = 0;
    while (pos < spec.size()) {
      const size_t comma = std::min(spec.find(',', pos), spec.size());
      const std::string item = spec.substr(pos, comma - pos);
      const size_t eq = item.find('=');
      if (eq != std::string::npos) {
        if (numeric) o.SetNumericValue(item.substr(0, eq), std::atof(item.c_str() + eq + 1));
        else o.SetStringValue(item.substr(0, eq), item.substr(eq + 1));
      }
      pos = comma + 1;
    }
  }
  if (app->Initialize() != Ipopt::Solve_Succeeded) throw Error(ErrorCode::Internal, "Ipopt failed to initialize");

  if (!std::getenv("POISE_SCOTCH_UNSEEDED")) reseedScotch();  // the hook: to measure the difference
  Ipopt::SmartPtr<Ipopt::TNLP> tnlp = new ProblemTnlp(problem, start, on_iteration, s.max_seconds, result);
  Ipopt::ApplicationReturnStatus status;
  {
    MumpsCounting counting(result.linear_solver);
    status = app->OptimizeTNLP(tnlp);
  }
  result.status = static_cast<int>(status);
  result.status_name = statusName(status);
  // Only Ipopt's optimal status counts; "acceptable" is a stall at a looser tolerance.
  result.optimal = status == Ipopt::Solve_Succeeded;
  if (result.time_limit) result.status_name = "Time_Limit_Exceeded";
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); Ipopt::IsValid(stats))
    result.iterations = stats->IterationCount();
  result.seconds = since(t0);
  // Ipopt 3.11's timers for the linear solver read zero or undercount with MUMPS; what is not
  // function evaluation is Ipopt's own work, dominated by MUMPS (profiled: BLAS + MUMPS ~80%).
  result.linear_solver_seconds = std::max(0.0, result.seconds - result.eval_seconds);
  return result;
}

}  // namespace poise::solver
