#pragma once
// One coupled step as the driver sees it: the exchange, the DEM sub-steps and one LBM step
// (none once the fluid is frozen), through the coupler of coupling/exchange/coupler.hpp. The
// driver keeps the wall time; the DEM part comes from the DEM's phase clocks when profiling.
#include <chrono>
#include <span>
#include <string>

#include "coupling/exchange/coupler.hpp"

namespace proppant::driver {

struct StepTimes {
  double total = 0;  // s of wall time in step(), accumulated
};

template <class Real>
class CoupledStepper {
 public:
  CoupledStepper(lbm::Solver<Real>& solver, dem::DemSystem& dem, const Units& u,
                 const coupling::exchange::CouplerConfig& cfg)
      : coupler_(solver, dem, u, cfg), two_way_(cfg.mode == coupling::exchange::CouplingMode::TwoWay) {}
  void step() {
    const auto t0 = std::chrono::steady_clock::now();
    coupler_.step();
    times_.total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  bool fluid_frozen() const { return !two_way_; }
  std::string description() const {
    return two_way_ ? "two-way coupled (coupling/exchange FluidParticleCoupler)"
                    : "one-way coupled, fluid frozen (coupling/exchange FluidParticleCoupler)";
  }
  // Per fluid cell (solver order), unfloored, after the last deposition.
  std::span<const double> solid_fraction() const { return coupler_.solid_fraction(); }
  const coupling::exchange::FluidParticleCoupler<Real>& coupler() const { return coupler_; }
  // Stencils and solid fraction at the particles' current positions (and eps to the solver,
  // two-way): what a restart recomputes before its first step, to check against the checkpoint.
  void refresh_solid_fraction() { coupler_.refresh_solid_fraction(); }
  const StepTimes& times() const { return times_; }

 private:
  coupling::exchange::FluidParticleCoupler<Real> coupler_;
  bool two_way_;
  StepTimes times_;
};

}  // namespace proppant::driver
