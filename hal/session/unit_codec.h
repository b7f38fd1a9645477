// UnitResult to bytes and back, for the pipe between a session's worker processes and the
// session (trial_workers.h). Images, audio and proprioception go as raw bytes: both ends are
// the same binary on the same machine, so no portable format is needed, only an exact one.
// Large images go through shared memory where a slot is free (shared_frames.h): the record then
// names the slot instead of holding the bytes.
#pragma once

#include <stdexcept>

#include "hal/session/session_unit.h"
#include "hal/session/shared_frames.h"
#include "sim/render/frame_pool.h"

namespace grounded::hal {

// Writes `r` to the file descriptor (blocking until all of it is written), its large images into
// `shared`'s free slots where it has them (nullptr: every byte through fd). Throws
// std::runtime_error if the write fails (the reader went away).
void write_unit(int fd, const UnitResult& r, SharedFrames* shared = nullptr);

// What read_unit throws when the pipe ends inside a record (the writer died part-way); other
// failures (a malformed record, a read error) are plain std::runtime_error.
class UnitRecordCutShort : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads one UnitResult, its images in the slots of `shared` the writer named (the writer's
// SharedFrames, shared by the fork) or else in memory from `frames` (which recycles the memory of
// images released since, instead of faulting fresh pages in for every trial). Returns false at end of
// file before its first byte; throws UnitRecordCutShort for a short record, std::runtime_error
// for a malformed one.
bool read_unit(int fd, UnitResult& r, sim::FramePool& frames, SharedFrames* shared = nullptr);

}  // namespace grounded::hal
