#pragma once
// Equilibrium time of a dune (docs/physics.md section 7; docs/coupled-run.md "Equilibrium time"):
// the first monitor time t0 with h_max(t0) >= h_floor after which the maximum grows by less than
// rel_tol * h_max(t0) during the following `window` seconds (every sample in [t0, t0 + window]
// stays below (1 + rel_tol) h_max(t0)). Known only once a full window after t0 has been seen;
// before that time() is empty ("not reached").
#include <cstdint>
#include <optional>
#include <vector>

namespace proppant::monitors {

class Equilibrium {
 public:
  Equilibrium(double window, double rel_tol, double h_floor)
      : window_(window), tol_(rel_tol), floor_(h_floor) {}
  void add(double t, double h_max);
  std::optional<double> time() const { return t_eq_; }
  double window() const { return window_; }
  double rel_tol() const { return tol_; }

  // The accumulated samples and search position, for checkpoints (docs/robustness.md): an
  // Equilibrium restored from state() continues exactly as the saved one would have.
  struct State {
    std::vector<double> t, h;
    std::uint64_t next = 0;
    double t_eq = -1;  // < 0: not reached
  };
  State state() const { return {t_, h_, next_, t_eq_ ? *t_eq_ : -1.0}; }
  void restore(State st);

 private:
  double window_, tol_, floor_;
  std::vector<double> t_, h_;
  std::size_t next_ = 0;  // first candidate t0 not yet ruled out
  std::optional<double> t_eq_;
};

}  // namespace proppant::monitors
