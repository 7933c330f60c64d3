// Motion editing by continuation and transition synthesis (poise/edit.hpp).
#include "poise/edit.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "formulation/cleanup_problem.hpp"
#include "poise/error.hpp"
#include "solver/continuation.hpp"

namespace poise {

namespace {
using Clock = std::chrono::steady_clock;
constexpr double kDeg = M_PI / 180.0;

[[noreturn]] void bad(const std::string& m) { throw Error(ErrorCode::InvalidArgument, m); }

Eigen::Quaterniond yawRotation(double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()));
}

// The point the edited offsets are built about: the pelvis at the cycle's first frame, on
// the ground. An offset's yaw turns about the world origin, so its translation alone says
// nothing of the travel: a cycle 1 m from the origin turned by 10 degrees moves 0.17 m more.
Eigen::Vector3d cycleCentre(const EditBase& base) {
  Eigen::Vector3d c = base.targets.frames() > 0 ? base.targets.pose(0, kPelvis).p : Eigen::Vector3d::Zero();
  c.y() = 0.0;
  return c;
}

// Horizontal travel of the unedited clip per cycle, at that point.
Eigen::Vector3d travelChord(const EditBase& base) {
  const Eigen::Vector3d c = cycleCentre(base);
  Eigen::Vector3d d = base.offset.rotation() * c + base.offset.translation - c;
  d.y() = 0.0;
  return d;
}

// Horizontal direction of travel of the unedited clip.
Eigen::Vector3d travelDirection(const EditBase& base) {
  const Eigen::Vector3d d = travelChord(base);
  if (d.norm() > 1e-3) return d.normalized();
  Eigen::Vector3d f = base.targets.pose(0, kPelvis).q * Eigen::Vector3d::UnitZ();
  f.y() = 0.0;
  return f.norm() > 1e-6 ? f.normalized() : Eigen::Vector3d::UnitZ();
}

LinkPose lerpPose(const LinkPose& a, const LinkPose& b, double w) {
  LinkPose p;
  p.p = (1.0 - w) * a.p + w * b.p;
  p.q = a.q.slerp(w, b.q).normalized();
  return p;
}

// Phase sample of a cycle at s in [0, T): frames i and i+1 (i+1 == T: offset of frame 0).
template <class Fn>
void samplePhase(int T, int frames, Fn fn) {
  for (int t = 0; t < frames; ++t) {
    const double s = static_cast<double>(t) * T / frames;
    int i = static_cast<int>(std::floor(s));
    i = std::min(i, T - 1);
    fn(t, i, s - i);
  }
}
}  // namespace

void validateEditParameters(const EditParameters& p) {
  if (!std::isfinite(p.slope_deg) || !std::isfinite(p.heading_deg) || !std::isfinite(p.stride_m))
    bad("edit: parameters must be finite");
  if (std::abs(p.slope_deg) >= 60.0) bad("edit: slope must lie within (-60, 60) degrees");
  if (std::abs(p.heading_deg) > 360.0) bad("edit: heading change per cycle must lie within [-360, 360] degrees");
  if (p.stride_m < 0.0 || p.stride_m > 5.0) bad("edit: stride must be 0 (the clip's own) or in (0, 5] m");
  if (p.frames != 0 && (p.frames < 4 || p.frames > 1000)) bad("edit: frames per cycle must be 0 or in [4, 1000]");
}

EditParameters baseParameters(const EditBase& base) {
  EditParameters p;
  p.stride_m = travelChord(base).norm();
  p.frames = base.targets.frames();
  return p;
}

CyclicOffset editedOffset(const EditBase& base, const EditParameters& p) {
  validateEditParameters(p);
  const EditParameters own = baseParameters(base);
  const double stride = p.stride_m > 0.0 ? p.stride_m : own.stride_m;
  const double turn = p.heading_deg * kDeg;
  CyclicOffset o;
  o.yaw = base.offset.yaw + turn;
  // The chord of a turning cycle points half the turn away from the start's travel; the
  // translation is what takes the cycle's centre along that chord after the turn.
  const Eigen::Vector3d c = cycleCentre(base);
  const Eigen::Vector3d chord = stride * (yawRotation(0.5 * turn) * travelDirection(base));
  o.translation = c + chord - o.rotation() * c;
  o.translation.y() = 0.0;
  return o;
}

Eigen::Vector3d editedGravity(const EditBase& base, const EditParameters& p) {
  validateEditParameters(p);
  const double g = base.gravity.norm();
  const double a = p.slope_deg * kDeg;
  // Walking uphill along d on a slope seen in the slope's own frame (flat ground): gravity
  // pulls back down the slope.
  return g * (-std::sin(a) * travelDirection(base) - std::cos(a) * Eigen::Vector3d::UnitY());
}

LinkTrajectory timeWarpCycle(const LinkTrajectory& cycle, const CyclicOffset& offset, int frames) {
  const int T = cycle.frames();
  if (T < 2 || frames < 2) bad("time warp: a cycle needs at least 2 frames");
  LinkTrajectory out(frames, cycle.dt());
  samplePhase(T, frames, [&](int t, int i, double w) {
    for (int l = 0; l < kLinkCount; ++l) {
      const LinkPose& a = cycle.pose(i, l);
      const LinkPose b = i + 1 < T ? cycle.pose(i + 1, l) : offset.apply(cycle.pose(0, l));
      out.pose(t, l) = lerpPose(a, b, w);
    }
  });
  out.alignHemispheres();
  return out;
}

Solution timeWarpCycle(const Solution& cycle, const CyclicOffset& offset, int frames) {
  const int T = cycle.trajectory.frames();
  Solution out;
  out.trajectory = timeWarpCycle(cycle.trajectory, offset, frames);
  const int contacts = T > 0 ? static_cast<int>(cycle.contact_force.size()) / T : 0;
  const Eigen::Quaterniond r = offset.rotation();
  auto blend = [&](const std::vector<Eigen::Vector3d>& v, int per, std::vector<Eigen::Vector3d>& dst) {
    dst.resize(static_cast<size_t>(frames) * per);
    samplePhase(T, frames, [&](int t, int i, double w) {
      for (int k = 0; k < per; ++k) {
        const Eigen::Vector3d a = v[i * per + k];
        const Eigen::Vector3d b = i + 1 < T ? v[(i + 1) * per + k] : Eigen::Vector3d(r * v[k]);
        dst[t * per + k] = (1.0 - w) * a + w * b;
      }
    });
  };
  blend(cycle.joint_force, kJointCount, out.joint_force);
  blend(cycle.joint_torque, kJointCount, out.joint_torque);
  blend(cycle.contact_force, contacts, out.contact_force);
  return out;
}

namespace {
// Vertical load a foot bears in frame t (N), and the centre of its loaded corners.
double footLoad(const Rig& rig, const Solution& s, int t, int foot, Eigen::Vector3d* centre) {
  const int contacts = static_cast<int>(rig.contacts.size());
  double load = 0.0;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int k = 0; k < contacts; ++k) {
    if (rig.contacts[k].link != foot) continue;
    const double f = std::max(0.0, s.contact_force[t * contacts + k].y());
    const LinkPose& p = s.trajectory.pose(t, foot);
    load += f;
    c += f * (p.q * rig.contacts[k].body_point + p.p);
  }
  if (centre && load > 0.0) *centre = c / load;
  return load;
}
}  // namespace

Solution bendCycle(const Rig& rig, const Solution& cycle, const CyclicOffset& from, const CyclicOffset& to) {
  const int T = cycle.trajectory.frames();
  Solution out = cycle;
  if (T == 0) return out;
  const int contacts = static_cast<int>(cycle.contact_force.size()) / T;
  const bool forces = contacts == static_cast<int>(rig.contacts.size()) && contacts > 0;
  const double planted = 0.05 * rig.total_mass * 9.81;  // a foot bearing 5 % of the weight
  const double delta = to.yaw - from.yaw;

  // Each foot's load and loaded-corner centre, once per frame.
  struct Stance {
    bool planted[2] = {false, false};
    Eigen::Vector3d centre[2];
  };
  std::vector<Stance> stance(T);
  if (forces)
    for (int t = 0; t < T; ++t)
      for (int f = 0; f < 2; ++f)
        stance[t].planted[f] = footLoad(rig, cycle, t, f == 0 ? kFootL : kFootR, &stance[t].centre[f]) > planted;

  // Per step t -> t+1 (frame T is from(frame 0)): a pivot the added turn is made about, and
  // weights for the turn (w) and for the translation left over (v). A foot planted in both
  // frames is the pivot, so it does not slide; with both feet planted the step takes no turn;
  // with none (flight, or no forces) it turns about the COM and takes the translation.
  std::vector<Eigen::Vector3d> pivot(T);
  std::vector<double> w(T), v(T);
  for (int t = 0; t < T; ++t) {
    const Stance& now = stance[t];
    const Stance& next = stance[t + 1 < T ? t + 1 : 0];
    int feet = 0;
    for (int f = 0; f < 2; ++f)
      if (now.planted[f] && next.planted[f]) {
        ++feet;
        pivot[t] = now.centre[f];
      }
    if (feet == 0) pivot[t] = cycle.trajectory.com(rig, t);
    w[t] = feet < 2 ? 1.0 : 0.0;
    v[t] = feet == 0 ? 1.0 : 0.0;
  }
  double W = 0.0, V = 0.0;
  for (int t = 0; t < T; ++t) W += w[t], V += v[t];
  if (W <= 0.0) std::fill(w.begin(), w.end(), 1.0), W = T;
  if (V <= 0.0) std::fill(v.begin(), v.end(), 1.0), V = T;

  // Frame t is moved by M_t(x) = R_t x + b_t, M_0 = identity, M_t+1 = M_t o (turn by eps_t
  // about pivot_t): the pivot of each step is where it would have been, unbent.
  std::vector<Eigen::Quaterniond> R(T + 1);
  std::vector<Eigen::Vector3d> b(T + 1);
  R[0] = Eigen::Quaterniond::Identity();
  b[0] = Eigen::Vector3d::Zero();
  for (int t = 0; t < T; ++t) {
    const Eigen::Quaterniond e = yawRotation(delta * w[t] / W);
    Eigen::Vector3d P = pivot[t];
    P.y() = 0.0;
    b[t + 1] = R[t] * (P - e * P) + b[t];
    R[t + 1] = (R[t] * e).normalized();
  }
  // M_T must take from(frame 0) to to(frame 0): M_T(y) = R_delta (y - d_from) + d_to.
  Eigen::Vector3d rest = to.translation - yawRotation(delta) * from.translation - b[T];
  rest.y() = 0.0;
  double acc = 0.0;
  for (int t = 0; t < T; ++t) {
    const Eigen::Vector3d u = b[t] + (acc / V) * rest;
    acc += v[t];
    for (int l = 0; l < kLinkCount; ++l) {
      LinkPose& p = out.trajectory.pose(t, l);
      p.p = R[t] * p.p + u;
      p.q = (R[t] * p.q).normalized();
    }
    for (int j = 0; j < kJointCount; ++j) {
      out.joint_force[t * kJointCount + j] = R[t] * out.joint_force[t * kJointCount + j];
      out.joint_torque[t * kJointCount + j] = R[t] * out.joint_torque[t * kJointCount + j];
    }
    for (int k = 0; k < contacts; ++k) out.contact_force[t * contacts + k] = R[t] * out.contact_force[t * contacts + k];
  }
  return out;
}

namespace solver {

bool insertIncrementRetry(std::vector<EditParameters>& plan, size_t i, const EditParameters& good, int& retries) {
  if (i >= plan.size() || retries >= kIncrementRetries) return false;
  const EditParameters& failed = plan[i];
  EditParameters half;
  half.slope_deg = 0.5 * (good.slope_deg + failed.slope_deg);
  half.heading_deg = 0.5 * (good.heading_deg + failed.heading_deg);
  half.stride_m = 0.5 * (good.stride_m + failed.stride_m);
  half.frames = static_cast<int>(std::lround(0.5 * (good.frames + failed.frames)));
  auto same = [](const EditParameters& a, const EditParameters& b) {
    return a.slope_deg == b.slope_deg && a.heading_deg == b.heading_deg && a.stride_m == b.stride_m &&
           a.frames == b.frames;
  };
  if (same(half, failed) || same(half, good)) return false;
  plan.insert(plan.begin() + static_cast<std::ptrdiff_t>(i), half);
  ++retries;
  return true;
}

}  // namespace solver

EditResult editCycle(const Rig& rig, const EditBase& base, const CleanupResult& start,
                     const EditParameters& start_params, const EditOptions& options,
                     const CleanupProgressFn& progress) {
  const auto t0 = Clock::now();
  if (!start.physics.cyclic) bad("edit: the start motion is not cyclic (clean the clip with cyclic on first)");
  if (base.targets.frames() < 2) bad("edit: the base cycle is empty");
  validateEditParameters(start_params);
  validateEditParameters(options.target);
  for (double s : {options.slope_step_deg, options.heading_step_deg, options.stride_step_m})
    if (!(s > 0.0) || !std::isfinite(s)) bad("edit: increment sizes must be positive");
  if (options.frames_step < 1) bad("edit: frames_step must be at least 1");
  if (options.increment_schedule.empty()) bad("edit: the increment schedule is empty");
  validateCleanupOptions(rig, base.targets, options.solve);
  if (start.solution.trajectory.frames() < 2) bad("edit: the start motion is empty");

  EditResult out;
  out.base = baseParameters(base);
  // Absolute values to interpolate: stride and frames resolved against the clip's own.
  auto resolved = [&](EditParameters p) {
    if (p.stride_m <= 0.0) p.stride_m = out.base.stride_m;
    if (p.frames <= 0) p.frames = out.base.frames;
    return p;
  };
  const EditParameters from = resolved(start_params), to = resolved(options.target);
  if (start.solution.trajectory.frames() != from.frames)
    bad("edit: the start motion has " + std::to_string(start.solution.trajectory.frames()) +
        " frames but its parameters say " + std::to_string(from.frames));
  int n = 1;
  n = std::max(n, static_cast<int>(std::ceil(std::abs(to.slope_deg - from.slope_deg) / options.slope_step_deg - 1e-9)));
  n = std::max(n, static_cast<int>(std::ceil(std::abs(to.heading_deg - from.heading_deg) / options.heading_step_deg - 1e-9)));
  n = std::max(n, static_cast<int>(std::ceil(std::abs(to.stride_m - from.stride_m) / options.stride_step_m - 1e-9)));
  n = std::max(n, static_cast<int>(std::ceil(std::abs(to.frames - from.frames) / static_cast<double>(options.frames_step) - 1e-9)));

  const formulation::Units units{start.scaling.mass_kg, start.scaling.length_m, start.scaling.time_s};
  Solution current = start.solution;
  CyclicOffset current_offset = start.physics.offset;
  std::shared_ptr<const SolverState> state = start.solver_state;
  EditParameters reached = start_params;
  CleanupResult last = start;
  out.result = start;
  out.result.steps.clear();
  out.result.total_iterations = 0;
  // The increments' absolute parameters; a failed one may get a halfway value inserted before it.
  std::vector<EditParameters> plan;
  for (int i = 1; i <= n; ++i) {
    const double w = static_cast<double>(i) / n;
    EditParameters p;
    p.slope_deg = from.slope_deg + w * (to.slope_deg - from.slope_deg);
    p.heading_deg = from.heading_deg + w * (to.heading_deg - from.heading_deg);
    p.stride_m = from.stride_m + w * (to.stride_m - from.stride_m);
    p.frames = static_cast<int>(std::lround(from.frames + w * (to.frames - from.frames)));
    plan.push_back(p);
  }
  EditParameters solved_at = from;  // absolute, the last increment that solved
  int retries = 0;
  std::string retried;
  for (size_t k = 0; k < plan.size(); ++k) {
    const EditParameters p = plan[k];
    const int i = static_cast<int>(k) + 1;
    const int count = static_cast<int>(plan.size());  // grows when a retry is inserted

    CleanupOptions opts = options.solve;
    opts.editing_objectives = true;
    opts.physics.cyclic = true;
    opts.offset_from_reference = false;
    opts.physics.gravity = editedGravity(base, p);
    opts.physics.offset = editedOffset(base, p);
    opts.target_frames.clear();
    if (options.solve.max_seconds > 0.0) {
      const double left = options.solve.max_seconds - std::chrono::duration<double>(Clock::now() - t0).count();
      opts.max_seconds = std::max(left, 1e-3);
    }
    const LinkTrajectory targets =
        p.frames == base.targets.frames() ? base.targets : timeWarpCycle(base.targets, base.offset, p.frames);
    const bool resized = current.trajectory.frames() != p.frames;
    // `current` stays the last optimum until this increment solves: a retry starts from it.
    const Solution warped = resized ? timeWarpCycle(current, current_offset, p.frames) : Solution{};
    const Solution init = bendCycle(rig, resized ? warped : current, current_offset, opts.physics.offset);

    formulation::CleanupProblem problem(rig, targets, opts, units, opts.physics.offset,
                                        formulation::ProblemStart{&init, base.offset});
    const nlp::Problem& nlp = problem.nlp();
    solver::IpoptStart warm;
    const bool warm_ok = state && !resized && state->variables == nlp.variableCount() && state->rows == nlp.rowCount();
    if (warm_ok) {
      warm = state->point;
      warm.x = nlp.initial();
    }
    const bool penalty = opts.method == ComplementarityMethod::ExactPenalty;
    const std::vector<double>& full = penalty ? opts.penalty_schedule : opts.relaxation_schedule;
    const std::vector<double>& schedule = warm_ok ? options.increment_schedule : full;
    if (warm_ok && penalty && schedule.front() > state->param)
      problem.shiftPenaltyMultipliers(schedule.front() - state->param, warm.x, warm.z_lower);
    CleanupResult r;
    r.blas_kernel = start.blas_kernel;
    r.scaling = start.scaling;
    r.ground_shift_m = start.ground_shift_m;
    r.physics = opts.physics;
    r.reference = targets;
    r.size = {nlp.variableCount(), nlp.rowCount(), static_cast<int>(nlp.jacobianRows().size()),
              static_cast<int>(nlp.hessianRows().size())};
    auto cb = [&](const CleanupProgress& pr) {
      if (!progress) return true;
      CleanupProgress q = pr;
      q.step = (i - 1);
      q.steps = count;
      q.fraction = ((i - 1) + pr.fraction) / count;
      return progress(q);
    };
    const auto ti = Clock::now();
    solver::runContinuation(problem, opts, schedule, warm, warm_ok, cb, r);
    r.solver_state = std::make_shared<SolverState>(SolverState{warm, nlp.variableCount(), nlp.rowCount(),
                                                             r.steps.empty() ? 0.0 : r.steps.back().param});
    EditIncrement inc;
    inc.params = p;
    inc.status = r.status;
    inc.seconds = std::chrono::duration<double>(Clock::now() - ti).count();
    for (const SolverStep& s : r.steps) {
      inc.iterations += s.iterations;
      inc.objective = s.objective;
    }
    out.increments.push_back(inc);
    out.result.steps.insert(out.result.steps.end(), r.steps.begin(), r.steps.end());
    out.result.total_iterations += r.total_iterations;
    const std::vector<SolverStep> steps = out.result.steps;
    const int total = out.result.total_iterations;
    out.result = r;
    out.result.steps = steps;
    out.result.total_iterations = total;
    if (!r.solved()) {
      // The last optimum (current, state) is untouched: retry from it with half the change.
      if (solver::cleanupRetryable(r) && solver::insertIncrementRetry(plan, k, solved_at, retries)) {
        out.increments.back().retried = true;
        char buf[160];
        std::snprintf(buf, sizeof buf, "%sincrement %d (%s) retried via slope %g, heading %g, stride %g, %d frames",
                      retried.empty() ? "" : "; ", i, r.steps.back().ipopt_status.c_str(), plan[k].slope_deg,
                      plan[k].heading_deg, plan[k].stride_m, plan[k].frames);
        retried += buf;
        --k;  // solve the inserted value next
        continue;
      }
      out.result.message = "increment " + std::to_string(i) + " of " + std::to_string(count) + ": " + r.message;
      break;
    }
    retries = 0;
    solved_at = p;
    reached = p;
    current = r.solution;
    current_offset = opts.physics.offset;
    state = r.solver_state;
  }
  // Parameters as the caller gave them: stride and frames 0 stay "the clip's own" if reached.
  out.params = reached;
  if (out.result.solved()) {
    out.params = options.target;
    out.result.message = std::to_string(plan.size()) + " increment" + (plan.size() == 1 ? "" : "s") +
                         ", every continuation step reached Ipopt's optimal status";
  }
  if (!retried.empty()) out.result.message += "; failed and retried with a smaller change: " + retried;
  out.result.total_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

TransitionOptions transitionOptions() {
  TransitionOptions o;
  o.solve = editSolveDefaults();
  o.solve.editing_objectives = true;
  o.solve.weights.knee_direction = 1000.0;
  o.solve.weights.gap_angular_velocity = kTransitionGapAngularVelocityWeight;
  o.solve.min_foot_separation_m = 0.12;
  o.solve.min_hand_hip_separation_m = 0.12;
  return o;
}

TransitionSetup transitionSetup(const Rig& rig, const LinkTrajectory& a, const LinkTrajectory& b,
                                const TransitionOptions& options) {
  if (a.frames() < 2 || b.frames() < 2) bad("transition: each motion needs at least 2 frames");
  if (options.gap_frames < 1 || options.gap_frames > 600) bad("transition: the gap must be 1 to 600 frames");
  if (!(options.blend_steepness > 0.0) || !std::isfinite(options.blend_steepness) || options.blend_steepness > 100.0)
    bad("transition: blend_steepness must be in (0, 100]");
  if (std::abs(a.dt() - b.dt()) > 1e-9) bad("transition: the two motions have different frame rates");
  const int na = a.frames(), nb = b.frames(), gap = options.gap_frames;
  const double dt = a.dt();
  auto velocity = [&](const LinkTrajectory& m, bool at_end) {
    const int k = std::min(5, m.frames() - 1);
    const int i0 = at_end ? m.frames() - 1 - k : 0, i1 = at_end ? m.frames() - 1 : k;
    Eigen::Vector3d v = (m.com(rig, i1) - m.com(rig, i0)) / (k * dt);
    v.y() = 0.0;
    return v;
  };
  auto yawOf = [](const LinkPose& pelvis) {
    const Eigen::Vector3d f = pelvis.q * Eigen::Vector3d::UnitZ();
    return std::atan2(f.x(), f.z());
  };
  // b turned to face where a ends facing and moved to where a's COM would arrive over the gap.
  const Eigen::Quaterniond turn = yawRotation(std::remainder(yawOf(a.pose(na - 1, kPelvis)) - yawOf(b.pose(0, kPelvis)), 2 * M_PI));
  const Eigen::Vector3d va = velocity(a, true), vb = turn * velocity(b, false);
  Eigen::Vector3d ca = a.com(rig, na - 1), cb = b.com(rig, 0);
  ca.y() = cb.y() = 0.0;
  const Eigen::Vector3d arrive = ca + 0.5 * (va + vb) * (gap + 1) * dt;
  LinkTrajectory bb(nb, dt);
  for (int t = 0; t < nb; ++t)
    for (int l = 0; l < kLinkCount; ++l) {
      const LinkPose& p = b.pose(t, l);
      bb.pose(t, l).p = turn * (p.p - cb) + arrive;
      bb.pose(t, l).q = (turn * p.q).normalized();
    }

  TransitionSetup s;
  s.frames = LinkTrajectory(na + gap + nb, dt);
  s.target_frames.assign(na + gap + nb, 1);
  for (int t = 0; t < na; ++t) s.frames.setFrame(t, a.frame(t));
  for (int t = 0; t < nb; ++t) s.frames.setFrame(na + gap + t, bb.frame(t));
  const JointPose ja = jointPoseFromLinks(rig, a.frame(na - 1)), jb = jointPoseFromLinks(rig, bb.frame(0));
  const double k = options.blend_steepness;
  auto sigmoid = [](double x) { return 1.0 / (1.0 + std::exp(-x)); };
  const double s0 = sigmoid(-0.5 * k), s1 = sigmoid(0.5 * k);
  for (int g = 1; g <= gap; ++g) {
    const double tau = static_cast<double>(g) / (gap + 1);
    const double w = (sigmoid(k * (tau - 0.5)) - s0) / (s1 - s0);
    JointPose j;
    j.root_orientation = ja.root_orientation.slerp(w, jb.root_orientation).normalized();
    j.root_position = (1.0 - tau) * ja.root_position + tau * jb.root_position;  // constant speed
    j.root_position.y() = (1.0 - w) * ja.root_position.y() + w * jb.root_position.y();
    j.rotation.resize(kJointCount);
    for (int i = 0; i < kJointCount; ++i) j.rotation[i] = ja.rotation[i].slerp(w, jb.rotation[i]).normalized();
    s.frames.setFrame(na + g - 1, forwardKinematics(rig, j));
    s.target_frames[na + g - 1] = 0;
  }
  s.frames.alignHemispheres();
  return s;
}

CleanupResult transition(const Rig& rig, const LinkTrajectory& a, const LinkTrajectory& b,
                         const TransitionOptions& options, const CleanupProgressFn& progress) {
  const TransitionSetup s = transitionSetup(rig, a, b, options);
  CleanupOptions o = options.solve;
  o.physics.cyclic = false;
  o.target_frames = s.target_frames;
  return cleanup(rig, s.frames, o, progress);
}

}  // namespace poise
