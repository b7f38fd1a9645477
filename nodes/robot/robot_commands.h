// "RobotCommands": a chunk of a session's robot transcript (hal/session/robot_transcript.h) on
// hal.Session's `commands` stream, so that `--record` keeps it in the log and a replay can
// compare the commands its behaviours issue with these. Byte layout: docs/log-format.md.
#pragma once
#include <vector>

#include "engine/bytes.h"
#include "engine/status.h"
#include "hal/session/robot_transcript.h"

namespace grounded::robot {

struct RobotCommands {
  std::vector<hal::RobotEvent> events;  // in call order
};

void encode(ByteWriter& w, const RobotCommands& c);
Status decode(ByteReader& r, RobotCommands& c);

}  // namespace grounded::robot
