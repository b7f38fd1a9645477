// A whole-file check of a record log, for `grounded log info LOG`: what it
// holds per stream, whether the writer closed it, where it was cut, and every
// corrupt stretch (skipping over each to the next valid frame, so one bad
// frame does not hide the rest of the file).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/status.h"

namespace grounded {

struct LogStreamSummary {
  uint32_t stream = 0;
  std::string name;                // header "streams"[stream]["name"], if the header has it
  std::string declared_type;       // header "streams"[stream]["type"], if the header has it
  std::vector<std::string> types;  // payload type names seen, in first-seen order
  uint64_t records = 0;
  uint64_t payload_bytes = 0;
  int64_t first_ns = 0;  // timestamp of the first and last record, in file order
  int64_t last_ns = 0;
  uint64_t backwards = 0;  // records whose timestamp is below the previous one's
};

struct LogCorruption {
  uint64_t offset = 0;   // where the bad frame (or bad bytes) start
  std::string message;   // the reader's error, which names the offset
  std::optional<uint64_t> resumed_at;  // the next valid frame, if any
};

struct LogSummary {
  std::string path;
  uint64_t file_bytes = 0;
  uint32_t format_version = 0;
  nlohmann::json header;
  uint64_t records = 0;
  uint64_t payload_bytes = 0;
  std::optional<int64_t> first_ns;  // smallest and largest timestamp overall
  std::optional<int64_t> last_ns;
  std::vector<LogStreamSummary> streams;  // by stream index, only those with records
  bool complete = false;   // the end frame was read: the writer closed the log
  bool truncated = false;  // the file ends inside a frame
  uint64_t truncated_at_offset = 0;
  std::vector<LogCorruption> corruptions;  // the first kMaxReported
  uint64_t corruptions_total = 0;

  static constexpr size_t kMaxReported = 100;
  // Every byte of the file belongs to a valid frame (a missing end frame or
  // a cut last frame is not damage: the writer was stopped).
  bool intact() const { return corruptions_total == 0; }
};

// Reads the whole file. An Error only when it is not a log at all (cannot be
// opened, bad magic or version, no readable header); damage after the header
// is reported in the summary.
Expected<LogSummary> scan_log(const std::string& path);

nlohmann::json log_summary_to_json(const LogSummary& summary);
// A few human-readable lines: file, status, then one line per stream.
std::string format_log_summary(const LogSummary& summary);

}  // namespace grounded
