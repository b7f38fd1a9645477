// How fast a session's trials finish, for the "time left" it shows (display only: wall time,
// never in results).
//
// The rate over the whole run says little early on: the first trials carry the workers' start-up
// (processes, worlds, the first set-up), and `workers` processes finish their trials nearly
// together, so that one trial in comes after a long wait and the next right after it. After the
// first trial of the full chapter-5 study that rate promised 8 167 s; the run took 2 544. So the
// rate here counts from the moment the first round of trials (one per worker) was done, and is
// known once another whole round has been: until then there is no time left to show.
#pragma once
#include <cstdint>
#include <optional>

namespace grounded::hal {

class TrialRate {
 public:
  explicit TrialRate(int workers);  // < 1: 1
  // After every finished trial: how many are done, at which wall-clock second of the run.
  void finished(std::int64_t trials_done, double wall_s);
  // Trials a second: from the first round on once a round has passed since, else over the run so
  // far (0 before the first).
  double per_second() const;
  // Seconds until `trials_total` are done; nullopt until the rate is known.
  std::optional<double> seconds_left(std::int64_t trials_total) const;
  // The number of trials done from which seconds_left is known (as far as is known now).
  std::int64_t known_from() const { return (round_done_ ? *round_done_ : workers_) + workers_; }

 private:
  std::int64_t workers_;
  std::int64_t done_ = 0;
  double wall_ = 0;
  std::optional<std::int64_t> round_done_;  // trials done when the first round was
  double round_wall_ = 0;
  bool steady() const { return round_done_ && done_ - *round_done_ >= workers_ && wall_ > round_wall_; }
};

}  // namespace grounded::hal
