#include "hal/session/trial_rate.h"

#include <algorithm>

namespace grounded::hal {

TrialRate::TrialRate(int workers) : workers_(std::max(1, workers)) {}

void TrialRate::finished(std::int64_t trials_done, double wall_s) {
  done_ = trials_done;
  wall_ = wall_s;
  if (!round_done_ && done_ >= workers_) {
    round_done_ = done_;
    round_wall_ = wall_;
  }
}

double TrialRate::per_second() const {
  if (steady()) return double(done_ - *round_done_) / (wall_ - round_wall_);
  return wall_ > 0 ? double(done_) / wall_ : 0.0;
}

std::optional<double> TrialRate::seconds_left(std::int64_t trials_total) const {
  if (!steady()) return std::nullopt;
  return double(std::max<std::int64_t>(0, trials_total - done_)) / per_second();
}

}  // namespace grounded::hal
