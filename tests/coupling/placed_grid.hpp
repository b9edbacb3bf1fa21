#pragma once
// A labelled grid with the fluid graph and the fluid-cell map the exchange builds on it: what the
// exchange tests place particles in.
#include <numbers>
#include <span>
#include <utility>
#include <vector>

#include "coupling/exchange/kernel.hpp"
#include "coupling/exchange/separable.hpp"
#include "lbm/fluid_graph.hpp"
#include "lbm/labels.hpp"

namespace exchange_test {

struct Placed {
  proppant::lbm::LabelGrid grid;
  proppant::lbm::FluidGraph graph;
  proppant::coupling::exchange::FluidCells fc;
};

inline Placed place(proppant::lbm::LabelGrid g) {
  Placed p{std::move(g), {}, {}};
  p.graph = proppant::lbm::build_fluid_graph(p.grid);
  p.fc = proppant::coupling::exchange::FluidCells::of(p.grid, p.graph.cell_of_grid, p.graph.n_fluid);
  return p;
}

inline double sphere_volume(double d) { return std::numbers::pi * d * d * d / 6; }

// The separable scheme's deposit of one value per particle onto n_fluid cells (zero before).
inline std::vector<double> deposit_field(proppant::coupling::exchange::SeparableExchange& ex,
                                         std::span<const double> value, std::size_t n_fluid) {
  std::vector<double> out(n_fluid, 0.0);
  const std::span<const double> in[1] = {value};
  const std::span<double> o[1] = {out};
  ex.deposit(in, o);
  return out;
}

}  // namespace exchange_test
