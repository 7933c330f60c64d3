// Cleans a clip through the C API from C++ and reads the results back: link trajectory, joint
// wrenches and ground forces. As a check any engine could make, it recomputes the whole-body
// Newton balance from those arrays alone (joint forces cancel between links):
//   sum_l m_l (p_l,t+1 - 2 p_l,t + p_l,t-1) / dt^2 = M g + sum_k f_k,t
//
// usage: sample_clean_clip_cpp FILE [START END]
// exit:  0 solved and balanced, 1 error, 2 usage, 3 not solved, 4 out of balance
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "poise.h"

namespace {

// Handles as unique_ptrs: destroyed in reverse order, also on early return.
struct ContextDeleter {
  void operator()(poise_context* c) const { poise_context_destroy(c); }
};
struct ClipDeleter {
  void operator()(poise_clip* c) const { poise_clip_destroy(c); }
};
struct ResultDeleter {
  void operator()(poise_result* r) const { poise_result_destroy(r); }
};
using Context = std::unique_ptr<poise_context, ContextDeleter>;
using Clip = std::unique_ptr<poise_clip, ClipDeleter>;
using Result = std::unique_ptr<poise_result, ResultDeleter>;

volatile std::sig_atomic_t g_interrupted = 0;

// Turns a failed call into an exception carrying the library's message.
void check(poise_status s, const poise_context* ctx, const char* what) {
  if (s != POISE_OK)
    throw std::runtime_error(std::string(what) + ": " + poise_status_name(s) + ": " + poise_last_error(ctx));
}

// A size query, then the copy into a vector the caller owns.
std::vector<double> fetch(poise_status (*get)(const poise_result*, double*, size_t, size_t*), const poise_result* r,
                          const poise_context* ctx, const char* what) {
  size_t need = 0;
  check(get(r, nullptr, 0, &need), ctx, what);
  std::vector<double> v(need);
  check(get(r, v.data(), v.size(), nullptr), ctx, what);
  return v;
}

int run(int argc, char** argv) {
  poise_context* raw_ctx = nullptr;
  check(poise_context_create(nullptr, &raw_ctx), nullptr, "poise_context_create");
  Context ctx(raw_ctx);
  poise_clip* raw_clip = nullptr;
  check(poise_clip_load(ctx.get(), argv[1], nullptr, &raw_clip), ctx.get(), "poise_clip_load");
  Clip clip(raw_clip);

  poise_clip_info clip_info{};
  clip_info.struct_size = sizeof clip_info;
  check(poise_clip_get_info(clip.get(), &clip_info), ctx.get(), "poise_clip_get_info");
  poise_rig_info rig{};
  rig.struct_size = sizeof rig;
  check(poise_clip_get_rig(clip.get(), &rig), ctx.get(), "poise_clip_get_rig");
  std::vector<double> mass(rig.link_count);
  for (int32_t l = 0; l < rig.link_count; ++l) {
    poise_link_info link{};
    link.struct_size = sizeof link;
    check(poise_clip_get_link(clip.get(), l, &link), ctx.get(), "poise_clip_get_link");
    mass[l] = link.mass;
  }

  poise_cleanup_def def;
  poise_cleanup_def_default(&def);
  if (argc == 4) {
    def.range_start = std::atof(argv[2]);
    def.range_end = std::atof(argv[3]);
  }
  def.progress = [](void*, const poise_progress* p) -> int32_t {
    if (p->iteration % 10 == 0)
      std::fprintf(stderr, "\rstep %d/%d iteration %d (%.0f%%)  ", p->step + 1, p->step_count, p->iteration,
                   100.0 * p->fraction);
    return g_interrupted ? 1 : 0;
  };
  std::signal(SIGINT, [](int) { g_interrupted = 1; });
  poise_result* raw_result = nullptr;
  const poise_status solve = poise_clip_clean(clip.get(), &def, &raw_result);
  std::fprintf(stderr, "\n");
  if (!raw_result) check(solve, ctx.get(), "poise_clip_clean");
  Result result(raw_result);

  poise_result_info info{};
  info.struct_size = sizeof info;
  check(poise_result_get_info(result.get(), &info), ctx.get(), "poise_result_get_info");
  const std::vector<double> x = fetch(poise_result_get_trajectory, result.get(), ctx.get(), "trajectory");
  const std::vector<double> w = fetch(poise_result_get_joint_wrenches, result.get(), ctx.get(), "joint wrenches");
  const std::vector<double> c = fetch(poise_result_get_contacts, result.get(), ctx.get(), "contacts");
  const int frames = info.frame_count, links = rig.link_count, joints = rig.joint_count, corners = rig.contact_count;
  std::printf("%s: %d frames, %d iterations, %.1f s\n", info.status, frames, info.total_iterations, info.total_seconds);

  // Whole-body Newton balance at each interior frame, from the arrays alone.
  const double dt = 1.0 / clip_info.frame_rate;
  double total_mass = 0.0;
  for (double m : mass) total_mass += m;
  const double weight = total_mass * std::sqrt(def.settings.gravity[0] * def.settings.gravity[0] + def.settings.gravity[1] * def.settings.gravity[1] +
                                               def.settings.gravity[2] * def.settings.gravity[2]);
  double worst_bw = 0.0, peak_ground_bw = 0.0;
  for (int t = 1; t + 1 < frames; ++t) {
    double r[3];
    for (int i = 0; i < 3; ++i) {
      double ma = 0.0, ground = 0.0;
      for (int l = 0; l < links; ++l) {
        auto p = [&](int f) { return x[(static_cast<size_t>(f) * links + l) * 7 + i]; };
        ma += mass[l] * (p(t + 1) - 2.0 * p(t) + p(t - 1)) / (dt * dt);
      }
      for (int k = 0; k < corners; ++k) ground += c[(static_cast<size_t>(t) * corners + k) * 4 + i];
      r[i] = ma - total_mass * def.settings.gravity[i] - ground;
      if (i == 1) peak_ground_bw = std::fmax(peak_ground_bw, ground / weight);
    }
    worst_bw = std::fmax(worst_bw, std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]) / weight);
  }
  double peak_torque = 0.0;
  for (int t = 0; t < frames; ++t)
    for (int j = 0; j < joints; ++j) {
      const double* tau = &w[(static_cast<size_t>(t) * joints + j) * 6 + 3];
      peak_torque = std::fmax(peak_torque, std::sqrt(tau[0] * tau[0] + tau[1] * tau[1] + tau[2] * tau[2]));
    }
  std::printf("whole-body Newton balance from the arrays: worst %.2g bw (library's own check %.2g bw)\n", worst_bw,
              info.force_max_bw);
  std::printf("peak vertical ground force %.2f bw, peak joint torque %.1f N m\n", peak_ground_bw, peak_torque);
  if (solve != POISE_OK) return 3;
  return worst_bw < 1e-3 ? 0 : 4;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 && argc != 4) {
    std::fprintf(stderr, "usage: %s FILE [START END]\n", argv[0]);
    return 2;
  }
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
