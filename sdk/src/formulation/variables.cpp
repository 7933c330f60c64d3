#include "formulation/variables.hpp"

#include <algorithm>

#include "formulation/contact_terms.hpp"

namespace poise::formulation {

namespace {
constexpr double kMaxSlipSpeed = 20.0;  // m/s
// Half-width of a held frame's pose bounds: none, so that Ipopt takes the poses as fixed
// parameters and the frames next to the held ones balance against exactly the neighbour's
// poses (any play would show up in their residuals).
constexpr double kHeldBox = 0.0;
}  // namespace

void addVariables(const ProblemData& d, nlp::Problem& nlp) {
  const ProblemLayout& at = d.layout;
  const SolveSettings& o = d.options;
  const double L = d.units.length;
  const int frames = d.frames(), contacts = d.contacts();
  nlp.addVariables(at.variableCount(), 0.0);
  for (int t = 0; t < frames; ++t) {
    const double limit_m = d.hasTarget(t) ? o.position_limit_m : o.free_position_limit_m;
    for (int l = 0; l < kLinkCount; ++l) {
      const LinkPose& r = d.init.pose(t, l);
      for (int i = 0; i < 3; ++i) {
        const double v = r.p[i] / L, box = d.held(t) ? kHeldBox : limit_m / L;
        nlp.setInitial(at.p(t, l) + i, v);
        nlp.setBounds(at.p(t, l) + i, v - box, v + box);
      }
      const double qc[4] = {r.q.w(), r.q.x(), r.q.y(), r.q.z()};
      for (int i = 0; i < 4; ++i) {
        nlp.setInitial(at.q(t, l) + i, qc[i]);
        if (d.held(t))
          nlp.setBounds(at.q(t, l) + i, qc[i] - kHeldBox, qc[i] + kHeldBox);
        else
          nlp.setBounds(at.q(t, l) + i, -1.5, 1.5);
      }
    }
    for (int k = 0; k < contacts; ++k) {
      const int c = at.contact(t, k);
      for (int i = 0; i < kContactVars; ++i) nlp.setBounds(c + i, 0.0, nlp::kInf);
      // Slip speeds are physical velocities: a generous cap keeps the feasible set compact.
      const double v_max = kMaxSlipSpeed / d.units.velocity();
      nlp.setBounds(c + kGamma, 0.0, v_max);
      for (int i = 0; i < 4; ++i) nlp.setBounds(c + kSlackSlip + i, 0.0, 3.0 * v_max);
      // Slacks start consistent with the start motion; forces start at zero.
      const ContactPoint& cp = d.rig.contacts[k];
      auto corner = [&](int frame) {
        const LinkPose& pose = d.init.pose(frame, cp.link);
        return Eigen::Vector3d((pose.p + pose.q * cp.body_point) / L);
      };
      const Eigen::Vector3d x = corner(t);
      // The slip velocity as its constraint defines it (contact_rows.cpp).
      Eigen::Vector3d v;
      if (t > 0) {
        v = (corner(t) - corner(t - 1)) / d.dt;
      } else if (d.cyclic()) {
        const FrameMap m = d.neighbourMap(-1);
        v = (corner(0) - (m.rot * corner(frames - 1) + m.shift)) / d.dt;
      } else {
        v = (corner(std::min(1, frames - 1)) - corner(0)) / d.dt;
      }
      double gamma = 0.0;
      for (const auto& dir : kTangent) gamma = std::max(gamma, -dir.dot(v));
      nlp.setInitial(c + kSlackGap, std::max(x.y(), 0.0));
      nlp.setInitial(c + kGamma, gamma);
      for (int i = 0; i < 4; ++i) nlp.setInitial(c + kSlackSlip + i, gamma + kTangent[i].dot(v));
      nlp.setInitial(c + kSlackCone, 0.0);
      if (d.start) {  // the start's ground force split into normal and pyramid components
        const Eigen::Vector3d F = d.start->contactForce(t, k, contacts) / d.units.force();
        const double lambda = std::max(F.y(), 0.0);
        const double beta[4] = {std::max(F.x(), 0.0), std::max(-F.x(), 0.0), std::max(F.z(), 0.0),
                                std::max(-F.z(), 0.0)};
        nlp.setInitial(c + kLambda, lambda);
        double sum = 0.0;
        for (int i = 0; i < 4; ++i) {
          nlp.setInitial(c + kBeta + i, beta[i]);
          sum += beta[i];
        }
        nlp.setInitial(c + kSlackCone, std::max(o.physics.friction * lambda - sum, 0.0));
      }
    }
    if (d.start) {
      for (int j = 0; j < kJointCount; ++j)
        for (int i = 0; i < 3; ++i) {
          nlp.setInitial(at.f(t, j) + i, d.start->jointForce(t, j)[i] / d.units.force());
          nlp.setInitial(at.tau(t, j) + i, d.start->jointTorque(t, j)[i] / d.units.torque());
        }
    }
  }
}

}  // namespace poise::formulation
