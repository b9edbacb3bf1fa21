#pragma once
// Buffers that keep their memory across neighbour-list rebuilds. Why: on this project's virtual
// machines a first touch of a fresh page costs ~14 us (measured, docs/journal/dem-throughput.md), and a
// rebuild that reallocates its lists, history and particle arrays touches ~180 fresh pages
// (2-3 ms per rebuild, ~25 % of it); a munmap with two threads running also costs a TLB
// shootdown on the other CPU. So growing buffers grow with headroom and are never freed.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace proppant::dem {

// Capacity for n elements, with 25 % headroom when it has to grow (assign/resize to exactly n
// would reallocate at every rebuild of a slowly growing list).
template <class T>
void reserve_headroom(std::vector<T>& v, std::size_t n) {
  if (n > v.capacity()) v.reserve(n + n / 4);
}

// a = a[order] through a reusable byte buffer (trivially copyable T): no allocation once the
// buffer and `a` have their size.
template <class T>
void gather_in_place(std::vector<T>& a, const std::vector<std::uint32_t>& order,
                     std::vector<unsigned char>& scratch) {
  if (a.empty()) return;  // an array not in use (e.g. no external forces)
  const std::size_t n = order.size();
  reserve_headroom(scratch, n * sizeof(T));
  scratch.resize(std::max(scratch.size(), n * sizeof(T)));
  T* b = reinterpret_cast<T*>(scratch.data());
  for (std::size_t k = 0; k < n; ++k) b[k] = a[order[k]];
  a.resize(n);
  std::memcpy(a.data(), b, n * sizeof(T));
}

}  // namespace proppant::dem
