#include "engine/run_profile.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace grounded {

namespace {

using nlohmann::json;

std::string printf_string(const char* format, auto... args) {
  std::string out(std::size_t(std::max(0, std::snprintf(nullptr, 0, format, args...))), '\0');
  std::snprintf(out.data(), out.size() + 1, format, args...);  // writes the terminator into size()
  return out;
}

double number(const json& j, const char* key, double fallback = -1.0) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : fallback;
}

struct Row {
  std::string id;
  double calls = 0, wall = 0, cpu = -1;  // cpu < 0: not recorded (a run of an earlier version)
};

}  // namespace

std::string format_profile(const json& results, double min_seconds) {
  if (!results.is_object() || !results.contains("provenance") || !results["provenance"].is_object())
    throw std::invalid_argument("no 'provenance' object: not a grounded results.json");
  const json& p = results["provenance"];
  if (!p.contains("node_time") || !p["node_time"].is_object())
    throw std::invalid_argument("provenance has no 'node_time' object");

  std::vector<Row> rows;
  for (const auto& [id, t] : p["node_time"].items())
    if (t.is_object()) rows.push_back({id, number(t, "calls", 0), number(t, "seconds", 0), number(t, "cpu_seconds")});
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.wall != b.wall ? a.wall > b.wall : a.id < b.id; });

  const double wall = number(p, "wall_s"), sim = number(p, "sim_s");
  std::string out = "profile of " + results.value("graph", std::string("?"));
  if (wall > 0) out += printf_string(": %.1f s wall", wall);
  if (sim > 0) out += printf_string(", %.1f s simulated (%.1fx real time)", sim, wall > 0 ? sim / wall : 0.0);
  if (p.contains("threads") && p["threads"].is_number()) out += ", " + std::to_string(p["threads"].get<int>()) + " thread(s)";
  out += "\n";
  if (p.contains("cpu_s") && p["cpu_s"].is_object()) {
    const double self = number(p["cpu_s"], "graph_process", 0), workers = number(p["cpu_s"], "workers", 0);
    out += printf_string("CPU: %.1f s in the graph's process, %.1f s in trial workers", self, workers);
    if (wall > 0) out += printf_string(" (%.2f cores busy on average)", (self + workers) / wall);
    out += "\n";
  }
  size_t width = 4;
  for (const Row& r : rows) width = std::max(width, r.id.size());
  out += printf_string("%-*s %10s %10s %7s %10s %8s\n", int(width), "node", "calls", "wall s", "of run", "CPU s", "CPU/wall");
  int small = 0;
  double small_s = 0;
  for (const Row& r : rows) {
    if (r.wall < min_seconds) {
      ++small;
      small_s += r.wall;
      continue;
    }
    out += printf_string("%-*s %10.0f %10.1f", int(width), r.id.c_str(), r.calls, r.wall);
    out += wall > 0 ? printf_string(" %6.1f%%", 100.0 * r.wall / wall) : printf_string(" %7s", "-");
    if (r.cpu >= 0) out += printf_string(" %10.1f %7.0f%%\n", r.cpu, r.wall > 0 ? 100.0 * r.cpu / r.wall : 0.0);
    else out += printf_string(" %10s %8s\n", "-", "-");
  }
  if (small) out += printf_string("(%d more node(s) under %.2f s: %.2f s together)\n", small, min_seconds, small_s);
  if (!rows.empty() && std::none_of(rows.begin(), rows.end(), [](const Row& r) { return r.cpu >= 0; }))
    out += "CPU per node is measured by grounded run --profile.\n";
  if (rows.size() > 1)
    out += "Nodes run side by side on the run's threads, so their wall times can add up to more than the run's.\n";
  return out;
}

}  // namespace grounded
