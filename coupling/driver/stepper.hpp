#pragma once
// One coupled step as the driver sees it: advance the LBM by one step and the DEM by its
// sub-steps, exchanging what the mode asks for. The driver holds a Stepper and never knows
// which one; the choice is made once at assembly.
//
// FluidBesideGrains is the stepper used while this build has no fluid-particle exchange: the
// fluid and the grains advance side by side and do NOT act on each other (grains feel gravity,
// contacts and walls only). The run says so on its first line; it is not a coupled run.
#include <chrono>
#include <span>
#include <string>
#include <vector>

#include "dem/system.hpp"
#include "lbm/solver.hpp"

namespace proppant::driver {

// Whether this build has the fluid-particle exchange (coupling/exchange). Without it the only
// stepper is FluidBesideGrains and `proppant run` asks for --uncoupled.
inline constexpr bool kExchangeAvailable = false;

// Wall time of the steps, accumulated (s). `total` always; the parts where the stepper can
// time them apart (the driver fills the DEM part from the DEM's phase clocks otherwise).
struct StepTimes {
  double total = 0, lbm = 0, dem = 0, coupling = 0;
};

template <class Real>
class Stepper {
 public:
  virtual ~Stepper() = default;
  virtual void step() = 0;
  // True when the fluid acts on the grains (drag, pressure gradient).
  virtual bool coupled() const = 0;
  virtual std::string description() const = 0;
  // Solid fraction per fluid cell (solver order), empty if the stepper computes none.
  virtual std::span<const double> solid_fraction() const { return {}; }
  // One-way mode: stop advancing the fluid (its converged field stays fixed).
  void freeze_fluid() { frozen_ = true; }
  bool fluid_frozen() const { return frozen_; }
  const StepTimes& times() const { return times_; }

 protected:
  static double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }
  bool frozen_ = false;
  StepTimes times_;
};

template <class Real>
class FluidBesideGrains final : public Stepper<Real> {
 public:
  FluidBesideGrains(lbm::Solver<Real>& solver, dem::DemSystem& dem, int substeps)
      : solver_(solver), dem_(dem), substeps_(substeps) {}
  void step() override {
    const double t0 = this->now();
    dem_.run(std::uint64_t(substeps_));
    const double t1 = this->now();
    if (!this->frozen_) solver_.step();
    const double t2 = this->now();
    this->times_.dem += t1 - t0;
    this->times_.lbm += t2 - t1;
    this->times_.total += t2 - t0;
  }
  bool coupled() const override { return false; }
  std::string description() const override {
    return "UNCOUPLED: this build has no fluid-particle exchange; the grains feel gravity, contacts "
           "and walls only, and the fluid does not see them";
  }

 private:
  lbm::Solver<Real>& solver_;
  dem::DemSystem& dem_;
  int substeps_;
};

}  // namespace proppant::driver
