// Flow monitor (coupling/monitors/flow.hpp): in a slot at steady state the outflow equals the
// inflow (mass conservation) and the pressure drop is positive and matches the slot law to the
// order of the lattice error.
#include <doctest/doctest.h>

#include <cmath>

#include "coupling/fluid_run.hpp"
#include "coupling/geometry.hpp"
#include "coupling/monitors/flow.hpp"

using namespace proppant;

TEST_CASE("flow monitor: steady slot flow, outflow = inflow, pressure drop near the plane Poiseuille value") {
  Scene s;
  const double dx = 1e-3, L = 0.03, e = 0.006, H = 0.008;
  s.grid = geom::planar_slot(L, H, e, dx);
  s.voxel_size = dx;
  s.inlets.push_back({"in", 0.01, "plug", 0.0});
  s.outlets.push_back({"out", 0.0});
  s.fluid.power_law = false;
  s.fluid.viscosity = 0.05;
  s.lattice.collision = "trt";
  const Units u(dx, 5e-4, 1000);
  lbm::Solver<double> solver(s.grid, fluid_config(s, u));
  apply_boundaries(solver, s, u, 1.0);
  solver.initialize_uniform();
  solver.run(6000);
  const monitors::FlowMonitor fm(s.grid, 1, 1);
  const auto f = fm.sample(solver, u);
  REQUIRE(f.inflow.size() == 1);
  REQUIRE(f.outflow.size() == 1);
  const double q = 0.01 * e * H;
  CHECK(f.inflow[0] == doctest::Approx(q).epsilon(0.02));
  CHECK(f.outflow[0] == doctest::Approx(f.inflow[0]).epsilon(1e-3));
  // Plane Poiseuille between the two walls e apart (the H walls add friction, so the lattice drop
  // is larger): dp = 12 mu v L / e^2 over the length between the patch cells' neighbours.
  const double dp_slot = 12 * 0.05 * 0.01 * (L - dx) / (e * e);
  CHECK(f.pressure_drop > dp_slot);
  CHECK(f.pressure_drop < 3 * dp_slot);
}
