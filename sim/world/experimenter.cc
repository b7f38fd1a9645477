#include "sim/world/experimenter.h"

#include <random>

#include "sim/robot/robot.h"

namespace grounded::sim {

Experimenter::Experimenter(World& world, ExperimenterConfig config) : world_(world), config_(std::move(config)) {}

TrialSetup Experimenter::reset(const ObjectSpec& object, const BlockSpec& block, std::uint64_t seed) {
  if (object_id_ >= 0) world_.remove_body(object_id_);
  if (block_id_ >= 0) world_.remove_body(block_id_);
  object_id_ = block_id_ = -1;
  world_.reset(seed);
  if (world_.has_robot()) world_.robot().reset();

  std::mt19937_64 rng(seed);
  const DomainRandomisation& d = config_.randomisation;
  const bool on = config_.randomise;
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto jitter_place = [&](Placement p) {
    const double dx = gauss(rng), dy = gauss(rng), dyaw = gauss(rng);
    if (on) {
      p.x += d.placement_sigma_m * dx;
      p.y += d.placement_sigma_m * dy;
      p.yaw += d.yaw_sigma_rad * dyaw;
    }
    return p;
  };
  auto spread = [&](double amount) {
    const double u = unit(rng);
    return on ? 1.0 + amount * u : 1.0;
  };
  auto colour = [&] {
    Eigen::Vector3f c;
    for (int i = 0; i < 3; ++i) c[i] = static_cast<float>(unit(rng) * (on ? d.colour_jitter : 0.0));
    return c;
  };

  TrialSetup s;
  s.seed = seed;
  s.object = jitter_place(config_.object_mark);
  s.block = jitter_place(config_.block_mark);
  s.object_friction_scale = spread(d.friction_spread);
  s.block_friction_scale = spread(d.friction_spread);
  s.object_mass_scale = spread(d.mass_spread);
  s.block_mass_scale = spread(d.mass_spread);
  s.object_colour_jitter = colour();
  s.block_colour_jitter = colour();
  s.lights = {Light{Eigen::Vector3d(0.3, 0.2, -1.0), 0.7f}, Light{Eigen::Vector3d(-0.5, -0.4, -0.6), 0.25f}};
  for (Light& l : s.lights) {
    l.intensity *= static_cast<float>(spread(d.light_intensity_jitter));
    for (int i = 0; i < 3; ++i) l.direction_world[i] += on ? d.light_direction_jitter * unit(rng) : 0.0;
  }
  s.ambient = static_cast<float>(0.3 + (on ? d.ambient_jitter * unit(rng) : 0.0));
  s.grasp_assist_enabled = world_.config().grasp_assist;

  object_id_ = world_.load_object(object, s.object);
  block_id_ = world_.load_block(block, s.block);
  block_spec_ = block;
  world_.set_friction_scale(object_id_, s.object_friction_scale);
  world_.set_friction_scale(block_id_, s.block_friction_scale);
  world_.set_mass_scale(object_id_, s.object_mass_scale);
  world_.set_mass_scale(block_id_, s.block_mass_scale);
  world_.set_colour_jitter(object_id_, s.object_colour_jitter);
  world_.set_colour_jitter(block_id_, s.block_colour_jitter);
  world_.set_lighting(s.lights, s.ambient);
  setup_ = s;
  return s;
}

bool Experimenter::block_off_table() const {
  if (block_id_ < 0) return false;
  const Eigen::Vector3d p = world_.pose(block_id_).translation();
  const TableConfig& t = world_.config().table;
  const Eigen::Vector2d rel = p.head<2>() - t.centre;
  return p.z() < -0.01 || std::abs(rel.x()) > 0.5 * t.size.x() || std::abs(rel.y()) > 0.5 * t.size.y();
}

void Experimenter::replace_block() {
  if (block_id_ < 0) return;
  const double half = block_spec_.shape == BlockShape::Box ? 0.5 * block_spec_.size.z() : 0.5 * block_spec_.size.x();
  world_.set_pose(block_id_, Eigen::Translation3d(setup_.block.x, setup_.block.y, half) *
                                 Eigen::AngleAxisd(setup_.block.yaw, Eigen::Vector3d::UnitZ()));
}

bool Experimenter::grasp_assist_engaged_this_trial() const {
  if (!world_.has_robot()) return false;
  for (int i = 0; i < world_.robot().arm_count(); ++i)
    if (world_.robot().arm(i).hand().grasp_assist_ever_engaged()) return true;
  return false;
}

}  // namespace grounded::sim
