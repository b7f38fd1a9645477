// One unit of a session's schedule, and what running it gave (hal::Session, trial_workers.h).
//
// A session is a list of units in protocol order: its trials, each with its attempts, and the
// object's look first in the object's first trial. On the sim binding every unit runs in a world
// of its own, built fresh for it and seeded from the unit's identity, so that a unit's result
// depends on nothing that ran before it:
// that is what lets units run in worker processes and still give the same bytes in protocol
// order. The session clock is made continuous afterwards: each unit's result is shifted by the
// simulated time of the units before it (shift_clock).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hal/session/robot_transcript.h"
#include "hal/session/session.h"

namespace grounded::hal {

struct SessionUnit {
  int object = 0, block = 0;
  std::int64_t trial = 0;  // the trial with this block
  bool look = false;       // the object's first trial: its look (Protocol::look_first) comes first
};

struct UnitResult {
  std::vector<RecordedInteraction> interactions;  // of the attempt that completed, on the unit's clock
  std::vector<RobotEvent> events;                 // the unit's robot transcript, when one is kept
  std::int64_t end_ns = 0;                        // the unit's clock when it ended
  double sim_seconds = 0;                         // what its binding had simulated by then
  int failed_attempts = 0;
  std::string skipped;                            // set: the trial was given up ("object/trial (block)")
  enum class Error : std::uint8_t { None, InvalidArgument, Runtime };
  Error error = Error::None;                      // set: the unit threw; error_message is what()
  std::string error_message;
};

// Adds `ns` to every time in the result (interactions, their samples, transcript events and
// the times in their answers) and `seconds` to the simulated seconds the transcript reports.
void shift_clock(UnitResult& r, std::int64_t ns, double seconds);

// Throws what the unit threw (the same exception type: std::invalid_argument or
// std::runtime_error), if it did.
void rethrow_unit_error(const UnitResult& r);

}  // namespace grounded::hal
