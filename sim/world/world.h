// The ODE world of the thesis's tabletop (issue 5): table, objects, blocks and the robot, stepped
// at a fixed step with QuickStep, contacts with dContactApprox1 (mu is a Coulomb coefficient) and
// per-material friction, restitution and softness.
//
// Frames and units: metres, seconds, kilograms, radians. World frame: x forward from the robot
// across the table, y to the robot's left, z up; the table's top surface is the plane z = 0.
//
// Determinism: the same WorldConfig (seed included), the same sequence of calls and the same
// binary give bit-identical states, in one process or in separate ones. The world is stepped on
// one thread; contacts are generated in an order fixed by geom creation order, never by pointer;
// ODE's process-global random generator (QuickStep's row reordering) is reseeded by the
// constructor and by reset(). Two Worlds must not be stepped concurrently.
//
// Ground truth (poses of every body, contacts, block-inside-object) is available through
// ground_truth() / block_inside() for evaluation and tests only; behaviours use the robot's
// proprioception and the sensors.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/objects/object_spec.h"
#include "sim/render/scene.h"
#include "sim/sound/contact_event.h"
#include "sim/world/body.h"
#include "sim/world/ground_truth.h"
#include "sim/world/materials.h"
#include "sim/world/ode_handles.h"

namespace grounded::sim {

class Robot;
struct RobotConfig;

struct TableConfig {
  Eigen::Vector2d centre{0.75, 0.0};  // of the top surface (x, y)
  Eigen::Vector2d size{1.1, 1.4};     // x (depth away from the robot), y (width)
  double thickness = 0.04;
  std::string material = "wood";
  // A teal laminate: no object or block of the shipped sets has its hue (180 degrees), and its
  // saturation as the camera shows it (0.53 in sRGB) sets it apart from the grey, white and black
  // objects, so colour segmentation sees objects, not table.
  Eigen::Vector3f rgb{0.08f, 0.40f, 0.40f};
  // The lab beyond the table (the renderer's background): an olive wall, a hue (about 98 degrees in
  // sRGB) between the yellow and the green objects' and as saturated as the table.
  Eigen::Vector3f background_rgb{0.17f, 0.38f, 0.09f};
};

struct WorldConfig {
  double dt = 0.001;                 // physics step, s
  int quickstep_iterations = 20;     // QuickStep SOR iterations
  double sor_w = 1.3;                // QuickStep over-relaxation
  Eigen::Vector3d gravity{0, 0, -9.81};
  double erp = 0.2, cfm = 1e-6;      // joints (contacts use per-material kp/kd)
  double contact_surface_layer = 0.001;
  double max_correcting_vel = 1.0;   // low: no "popping" out of deep penetration
  int max_contacts_per_pair = 4;     // dCollide cap (contact count dominates cost)
  double bounce_vel = 0.2;           // no bounce below this approach speed: resting contacts don't chatter
  double linear_damping = 1e-4, angular_damping = 1e-4;  // as Gazebo
  std::uint64_t seed = 1;            // drives dRandSetSeed (and nothing else in World)
  TableConfig table{};
  std::string materials_path{};      // empty: the shipped graphs/materials.yaml
  bool with_robot = true;            // build the upper torso with its arm(s)
  int arms = 1;                      // 1: the right arm only (the thesis's behaviours); 2: both
  bool grasp_assist = false;         // optional fixed joint palm-object once a grasp is stable
  std::string finger_material = "rubber";  // chapters 5-6 stretched rubber over the fingers
  // An object that has stood still on the table for rest_steps, touching nothing else (below
  // rest_speed and rest_spin), leaves the solve until a moving body touches it or it is moved:
  // most of a trial's object stands alone while the arm fetches and carries the block, and its
  // contacts with the table cost as much as the arm's (sim/README.md). Its weight still presses
  // on the table (contact state, sound) as it did when it fell asleep. Blocks never sleep.
  bool rest_objects = true;
  int rest_steps = 200;
  double rest_speed = 0.002;  // m/s
  double rest_spin = 0.01;    // rad/s
};

// Where an object or block is put: on the table top at (x, y), turned by yaw about z.
struct Placement {
  double x = 0.55, y = -0.1, yaw = 0.0;
  double lift = 0.0;  // extra height above resting on the table
};

class World {
 public:
  explicit World(WorldConfig config = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // One physics step of config().dt: controller tick (every 2 ms), collision, QuickStep, contact
  // feedback into contact events.
  void step();
  void step_for(double seconds);  // whole steps, rounded to the nearest count
  double time() const { return time_; }
  std::uint64_t step_count() const { return steps_; }

  // Starts an episode: reseeds ODE's generator, forgets previous contacts. Bodies stay.
  void reset(std::uint64_t seed);

  // Objects and blocks. Returns the body id (ids are never reused).
  int load_object(const ObjectSpec& spec, const Placement& where);
  int load_block(const BlockSpec& spec, const Placement& where);
  void remove_body(int id);

  // Teleport (velocities zeroed) and velocity of a body, by the pose of its frame: an object's
  // resting frame (origin under its centre on the table, z up when upright) or a block's centre.
  void set_pose(int id, const Eigen::Isometry3d& world_from_frame);
  Eigen::Isometry3d pose(int id) const;
  void set_velocity(int id, const Eigen::Vector3d& linear, const Eigen::Vector3d& angular);
  // A kinematic body follows the velocities it is given and pushes others (for scripted tests).
  void set_kinematic(int id, bool kinematic);
  // Scales a body's mass (domain randomisation); friction scale applies to its contacts.
  void set_mass_scale(int id, double scale);
  void set_friction_scale(int id, double scale);

  Robot& robot();
  bool has_robot() const { return robot_ != nullptr; }

  // What the renderer needs now (primitives of every body with its colour, lights).
  SceneView scene_view() const;
  // Per-body colour offsets and light jitter (domain randomisation), applied by scene_view().
  void set_colour_jitter(int id, const Eigen::Vector3f& delta_rgb);
  void set_lighting(std::vector<Light> lights, float ambient);

  // Contact events since the last call, in simulated-time order (one per touching pair per step).
  std::vector<ContactEvent> drain_contact_events();

  GroundTruth ground_truth() const;
  // Whether the block's centre is inside the object's hollow (open-top shell), by geometry.
  bool block_inside(int object_id, int block_id) const;
  // Pairs touching after the last step.
  const std::vector<ContactPairState>& touching() const { return touching_; }

  // FNV-1a hash of time and every body's position, orientation and velocities (determinism tests).
  std::uint64_t state_hash() const;

  const WorldConfig& config() const { return config_; }
  const MaterialTable& materials() const { return materials_; }
  const SimBody& body(int id) const;
  int body_count() const { return static_cast<int>(bodies_.size()); }
  std::string ode_configuration() const;

  // --- For builders inside sim/ (the robot) ---
  // Creates a dynamic body from parts given in `frame`, placed at world_from_frame.
  int create_body(const std::string& name, BodyKind kind, std::vector<Primitive> parts,
                  const MassModel& mass, const Material& material, double size_m,
                  const Eigen::Isometry3d& world_from_frame);
  SimBody& mutable_body(int id);
  dWorldID ode_world() const { return world_.get(); }

 private:
  struct GeomTag;
  struct ContactRecord;
  void build_table();
  GeomPtr make_geom(const Primitive& p, int body_id);
  void collide();
  void emit_contact_events();
  bool should_collide(int a, int b) const;
  void wake(SimBody& b);
  void update_rest(std::size_t first_event);  // after a step: who falls asleep (this step's events from first_event)

  WorldConfig config_;
  MaterialTable materials_;
  WorldPtr world_;
  SpacePtr space_;
  JointGroupPtr contacts_;
  std::vector<std::unique_ptr<SimBody>> bodies_;  // index = id; removed bodies stay as null
  std::vector<std::unique_ptr<GeomTag>> tags_;
  std::vector<ContactRecord> records_;
  std::vector<dJointFeedback> feedback_;
  std::vector<ContactPairState> touching_;
  std::vector<std::pair<int, int>> previous_pairs_;
  std::vector<ContactEvent> events_;
  std::vector<Eigen::Vector3f> colour_jitter_;
  std::vector<double> friction_scale_;
  std::vector<Light> lights_;
  float ambient_ = 0.3f;
  std::unique_ptr<Robot> robot_;
  SimBody table_;
  double time_ = 0;
  std::uint64_t steps_ = 0;
  unsigned long ode_random_state_ = 0;  // this world's state of ODE's process-wide generator
};

}  // namespace grounded::sim
