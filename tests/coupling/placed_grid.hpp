#pragma once
// A labelled grid with the fluid graph and the fluid-cell map the exchange builds on it: what the
// exchange tests place particles in.
#include <numbers>
#include <utility>

#include "coupling/exchange/kernel.hpp"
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

}  // namespace exchange_test
