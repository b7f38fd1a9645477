#include "hal/session/behaviour_params.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <stdexcept>

#include "sim/world/yaml_fields.h"

namespace grounded::hal {
namespace {

// What a field may be set to: durations, forces, rates and lengths of a move are positive;
// heights, gaps, insets and the lean are at least 0; angles, amplitudes (their sign is the
// direction) and the grasp's height above the rim (below it is a deeper grasp) are any number.
enum class Domain { any, non_negative, positive };

struct Field {
  const char* name;  // "behaviour.field"
  std::function<double*(BehaviourParams&)> number;  // null for wave.times
  Domain domain = Domain::any;
};

const std::vector<Field>& fields() {
  using enum Domain;
#define GROUNDED_FIELD(b, f, d) Field{#b "." #f, [](BehaviourParams& p) { return &p.b.f; }, d}
  static const std::vector<Field> all = {
      GROUNDED_FIELD(grasp_block, clear_height, non_negative),    GROUNDED_FIELD(grasp_block, approach_height, non_negative),
      GROUNDED_FIELD(grasp_block, grasp_height, non_negative),    GROUNDED_FIELD(grasp_block, lift_height, non_negative),
      GROUNDED_FIELD(grasp_block, yaw, any),                      GROUNDED_FIELD(grasp_block, approach_s, positive),
      GROUNDED_FIELD(grasp_block, descend_s, positive),           GROUNDED_FIELD(grasp_block, close_s, positive),
      GROUNDED_FIELD(grasp_block, lift_s, positive),              GROUNDED_FIELD(grasp_block, force_limit_n, positive),
      GROUNDED_FIELD(position_above, drop_height, positive),
      GROUNDED_FIELD(position_above, move_s, positive),           GROUNDED_FIELD(position_above, release_tilt, non_negative),
      GROUNDED_FIELD(drop_block, settle_s, non_negative),
      GROUNDED_FIELD(push, distance, positive),                   GROUNDED_FIELD(push, gap, non_negative),
      GROUNDED_FIELD(push, hand_half_depth, non_negative),        GROUNDED_FIELD(push, push_height, non_negative),
      GROUNDED_FIELD(push, clear_height, non_negative),           GROUNDED_FIELD(push, travel_s, positive),
      GROUNDED_FIELD(push, descend_s, positive),                  GROUNDED_FIELD(push, push_s, positive),
      GROUNDED_FIELD(push, retreat_s, positive),                  GROUNDED_FIELD(grasp_object, rim_inset, non_negative),
      GROUNDED_FIELD(grasp_object, grasp_above_rim, any),         GROUNDED_FIELD(grasp_object, approach_above, non_negative),
      GROUNDED_FIELD(grasp_object, lift, positive),               GROUNDED_FIELD(grasp_object, approach_s, positive),
      GROUNDED_FIELD(grasp_object, descend_s, positive),          GROUNDED_FIELD(grasp_object, close_s, positive),
      GROUNDED_FIELD(grasp_object, lift_s, positive),             GROUNDED_FIELD(grasp_object, force_limit_n, positive),
      GROUNDED_FIELD(move_right, distance, any),                  GROUNDED_FIELD(move_right, duration_s, positive),
      GROUNDED_FIELD(shake, duration_s, positive),                GROUNDED_FIELD(shake, frequency_hz, positive),
      GROUNDED_FIELD(shake, shoulder_amplitude, any),             GROUNDED_FIELD(shake, wrist_amplitude, any),
      GROUNDED_FIELD(shake, command_period_s, positive),          GROUNDED_FIELD(flip, duration_s, positive),
      GROUNDED_FIELD(flip, turn, any),                            GROUNDED_FIELD(flip, shift_left, any),
      GROUNDED_FIELD(flip, max_step_rad, positive),
      GROUNDED_FIELD(drop_object, duration_s, positive),          GROUNDED_FIELD(drop_object, open_s, non_negative),
      GROUNDED_FIELD(drop_object, back_off, non_negative),        GROUNDED_FIELD(drop_object, back_off_s, positive),
      Field{"wave.times", nullptr},
      GROUNDED_FIELD(wave, period_s, positive),                   GROUNDED_FIELD(wave, shoulder_amplitude, any),
      GROUNDED_FIELD(wave, command_period_s, positive),
  };
#undef GROUNDED_FIELD
  return all;
}

// What to offer for a name that is no field: the fields of its behaviour where the part before
// the dot names one (a misspelt field), else the behaviours that have fields. Either list is short
// enough to read, where all ~50 fields were not.
std::string fields_near(const std::string& name) {
  const std::string behaviour = name.substr(0, name.find('.'));
  std::vector<std::string> mine, behaviours;
  for (const Field& f : fields()) {
    const std::string full = f.name, b = full.substr(0, full.find('.'));
    if (b == behaviour) mine.push_back(full.substr(b.size() + 1));
    if (std::find(behaviours.begin(), behaviours.end(), b) == behaviours.end()) behaviours.push_back(b);
  }
  if (!mine.empty()) return behaviour + "'s fields: " + sim::listed(mine);
  return "no behaviour '" + behaviour + "' has fields; those that do: " + sim::listed(behaviours);
}

}  // namespace

std::vector<std::string> behaviour_param_names() {
  std::vector<std::string> out;
  for (const Field& f : fields()) out.push_back(f.name);
  return out;
}

void set_behaviour_param(BehaviourParams& params, const std::string& assignment) {
  const auto eq = assignment.find('=');
  const std::string name = assignment.substr(0, eq);
  auto fail = [&](const std::string& why) {
    throw std::invalid_argument("behaviour_params: '" + assignment + "': " + why);
  };
  if (eq == std::string::npos || eq == 0) fail("expected behaviour.field=value, e.g. shake.duration_s=3");
  const Field* field = nullptr;
  for (const Field& f : fields())
    if (name == f.name) field = &f;
  if (!field) fail("unknown behaviour field '" + name + "' (" + fields_near(name) + ")");
  const std::string text = assignment.substr(eq + 1);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) fail("expected a number, got '" + text + "'");
  if (!field->number) {
    if (v != std::floor(v) || v < 1 || v > 1000) fail("expected a whole number of cycles in 1..1000");
    params.wave.times = int(v);
    return;
  }
  if (field->domain == Domain::positive && !(v > 0)) fail("must be > 0");
  if (field->domain == Domain::non_negative && !(v >= 0)) fail("must be >= 0");
  *field->number(params) = v;
}

BehaviourParams behaviour_params(const std::vector<std::string>& assignments) {
  BehaviourParams p;
  for (const auto& a : assignments) set_behaviour_param(p, a);
  return p;
}

}  // namespace grounded::hal
