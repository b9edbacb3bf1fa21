// Inlet and outlet links (lbm/boundary.hpp, lbm/solver.cpp apply_boundaries) on both parities of
// the AA pattern: every link from a fluid cell into a patch voxel is corrected exactly once,
// including the diagonal links at the edges and corners of a face, and a uniform flow through an
// open box is an exact steady state of every inlet/outlet scheme on both parities.
#include <doctest/doctest.h>

#include <cmath>
#include <set>
#include <utility>

#include "lbm/d3q19.hpp"
#include "lbm/equilibrium.hpp"
#include "lbm/solver.hpp"

using namespace proppant::lbm;

namespace {

// Duct along x, 6 x 5 cells between walls, inlet voxels on x = 0 and outlet voxels on x = n-1
// over the fluid cross-section only (as build_label_grid labels a face): the face's edge and
// corner cells have diagonal links into wall voxels, into patch voxels and into fluid.
LabelGrid duct(bool walls) {
  const int nx = 12, ny = walls ? 8 : 6, nz = walls ? 7 : 5;
  LabelGrid g({nx, ny, nz}, 1.0, kSolid);
  if (!walls) g.periodic = {false, true, true};
  const int j0 = walls ? 1 : 0, j1 = walls ? ny - 1 : ny, k0 = walls ? 1 : 0, k1 = walls ? nz - 1 : nz;
  for (int k = k0; k < k1; ++k)
    for (int j = j0; j < j1; ++j) {
      for (int i = 1; i < nx - 1; ++i) g.at(i, j, k) = kFluid;
      g.at(0, j, k) = inlet_label(0);
      g.at(nx - 1, j, k) = outlet_label(0);
    }
  return g;
}

}  // namespace

TEST_CASE("boundary: every link into an inlet or outlet voxel is listed once, edge and corner links included") {
  const LabelGrid g = duct(true);
  const FluidGraph fg = build_fluid_graph(g);
  std::set<std::pair<std::uint32_t, int>> listed;
  for (const auto& bc : fg.boundary_cells)
    for (std::uint32_t l = bc.first; l < bc.first + bc.count; ++l) {
      CHECK(listed.insert({bc.cell, fg.links[l].q}).second);  // no (cell, q) twice
    }
  std::size_t expected = 0, diagonal_edge = 0;
  for (std::size_t x = 0; x < fg.n_fluid; ++x) {
    const std::size_t gi = fg.grid_of_cell[x];
    const int i = int(gi % g.n[0]), j = int((gi / g.n[0]) % g.n[1]), k = int(gi / (g.n[0] * g.n[1]));
    for (int q = 1; q < kQ; ++q) {
      const Label l = g.at(i - kC[q][0], j - kC[q][1], k - kC[q][2]);
      if (!is_inlet(l) && !is_outlet(l)) continue;
      ++expected;
      CHECK(listed.count({std::uint32_t(x), q}) == 1);
      // A patch link's address is the cell's own slot q: the kernel bounces it back in place and
      // apply_boundaries overwrites that slot, which is what the next step reads on both parities.
      CHECK(fg.addr[(q - 1) * fg.n_pad + x] == q * fg.n_pad + x);
      const bool edge = (j == 1 || j == g.n[1] - 2) && (k == 1 || k == g.n[2] - 2);
      if (edge && kC[q][0] != 0 && (kC[q][1] != 0 || kC[q][2] != 0)) ++diagonal_edge;
    }
  }
  CHECK(listed.size() == expected);
  CHECK(diagonal_edge > 0);
}

TEST_CASE("boundary: uniform flow through an open periodic box stays exact on both parities, every outlet scheme") {
  const double u = 0.05;
  for (OutletScheme o : {OutletScheme::NonEquilibriumExtrapolation, OutletScheme::AntiBounceBack})
    for (Collision c : {Collision::BGK, Collision::RecursiveRegularized}) {
      SolverConfig cfg;
      cfg.collision = c;
      cfg.tau = 0.52;
      cfg.outlet = o;
      Solver<double> s(duct(false), cfg);
      s.set_inlet_velocity(0, {u, 0, 0});
      s.set_outlet_density(0, 1.0);
      s.initialize_uniform(1.0, {u, 0, 0});
      double worst = 0;
      for (int t = 0; t < 41; ++t) {  // odd count: ends after an even step
        s.step();
        for (std::size_t x = 0; x < s.num_fluid_cells(); ++x) {
          const auto st = s.cell_state(x);
          worst = std::max({worst, std::abs(st.rho - 1), std::abs(st.u[0] - u), std::abs(st.u[1]), std::abs(st.u[2])});
        }
      }
      CHECK(worst < 1e-13);
      CHECK(s.inlet_flux(0) == doctest::Approx(-u * 30).epsilon(1e-12));
      CHECK(s.outlet_flux(0) == doctest::Approx(u * 30).epsilon(1e-12));
    }
}
