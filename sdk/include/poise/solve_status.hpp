// How a solve ended. Reports and the C API spell it with solveStatusName().
#pragma once
#include <optional>
#include <ostream>
#include <string>

namespace poise {

enum class SolveStatus {
  Solved,             // every continuation step reached the solver's optimal status
  MaxIterations,      // a step ran out of iterations; the best point found is kept
  Acceptable,         // the last step reached only the solver's acceptable level
  TimeLimit,          // the wall-clock bound was reached
  Cancelled,          // the progress callback asked to stop
  RestorationFailed,  // the solver could not regain feasibility
  Failed,             // any other failure of the solver
};

// "solved", "max_iterations", "acceptable", "time_limit", "cancelled", "restoration_failed", "failed".
const char* solveStatusName(SolveStatus status);
// The status a name stands for (reports read back); nothing for an unknown name.
std::optional<SolveStatus> solveStatusFromName(const std::string& name);

inline std::ostream& operator<<(std::ostream& out, SolveStatus status) { return out << solveStatusName(status); }

}  // namespace poise
