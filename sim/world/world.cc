#include "sim/world/world.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>

#include "sim/objects/shell.h"
#include "sim/robot/robot.h"

namespace grounded::sim {

namespace {
// ODE keeps one random generator per process (QuickStep draws from it) and is not safe to step
// from two threads at once. Worlds step one at a time, each with its own generator state, so
// two worlds in one process (two sessions of a graph, on any thread count) never disturb each
// other's results.
// Bodies are also created and removed under it, so a reset never lands inside another's step.
std::mutex& ode_step_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace


// What a geom's user data points at: its body id (-1 = table) and a creation serial that fixes
// the order in which contacts are generated.
struct World::GeomTag {
  int body_id = -1;
  int serial = 0;
};

struct World::ContactRecord {
  int body_a = -1, body_b = -1;  // a < b
  int feedback = -1;
  dVector3 pos{}, normal{};      // normal points from b into a
  double depth = 0;
  double approach_speed = 0;     // relative normal speed before the step (m/s, > 0 closing)
  bool flipped = false;          // the joint's first body is b (a is static)
};

namespace {

Eigen::Isometry3d body_pose(dBodyID b) {
  const dReal* p = dBodyGetPosition(b);
  const dReal* q = dBodyGetQuaternion(b);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(p[0], p[1], p[2]));
  t.rotate(Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized());
  return t;
}

void set_body_pose(dBodyID b, const Eigen::Isometry3d& t) {
  dBodySetPosition(b, t.translation().x(), t.translation().y(), t.translation().z());
  const Eigen::Quaterniond q(t.rotation());
  const dReal dq[4] = {q.w(), q.x(), q.y(), q.z()};
  dBodySetQuaternion(b, dq);
}

void to_matrix3(const Eigen::Matrix3d& r, dMatrix3 out) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[i * 4 + j] = r(i, j);
    out[i * 4 + 3] = 0;
  }
}

Eigen::Vector3d point_velocity(dBodyID b, const dReal* p) {
  if (!b) return Eigen::Vector3d::Zero();
  dVector3 v;
  dBodyGetPointVel(b, p[0], p[1], p[2], v);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

void fnv(std::uint64_t& h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
}

}  // namespace

World::World(WorldConfig config)
    : config_(std::move(config)),
      materials_(config_.materials_path.empty() ? MaterialTable::load_default()
                                                : MaterialTable::load(config_.materials_path)) {
  if (!(config_.dt > 0 && config_.dt <= 0.01))
    throw std::invalid_argument("WorldConfig.dt must be in (0, 0.01] s, got " + std::to_string(config_.dt));
  if (config_.quickstep_iterations < 1)
    throw std::invalid_argument("WorldConfig.quickstep_iterations must be >= 1");
  if (config_.max_contacts_per_pair < 1 || config_.max_contacts_per_pair > 16)
    throw std::invalid_argument("WorldConfig.max_contacts_per_pair must be in 1..16");
  if (config_.arms < 1 || config_.arms > 2) throw std::invalid_argument("WorldConfig.arms must be 1 or 2");
  ensure_ode_initialised();
  // ODE's generator is process-wide: this world's state is installed only inside step(), under
  // the step lock (writing it here could land in the middle of another world's step).
  ode_random_state_ = static_cast<unsigned long>(config_.seed);
  world_.reset(dWorldCreate());
  // A simple space (every pair's bounding boxes tested) rather than a hash space: a scene holds
  // about 35 geoms (robot links, a shell's bottom and wall segments, the block, the table), where
  // ~600 box tests cost a third of what hashing them into cells does (bench_sim, physics: the
  // space went from 6.7 % to 1.9 % of the step). Both report the same overlapping pairs, and
  // collide() orders them by creation, so results are unchanged bit for bit.
  space_.reset(dSimpleSpaceCreate(nullptr));
  dSpaceSetCleanup(space_.get(), 0);  // geoms are owned by their SimBody
  contacts_.reset(dJointGroupCreate(0));
  dWorldID w = world_.get();
  dWorldSetGravity(w, config_.gravity.x(), config_.gravity.y(), config_.gravity.z());
  dWorldSetERP(w, config_.erp);
  dWorldSetCFM(w, config_.cfm);
  dWorldSetQuickStepNumIterations(w, config_.quickstep_iterations);
  dWorldSetQuickStepW(w, config_.sor_w);
  dWorldSetContactSurfaceLayer(w, config_.contact_surface_layer);
  dWorldSetContactMaxCorrectingVel(w, config_.max_correcting_vel);
  dWorldSetDamping(w, config_.linear_damping, config_.angular_damping);
  // ODE's auto-disable stays off: it would freeze blocks too, and re-enable a body only inside
  // the step, after its pairs were collided (World::update_rest and collide() rest objects instead).
  dWorldSetAutoDisableFlag(w, 0);
  lights_ = {Light{Eigen::Vector3d(0.3, 0.2, -1.0), 0.7f}, Light{Eigen::Vector3d(-0.5, -0.4, -0.6), 0.25f}};
  build_table();
  if (config_.with_robot) robot_ = std::make_unique<Robot>(*this);
}

World::~World() {
  robot_.reset();      // joints before bodies
  dJointGroupEmpty(contacts_.get());
  bodies_.clear();     // geoms and bodies before the space and the world
  table_.geoms.clear();
}

void World::build_table() {
  const TableConfig& t = config_.table;
  table_.id = -1;
  table_.name = "table";
  table_.kind = BodyKind::Table;
  table_.material = &materials_.get(t.material);
  table_.size_m = std::max(t.size.x(), t.size.y());
  Primitive top;
  top.shape = Primitive::Shape::Box;
  top.half_extents = Eigen::Vector3d(0.5 * t.size.x(), 0.5 * t.size.y(), 0.5 * t.thickness);
  top.world_from_local = Eigen::Translation3d(t.centre.x(), t.centre.y(), -0.5 * t.thickness) *
                         Eigen::Isometry3d::Identity();
  top.rgb = t.rgb;
  top.body_id = -1;
  GeomPtr g = make_geom(top, -1);
  dGeomSetPosition(g.get(), top.world_from_local.translation().x(), top.world_from_local.translation().y(),
                   top.world_from_local.translation().z());
  table_.geoms.push_back(std::move(g));
  table_.visuals.push_back(top);
}

GeomPtr World::make_geom(const Primitive& p, int body_id) {
  dGeomID g = nullptr;
  switch (p.shape) {
    case Primitive::Shape::Box:
      g = dCreateBox(space_.get(), 2 * p.half_extents.x(), 2 * p.half_extents.y(), 2 * p.half_extents.z());
      break;
    case Primitive::Shape::Cylinder: g = dCreateCylinder(space_.get(), p.radius, p.length); break;
    case Primitive::Shape::Sphere: g = dCreateSphere(space_.get(), p.radius); break;
    case Primitive::Shape::Capsule: g = dCreateCapsule(space_.get(), p.radius, p.length); break;
  }
  auto tag = std::make_unique<GeomTag>();
  tag->body_id = body_id;
  tag->serial = static_cast<int>(tags_.size());
  dGeomSetData(g, tag.get());
  tags_.push_back(std::move(tag));
  return GeomPtr(g);
}

int World::create_body(const std::string& name, BodyKind kind, std::vector<Primitive> parts,
                       const MassModel& mass, const Material& material, double size_m,
                       const Eigen::Isometry3d& world_from_frame) {
  if (parts.empty()) throw std::invalid_argument("create_body '" + name + "': no parts");
  if (!(mass.mass > 0)) throw std::invalid_argument("create_body '" + name + "': mass must be positive");
  auto sb = std::make_unique<SimBody>();
  sb->id = static_cast<int>(bodies_.size());
  sb->name = name;
  sb->kind = kind;
  sb->material = &material;
  sb->size_m = size_m;

  // Mass in the frame, then move the body origin to the centre of mass (ODE requires it).
  dMass total;
  dMassSetZero(&total);
  Eigen::Vector3d com;
  if (mass.explicit_inertia) {
    com = mass.com_in_frame;
  } else {
    double volume = 0;
    for (const Primitive& p : parts) volume += primitive_volume(p);
    for (const Primitive& p : parts) {
      dMass m;
      const double share = mass.mass * primitive_volume(p) / volume;
      switch (p.shape) {
        case Primitive::Shape::Box:
          dMassSetBoxTotal(&m, share, 2 * p.half_extents.x(), 2 * p.half_extents.y(), 2 * p.half_extents.z());
          break;
        case Primitive::Shape::Cylinder: dMassSetCylinderTotal(&m, share, 3, p.radius, p.length); break;
        case Primitive::Shape::Sphere: dMassSetSphereTotal(&m, share, p.radius); break;
        case Primitive::Shape::Capsule: dMassSetCapsuleTotal(&m, share, 3, p.radius, p.length); break;
      }
      dMatrix3 r;
      to_matrix3(p.world_from_local.rotation(), r);
      dMassRotate(&m, r);
      const Eigen::Vector3d c = p.world_from_local.translation();
      dMassTranslate(&m, c.x(), c.y(), c.z());
      dMassAdd(&total, &m);
    }
    com = Eigen::Vector3d(total.c[0], total.c[1], total.c[2]);
    dMassTranslate(&total, -com.x(), -com.y(), -com.z());
  }
  if (mass.explicit_inertia) {
    dMassSetParameters(&total, mass.mass, 0, 0, 0, mass.inertia_diag.x(), mass.inertia_diag.y(),
                       mass.inertia_diag.z(), 0, 0, 0);
  }
  sb->body_from_frame = Eigen::Translation3d(-com) * Eigen::Isometry3d::Identity();

  dBodyID b = dBodyCreate(world_.get());
  dBodySetMass(b, &total);
  set_body_pose(b, world_from_frame * sb->body_from_frame.inverse());
  sb->body.reset(b);
  for (Primitive& p : parts) {
    p.world_from_local = sb->body_from_frame * p.world_from_local;  // now in the body frame
    p.body_id = sb->id;
    GeomPtr g = make_geom(p, sb->id);
    dGeomSetBody(g.get(), b);
    const Eigen::Vector3d o = p.world_from_local.translation();
    dGeomSetOffsetPosition(g.get(), o.x(), o.y(), o.z());
    dMatrix3 r;
    to_matrix3(p.world_from_local.rotation(), r);
    dGeomSetOffsetRotation(g.get(), r);
    sb->geoms.push_back(std::move(g));
  }
  sb->visuals = std::move(parts);
  bodies_.push_back(std::move(sb));
  colour_jitter_.push_back(Eigen::Vector3f::Zero());
  friction_scale_.push_back(1.0);
  return bodies_.back()->id;
}

int World::load_object(const ObjectSpec& spec, const Placement& where) {
  std::lock_guard<std::mutex> lock(ode_step_mutex());
  MassModel m;
  m.mass = spec.mass;
  const Eigen::Isometry3d world_from_rest =
      Eigen::Translation3d(where.x, where.y, where.lift) * Eigen::AngleAxisd(where.yaw, Eigen::Vector3d::UnitZ());
  // Build in the construction frame, then express everything in the resting frame.
  std::vector<Primitive> parts = build_shell(spec);
  const Eigen::Isometry3d rest_from_cons = rest_from_construction(spec);
  for (Primitive& p : parts) p.world_from_local = rest_from_cons * p.world_from_local;
  const int id = create_body(spec.name, BodyKind::Object, std::move(parts), m, materials_.get(spec.material),
                             spec.size_m(), world_from_rest);
  bodies_[id]->is_object = true;
  bodies_[id]->object = spec;
  return id;
}

bool World::block_inside(int object_id, int block_id) const {
  const SimBody& o = body(object_id);
  if (!o.is_object) throw std::invalid_argument("block_inside: body " + std::to_string(object_id) + " is not an object");
  const ObjectSpec& s = o.object;
  const Eigen::Isometry3d world_from_cons = pose(object_id) * rest_from_construction(s);
  const Eigen::Vector3d p = world_from_cons.inverse() * pose(block_id).translation();
  if (p.z() <= 0 || p.z() >= s.height) return false;
  const double f = std::clamp((p.z() - s.base) / (s.height - s.base), 0.0, 1.0);
  const Eigen::Vector2d half = 0.5 * ((1 - f) * s.bottom + f * s.top) - Eigen::Vector2d::Constant(s.wall);
  if (s.profile == Profile::Round) return p.head<2>().norm() < half.x();
  return std::abs(p.x()) < half.x() && std::abs(p.y()) < half.y();
}

int World::load_block(const BlockSpec& spec, const Placement& where) {
  std::lock_guard<std::mutex> lock(ode_step_mutex());
  MassModel m;
  m.mass = spec.mass;
  const double half_height = spec.shape == BlockShape::Box ? 0.5 * spec.size.z() : 0.5 * spec.size.x();
  const Eigen::Isometry3d world_from_block = Eigen::Translation3d(where.x, where.y, half_height + where.lift) *
                                             Eigen::AngleAxisd(where.yaw, Eigen::Vector3d::UnitZ());
  return create_body(spec.name, BodyKind::Block, {build_block(spec)}, m, materials_.get(spec.material),
                     spec.size_m(), world_from_block);
}

void World::remove_body(int id) {
  std::lock_guard<std::mutex> lock(ode_step_mutex());
  SimBody& b = mutable_body(id);
  if (b.kind == BodyKind::RobotLink) throw std::invalid_argument("remove_body: body " + std::to_string(id) + " is part of the robot");
  dJointGroupEmpty(contacts_.get());
  bodies_[id].reset();
}

const SimBody& World::body(int id) const {
  if (id < 0 || id >= static_cast<int>(bodies_.size()) || !bodies_[id])
    throw std::invalid_argument("no body with id " + std::to_string(id));
  return *bodies_[id];
}

SimBody& World::mutable_body(int id) { return const_cast<SimBody&>(static_cast<const World*>(this)->body(id)); }

void World::set_pose(int id, const Eigen::Isometry3d& world_from_frame) {
  SimBody& b = mutable_body(id);
  wake(b);
  set_body_pose(b.body.get(), world_from_frame * b.body_from_frame.inverse());
  dBodySetLinearVel(b.body.get(), 0, 0, 0);
  dBodySetAngularVel(b.body.get(), 0, 0, 0);
}

Eigen::Isometry3d World::pose(int id) const {
  const SimBody& b = body(id);
  return body_pose(b.body.get()) * b.body_from_frame;
}

void World::set_velocity(int id, const Eigen::Vector3d& linear, const Eigen::Vector3d& angular) {
  SimBody& b = mutable_body(id);
  wake(b);
  // `linear` is the velocity of the frame origin; the body origin (COM) moves with it plus w x r.
  const Eigen::Vector3d r = body_pose(b.body.get()).translation() - pose(id).translation();
  const Eigen::Vector3d v = linear + angular.cross(r);
  dBodySetLinearVel(b.body.get(), v.x(), v.y(), v.z());
  dBodySetAngularVel(b.body.get(), angular.x(), angular.y(), angular.z());
}

void World::set_kinematic(int id, bool kinematic) {
  SimBody& b = mutable_body(id);
  wake(b);
  if (kinematic) dBodySetKinematic(b.body.get());
  else dBodySetDynamic(b.body.get());
  b.kinematic = kinematic;
}

void World::set_mass_scale(int id, double scale) {
  if (!(scale > 0)) throw std::invalid_argument("set_mass_scale: scale must be positive");
  SimBody& b = mutable_body(id);
  wake(b);
  dMass m;
  dBodyGetMass(b.body.get(), &m);
  dMassAdjust(&m, m.mass * scale);
  dBodySetMass(b.body.get(), &m);
}

void World::set_friction_scale(int id, double scale) {
  if (!(scale > 0)) throw std::invalid_argument("set_friction_scale: scale must be positive");
  wake(mutable_body(id));
  friction_scale_[id] = scale;
}

Robot& World::robot() {
  if (!robot_) throw std::logic_error("World has no robot (WorldConfig.with_robot = false)");
  return *robot_;
}

void World::reset(std::uint64_t seed) {
  std::lock_guard<std::mutex> lock(ode_step_mutex());
  config_.seed = seed;
  ode_random_state_ = static_cast<unsigned long>(seed);  // installed by step() (see the constructor)
  dJointGroupEmpty(contacts_.get());
  previous_pairs_.clear();
  touching_.clear();
  events_.clear();
  for (auto& b : bodies_)
    if (b) wake(*b);  // what a body rested on is forgotten with the contacts
}

void World::wake(SimBody& b) {
  b.still_steps = 0;
  if (!b.asleep) return;
  b.asleep = false;
  b.resting_pairs.clear();
  b.resting_events.clear();
  dBodyEnable(b.body.get());
}

void World::update_rest(std::size_t first_event) {
  if (!config_.rest_objects) return;
  for (auto& bp : bodies_) {
    if (!bp || !bp->is_object || bp->asleep || !bp->body || bp->kinematic) continue;
    SimBody& b = *bp;
    // Still, and pressing on the table alone: no hand, block or other object touches it.
    bool on_table = false, alone = true;
    for (const ContactPairState& p : touching_) {
      if (p.body_a != b.id && p.body_b != b.id) continue;
      if (p.body_a == -1) on_table = true;
      else alone = false;
    }
    const dReal* v = dBodyGetLinearVel(b.body.get());
    const dReal* w = dBodyGetAngularVel(b.body.get());
    const bool still = Eigen::Vector3d(v[0], v[1], v[2]).norm() < config_.rest_speed &&
                       Eigen::Vector3d(w[0], w[1], w[2]).norm() < config_.rest_spin;
    b.still_steps = on_table && alone && still ? b.still_steps + 1 : 0;
    if (b.still_steps < config_.rest_steps) continue;
    // Asleep: out of the solve, at rest where it stands, pressing on the table as it did this step.
    b.asleep = true;
    dBodySetLinearVel(b.body.get(), 0, 0, 0);
    dBodySetAngularVel(b.body.get(), 0, 0, 0);
    dBodyDisable(b.body.get());
    for (const ContactPairState& p : touching_)
      if (p.body_b == b.id) {
        b.resting_pairs.push_back(p);
        b.resting_pairs.back().sliding_speed = 0;
      }
    for (std::size_t i = first_event; i < events_.size(); ++i)
      if (events_[i].body_b == b.id && events_[i].body_a == -1) {
        b.resting_events.push_back(events_[i]);
        b.resting_events.back().sliding_speed = 0;
      }
  }
}

bool World::should_collide(int a, int b) const {
  const SimBody* ba = a >= 0 ? bodies_[a].get() : &table_;
  const SimBody* bb = b >= 0 ? bodies_[b].get() : &table_;
  const bool dyn_a = ba->body && !ba->kinematic && !ba->asleep, dyn_b = bb->body && !bb->kinematic && !bb->asleep;
  if (!dyn_a && !dyn_b) return false;
  // Links of one robot overlap at their joints; the arm does not collide with itself.
  if (ba->kind == BodyKind::RobotLink && bb->kind == BodyKind::RobotLink) return false;
  return true;
}

void World::collide() {
  struct Candidate { dGeomID g1, g2; int s1, s2; };
  std::vector<Candidate> candidates;
  auto near = [](void* data, dGeomID g1, dGeomID g2) {
    auto* out = static_cast<std::vector<Candidate>*>(data);
    const auto* t1 = static_cast<const GeomTag*>(dGeomGetData(g1));
    const auto* t2 = static_cast<const GeomTag*>(dGeomGetData(g2));
    if (t1->serial < t2->serial) out->push_back({g1, g2, t1->serial, t2->serial});
    else out->push_back({g2, g1, t2->serial, t1->serial});
  };
  dSpaceCollide(space_.get(), &candidates, near);
  // The space reports pairs in an order that depends on its internals; fix it by creation order.
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& x, const Candidate& y) { return x.s1 != y.s1 ? x.s1 < y.s1 : x.s2 < y.s2; });

  records_.clear();
  std::vector<dContact> made;
  const int cap = config_.max_contacts_per_pair;
  std::vector<dContactGeom> buffer(cap);
  // A resting body wakes when a body that moves (or is moved) touches it, before any of its pairs
  // is collided, so this step solves it with the table under it. One that ODE itself enabled (a
  // joint made to it, which ODE follows into its island) is awake as well.
  for (auto& bp : bodies_)
    if (bp && bp->asleep && dBodyIsEnabled(bp->body.get())) wake(*bp);
  for (const Candidate& c : candidates) {
    const int a = static_cast<const GeomTag*>(dGeomGetData(c.g1))->body_id;
    const int b = static_cast<const GeomTag*>(dGeomGetData(c.g2))->body_id;
    if (a < 0 || b < 0 || a == b) continue;
    SimBody& ba = *bodies_[a];
    SimBody& bb = *bodies_[b];
    if (ba.asleep == bb.asleep) continue;
    SimBody& sleeper = ba.asleep ? ba : bb;
    const SimBody& other = ba.asleep ? bb : ba;  // dynamic or kinematic, awake
    if (!other.body) continue;
    if (dCollide(c.g1, c.g2, 1, buffer.data(), sizeof(dContactGeom)) > 0) wake(sleeper);
  }
  for (const Candidate& c : candidates) {
    const int a = static_cast<const GeomTag*>(dGeomGetData(c.g1))->body_id;
    const int b = static_cast<const GeomTag*>(dGeomGetData(c.g2))->body_id;
    if (a == b || !should_collide(a, b)) continue;
    const int n = dCollide(c.g1, c.g2, cap, buffer.data(), sizeof(dContactGeom));
    const SimBody* ba = a >= 0 ? bodies_[a].get() : &table_;
    const SimBody* bb = b >= 0 ? bodies_[b].get() : &table_;
    ContactSurface s = combine(*ba->material, *bb->material);
    if (a >= 0) s.mu *= friction_scale_[a];
    if (b >= 0) s.mu *= friction_scale_[b];
    const double h = config_.dt;
    for (int i = 0; i < n; ++i) {
      dContact ct{};
      ct.geom = buffer[i];  // normal points from g2 into g1 (ODE convention: towards g1)
      ct.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      ct.surface.mu = s.mu;
      if (s.restitution > 0) {
        ct.surface.mode |= dContactBounce;
        ct.surface.bounce = s.restitution;
        ct.surface.bounce_vel = config_.bounce_vel;
      }
      ct.surface.soft_erp = h * s.kp / (h * s.kp + s.kd);
      ct.surface.soft_cfm = 1.0 / (h * s.kp + s.kd);
      made.push_back(ct);
      ContactRecord r;
      r.body_a = std::min(a, b);
      r.body_b = std::max(a, b);
      // Store the normal as pointing from body_b into body_a.
      const double sign = (a == r.body_a) ? 1.0 : -1.0;
      for (int k = 0; k < 3; ++k) {
        r.pos[k] = ct.geom.pos[k];
        r.normal[k] = sign * ct.geom.normal[k];
      }
      r.depth = ct.geom.depth;
      const SimBody* lo = r.body_a >= 0 ? bodies_[r.body_a].get() : &table_;
      const SimBody* hi = bodies_[r.body_b].get();
      const Eigen::Vector3d rel = point_velocity(lo->body.get(), r.pos) - point_velocity(hi->body.get(), r.pos);
      r.approach_speed = -rel.dot(Eigen::Vector3d(r.normal[0], r.normal[1], r.normal[2]));
      records_.push_back(r);
    }
  }
  feedback_.assign(made.size(), dJointFeedback{});
  for (std::size_t i = 0; i < made.size(); ++i) {
    dJointID j = dJointCreateContact(world_.get(), contacts_.get(), &made[i]);
    dBodyID b1 = dGeomGetBody(made[i].geom.g1);
    dBodyID b2 = dGeomGetBody(made[i].geom.g2);
    dJointAttach(j, b1, b2);
    dJointSetFeedback(j, &feedback_[i]);
    records_[i].feedback = static_cast<int>(i);
    records_[i].flipped = (b1 == nullptr);
  }
}

void World::emit_contact_events() {
  // Aggregate contact points per body pair, in record order (deterministic).
  std::map<std::pair<int, int>, std::size_t> index;
  std::vector<ContactPairState> pairs;
  std::vector<Eigen::Vector3d> centre;
  std::vector<double> max_depth, max_approach;
  std::vector<ContactPairState> touching_rest;
  for (const ContactRecord& r : records_) {
    const auto key = std::make_pair(r.body_a, r.body_b);
    auto [it, fresh] = index.emplace(key, pairs.size());
    if (fresh) {
      ContactPairState p;
      p.body_a = r.body_a;
      p.body_b = r.body_b;
      pairs.push_back(p);
      centre.push_back(Eigen::Vector3d::Zero());
      max_depth.push_back(0);
      max_approach.push_back(0);
    }
    const std::size_t k = it->second;
    ContactPairState& p = pairs[k];
    const dJointFeedback& f = feedback_[r.feedback];
    // The first attached body receives f1: with a static first geom ODE attached only body 2 and
    // reports its force in f1 as well.
    const Eigen::Vector3d force(f.f1[0], f.f1[1], f.f1[2]);
    const Eigen::Vector3d n(r.normal[0], r.normal[1], r.normal[2]);
    p.normal_impulse += std::abs(force.dot(n)) * config_.dt;
    const SimBody* lo = r.body_a >= 0 ? bodies_[r.body_a].get() : &table_;
    const SimBody* hi = bodies_[r.body_b].get();
    Eigen::Vector3d rel = point_velocity(lo->body.get(), r.pos) - point_velocity(hi->body.get(), r.pos);
    rel -= rel.dot(n) * n;
    p.sliding_speed = std::max(p.sliding_speed, rel.norm());
    centre[k] += Eigen::Vector3d(r.pos[0], r.pos[1], r.pos[2]);
    max_depth[k] = std::max(max_depth[k], r.depth);
    max_approach[k] = std::max(max_approach[k], r.approach_speed);
    ++p.contacts;
  }
  const double step_start = time_ - config_.dt;
  // A resting body presses on the table as when it fell asleep: the pair goes on, unchanged.
  for (const auto& bp : bodies_) {
    if (!bp || !bp->asleep) continue;
    for (const ContactPairState& p : bp->resting_pairs) touching_rest.push_back(p);
    for (ContactEvent e : bp->resting_events) {
      e.time_s = step_start;
      events_.push_back(e);
    }
  }
  std::vector<std::pair<int, int>> now;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const ContactPairState& p = pairs[k];
    const auto key = std::make_pair(p.body_a, p.body_b);
    now.push_back(key);
    const bool fresh = !std::binary_search(previous_pairs_.begin(), previous_pairs_.end(), key);
    ContactEvent e;
    // A new contact began when the surfaces first met, depth/approach-speed before detection.
    double onset = step_start;
    if (fresh && max_approach[k] > 1e-6)
      onset = step_start - std::min(config_.dt, max_depth[k] / max_approach[k]);
    e.time_s = std::max(0.0, onset);
    e.normal_impulse = p.normal_impulse;
    e.sliding_speed = p.sliding_speed;
    e.position_world = centre[k] / p.contacts;
    e.body_a = p.body_a;
    e.body_b = p.body_b;
    const SimBody* ba = p.body_a >= 0 ? bodies_[p.body_a].get() : &table_;
    const SimBody* bb = bodies_[p.body_b].get();
    e.material_a = ba->material->sound;
    e.material_b = bb->material->sound;
    e.size_a_m = ba->size_m;
    e.size_b_m = bb->size_m;
    events_.push_back(e);
  }
  for (const ContactPairState& p : touching_rest) now.emplace_back(p.body_a, p.body_b);
  pairs.insert(pairs.end(), touching_rest.begin(), touching_rest.end());
  std::sort(now.begin(), now.end());
  previous_pairs_ = std::move(now);
  touching_ = std::move(pairs);
}

void World::step() {
  std::lock_guard<std::mutex> lock(ode_step_mutex());
  dRandSetSeed(ode_random_state_);
  if (robot_) robot_->before_step(time_);
  collide();
  dWorldQuickStep(world_.get(), config_.dt);
  ode_random_state_ = dRandGetSeed();
  ++steps_;
  time_ = static_cast<double>(steps_) * config_.dt;
  const std::size_t first_event = events_.size();
  emit_contact_events();
  update_rest(first_event);
  dJointGroupEmpty(contacts_.get());
  if (robot_) robot_->after_step(time_);
}

void World::step_for(double seconds) {
  const auto n = static_cast<std::uint64_t>(std::llround(seconds / config_.dt));
  for (std::uint64_t i = 0; i < n; ++i) step();
}

std::vector<ContactEvent> World::drain_contact_events() {
  std::vector<ContactEvent> out;
  out.swap(events_);
  std::stable_sort(out.begin(), out.end(),
                   [](const ContactEvent& a, const ContactEvent& b) { return a.time_s < b.time_s; });
  return out;
}

SceneView World::scene_view() const {
  SceneView v;
  v.lights = lights_;
  v.ambient = ambient_;
  v.background_rgb = config_.table.background_rgb;
  for (const Primitive& p : table_.visuals) v.primitives.push_back(p);
  if (robot_)
    for (const Primitive& p : robot_->static_visuals()) v.primitives.push_back(p);
  for (const auto& b : bodies_) {
    if (!b) continue;
    const Eigen::Isometry3d world_from_body = body_pose(b->body.get());
    for (Primitive p : b->visuals) {
      p.world_from_local = world_from_body * p.world_from_local;
      p.rgb = (p.rgb + colour_jitter_[b->id]).cwiseMax(0.0f).cwiseMin(1.0f);
      v.primitives.push_back(p);
    }
  }
  return v;
}

void World::set_colour_jitter(int id, const Eigen::Vector3f& delta_rgb) {
  mutable_body(id);
  colour_jitter_[id] = delta_rgb;
}

void World::set_lighting(std::vector<Light> lights, float ambient) {
  lights_ = std::move(lights);
  ambient_ = ambient;
}

GroundTruth World::ground_truth() const {
  GroundTruth g;
  g.time_s = time_;
  for (const auto& b : bodies_) {
    if (!b) continue;
    BodyState s;
    s.id = b->id;
    s.name = b->name;
    s.kind = static_cast<int>(b->kind);
    s.pose = pose(b->id);
    const dReal* lv = dBodyGetLinearVel(b->body.get());
    const dReal* av = dBodyGetAngularVel(b->body.get());
    s.linear_velocity = Eigen::Vector3d(lv[0], lv[1], lv[2]);
    s.angular_velocity = Eigen::Vector3d(av[0], av[1], av[2]);
    g.bodies.push_back(s);
  }
  g.contacts = touching_;
  if (robot_) g.grasp_assist_engaged = robot_->grasp_assist_engaged();
  return g;
}

std::uint64_t World::state_hash() const {
  std::uint64_t h = 1469598103934665603ull;
  fnv(h, &time_, sizeof time_);
  for (const auto& b : bodies_) {
    if (!b) continue;
    dBodyID id = b->body.get();
    fnv(h, dBodyGetPosition(id), 3 * sizeof(dReal));
    fnv(h, dBodyGetQuaternion(id), 4 * sizeof(dReal));
    fnv(h, dBodyGetLinearVel(id), 3 * sizeof(dReal));
    fnv(h, dBodyGetAngularVel(id), 3 * sizeof(dReal));
  }
  return h;
}

std::string World::ode_configuration() const { return dGetConfiguration(); }

}  // namespace grounded::sim
