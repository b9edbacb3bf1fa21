#pragma once
// PhaseProfile: wall time of the phases of DemSystem::run, per thread, when DemConfig::profile
// is set (`proppant bench dem --profile`). Its purpose is to show where a 2-thread run loses
// against twice the 1-thread speed: work per thread (drift, forces), time waiting at the two
// barriers of a step, and the serial work between parallel regions (rebuilds, insertion).
// Off by default: then no clock is read.
#include <chrono>
#include <cstdint>
#include <vector>

namespace proppant::dem {

struct PhaseProfile {
  struct alignas(64) Thread {  // one cache line each: the threads write their own only
    double drift = 0, drift_wait = 0, force = 0, force_wait = 0;  // s
    std::uint64_t chunks = 0;  // chunks taken (drift + force)
  };
  std::vector<Thread> threads;
  double region = 0;         // s inside the step loop's parallel regions (entry to exit)
  double rebuild = 0;        // s in list rebuilds (serial parts and their own parallel loops)
  double rebuild_lists = 0;  // s of `rebuild` building the pair and wall lists (parallel loops)
  double other_serial = 0;   // s of insertion and bookkeeping between regions
  std::uint64_t regions = 0, serial_steps = 0;

  void reset(int nthreads) { *this = PhaseProfile{}; threads.resize(nthreads); }
  static double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }
  // lap(x): adds the time since the previous lap (or construction) to x; nothing when off.
  class Lap {
   public:
    explicit Lap(bool on) : on_(on), t_(on ? now() : 0) {}
    void operator()(double& into) {
      if (!on_) return;
      const double t = now();
      into += t - t_;
      t_ = t;
    }

   private:
    bool on_;
    double t_;
  };
};

}  // namespace proppant::dem
