#include "formulation/kinematic_rows.hpp"

#include <algorithm>
#include <cmath>

#include "formulation/index_lists.hpp"
#include "formulation/kinematic_terms.hpp"

namespace poise::formulation {

void addKinematicRows(const ProblemData& d, nlp::Problem& nlp) {
  using nlp::makeAutoDiff;
  const ProblemLayout& at = d.layout;
  const double L = d.units.length;
  for (int t = 0; t < d.frames(); ++t) {
    const double limit_deg = d.hasTarget(t) ? d.options.orientation_limit_deg : d.options.free_orientation_limit_deg;
    const double cos_limit = std::cos(0.5 * std::min(limit_deg, 179.0) * M_PI / 180.0);
    for (int l = 0; l < kLinkCount; ++l) {
      nlp.addConstraint(makeAutoDiff<4, 1>(UnitQuaternion{}), range(at.q(t, l), 4), at.unitQuaternionRow(t, l));
      if (at.hasNextFrame(t)) {
        SameHemisphere h{d.neighbourMap(t + 1)};
        const int row = at.hemisphereRow(t, l);
        nlp.setRowBounds(row, 0.0, nlp::kInf);
        nlp.addConstraint(makeAutoDiff<8, 1>(h), concat({range(at.q(t, l), 4), range(at.q(at.wrap(t + 1), l), 4)}),
                          row);
      }
    }
    // The root's orientation and each joint's stay within the limit of their initial values.
    nlp.setRowBounds(at.rootOrientationRow(t), cos_limit, nlp::kInf);
    nlp.addConstraint(makeAutoDiff<4, 1>(OrientationNear{d.init.pose(t, kPelvis).q}), range(at.q(t, kPelvis), 4),
                      at.rootOrientationRow(t));
    for (int j = 0; j < kJointCount; ++j) {
      const RigJoint& joint = d.rig.joints[j];
      const Eigen::Quaterniond r0 = d.init.pose(t, joint.parent).q.conjugate() * d.init.pose(t, joint.child).q;
      nlp.setRowBounds(at.jointOrientationRow(t, j), cos_limit, nlp::kInf);
      nlp.addConstraint(makeAutoDiff<8, 1>(JointOrientationLimit{r0.normalized()}),
                        concat({range(at.q(t, joint.child), 4), range(at.q(t, joint.parent), 4)}),
                        at.jointOrientationRow(t, j));
      JointAlignment align{joint.anchor_child / L, joint.anchor_parent / L};
      nlp.addConstraint(makeAutoDiff<14, 3>(align),
                        concat({range(at.p(t, joint.child), 7), range(at.p(t, joint.parent), 7)}),
                        at.jointAlignmentRows(t, j));
    }
  }
}

}  // namespace poise::formulation
