// The join of a take's windows (docs/windows.md): the overlaps blended into a start, each seam
// re-solved as a short window whose two first and two last frames are held where its
// neighbours put them, and the whole take checked by the same independent validation as a
// single solve.
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "pipeline/run_checks.hpp"
#include "pipeline/windows_files.hpp"
#include "poise/error.hpp"
#include "poise/report_reader.hpp"
#include "poise/windows.hpp"
#include "solver/cleanup_from.hpp"

namespace poise {

using windows::kSeamHeld;
using windows::kSeamMargin;

namespace {

bool usable(SolveStatus s) { return s == SolveStatus::Solved || s == SolveStatus::Acceptable; }

// Sizes a solution for `frames` frames, every force zero.
Solution emptySolution(int frames, double dt, int contacts) {
  Solution s;
  s.trajectory = LinkTrajectory(frames, dt);
  s.joint_force.assign(size_t(frames) * kJointCount, Eigen::Vector3d::Zero());
  s.joint_torque.assign(size_t(frames) * kJointCount, Eigen::Vector3d::Zero());
  s.contact_force.assign(size_t(frames) * contacts, Eigen::Vector3d::Zero());
  return s;
}

// Frame `from` of `src` into frame `to` of `dst`, weighted by w over what dst holds (w = 1: a copy).
void blendFrame(Solution& dst, int to, const Solution& src, int from, double w, int contacts) {
  for (int l = 0; l < kLinkCount; ++l) {
    LinkPose& d = dst.trajectory.pose(to, l);
    const LinkPose& s = src.trajectory.pose(from, l);
    if (w >= 1.0) {
      d = s;
      continue;
    }
    d.p = (1.0 - w) * d.p + w * s.p;
    Eigen::Quaterniond q = s.q;
    if (d.q.dot(q) < 0.0) q.coeffs() = -q.coeffs();
    d.q = Eigen::Quaterniond((1.0 - w) * d.q.coeffs() + w * q.coeffs()).normalized();
  }
  auto mix = [w](Eigen::Vector3d& d, const Eigen::Vector3d& s) { d = w >= 1.0 ? s : Eigen::Vector3d((1.0 - w) * d + w * s); };
  for (int j = 0; j < kJointCount; ++j) {
    mix(dst.joint_force[to * kJointCount + j], src.joint_force[from * kJointCount + j]);
    mix(dst.joint_torque[to * kJointCount + j], src.joint_torque[from * kJointCount + j]);
  }
  for (int k = 0; k < contacts; ++k) mix(dst.contact_force[to * contacts + k], src.contact_force[from * contacts + k]);
}

Solution sliceSolution(const Solution& s, int first, int frames, int contacts) {
  Solution out = emptySolution(frames, s.trajectory.dt(), contacts);
  for (int t = 0; t < frames; ++t) blendFrame(out, t, s, first + t, 1.0, contacts);
  return out;
}

// The largest change of any link's COM velocity at frame t: |p(t+1) - 2 p(t) + p(t-1)| / dt.
double velocityJump(const LinkTrajectory& m, int t) {
  if (t < 1 || t + 1 >= m.frames()) return 0.0;
  double worst = 0.0;
  for (int l = 0; l < kLinkCount; ++l)
    worst = std::max(worst, (m.pose(t + 1, l).p - 2.0 * m.pose(t, l).p + m.pose(t - 1, l).p).norm() / m.dt());
  return worst;
}

// The worse of two statuses, for the whole take.
SolveStatus worse(SolveStatus a, SolveStatus b) {
  auto rank = [](SolveStatus s) {
    switch (s) {
      case SolveStatus::Solved: return 0;
      case SolveStatus::Acceptable: return 1;
      case SolveStatus::MaxIterations: return 2;
      case SolveStatus::TimeLimit: return 3;
      case SolveStatus::RestorationFailed: return 4;
      case SolveStatus::Failed: return 5;
      case SolveStatus::Cancelled: return 6;
    }
    return 5;
  };
  return rank(b) > rank(a) ? b : a;
}

}  // namespace

Run joinWindows(const WindowJob& job, const CleanupProgressFn& progress) {
  const WindowPlan plan = windows::checkedPlan(job);
  const int n = static_cast<int>(plan.windows.size());
  const int contacts = static_cast<int>(job.rig->contacts.size());
  const LinkTrajectory take = windows::takeReference(job, plan);
  const SolveSettings settings = windows::windowSettings(job, plan);

  Run run;
  run.kind = RunKind::Cleanup;
  run.source = job.source;
  run.rig = *job.rig;
  run.settings = settings;
  run.first_frame = plan.first_frame;
  WindowsSection section;
  section.window_s = plan.window_s;
  section.overlap_s = plan.overlap_s;
  CleanupResult& whole = run.solve;
  whole.status = SolveStatus::Solved;
  whole.physics = settings.physics;
  whole.reference = take;
  whole.ground_shift_m = plan.ground_shift_m;
  whole.scaling = plan.units;
  std::string failures;

  // The windows, each solved here first if no process has yet; then blended into one motion.
  Solution joined = emptySolution(take.frames(), take.dt(), contacts);
  for (int k = 0; k < n; ++k) {
    WindowRecord rec = readWindowRecord(job.work_dir, plan, k);
    if (!rec.done) rec = solveWindow(job, k, progress);
    else rec.reused = true;
    section.windows.push_back(rec);
    const LoadedCleanup loaded = readCleanupReport(windows::resultPath(job.work_dir, k));
    const CleanupResult& r = loaded.result;
    if (!rec.ok) {
      whole.status = worse(whole.status, solveStatusFromName(rec.status).value_or(SolveStatus::Failed));
      failures += (failures.empty() ? "" : "; ") + std::string("window ") + std::to_string(k) + " (frames " +
                  std::to_string(rec.first_frame) + "+" + std::to_string(rec.frames) + ") " + rec.status + ": " +
                  rec.message;
    } else if (r.status == SolveStatus::Acceptable) {
      whole.status = worse(whole.status, SolveStatus::Acceptable);
    }
    whole.steps.insert(whole.steps.end(), r.steps.begin(), r.steps.end());
    whole.total_iterations += rec.iterations;
    whole.total_seconds += rec.seconds;
    if (k == 0) whole.size = r.size;
    whole.blas_kernel = r.blas_kernel;
    const int a = plan.windows[k].first_frame - plan.first_frame;
    const int overlap = k == 0 ? 0 : plan.windows[k - 1].first_frame + plan.windows[k - 1].frames - plan.windows[k].first_frame;
    for (int t = 0; t < plan.windows[k].frames; ++t) {
      // Inside the overlap with the window before, its weight rises smoothly from 0 to 1.
      double w = 1.0;
      if (t < overlap) {
        const double x = (t + 1.0) / (overlap + 1.0);
        w = x * x * (3.0 - 2.0 * x);
      }
      blendFrame(joined, a + t, r.solution, t, w, contacts);
    }
  }

  // Each seam re-solved between its held ends; only its frames inside them are taken.
  for (int k = 0; k + 1 < n; ++k) {
    const int o0 = plan.windows[k + 1].first_frame - plan.first_frame;
    const int o1 = plan.windows[k].first_frame + plan.windows[k].frames - plan.first_frame;
    const int s0 = std::max(0, o0 - kSeamMargin), s1 = std::min(take.frames(), o1 + kSeamMargin);
    const int frames = s1 - s0;
    SeamRecord seam;
    seam.frame = plan.first_frame + (o0 + o1) / 2;
    if (!section.windows[k].ok || !section.windows[k + 1].ok) {
      // Next to a failed window the take is failed anyway: its blend is kept, unsolved.
      seam.status = "skipped";
      section.seams.push_back(seam);
      continue;
    }
    std::vector<char> held(frames, 0);
    for (int i = 0; i < kSeamHeld; ++i) held[i] = held[frames - 1 - i] = 1;
    const CleanupResult r = cleanupFrom(*job.rig, windows::slice(take, s0, frames), settings,
                                        sliceSolution(joined, s0, frames, contacts), held, progress);
    for (int t = 1; t + 1 < frames; ++t) blendFrame(joined, s0 + t, r.solution, t, 1.0, contacts);
    seam.status = solveStatusName(r.status);
    seam.iterations = r.total_iterations;
    seam.seconds = r.total_seconds;
    section.seams.push_back(seam);
    whole.steps.insert(whole.steps.end(), r.steps.begin(), r.steps.end());
    whole.total_iterations += r.total_iterations;
    whole.total_seconds += r.total_seconds;
    if (!usable(r.status)) {
      whole.status = worse(whole.status, r.status);
      failures += (failures.empty() ? "" : "; ") + std::string("seam at frame ") + std::to_string(seam.frame) + " " +
                  seam.status + ": " + r.message;
    } else if (r.status == SolveStatus::Acceptable) {
      whole.status = worse(whole.status, SolveStatus::Acceptable);
    }
  }
  whole.solution = joined;
  whole.message = failures.empty()
                      ? std::to_string(n) + " windows and " + std::to_string(n - 1) +
                            " seams solved (the seams between held neighbours)"
                      : failures;

  // The seams' neighbourhoods checked like the whole take, by the independent validation.
  for (SeamRecord& seam : section.seams) {
    const int f = seam.frame - plan.first_frame;
    const int a = std::max(0, f - kSeamReach - 1), b = std::min(take.frames(), f + kSeamReach + 2);
    const ResidualReport rr = checkResiduals(*job.rig, sliceSolution(joined, a, b - a, contacts), whole.physics);
    seam.force_max_bw = rr.force_max_bw;
    seam.torque_max_bwm = rr.torque_max_bwm;
    seam.velocity_jump_m_s = velocityJump(joined.trajectory, f);
  }
  // What a seam's jump is compared with: the largest over the joined take, and the largest the
  // input motion itself has (its landings and take-offs), which a seam should not exceed.
  for (int t = 1; t + 1 < take.frames(); ++t) {
    section.velocity_jump_max_m_s = std::max(section.velocity_jump_max_m_s, velocityJump(joined.trajectory, t));
    section.reference_velocity_jump_max_m_s = std::max(section.reference_velocity_jump_max_m_s, velocityJump(take, t));
  }
  run.ground_offset_m = job.source.ground_offset_m + plan.ground_shift_m;
  run.checks = pipeline::checkRun(*job.rig, whole);
  run.windows = section;
  return run;
}

}  // namespace poise
