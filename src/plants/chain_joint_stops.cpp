#include "plants/chain_joint_stops.h"

#include <cmath>

namespace hic::sim {

std::vector<JointStop> chain_joint_stops(const model::SerialChain& chain,
                                         const scenario::JointStopsSpec& spec,
                                         const Eigen::VectorXd& q0) {
  const auto& joints = chain.joint_info();
  Eigen::MatrixXd D;
  chain.mass_matrix(q0, D);
  std::vector<JointStop> stops;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const model::ChainJoint& joint = joints[j];
    JointStop stop;
    stop.joint = static_cast<int>(j);
    if (spec.limits) {
      const auto& range = (*spec.limits)[j];
      if (!range) continue;
      stop.low = range->first;
      stop.high = range->second;
    } else {
      // Continuous joints have no limits; lower == upper (both default to 0 when a <limit>
      // omits them) is taken as no range given, not as a locked joint.
      if (!joint.limited || !(joint.lower < joint.upper)) continue;
      stop.low = joint.lower;
      stop.high = joint.upper;
    }
    const bool prismatic = joint.type == model::ChainJoint::Type::Prismatic;
    stop.stiffness = spec.stiffness ? (*spec.stiffness)[j]
                     : prismatic    ? kPrismaticStopStiffness
                                    : kRevoluteStopStiffness;
    const auto jj = static_cast<Eigen::Index>(j);
    stop.damping = spec.damping ? (*spec.damping)[j] : 2.0 * std::sqrt(stop.stiffness * D(jj, jj));
    stops.push_back(stop);
  }
  return stops;
}

}  // namespace hic::sim
