#pragma once
// YieldBarrier: the barrier of DemSystem's step loop (two per step). Waiting threads poll a
// phase counter and call sched_yield between polls, as MPI's mpi_yield_when_idle does, instead
// of sleeping in the kernel as libgomp's passive barrier does (OMP_WAIT_POLICY=passive).
// Why: on a 2-vCPU virtual machine a thread asleep in a futex is woken through the hypervisor,
// which costs tens to hundreds of microseconds per barrier, against a step of about a
// millisecond; a yielding thread sees the release within a poll, and still hands its CPU to
// any other runnable process while it waits (a pure spin would steal it). docs/dem.md gives
// the measurements.
//
// Sense by phase: a thread reads the phase, arrives (acq_rel increment); the last arrival
// resets the count and publishes phase + 1 (release); the others wait for it (acquire). All
// writes before the barrier in any thread are visible after it in every thread.
#include <atomic>
#include <sched.h>

namespace proppant::dem {

class YieldBarrier {
 public:
  explicit YieldBarrier(int threads = 1) : threads_(threads) {}
  void reset(int threads) {
    threads_ = threads;
    count_.store(0, std::memory_order_relaxed);
  }
  int threads() const { return threads_; }

  void wait() {
    if (threads_ <= 1) return;
    const unsigned phase = phase_.load(std::memory_order_relaxed);
    if (count_.fetch_add(1, std::memory_order_acq_rel) == threads_ - 1) {
      count_.store(0, std::memory_order_relaxed);
      phase_.store(phase + 1, std::memory_order_release);
      return;
    }
    // A short pure spin catches a partner that is a few microseconds behind without a
    // system call; past that, yield on every poll.
    for (int spin = 0; phase_.load(std::memory_order_acquire) == phase; ++spin)
      if (spin >= kSpins) sched_yield();
  }

 private:
  static constexpr int kSpins = 200;
  alignas(64) std::atomic<int> count_{0};
  alignas(64) std::atomic<unsigned> phase_{0};
  int threads_;
};

}  // namespace proppant::dem
