// The Barrett WAM's kinematic chain for hal::kinematics::ChainKinematics: the DH rows of
// sim::WamModel (libbarrett's wam7w.conf, shared/reference/sim-and-wam.md 2.1) and a tool rigid
// with frame 7 (the bindings' grasp point, 0.12 m out of the palm along its z). One source of DH
// numbers for the simulation, the sim binding and the wam binding.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hal/kinematics/chain_kinematics.h"

namespace grounded::hal::kinematics {

std::vector<DhLink> wam_dh_links();

// Limits default to the WAM manual's (sim::WamModel); a binding passes its own (narrower) ones.
ChainKinematics wam_kinematics(const Eigen::Isometry3d& frame7_from_tool, const Eigen::VectorXd& lower,
                               const Eigen::VectorXd& upper, IkOptions options = {});
ChainKinematics wam_kinematics(const Eigen::Isometry3d& frame7_from_tool, IkOptions options = {});

}  // namespace grounded::hal::kinematics
