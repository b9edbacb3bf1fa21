#pragma once
// ChunkQueue: the chunks of one phase of DemSystem's step loop, handed out to the threads.
// Thread t first takes the chunks of its home range (the t-th contiguous share, the same in
// every phase and step), in order, then helps with the chunks the others have not started.
// Why: a thread descheduled by the OS still holds up only the chunk it is in (as with one
// shared counter), but when no thread falls behind every chunk stays with the same thread, so
// the particle data it wrote in one phase is still in its own cache in the next, instead of
// being fetched from the other core's (a shared counter gave chunk c to either thread at
// random; docs/journal/dem-throughput.md). Which thread computes a chunk never changes the results.
#include <atomic>
#include <memory>

namespace proppant::dem {

class ChunkQueue {
 public:
  explicit ChunkQueue(int max_threads) : slots_(new Slot[max_threads]), max_(max_threads) {}

  // Call with no thread taking chunks (between barriers).
  void reset(int chunks, int threads) {
    threads_ = threads < max_ ? threads : max_;
    for (int t = 0; t < threads_; ++t) {
      slots_[t].next.store(chunks * t / threads_, std::memory_order_relaxed);
      slots_[t].end = chunks * (t + 1) / threads_;
    }
  }

  // The next chunk for thread tid, or -1 when every chunk of the phase is taken.
  int take(int tid) {
    for (int k = 0; k < threads_; ++k) {
      Slot& s = slots_[(tid + k) % threads_];
      if (s.next.load(std::memory_order_relaxed) >= s.end) continue;
      const int c = s.next.fetch_add(1, std::memory_order_relaxed);
      if (c < s.end) return c;
    }
    return -1;
  }

 private:
  struct alignas(64) Slot {
    std::atomic<int> next{0};
    int end = 0;
  };
  std::unique_ptr<Slot[]> slots_;
  int max_, threads_ = 1;
};

}  // namespace proppant::dem
