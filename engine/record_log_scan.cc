#include "engine/record_log_scan.h"

#include <algorithm>
#include <map>
#include <sstream>

#include "engine/record_log.h"

namespace grounded {
namespace {

// The header's description of stream i, by the convention in record_log.h.
void name_stream(const nlohmann::json& header, LogStreamSummary& s) {
  const auto streams = header.find("streams");
  if (streams == header.end() || !streams->is_array() || s.stream >= streams->size()) return;
  const auto& entry = (*streams)[s.stream];
  if (!entry.is_object()) return;
  if (auto name = entry.find("name"); name != entry.end() && name->is_string()) s.name = *name;
  if (auto type = entry.find("type"); type != entry.end() && type->is_string())
    s.declared_type = *type;
}

void count(LogSummary& summary, std::map<uint32_t, LogStreamSummary>& streams,
           const LogRecord& record) {
  auto [it, fresh] = streams.try_emplace(record.stream);
  LogStreamSummary& s = it->second;
  if (fresh) {
    s.stream = record.stream;
    s.first_ns = record.timestamp_ns;
    name_stream(summary.header, s);
  } else if (record.timestamp_ns < s.last_ns) {
    ++s.backwards;
  }
  s.last_ns = record.timestamp_ns;
  if (std::find(s.types.begin(), s.types.end(), record.type) == s.types.end())
    s.types.push_back(record.type);
  ++s.records;
  s.payload_bytes += record.payload.size();

  ++summary.records;
  summary.payload_bytes += record.payload.size();
  if (!summary.first_ns || record.timestamp_ns < *summary.first_ns)
    summary.first_ns = record.timestamp_ns;
  if (!summary.last_ns || record.timestamp_ns > *summary.last_ns)
    summary.last_ns = record.timestamp_ns;
}

std::string seconds(int64_t ns) {
  std::ostringstream out;
  out.precision(9);
  out << std::fixed << static_cast<double>(ns) * 1e-9 << " s";
  return out.str();
}

}  // namespace

Expected<LogSummary> scan_log(const std::string& path) {
  auto reader = LogReader::open(path);
  if (!reader) return reader.error();
  LogSummary summary;
  summary.path = path;
  summary.file_bytes = reader->file_size();
  summary.format_version = reader->format_version();
  summary.header = reader->header();
  std::map<uint32_t, LogStreamSummary> streams;
  for (;;) {
    auto record = reader->next();
    if (record) {
      if (!*record) break;
      count(summary, streams, **record);
      continue;
    }
    LogCorruption bad;
    bad.offset = reader->error_offset();
    bad.message = record.error().to_string();
    auto resumed = reader->resync();
    if (!resumed) return resumed.error();  // an I/O error, not damage
    bad.resumed_at = *resumed;
    ++summary.corruptions_total;
    if (summary.corruptions.size() < LogSummary::kMaxReported)
      summary.corruptions.push_back(std::move(bad));
  }
  summary.complete = reader->complete();
  summary.truncated = reader->truncated();
  summary.truncated_at_offset = reader->truncated_at_offset();
  for (auto& [index, s] : streams) summary.streams.push_back(std::move(s));
  return summary;
}

nlohmann::json log_summary_to_json(const LogSummary& summary) {
  nlohmann::json out = {{"path", summary.path},
                        {"file_bytes", summary.file_bytes},
                        {"format_version", summary.format_version},
                        {"records", summary.records},
                        {"payload_bytes", summary.payload_bytes},
                        {"complete", summary.complete},
                        {"truncated", summary.truncated},
                        {"intact", summary.intact()},
                        {"corruptions_total", summary.corruptions_total}};
  out["first_ns"] = summary.first_ns ? nlohmann::json(*summary.first_ns) : nlohmann::json();
  out["last_ns"] = summary.last_ns ? nlohmann::json(*summary.last_ns) : nlohmann::json();
  if (summary.truncated) out["truncated_at_offset"] = summary.truncated_at_offset;
  out["streams"] = nlohmann::json::array();
  for (const auto& s : summary.streams) {
    out["streams"].push_back({{"stream", s.stream},
                              {"name", s.name},
                              {"declared_type", s.declared_type},
                              {"types", s.types},
                              {"records", s.records},
                              {"payload_bytes", s.payload_bytes},
                              {"first_ns", s.first_ns},
                              {"last_ns", s.last_ns},
                              {"backwards", s.backwards}});
  }
  out["corruptions"] = nlohmann::json::array();
  for (const auto& c : summary.corruptions) {
    out["corruptions"].push_back(
        {{"offset", c.offset},
         {"message", c.message},
         {"resumed_at", c.resumed_at ? nlohmann::json(*c.resumed_at) : nlohmann::json()}});
  }
  return out;
}

std::string format_log_summary(const LogSummary& summary) {
  std::ostringstream out;
  out << summary.path << ": grounded log, format " << summary.format_version << ", "
      << summary.file_bytes << " bytes, " << summary.records << " records, "
      << summary.payload_bytes << " payload bytes\n";
  if (summary.first_ns)
    out << "time: " << seconds(*summary.first_ns) << " .. " << seconds(*summary.last_ns) << "\n";
  out << "status: ";
  if (summary.complete && summary.intact()) {
    out << "complete";
  } else {
    out << (summary.complete ? "closed by the writer" : "not closed by the writer");
    if (summary.truncated)
      out << ", cut inside the frame at byte offset " << summary.truncated_at_offset;
    if (!summary.intact()) out << ", " << summary.corruptions_total << " corrupt stretch(es)";
  }
  out << "\n";
  for (const auto& s : summary.streams) {
    out << "stream " << s.stream;
    if (!s.name.empty()) out << " '" << s.name << "'";
    out << ":";
    for (size_t i = 0; i < s.types.size(); ++i) out << (i ? ", " : " ") << s.types[i];
    out << ", " << s.records << " records, " << s.payload_bytes << " bytes, "
        << seconds(s.first_ns) << " .. " << seconds(s.last_ns);
    if (s.backwards) out << ", " << s.backwards << " timestamp(s) going backwards";
    out << "\n";
  }
  for (const auto& c : summary.corruptions) {
    out << c.message;
    if (c.resumed_at)
      out << " (resumed at byte offset " << *c.resumed_at << ")";
    else
      out << " (no valid frame after it)";
    out << "\n";
  }
  if (summary.corruptions_total > summary.corruptions.size())
    out << "... and " << summary.corruptions_total - summary.corruptions.size()
        << " more corrupt stretches\n";
  return out.str();
}

}  // namespace grounded
