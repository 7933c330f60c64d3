#include "poise/solve_status.hpp"

namespace poise {

namespace {
constexpr struct {
  SolveStatus status;
  const char* name;
} kNames[] = {
    {SolveStatus::Solved, "solved"},
    {SolveStatus::MaxIterations, "max_iterations"},
    {SolveStatus::Acceptable, "acceptable"},
    {SolveStatus::TimeLimit, "time_limit"},
    {SolveStatus::Cancelled, "cancelled"},
    {SolveStatus::RestorationFailed, "restoration_failed"},
    {SolveStatus::Failed, "failed"},
};
}  // namespace

const char* solveStatusName(SolveStatus status) {
  for (const auto& n : kNames)
    if (n.status == status) return n.name;
  return "failed";
}

std::optional<SolveStatus> solveStatusFromName(const std::string& name) {
  for (const auto& n : kNames)
    if (name == n.name) return n.status;
  return std::nullopt;
}

}  // namespace poise
