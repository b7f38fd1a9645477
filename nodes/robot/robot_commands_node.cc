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

Status decode(ByteReader& r, RobotCommands& c) {
  auto n = r.read_u64();
  if (!n) return n.error();
  // Each event takes at least 53 bytes: a corrupt count cannot make us reserve more than the payload holds.
  if (*n > r.remaining() / 53) return Error("RobotCommands: " + std::to_string(*n) + " events cannot fit in " +
                                            std::to_string(r.remaining()) + " bytes");
  c.events.resize(size_t(*n));
  for (auto& e : c.events) {
    auto kind = r.read_u8();
    if (!kind) return kind.error();
    if (*kind >= hal::kRobotEventKinds) return Error("RobotCommands: unknown event kind " + std::to_string(*kind));
    e.kind = static_cast<hal::RobotEventKind>(*kind);
    auto time = r.read_i64();
    if (!time) return time.error();
    e.time_ns = *time;
    for (std::string* s : {&e.object, &e.block, &e.behaviour}) {
      auto v = r.read_string();
      if (!v) return v.error();
      *s = std::move(*v);
    }
    auto trial = r.read_i64();
    if (!trial) return trial.error();
    e.trial = *trial;
    auto attempt = r.read_i32();
    if (!attempt) return attempt.error();
    e.attempt = *attempt;
    auto text = r.read_string();
    if (!text) return text.error();
    e.text = std::move(*text);
    auto args = r.read_vector<double>();
    if (!args) return args.error();
    e.args = std::move(*args);
    auto answer = r.read_vector<double>();
    if (!answer) return answer.error();
    e.answer = std::move(*answer);
  }
  return {};
}

}  // namespace grounded::robot

GROUNDED_REGISTER_TYPE(grounded::robot::RobotCommands, "RobotCommands", [](grounded::PayloadType& t) {
  t.doc = "a chunk of a robot session's transcript: motion commands and the answers read back (hal.Session)";
  t.to_json = [](const void* p) {
    const auto& c = *static_cast<const grounded::robot::RobotCommands*>(p);
    size_t commands = 0;
    for (const auto& e : c.events) commands += grounded::hal::is_command(e.kind) ? 1 : 0;
    return nlohmann::json{{"events", c.events.size()}, {"commands", commands}};
  };
  grounded::data::add_serializer<grounded::robot::RobotCommands>(t);
});
