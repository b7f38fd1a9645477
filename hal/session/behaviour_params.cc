#include "hal/session/behaviour_params.h"

#include <cmath>
#include <cstdlib>
#include <functional>
#include <stdexcept>

namespace grounded::hal {
namespace {

struct Field {
  const char* name;  // "behaviour.field"
  std::function<double*(BehaviourParams&)> number;  // null for wave.times
};

const std::vector<Field>& fields() {
#define GROUNDED_FIELD(b, f) Field{#b "." #f, [](BehaviourParams& p) { return &p.b.f; }}
  static const std::vector<Field> all = {
      GROUNDED_FIELD(grasp_block, clear_height),    GROUNDED_FIELD(grasp_block, approach_height),
      GROUNDED_FIELD(grasp_block, grasp_height),    GROUNDED_FIELD(grasp_block, lift_height),
      GROUNDED_FIELD(grasp_block, yaw),             GROUNDED_FIELD(grasp_block, approach_s),
      GROUNDED_FIELD(grasp_block, descend_s),       GROUNDED_FIELD(grasp_block, close_s),
      GROUNDED_FIELD(grasp_block, lift_s),          GROUNDED_FIELD(grasp_block, force_limit_n),
      GROUNDED_FIELD(position_above, drop_height),
      GROUNDED_FIELD(position_above, move_s),       GROUNDED_FIELD(position_above, release_tilt),
      GROUNDED_FIELD(drop_block, settle_s),
      GROUNDED_FIELD(push, distance),               GROUNDED_FIELD(push, gap),
      GROUNDED_FIELD(push, hand_half_depth),        GROUNDED_FIELD(push, push_height),
      GROUNDED_FIELD(push, clear_height),           GROUNDED_FIELD(push, travel_s),
      GROUNDED_FIELD(push, descend_s),              GROUNDED_FIELD(push, push_s),
      GROUNDED_FIELD(push, retreat_s),              GROUNDED_FIELD(grasp_object, rim_inset),
      GROUNDED_FIELD(grasp_object, grasp_above_rim), GROUNDED_FIELD(grasp_object, approach_above),
      GROUNDED_FIELD(grasp_object, lift),           GROUNDED_FIELD(grasp_object, approach_s),
      GROUNDED_FIELD(grasp_object, descend_s),      GROUNDED_FIELD(grasp_object, close_s),
      GROUNDED_FIELD(grasp_object, lift_s),         GROUNDED_FIELD(grasp_object, force_limit_n),
      GROUNDED_FIELD(move_right, distance),         GROUNDED_FIELD(move_right, duration_s),
      GROUNDED_FIELD(shake, duration_s),            GROUNDED_FIELD(shake, frequency_hz),
      GROUNDED_FIELD(shake, shoulder_amplitude),    GROUNDED_FIELD(shake, wrist_amplitude),
      GROUNDED_FIELD(shake, command_period_s),      GROUNDED_FIELD(flip, duration_s),
      GROUNDED_FIELD(flip, turn),                   GROUNDED_FIELD(flip, shift_left),
      GROUNDED_FIELD(flip, max_step_rad),
      GROUNDED_FIELD(drop_object, duration_s),      GROUNDED_FIELD(drop_object, open_s),
      GROUNDED_FIELD(drop_object, back_off),        GROUNDED_FIELD(drop_object, back_off_s),
      Field{"wave.times", nullptr},
      GROUNDED_FIELD(wave, period_s),               GROUNDED_FIELD(wave, shoulder_amplitude),
      GROUNDED_FIELD(wave, command_period_s),
  };
#undef GROUNDED_FIELD
  return all;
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
  if (!field) {
    std::string all;
    for (const Field& f : fields()) all += (all.empty() ? "" : ", ") + std::string(f.name);
    fail("unknown behaviour field '" + name + "' (" + all + ")");
  }
  const std::string text = assignment.substr(eq + 1);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) fail("expected a number, got '" + text + "'");
  if (!field->number) {
    if (v != std::floor(v) || v < 1 || v > 1000) fail("expected a whole number of cycles in 1..1000");
    params.wave.times = int(v);
    return;
  }
  *field->number(params) = v;
}

BehaviourParams behaviour_params(const std::vector<std::string>& assignments) {
  BehaviourParams p;
  for (const auto& a : assignments) set_behaviour_param(p, a);
  return p;
}

}  // namespace grounded::hal
