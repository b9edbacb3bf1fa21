#pragma once
// YieldBarrier: the barrier of DemSystem's step loop (two per step). A waiting thread polls a
// phase counter: a short pure spin, then sched_yield between polls, as MPI's
// mpi_yield_when_idle does, and after kYieldFor of that it sleeps in the kernel (futex) until
// the last arrival wakes it. Why each stage (measurements in docs/journal/dem-throughput.md):
// - a thread asleep in a futex is woken through the hypervisor on this project's 2-vCPU
//   machines, ~85 us per wake against a step of about a millisecond, so the usual case (the
//   partner a few microseconds behind) must not sleep: libgomp's passive barrier sleeps at once;
// - a yielding thread still burns its session's CPU share: the kernel shares the CPUs between
//   sessions (autogroups) and sched_yield only lets threads of the same session run, so while
//   another session keeps a CPU busy and the partner waits for its turn (milliseconds), a
//   yielding waiter takes the very CPU time the partner lacks; past kYieldFor it sleeps.
//
// Sense by phase: a thread reads the phase, arrives (acq_rel increment); the last arrival
// resets the count and publishes phase + 1 (release), then wakes sleepers if any; the others
// wait for it (acquire). All writes before the barrier in any thread are visible after it in
// every thread. No lost wake-up: a sleeper announces itself (sleepers_, seq_cst) before its
// last check of the phase, the releaser publishes the phase (seq_cst) before reading
// sleepers_, and the futex sleeps only while the phase still has the old value.
#include <atomic>
#include <chrono>
#include <climits>
#include <sched.h>
#ifdef __linux__
#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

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
      phase_.store(phase + 1, std::memory_order_seq_cst);
      if (sleepers_.load(std::memory_order_seq_cst) > 0) wake_all();
      return;
    }
    for (int spin = 0; spin < kSpins; ++spin)
      if (phase_.load(std::memory_order_acquire) != phase) return;
    const auto start = std::chrono::steady_clock::now();
    while (phase_.load(std::memory_order_acquire) == phase) {
      if (std::chrono::steady_clock::now() - start < kYieldFor) {
        sched_yield();
        continue;
      }
      sleepers_.fetch_add(1, std::memory_order_seq_cst);
      if (phase_.load(std::memory_order_seq_cst) == phase) sleep_while(phase);
      sleepers_.fetch_sub(1, std::memory_order_relaxed);
    }
  }

 private:
  static constexpr int kSpins = 200;
  // Longer than the usual wait on an idle machine (at most about one chunk, ~50-100 us), far
  // shorter than a scheduler slice (milliseconds).
  static constexpr std::chrono::microseconds kYieldFor{300};

#ifdef __linux__
  void sleep_while(unsigned phase) {
    // Returns at once if the phase already moved on (the kernel compares it atomically).
    syscall(SYS_futex, reinterpret_cast<unsigned*>(&phase_), FUTEX_WAIT_PRIVATE, phase, nullptr,
            nullptr, 0);
  }
  void wake_all() {
    syscall(SYS_futex, reinterpret_cast<unsigned*>(&phase_), FUTEX_WAKE_PRIVATE, INT_MAX,
            nullptr, nullptr, 0);
  }
#else
  void sleep_while(unsigned) { sched_yield(); }  // no futex: keep yielding
  void wake_all() {}
#endif

  alignas(64) std::atomic<int> count_{0};
  alignas(64) std::atomic<unsigned> phase_{0};
  std::atomic<int> sleepers_{0};
  int threads_;
};

static_assert(sizeof(std::atomic<unsigned>) == sizeof(unsigned));

}  // namespace proppant::dem
