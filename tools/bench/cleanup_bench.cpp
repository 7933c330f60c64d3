// Benchmark of the cleanup solve (not a test): prints problem size and, per continuation
// step, iterations, seconds, objective and complementarity, plus where the time goes.
// usage: poise_cleanup_bench FILE [--range A:B] [--cyclic] [--method penalty|relaxation]
//                            [--no-scaling] [--max-iter N]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "poise/pipeline.hpp"
#include "poise/importers/bone_map.hpp"
#include "poise/importers/import.hpp"
#include "poise/importers/retarget.hpp"
#include "poise/validation.hpp"
#include "../common/openblas_kernel.hpp"

using namespace poise;

int main(int argc, char** argv) {
  poise_tools::useFastOpenBlasKernel(argv);
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FILE [--range A:B] [--cyclic] [--method penalty|relaxation] [--no-scaling] [--max-iter N]\n", argv[0]);
    return 2;
  }
  SolveSettings o;
  double a = 0.0, b = 0.0;
  for (int i = 2; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--range" && i + 1 < argc) std::sscanf(argv[++i], "%lf:%lf", &a, &b);
    else if (s == "--cyclic") o.physics.cyclic = true;
    else if (s == "--no-scaling") o.scaling = false;
    else if (s == "--keep-ground") o.ground_from_frames = false;
    else if (s == "--method" && i + 1 < argc) o.method = std::strcmp(argv[++i], "relaxation") == 0 ? ComplementarityMethod::Relaxation : ComplementarityMethod::ExactPenalty;
    else if (s == "--max-iter" && i + 1 < argc) o.max_iterations = std::atoi(argv[++i]);
    else if (s == "--schedule" && i + 1 < argc) {  // comma-separated rho or alpha values
      o.penalty_schedule.clear();
      o.relaxation_schedule.clear();
      for (char* tok = std::strtok(argv[++i], ","); tok; tok = std::strtok(nullptr, ",")) {
        o.penalty_schedule.push_back(std::atof(tok));
        o.relaxation_schedule.push_back(std::atof(tok));
      }
    } else if (s == "--units" && i + 1 < argc)
      std::sscanf(argv[++i], "%lf,%lf,%lf", &o.unit_mass_kg, &o.unit_length_m, &o.unit_time_s);
  }
  SourceClip clip = importClip(argv[1]);
  RetargetResult r = retarget(clip, detectBoneMap(clip.skeleton));
  const Run run = runCleanup(r.rig, r.reference, TimeRange{a, b}, RunSource{}, o);
  const CleanupResult& res = run.solve;
  const LinkTrajectory& ref = res.reference;
  std::printf("frames %d  variables %d  constraints %d  jacobian nnz %d  hessian nnz %d\n", ref.frames(),
              res.size.variables, res.size.constraints, res.size.jacobian_nonzeros, res.size.hessian_nonzeros);
  std::printf("ground shift of the range %.1f mm\n", 1000 * res.ground_shift_m);
  std::printf("scaling %s: %.3g kg %.3g m %.3g s\n", res.scaling.enabled ? "on" : "off", res.scaling.mass_kg,
              res.scaling.length_m, res.scaling.time_s);
  std::printf("| param | iterations | seconds | objective | complementarity | s/iter | eval share | linear solver share | status |\n");
  for (const SolverStep& s : res.steps)
    std::printf("| %g | %d | %.2f | %.4g | %.2g | %.3f | %.0f%% | %.0f%% | %s |\n", s.param, s.iterations, s.seconds,
                s.objective, s.complementarity_max, s.seconds / std::max(1, s.iterations),
                100 * s.eval_seconds / s.seconds, 100 * s.linear_solver_seconds / s.seconds, s.ipopt_status.c_str());
  std::printf("status %s: %s; total %.2f s, %d iterations\n", solveStatusName(res.status), res.message.c_str(), res.total_seconds,
              res.total_iterations);
  for (const auto& [name, value] : res.objective_terms) std::printf("  objective %-20s %.6g\n", name.c_str(), value);
  const ResidualReport& rr = run.checks.residuals;
  std::printf("residuals: force %.3g bw, torque %.3g bwm, joint gap %.3g mm, penetration %.3g mm, cone %.3g N\n",
              rr.force_max_bw, rr.torque_max_bwm, rr.joint_gap_max_mm, rr.penetration_max_mm, rr.friction_cone_max_n);
  return res.solved() ? 0 : 1;
}
