#include "hal/kinematics/wam_kinematics.h"

#include "sim/robot/wam_model.h"

namespace grounded::hal::kinematics {

std::vector<DhLink> wam_dh_links() {
  std::vector<DhLink> links;
  for (const sim::DhRow& r : sim::WamModel::dh()) links.push_back(DhLink{r.alpha, r.a, r.d});
  return links;
}

ChainKinematics wam_kinematics(const Eigen::Isometry3d& frame7_from_tool, const Eigen::VectorXd& lower,
                               const Eigen::VectorXd& upper, IkOptions options) {
  return ChainKinematics(wam_dh_links(), frame7_from_tool, lower, upper, options);
}

ChainKinematics wam_kinematics(const Eigen::Isometry3d& frame7_from_tool, IkOptions options) {
  return wam_kinematics(frame7_from_tool, sim::WamModel::lower_limits(), sim::WamModel::upper_limits(), options);
}

}  // namespace grounded::hal::kinematics
