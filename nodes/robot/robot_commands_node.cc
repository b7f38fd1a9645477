#include "nodes/robot/robot_commands.h"

#include "engine/payload_type.h"
#include "nodes/data/serialize.h"

namespace grounded::robot {

void encode(ByteWriter& w, const RobotCommands& c) {
  w.write_u64(c.events.size());
  for (const auto& e : c.events) {
    w.write_u8(static_cast<uint8_t>(e.kind));
    w.write_i64(e.time_ns);
    w.write_string(e.object);
    w.write_string(e.block);
    w.write_string(e.behaviour);
    w.write_i64(e.trial);
    w.write_i32(e.attempt);
    w.write_string(e.text);
    w.write_vector(e.args);
    w.write_vector(e.answer);
  }
}

namespace {
template <class T, class U>
Status read_into(Expected<T> value, U& out) {
  if (!value) return value.error();
  out = std::move(*value);
  return {};
}
}  // namespace

Status decode(ByteReader& r, RobotCommands& c) {
  uint64_t n = 0;
  GROUNDED_RETURN_IF_ERROR(read_into(r.read_u64(), n));
  // Each event takes at least 53 bytes: a corrupt count cannot make us reserve more than the payload holds.
  if (n > r.remaining() / 53) return r.error_here("RobotCommands event count larger than the payload");
  c.events.resize(size_t(n));
  for (auto& e : c.events) {
    uint8_t kind = 0;
    GROUNDED_RETURN_IF_ERROR(read_into(r.read_u8(), kind));
    if (kind >= hal::kRobotEventKinds) return r.error_here("RobotCommands: unknown event kind " + std::to_string(kind));
    e.kind = static_cast<hal::RobotEventKind>(kind);
    GROUNDED_RETURN_IF_ERROR(read_into(r.read_i64(), e.time_ns));
    for (std::string* s : {&e.object, &e.block, &e.behaviour}) GROUNDED_RETURN_IF_ERROR(read_into(r.read_string(), *s));
    GROUNDED_RETURN_IF_ERROR(read_into(r.read_i64(), e.trial));
    GROUNDED_RETURN_IF_ERROR(read_into(r.read_i32(), e.attempt));
    GROUNDED_RETURN_IF_ERROR(read_into(r.read_string(), e.text));
    GROUNDED_RETURN_IF_ERROR(read_into(r.read_vector<double>(), e.args));
    GROUNDED_RETURN_IF_ERROR(read_into(r.read_vector<double>(), e.answer));
  }
  return {};
}

}  // namespace grounded::robot

GROUNDED_REGISTER_TYPE(grounded::robot::RobotCommands, "RobotCommands", [](grounded::PayloadType& t) {
  t.doc = "a chunk of a robot session's transcript: motion commands and the answers read back (hal.Session); "
          "holds the simulation's ground truth, so only eval.* nodes may read it";
  // The binding's `truth` answers (block inside, object pose) are in it: no learning node may see them.
  t.ground_truth = true;
  t.to_json = [](const void* p) {
    const auto& c = *static_cast<const grounded::robot::RobotCommands*>(p);
    size_t commands = 0;
    for (const auto& e : c.events) commands += grounded::hal::is_command(e.kind) ? 1 : 0;
    return nlohmann::json{{"events", c.events.size()}, {"commands", commands}};
  };
  grounded::data::add_serializer<grounded::robot::RobotCommands>(t);
});
