#pragma once
// When a run writes a checkpoint (docs/robustness.md "Checkpoint and restart"): every
// run.checkpoint_interval simulated seconds (a whole number of LBM steps), every
// --checkpoint-every wall seconds, at the last step of a run that checkpoints at all, and at the
// step a SIGINT/SIGTERM arrived in. The fluid-only and the coupled run share it, so both save at
// the same steps for the same settings.
#include <algorithm>
#include <cmath>

namespace proppant::checkpoint {

class Schedule {
 public:
  // interval_s: simulated seconds between checkpoints (0 = none); dt: the LBM step; wall_s: wall
  // seconds between checkpoints (0 = none); last_step: the run's final step; wall_now: the clock.
  Schedule(double interval_s, double dt, double wall_s, long long last_step, double wall_now)
      : every_(interval_s > 0 ? std::max(1LL, std::llround(interval_s / dt)) : 0),
        wall_s_(wall_s),
        last_step_(last_step),
        last_wall_(wall_now) {}

  bool enabled() const { return every_ > 0 || wall_s_ > 0; }
  // Whether step `step` (just completed at wall time wall_now) ends with a checkpoint.
  bool due(long long step, double wall_now, bool stop_requested) const {
    return stop_requested || (every_ && step % every_ == 0) || (wall_s_ > 0 && wall_now - last_wall_ >= wall_s_) ||
           (enabled() && step == last_step_);
  }
  // The wall-clock interval counts from the last checkpoint written.
  void written(double wall_now) { last_wall_ = wall_now; }

 private:
  long long every_;
  double wall_s_;
  long long last_step_;
  double last_wall_;
};

}  // namespace proppant::checkpoint
