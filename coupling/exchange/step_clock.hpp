#pragma once
// Wall-clock laps of the coupled step (CouplerTimes): a lap adds the time since the last mark
// to one of the parts and moves the mark.
#include <chrono>

namespace proppant::coupling::exchange {

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct StepClock {
  std::chrono::steady_clock::time_point mark = std::chrono::steady_clock::now();
  void restart() { mark = std::chrono::steady_clock::now(); }
  void lap(double& into) {
    const auto now = std::chrono::steady_clock::now();
    into += std::chrono::duration<double>(now - mark).count();
    mark = now;
  }
};

}  // namespace proppant::coupling::exchange
