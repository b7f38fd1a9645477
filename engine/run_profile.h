// A run's profile as a table a person reads: where the wall time went, node by node, and how much
// of it was CPU (the rest is waiting: a session for its trial workers, a node for a file). Read
// from a results.json's provenance, so it serves a run that just ended (`grounded run --profile`)
// and any earlier one (`grounded profile RUN`).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace grounded {

// The table of results.json `results` (its provenance: wall_s, sim_s, threads, node_time and, from
// runs of this version on, cpu_s, and each node's cpu_seconds where the run had --profile). Nodes in order of wall time, the
// longest first; those under `min_seconds` are counted in one line. Throws std::invalid_argument
// naming what is missing when the object has no provenance.node_time.
std::string format_profile(const nlohmann::json& results, double min_seconds = 0.05);

}  // namespace grounded
