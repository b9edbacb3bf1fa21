#include "coupling/monitors/equilibrium.hpp"

#include <stdexcept>
#include <string>

namespace proppant::monitors {

void Equilibrium::add(double t, double h) {
  t_.push_back(t);
  h_.push_back(h);
  if (t_eq_) return;
  // Test each candidate t0 whose window has been covered by the samples seen.
  for (; next_ < t_.size() && t_[next_] + window_ <= t + 1e-12; ++next_) {
    const double h0 = h_[next_];
    if (h0 < floor_ || h0 <= 0) continue;
    bool flat = true;
    for (std::size_t j = next_; j < t_.size() && t_[j] <= t_[next_] + window_ + 1e-12; ++j)
      flat &= h_[j] <= (1 + tol_) * h0;
    if (flat) {
      t_eq_ = t_[next_];
      return;
    }
  }
}

void Equilibrium::restore(State st) {
  if (st.t.size() != st.h.size() || st.next > st.t.size())
    throw std::runtime_error("equilibrium monitor state: " + std::to_string(st.t.size()) + " times, " +
                             std::to_string(st.h.size()) + " heights, next " + std::to_string(st.next));
  t_ = std::move(st.t);
  h_ = std::move(st.h);
  next_ = std::size_t(st.next);
  t_eq_.reset();
  if (st.t_eq >= 0) t_eq_ = st.t_eq;
}

}  // namespace proppant::monitors
