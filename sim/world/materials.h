// Materials of the simulated world: friction, restitution, density, contact stiffness and the
// modal sound parameters the microphone model needs (issue 5). Loaded from a data file
// (graphs/materials.yaml), never hard-coded.
//
// Pair rules (documented in the data file): mu = sqrt(mu_a mu_b), restitution = min, contact
// springs in series (kp) and dampers in parallel (kd), as Gazebo combines surfaces.
#pragma once

#include <map>
#include <string>

#include "sim/sound/contact_event.h"

namespace grounded::sim {

struct Material {
  std::string name;
  double friction = 0.5;      // Coulomb mu (dContactApprox1)
  double restitution = 0.2;   // e
  double density = 1000;      // kg/m^3
  double stiffness = 1e6;     // contact kp, N/m
  double damping = 1e3;       // contact kd, N*s/m
  SoundMaterial sound{500, 50, 0.5, 8};
};

// The surface of one contact pair, combined from both materials by the pair rules above.
struct ContactSurface {
  double mu = 0.5, restitution = 0.2, kp = 1e6, kd = 1e3;
};
ContactSurface combine(const Material& a, const Material& b);

class MaterialTable {
 public:
  // Throws std::invalid_argument naming the file and the offending material/field.
  static MaterialTable load(const std::string& path);
  // The shipped table (GROUNDED_SIM_DATA_DIR/materials.yaml).
  static MaterialTable load_default();

  // Throws std::invalid_argument("unknown material 'x'") for a name not in the table.
  const Material& get(const std::string& name) const;
  bool contains(const std::string& name) const { return by_name_.count(name) != 0; }
  void add(Material m) { by_name_[m.name] = std::move(m); }
  std::size_t size() const { return by_name_.size(); }

 private:
  std::map<std::string, Material> by_name_;
};

// Path of a shipped data file under graphs/ (GROUNDED_SIM_DATA_DIR).
std::string sim_data_path(const std::string& relative);

}  // namespace grounded::sim
