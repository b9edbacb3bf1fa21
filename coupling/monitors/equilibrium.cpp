#include "coupling/monitors/equilibrium.hpp"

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

}  // namespace proppant::monitors
