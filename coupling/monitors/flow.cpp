#include "coupling/monitors/flow.hpp"

namespace proppant::monitors {

FlowMonitor::FlowMonitor(const lbm::LabelGrid& g, int inlets, int outlets) {
  for (int k = 0; k < inlets; ++k) in_.push_back(driver::find_patch(g, lbm::inlet_label(k)));
  for (int k = 0; k < outlets; ++k) out_.push_back(driver::find_patch(g, lbm::outlet_label(k)));
}

template <class Real>
FlowSample FlowMonitor::sample(const lbm::Solver<Real>& solver, const Units& u) const {
  const double flow_si = u.dx() * u.dx() * u.dx() / u.dt();
  auto mean_p = [&](const driver::Patch& p) {
    double s = 0;
    for (std::size_t gi : p.fluid_neighbours)
      s += u.gauge_pressure_from_density(solver.cell_state(std::size_t(solver.cell_of(gi))).rho);
    return p.fluid_neighbours.empty() ? 0.0 : s / double(p.fluid_neighbours.size());
  };
  FlowSample f;
  double pin = 0, pout = 0;
  for (std::size_t k = 0; k < in_.size(); ++k) {
    f.inflow.push_back(-solver.inlet_flux(int(k)) * flow_si);
    f.p_in.push_back(mean_p(in_[k]));
    pin += f.p_in.back() / double(in_.size());
  }
  for (std::size_t k = 0; k < out_.size(); ++k) {
    f.outflow.push_back(solver.outlet_flux(int(k)) * flow_si);
    f.p_out.push_back(mean_p(out_[k]));
    pout += f.p_out.back() / double(out_.size());
  }
  f.pressure_drop = pin - pout;
  return f;
}

template FlowSample FlowMonitor::sample(const lbm::Solver<double>&, const Units&) const;
template FlowSample FlowMonitor::sample(const lbm::Solver<float>&, const Units&) const;

}  // namespace proppant::monitors
