#include "hal/kinematics/chain_kinematics.h"

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_wdls.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim/render/counter_rng.h"

namespace grounded::hal::kinematics {

namespace {

KDL::Frame to_kdl(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& r = t.linear();
  const Eigen::Vector3d& p = t.translation();
  return KDL::Frame(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
                    KDL::Vector(p.x(), p.y(), p.z()));
}

Eigen::Isometry3d from_kdl(const KDL::Frame& f) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i) {
    t.translation()[i] = f.p(i);
    for (int j = 0; j < 3; ++j) t.linear()(i, j) = f.M(i, j);
  }
  return t;
}

KDL::JntArray to_kdl(const Eigen::VectorXd& q) {
  KDL::JntArray a(static_cast<unsigned int>(q.size()));
  a.data = q;
  return a;
}

KDL::Chain build_chain(const std::vector<DhLink>& links, const Eigen::Isometry3d& last_from_tool) {
  KDL::Chain c;
  // KDL::Frame::DH(a, alpha, d, theta) = Rz(theta) Tz(d) Tx(a) Rx(alpha), and a segment's pose at
  // q is joint.pose(q) * f_tip = Rz(q) * DH(a, alpha, d, 0): the standard DH row of joint i.
  for (const DhLink& l : links)
    c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(l.a, l.alpha, l.d, 0.0)));
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), to_kdl(last_from_tool)));
  return c;
}

Eigen::Matrix<double, 6, 1> task_weights(double orientation_weight) {
  Eigen::Matrix<double, 6, 1> l;
  l << 1, 1, 1, orientation_weight, orientation_weight, orientation_weight;  // KDL twist order: vel, rot
  return l;
}

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("ChainKinematics: " + message);
}

}  // namespace

struct ChainKinematics::Impl {
  Impl(const std::vector<DhLink>& links, const Eigen::Isometry3d& tool, const Eigen::VectorXd& lo,
       const Eigen::VectorXd& hi, const IkOptions& o)
      : options(o),
        lower(lo),
        upper(hi),
        chain(build_chain(links, tool)),
        fk(chain),
        lma(chain, task_weights(o.orientation_weight), o.lma_eps, o.lma_max_iterations),
        velocity(chain),
        nr(chain, to_kdl(lo), to_kdl(hi), fk, velocity, static_cast<unsigned int>(o.nr_max_iterations), o.nr_eps),
        nr_step(chain, to_kdl(lo), to_kdl(hi), fk, velocity, static_cast<unsigned int>(o.continuation_iterations),
                o.continuation_eps),
        q_in(chain.getNrOfJoints()),
        q_out(chain.getNrOfJoints()) {
    // Each transform T_i moves the origin by |(a_i, d_i)| whatever q_i: their sum plus the tool's
    // offset bounds how far the tool point can get from the base origin.
    for (const DhLink& l : links) reach += std::hypot(l.a, l.d);
    reach += tool.translation().norm();
  }

  IkOptions options;
  Eigen::VectorXd lower, upper;
  double reach = 0;
  // The solvers keep references to the chain and to one another: declaration order matters.
  KDL::Chain chain;
  KDL::ChainFkSolverPos_recursive fk;
  KDL::ChainIkSolverPos_LMA lma;
  KDL::ChainIkSolverVel_wdls velocity;
  KDL::ChainIkSolverPos_NR_JL nr;       // to the target
  KDL::ChainIkSolverPos_NR_JL nr_step;  // to a continuation waypoint: a few iterations, coarse
  KDL::JntArray q_in, q_out;  // scratch

  Eigen::Isometry3d forward(const Eigen::VectorXd& q) {
    KDL::Frame f;
    q_in.data = q;
    fk.JntToCart(q_in, f);
    return from_kdl(f);
  }
  bool within_limits(const Eigen::VectorXd& q) const {
    return q.allFinite() && (q.array() >= lower.array()).all() && (q.array() <= upper.array()).all();
  }
  Eigen::VectorXd clamp(const Eigen::VectorXd& q) const { return q.cwiseMax(lower).cwiseMin(upper); }
  Eigen::VectorXd run_lma(const Eigen::VectorXd& from, const KDL::Frame& goal) {
    q_in.data = from;
    lma.CartToJnt(q_in, goal, q_out);  // the return code is not trusted: the pose error is measured
    return q_out.data;
  }
  Eigen::VectorXd run_nr(const Eigen::VectorXd& from, const KDL::Frame& goal) {
    q_in.data = from;
    nr.CartToJnt(q_in, goal, q_out);
    return q_out.data;
  }
  // NR_JL along the straight line (and slerp) from the tool's pose at `from` to `target`, in
  // steps of at most continuation_position / continuation_orientation, each from the last answer.
  Eigen::VectorXd run_continuation(const Eigen::VectorXd& from, const Eigen::Isometry3d& target) {
    const Eigen::Isometry3d start = forward(from);
    const Eigen::Quaterniond r0(start.linear()), r1(target.linear());
    const double distance = (target.translation() - start.translation()).norm();
    const double angle = r0.angularDistance(r1);
    const int steps = std::max(1, static_cast<int>(std::ceil(std::max(distance / options.continuation_position,
                                                                       angle / options.continuation_orientation))));
    Eigen::VectorXd q = from;
    for (int k = 1; k < steps; ++k) {
      const double s = static_cast<double>(k) / steps;
      Eigen::Isometry3d waypoint = Eigen::Isometry3d::Identity();
      waypoint.translation() = (1 - s) * start.translation() + s * target.translation();
      waypoint.linear() = r0.slerp(s, r1).toRotationMatrix();
      q_in.data = q;
      nr_step.CartToJnt(q_in, to_kdl(waypoint), q_out);
      q = q_out.data;
    }
    return run_nr(q, to_kdl(target));
  }
};

ChainKinematics::ChainKinematics(const std::vector<DhLink>& links, const Eigen::Isometry3d& last_from_tool,
                                 const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, IkOptions o) {
  const auto n = static_cast<Eigen::Index>(links.size());
  require(n > 0, "no links");
  require(lower.size() == n && upper.size() == n,
          "limits for " + std::to_string(lower.size()) + "/" + std::to_string(upper.size()) + " joints, chain has " +
              std::to_string(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    const DhLink& l = links[static_cast<std::size_t>(i)];
    require(std::isfinite(l.alpha) && std::isfinite(l.a) && std::isfinite(l.d),
            "link " + std::to_string(i + 1) + " has a non-finite DH parameter");
    require(std::isfinite(lower[i]) && std::isfinite(upper[i]) && lower[i] <= upper[i],
            "joint " + std::to_string(i + 1) + " limits [" + std::to_string(lower[i]) + ", " + std::to_string(upper[i]) +
                "] are not finite with lower <= upper");
  }
  require(last_from_tool.matrix().allFinite(), "the tool frame is not finite");
  require(o.orientation_weight > 0 && o.lma_max_iterations > 0 && o.nr_max_iterations > 0 && o.restarts >= 0 &&
              o.lma_eps > 0 && o.nr_eps > 0 && o.continuation_position > 0 && o.continuation_orientation > 0 &&
              o.continuation_iterations > 0 && o.continuation_eps > 0,
          "IkOptions: weights, epsilons and iteration counts must be > 0 (restarts >= 0)");
  require(o.exact_position > 0 && o.exact_orientation > 0 && o.accept_position >= o.exact_position &&
              o.accept_orientation >= o.exact_orientation,
          "IkOptions: need 0 < exact_* <= accept_*");
  impl_ = std::make_unique<Impl>(links, last_from_tool, lower, upper, o);
}

ChainKinematics::~ChainKinematics() = default;
ChainKinematics::ChainKinematics(ChainKinematics&&) noexcept = default;
ChainKinematics& ChainKinematics::operator=(ChainKinematics&&) noexcept = default;

int ChainKinematics::dof() const { return static_cast<int>(impl_->lower.size()); }
const Eigen::VectorXd& ChainKinematics::lower() const { return impl_->lower; }
const Eigen::VectorXd& ChainKinematics::upper() const { return impl_->upper; }
const IkOptions& ChainKinematics::options() const { return impl_->options; }
double ChainKinematics::reach() const { return impl_->reach; }

Eigen::Isometry3d ChainKinematics::forward(const Eigen::VectorXd& q) const {
  if (q.size() != dof())
    throw std::invalid_argument("ChainKinematics::forward: " + std::to_string(q.size()) + " joints for a chain of " +
                                std::to_string(dof()));
  return impl_->forward(q);
}

IkSolution ChainKinematics::inverse(const Eigen::Isometry3d& target, const Eigen::VectorXd& seed) const {
  if (seed.size() != dof() || !seed.allFinite())
    throw std::invalid_argument("ChainKinematics::inverse: the seed must be " + std::to_string(dof()) +
                                " finite joint positions");
  Impl& m = *impl_;
  const IkOptions& o = m.options;
  const Eigen::VectorXd start = m.clamp(seed);

  const auto weighted = [&](const IkSolution& s) {
    return std::hypot(s.position_error, o.orientation_weight * s.orientation_error);
  };
  const auto measure = [&](const Eigen::VectorXd& q, int stage) {
    const Eigen::Isometry3d at = m.forward(q);
    IkSolution s;
    s.q = q;
    s.position_error = (target.translation() - at.translation()).norm();
    s.orientation_error = Eigen::AngleAxisd(target.linear().transpose() * at.linear()).angle();
    s.stage = stage;
    return s;
  };
  const auto exact = [&](const IkSolution& s) {
    return s.position_error <= o.exact_position && s.orientation_error <= o.exact_orientation;
  };
  IkSolution best;
  best.q = start;
  best.position_error = best.orientation_error = std::numeric_limits<double>::infinity();
  if (!target.matrix().allFinite()) return best;
  best = measure(start, 0);
  if (target.translation().norm() > m.reach + o.accept_position) return best;  // stage 0: out of reach
  const KDL::Frame goal = to_kdl(target);

  // Keeps the best in-limit pose; true when it is exact.
  const auto consider = [&](const Eigen::VectorXd& q, int stage) {
    if (!m.within_limits(q)) return false;
    const IkSolution s = measure(q, stage);
    if (weighted(s) < weighted(best)) best = s;
    return exact(s);
  };
  const auto finish = [&](IkSolution s) {
    s.reached = s.position_error <= o.accept_position && s.orientation_error <= o.accept_orientation;
    return s;
  };

  // Stage 1: Levenberg-Marquardt from the seed.
  if (consider(m.run_lma(start, goal), 1)) return finish(best);
  // Stage 2: clamped Newton-Raphson, continued from the seed's pose to the target.
  if (consider(m.run_continuation(start, target), 2)) return finish(best);

  // Stage 3: restarts spread over the joint ranges; the exact solution nearest the seed wins.
  IkSolution nearest;
  double nearest_distance = std::numeric_limits<double>::infinity();
  const auto keep_if_nearest = [&](const Eigen::VectorXd& q) {
    if (!consider(q, 3)) return false;
    const double d = (q - start).norm();
    if (d < nearest_distance) {
      nearest_distance = d;
      nearest = measure(q, 3);
    }
    return true;
  };
  Eigen::VectorXd from(dof());
  for (int k = 0; k < o.restarts; ++k) {
    // Restart k perturbs the seed by up to radius_k of each joint's range, doubling from 1/8:
    // nearby seeds first, the whole range from the fourth on.
    const double radius = std::min(1.0, 0.125 * std::ldexp(1.0, k));
    for (int i = 0; i < dof(); ++i) {
      const double u = sim::unit_double(sim::stream_key(o.restart_seed, static_cast<std::uint64_t>(k),
                                                        static_cast<std::uint64_t>(i)));
      from[i] = std::clamp(start[i] + radius * (2 * u - 1) * (m.upper[i] - m.lower[i]), m.lower[i], m.upper[i]);
    }
    // LMA, then (its answer outside the limits) NR_JL from its clamped answer, then NR_JL from
    // the restart seed itself.
    const Eigen::VectorXd r = m.run_lma(from, goal);
    if (m.within_limits(r) ? keep_if_nearest(r) : r.allFinite() && keep_if_nearest(m.run_nr(m.clamp(r), goal)))
      continue;
    keep_if_nearest(m.run_nr(from, goal));
  }
  if (nearest_distance < std::numeric_limits<double>::infinity()) return finish(nearest);
  return finish(best);
}

}  // namespace grounded::hal::kinematics
