#pragma once
// The D3Q19 fluid solver over the fluid cells of a LabelGrid (docs/physics.md sections 2, 4, 5).
// Lattice units only. One Solver<Real> per run; Real is the population precision (double or
// float). The variant (collision operator, Newtonian or power law, forcing, epsilon) is fixed
// by SolverConfig and picked as one compiled kernel per parity (lbm/stream_collide.hpp).
//
// Typical use (coupling/):
//   lbm::Solver<double> s(grid, cfg);
//   s.set_inlet_velocity(0, {u, 0, 0});  or  s.set_inlet_profile(0, [](int i, int j, int k) {...});
//   s.set_outlet_density(k, 1.0);
//   s.initialize_uniform();
//   for (...) { fill s.epsilon() / s.force(a); s.step(); if (auto d = s.check(); !d.ok) ... }
#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "lbm/collision.hpp"
#include "lbm/fluid_graph.hpp"
#include "lbm/labels.hpp"
#include "lbm/power_law.hpp"
#include "lbm/stream_collide.hpp"

namespace proppant::lbm {

using Vec3 = std::array<double, 3>;

// Pressure outlets: non-equilibrium extrapolation (survives the straight-slot case where
// anti-bounce-back diverges, docs/stability.md; used by bench lbm-stability) or anti-bounce-back
// (the default: the quickstart case diverged at 0.74 s with extrapolation and runs with it).
enum class OutletScheme { NonEquilibriumExtrapolation, AntiBounceBack };

struct SolverConfig {
  Collision collision = Collision::TRT;
  OutletScheme outlet = OutletScheme::AntiBounceBack;
  double trt_magic = 3.0 / 16;        // TRT Lambda
  double tau = 0.8;                   // Newtonian relaxation time (ignored with power_law)
  bool power_law = false;             // n == 1 is run as Newtonian with tau = 1/2 + 3 k
  // Smagorinsky constant C_s (lbm/smagorinsky.hpp); 0 = no closure and no closure code.
  double smagorinsky = 0;
  // Constant C of the QR closure (lbm/qr_closure.hpp), central_moment only; 0 = no closure and
  // no closure code. Not together with the Smagorinsky closure.
  double qr = 0;
  // Relaxation rate of the trace of Pi^neq (bulk viscosity) in the regularized operators,
  // 0 = the shear rate omega (no separate bulk relaxation). lbm/collision.hpp bulk_correction.
  double bulk_relaxation = 0;
  PowerLawParams power_law_params;
  Vec3 body_force{0, 0, 0};           // constant body-force density (verification)
  bool epsilon_field = false;         // allocate and use a per-cell fluid fraction
  bool force_field = false;           // allocate and use a per-cell body-force density
  CellOrder cell_order = CellOrder::LongestRun;  // numbering of the fluid cells (fluid_graph.hpp)
  // Divergence guard (check()): density bounds and Mach = |u| / c_s.
  double rho_min = 0.1, rho_max = 10.0, mach_max = 1.0;
};

struct CellState {
  double rho = 0;
  Vec3 u{0, 0, 0};
  double tau = 0, nu = 0, shear_rate = 0;
};

// What check() found; ok == false carries the first offending cell (lowest fluid index).
struct Diagnosis {
  bool ok = true;
  std::string reason;                 // "NaN/Inf", "density out of bounds", "Mach above limit"
  std::array<int, 3> ijk{-1, -1, -1};
  std::int64_t step = 0;
  double rho = 0, tau = 0, mach = 0, shear_rate = 0;   // at that cell
  double max_mach = 0, min_tau = 0, max_tau = 0;        // over all (finite) fluid cells; the tau
                                                        // range only on failure with TauRange::on_failure
  std::string message() const;
};

// Fields on the full label grid (x fastest, non-fluid voxels 0), for .vti output by the caller.
struct GridFields {
  std::array<int, 3> n{0, 0, 0};
  std::vector<double> density;        // lattice rho
  std::vector<double> pressure;       // lattice gauge pressure c_s^2 (rho / eps - 1)
  std::vector<double> velocity;       // 3 per voxel, interleaved
  std::vector<double> viscosity;      // lattice kinematic
  std::vector<double> shear_rate;     // lattice
  std::vector<double> epsilon;
  std::vector<double> label;
};

template <class Real>
class Solver {
 public:
  Solver(const LabelGrid& grid, const SolverConfig& cfg);

  const LabelGrid& grid() const { return grid_; }
  const SolverConfig& config() const { return cfg_; }
  const FluidGraph& graph() const { return g_; }
  std::size_t num_fluid_cells() const { return g_.n_fluid; }
  std::int64_t cell_of(std::size_t grid_index) const { return g_.cell_of_grid[grid_index]; }
  std::size_t grid_index_of(std::size_t cell) const { return g_.grid_of_cell[cell]; }
  std::array<int, 3> ijk_of(std::size_t cell) const;
  int num_inlets() const { return g_.n_inlets; }
  int num_outlets() const { return g_.n_outlets; }

  // Velocity inlets (bounce-back with the momentum term): plug, or per inlet voxel.
  void set_inlet_velocity(int patch, const Vec3& u);
  void set_inlet_profile(int patch, const std::function<Vec3(int i, int j, int k)>& u_at_voxel);
  std::vector<std::size_t> inlet_voxels(int patch) const;  // grid indices facing fluid
  // Pressure outlets (anti-bounce-back) at lattice density rho (1 = zero gauge pressure).
  void set_outlet_density(int patch, double rho);
  void set_body_force(const Vec3& f);

  // Equilibrium initialisation; resets the step count to 0.
  void initialize(const std::function<void(int i, int j, int k, double& rho, Vec3& u)>& state);
  void initialize_uniform(double rho = 1.0, const Vec3& u = {0, 0, 0});

  // Writable per-cell fields (length num_fluid_cells()); empty unless enabled in the config.
  std::span<double> epsilon() { return {eps_.data(), eps_.empty() ? 0 : g_.n_fluid}; }
  // The force field (force_field): before step(), the explicit force density F' of the step;
  // step() replaces it with the force density it applied, F' - K u (K: friction()).
  std::span<double> force(int axis) {
    return {force_.empty() ? nullptr : force_.data() + axis * g_.n_pad, force_.empty() ? 0 : g_.n_fluid};
  }
  // Coefficient K >= 0 of a linear friction -K u per cell, taken implicitly by the collision
  // (docs/lbm.md "Forcing"; force_field; 0 everywhere unless written). u is the cell's velocity
  // moment (the superficial velocity with a fluid fraction).
  std::span<double> friction() { return {friction_.data(), friction_.empty() ? 0 : g_.n_fluid}; }

  // Adds momentum dj (lattice) to a cell's populations at once, mass unchanged (f_q += 3 w_q
  // c_q . dj): a momentum source outside the step (coupling: grains removed at outlets).
  void add_momentum(std::size_t cell, const Vec3& dj);

  void step();
  void run(std::int64_t steps) { for (std::int64_t s = 0; s < steps; ++s) step(); }
  std::int64_t time_step() const { return t_; }

  CellState cell_state(std::size_t cell) const;
  // Density, velocity and kinematic viscosity of a cell, cheaper than cell_state() (no
  // non-equilibrium moments): a power-law viscosity is that of the shear rate the last
  // collision solved (its warm start). With a closure (Smagorinsky, QR) that is the fluid's own
  // viscosity at the shear rate of its power-law solve, without the closure's eddy viscosity
  // (cell_state() reports the total). Before the first step it falls back to cell_state().
  // tau and shear_rate are left 0. (coupling/exchange: the drag laws take the fluid's viscosity)
  CellState cell_moments(std::size_t cell) const;
  GridFields grid_fields() const;
  // The divergence scan (NaN/Inf, density bounds, Mach) and the domain's tau range. With a
  // closure the range needs each cell's Pi^neq and a scalar shear-rate solve, several times the
  // scan: a run's guard, which checks every few hundred steps and reports the range only in a
  // diagnosis, asks for it on failure only.
  enum class TauRange { always, on_failure };
  Diagnosis check(TauRange range = TauRange::always) const;
  double total_mass() const;
  // Mass leaving through each patch during the last step (inlets negative when fluid enters).
  double outlet_flux(int patch) const { return flux_[g_.n_inlets + patch]; }
  double inlet_flux(int patch) const { return flux_[patch]; }
  // Bytes the solver holds: populations, addresses, fields, the cell <-> voxel maps, its copy of
  // the label grid and the boundary links.
  std::size_t bytes() const;
  // The same before a solver exists (for `proppant check`), from the numbers of fluid cells and
  // voxels. The mixed blocks' copy of their addresses, which the shape decides (9 B per cell in
  // the 128^3 box, about 4 B in the thesis T at 1 mm, docs/lbm.md), is counted for every block
  // (72 B per cell); that allowance covers the boundary links and padding cells left out, so the
  // figure is an upper bound unless nearly every block is mixed (tests/lbm/test_solver.cpp).
  static double bytes_estimate(std::size_t fluid_cells, std::size_t voxels, bool power_law, bool epsilon_field,
                               bool force_field);
  // Bytes moved per cell update.
  double bytes_per_update() const;
  // Share of the blocks of 8 cells whose odd step gathers in some direction (fluid_graph.hpp).
  double mixed_block_fraction() const {
    return static_cast<double>(g_.mixed_blocks.size()) * kLanes / static_cast<double>(g_.n_pad);
  }
  const PowerLaw* power_law() const { return power_law_ ? &pl_ : nullptr; }

  // Every array step() reads or writes besides the fixed graph, for checkpoints
  // (coupling/checkpoint/fluid_state.hpp); restoring them and the step count (the AA pattern's
  // parity) continues a run bit for bit.
  struct StateArrays {
    std::span<Real> populations, warm_start;
    std::span<double> epsilon, force, flux, outlet_rho;
    std::span<Vec3> link_u;
  };
  StateArrays state_arrays() { return {f_, log_gamma_, eps_, force_, flux_, outlet_rho_, link_u_}; }
  void set_time_step(std::int64_t t) { t_ = t; }
  double newtonian_tau() const { return tau_; }

 private:
  void load(std::size_t x, double* f) const;
  void select_kernels();
  void apply_boundaries();
  void build_extrapolation_sources();
  CellState state_from(std::size_t x, const double* f) const;
  Vec3 cell_force(std::size_t x) const;

  LabelGrid grid_;
  SolverConfig cfg_;
  FluidGraph g_;
  bool power_law_ = false;   // the kernel solves for tau per cell (power law and/or closure)
  bool smagorinsky_ = false;
  bool qr_ = false;
  PowerLaw pl_;
  double tau_ = 0.8;
  std::vector<Real> f_;        // 19 * n_pad
  std::vector<Real> log_gamma_;  // n_pad: ln shear rate, power-law warm start
  std::vector<double> eps_;    // n_pad (epsilon_field)
  std::vector<double> force_;  // 3 * n_pad (force_field)
  std::vector<double> friction_;  // n_pad (force_field)
  std::vector<Vec3> link_u_;   // per boundary link: inlet velocity
  std::vector<double> outlet_rho_;
  std::vector<double> flux_;   // inlets then outlets
  // Per boundary link: the boundary cell whose state an extrapolation outlet link copies.
  std::vector<std::uint32_t> nee_src_;
  // Scratch of apply_boundaries: each boundary cell's populations, rho, u and 1/eps.
  static constexpr std::size_t kBoundaryState = kQ + 5;
  std::vector<double> bc_state_;
  std::int64_t t_ = 0;
  KernelFn<Real> kernel_[2] = {nullptr, nullptr};
  KernelData<Real> kd_;
};

}  // namespace proppant::lbm
