#pragma once
// Fluid monitors: volume flow through each inlet and outlet (the solver's boundary fluxes) and
// the pressure drop = mean gauge pressure in the fluid cells next to the inlets minus that next
// to the outlets (the same definition as the fluid-only run, coupling/fluid_run).
#include <vector>

#include "coupling/driver/patches.hpp"
#include "coupling/units.hpp"
#include "lbm/solver.hpp"

namespace proppant::monitors {

struct FlowSample {
  std::vector<double> inflow, outflow;  // m^3/s per inlet / outlet
  std::vector<double> p_in, p_out;      // Pa, mean gauge pressure next to each patch
  double pressure_drop = 0;             // Pa
};

class FlowMonitor {
 public:
  FlowMonitor(const lbm::LabelGrid& g, int inlets, int outlets);
  template <class Real>
  FlowSample sample(const lbm::Solver<Real>& solver, const Units& u) const;

 private:
  std::vector<driver::Patch> in_, out_;
};

}  // namespace proppant::monitors
