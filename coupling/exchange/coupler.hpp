#pragma once
// The coupled step of the unresolved LBM-DEM (docs/coupling.md section 5; docs/physics.md 4).
//
// FluidParticleCoupler<Real> holds references to the fluid solver, the DEM and the unit
// converter and advances both by one LBM step per step(). With the implicit reaction (the
// default, CouplerConfig::reaction; docs/coupling.md 5.4; exchange/implicit_reaction.cpp) the
// fluid steps first, with the particles' drag as a friction taken implicitly by the collision,
// and the DEM then relaxes each particle towards the velocity the fluid reached. With the
// explicit reaction the sequence is:
//   1. fluid fields of the last LBM step per cell (rho, superficial U, nu, grad p), fixed;
//   2. per particle: interpolate u_f, nu, grad p, eps with the kernel stencil; drag
//      coefficient c from the drag law (primary diameter, times cg^3 for a parcel); pressure-
//      gradient force -V grad p and buoyancy -rho_f V g as an external force; c and u_f handed
//      to the DEM, which integrates F = c (u_f - v) exactly (no overshoot for any c dt/m);
//   3. N DEM sub-steps (N dt_DEM = dt_LBM). The drag is re-linearized (c recomputed from the
//      current slip |u_f - v|, with u_f at the current position) every `relinearize_every`
//      sub-steps; 0 (the default) = once per LBM step. docs/verification_coupled.md gives the
//      measured error of that choice;
//   4. stencils at the new positions; solid fraction deposited -> eps = max(1 - alpha_s,
//      eps_min_fluid) written to the solver;
//   5. two-way: the reaction of the drag impulse the DEM accumulated (drag_impulse()) and of
//      the pressure-gradient force, spread with the same stencils as a force density held over
//      the LBM step (Guo forcing). The momentum given to the fluid is minus what the particles
//      received from the fluid, to round-off. Buoyancy (the hydrostatic part, which the LBM does
//      not carry: its pressure is the dynamic one) has no reaction in the cells;
//   6. one LBM step.
// One-way: the fluid is frozen (fields read once at the first step, no LBM step, nothing spread).
//
// Fixed particles (inv_mass = 0, a frozen bed) are not integrated by the DEM; their drag
// c (u_f - v) is evaluated here and its reaction spread the same way.
//
// Coarse graining (cg >= 1): a DEM parcel of diameter D = cg d stands for cg^3 grains of
// diameter d; its drag is cg^3 times one grain's drag at the same slip (docs/coupling.md 5.3),
// and it deposits its own volume. The contact scaling is the DEM's business (docs/coupling.md).
#include <array>
#include <chrono>
#include <cstdint>
#include <span>
#include <vector>

#include "coupling/drag/drag_laws.hpp"
#include "coupling/exchange/deposition.hpp"
#include "coupling/exchange/interpolation.hpp"
#include "coupling/exchange/kernel.hpp"
#include "coupling/exchange/reaction.hpp"
#include "coupling/exchange/scheme.hpp"
#include "coupling/exchange/self_response.hpp"
#include "coupling/exchange/separable.hpp"
#include "coupling/units.hpp"
#include "dem/system.hpp"
#include "lbm/solver.hpp"

namespace proppant::coupling::exchange {

struct StepClock;  // coupling/exchange/step_clock.hpp

enum class CouplingMode { OneWay, TwoWay };
enum class SelfVelocity { None, StokesGaussian, LatticeResponse };  // table: exchange/self_response.hpp

struct CouplerConfig {
  drag::DragLaw drag = &drag::gidaspow;
  double kernel_width = 3;          // kernel half-width in primary-grain diameters
  ExchangeScheme scheme = ExchangeScheme::Separable;  // exchange/scheme.hpp, docs/coupling.md section 6
  // Separable scheme: > 0 rounds each half-width to the geometric grid 2^(m / n), n steps per
  // octave, so that a continuous size range forms a few groups of passes instead of one per
  // particle (docs/coupling.md 6.2); 0 keeps the exact widths (monodisperse, discrete sizes).
  int half_width_steps_per_octave = 0;
  double min_half_width_cells = 1;  // lower bound of the half-width, cells (grains << dx)
  int dem_substeps = 0;             // 0: dt_LBM / dt_DEM, which must then be an integer
  CouplingMode mode = CouplingMode::TwoWay;
  int relinearize_every = 0;        // DEM sub-steps between drag re-linearizations; 0 = per LBM step
  // Floors on the fluid fraction (docs/coupling.md 2.3): for the fluid equations (the 1/eps of
  // the equilibrium) and for drag (the laws are fitted down to random close packing).
  double eps_min_fluid = 0.3;
  double eps_min_drag = 0.36;
  bool pressure_gradient = true;    // -V grad p on the particles (and its reaction)
  bool buoyancy = true;             // -rho_f V g on the particles
  double coarse_graining = 1;       // cg: parcels of cg^3 grains
  // Imposed mean pressure gradient (Pa/m, SI) of a periodic flow (packed-bed verification):
  // the fluid gets the body-force density -grad p, the particles -V grad p on top of the
  // interpolated gradient, its reaction spread like the others (docs/coupling.md 5.2).
  std::array<double, 3> imposed_pressure_gradient{0, 0, 0};
  // Periodic suspensions: subtract the mean of the spread reaction over the fluid cells, the
  // mean pressure gradient that carries the particles' buoyant weight in a box without a
  // bottom (settling verification). The fluid then gets zero net momentum from the particles;
  // ExchangeTotals::to_fluid reports the reaction before the subtraction.
  bool remove_mean_reaction = false;
  // Self-induced velocity correction (docs/coupling.md 5.5, 5.6): the fluid velocity interpolated
  // at a particle contains the disturbance of the particle's own reaction force,
  // u_interp = u_undisturbed + k F_fluid, and the drag c (u_undisturbed - v) equals
  // c / (1 - k c) (u_interp - v). k from the steady Stokes response of a Gaussian blob in
  // unbounded fluid (StokesGaussian: over-corrects in the settling verification), or measured
  // on the run's own lattice and scheme once per half-width (LatticeResponse,
  // exchange/self_response.hpp). Off by default (docs/verification_coupled.md).
  SelfVelocity self_velocity = SelfVelocity::None;
  // How the drag's reaction enters the fluid (exchange/reaction.hpp, docs/coupling.md 5.4).
  // Implicit needs relinearize_every = 0.
  DragReaction reaction = DragReaction::Implicit;
};

// Momentum exchanged during one step() (SI, N s), volumes, and particles the kernel missed.
struct ExchangeTotals {
  std::array<double, 3> to_particles{0, 0, 0};  // drag + pressure-gradient impulse received by the particles
  std::array<double, 3> to_fluid{0, 0, 0};      // force density spread x cell volume x dt_LBM
  double volume_particles = 0, volume_deposited = 0;  // m^3
  std::size_t missed = 0;                       // particles with no fluid cell in their support
  double max_solid_fraction = 0;                // largest alpha_s of a cell (unfloored)
  // Stiffness of the explicit drag reaction on the fluid (docs/coupling.md 5.4): the largest
  // over cells of dt_LBM sum_p c_p w_p(c) / (eps rho_f dx^3). Above 1 the fluid side of the
  // drag overshoots, above 2 it is unstable; drag_stiffness_cell is that cell (-1: none).
  double max_drag_stiffness = 0;
  std::int64_t drag_stiffness_cell = -1;
  // Implicit reaction: momentum the particles have received and the fluid has not yet (the
  // remainder of the last step, given to the fluid in the next), as its negative: the momentum
  // owed to the fluid. to_particles + to_fluid + owed_to_fluid sums to round-off over a run.
  std::array<double, 3> owed_to_fluid{0, 0, 0};
};

// Wall time spent in step() (s), summed over steps: the DEM sub-steps, the LBM step, and the
// rest (the coupling: reading the fluid, stencils, deposition, interpolation, drag, spreading).
struct CouplerTimes {
  double dem = 0, lbm = 0, coupling = 0;
  // Parts of `coupling`: reading the fluid (moments, grad p at the cells the exchange reads),
  // placing the particles on the cells (stencils / trilinear corners and regions), interpolation
  // with the drag law, the drag-stiffness sum, deposition with the reactions, eps and force
  // handed to the solver. The remainder is bookkeeping.
  double read = 0, place = 0, interpolate = 0, stiffness = 0, deposit = 0;
  std::int64_t steps = 0;
};

template <class Real>
class FluidParticleCoupler {
 public:
  // The solver must have been built with epsilon_field and force_field (two-way) enabled.
  FluidParticleCoupler(lbm::Solver<Real>& fluid, dem::DemSystem& dem, const Units& units,
                       const CouplerConfig& cfg);
  // The kernel's support and the separable scheme view support_map_: a copy would view the
  // original's (a move keeps the storage).
  FluidParticleCoupler(const FluidParticleCoupler&) = delete;
  FluidParticleCoupler(FluidParticleCoupler&&) = default;

  void step();  // the sequence of docs/coupling.md 5.1 (explicit reaction) or 5.4 (implicit)
  void run(std::int64_t steps) { for (std::int64_t s = 0; s < steps; ++s) step(); }

  int substeps() const { return substeps_; }
  const CouplerConfig& config() const { return cfg_; }
  // A periodic flow driven at a prescribed flow rate changes the imposed mean pressure gradient
  // between steps (fluidization verification); SI, Pa/m, as CouplerConfig's.
  void set_imposed_pressure_gradient(const std::array<double, 3>& g) { cfg_.imposed_pressure_gradient = g; }
  // Per fluid cell (solver order), unfloored, after the last deposition.
  std::span<const double> solid_fraction() const { return alpha_s_; }
  const ExchangeTotals& last_exchange() const { return last_; }
  // Summed over all steps so far.
  const ExchangeTotals& total_exchange() const { return total_; }
  // Fluid values at each particle from the last interpolation (SI; particle order of that time).
  struct ParticleFluid {
    std::array<double, 3> u_f{0, 0, 0};   // m/s, interstitial
    std::array<double, 3> grad_p{0, 0, 0};// Pa/m
    double mu = 0;                        // Pa s
    double eps = 1;                       // fluid fraction used by the drag (floored)
    double drag_coefficient = 0;          // kg/s
  };
  std::span<const ParticleFluid> particle_fluid() const { return at_particle_; }
  // Cell fields read from the solver at the start of the last step (lattice).
  const CellFields& cell_fields() const { return fields_; }
  const FluidCells& fluid_cells() const { return fc_; }
  // The kernel's support: the fluid cells bounded by the DEM's planes (exchange/support.hpp).
  const FluidCells& support() const { return support_; }
  // Groups of equal half-width of the separable scheme (0 for the pair scheme).
  std::size_t exchange_groups() const { return separable_ ? sep_.groups() : 0; }
  // Fluid cells read from the solver at the last step (all of them one-way).
  std::size_t cells_read() const;
  const CouplerTimes& times() const { return times_; }
  void reset_times() { times_ = CouplerTimes{}; }

  // Recomputes stencils and the solid fraction from the current particle positions and writes
  // eps to the solver (called by the first step(); call after moving particles by hand).
  void refresh_solid_fraction();

 private:
  void step_implicit();
  // The parts of the explicit-reaction step (docs/coupling.md 5.1), in their order.
  void prepare_fields(bool two_way, StepClock& clock);  // stencils, solid fraction, fluid fields
  void clear_force_accumulator();                       // force_acc_ to zero where it was written
  double run_dem_segments(bool two_way, StepClock& clock);  // returns the DEM's wall time, s
  void write_fluid_forcing();                           // eps and the force density to the solver
  // End of a step: last_ into total_, the step's times.
  void accumulate(std::chrono::steady_clock::time_point t_step, double t_dem, double t_lbm);     // two-way with DragReaction::Implicit (exchange/implicit_reaction.cpp)
  // Implicit reaction, before the fluid step: the friction and explicit force of every particle
  // deposited at the current stencils and written to the solver.
  void deposit_friction();
  void slip_masses();       // its parts: per particle a, v0 and the values to deposit (5.4a, b)
  void spread_friction(std::span<const std::span<const double>> v, std::span<const std::span<double>> o);
  void write_friction();    // friction and force density to the solver
  // Implicit reaction, after the fluid step: the cell velocities the collision used, their
  // interpolation (the drag target of every particle) and the momentum the fluid received.
  void drag_targets();
  void give_removed_momentum();  // the drag momentum of grains removed at outlets, to the fluid
  void carry_remainders();       // what the particles received against what was charged (5.4d)
  void read_fluid_fields();
  void update_stencils();   // stencils (and volumes, skip flags) at the current positions
  void linearize_drag();    // c, u_f and the pressure-gradient force at the current stencils
  // The parts of linearize_drag, per particle i (docs/coupling.md sections 3 to 5).
  struct DemFluidForces {   // the DEM's arrays the linearization writes
    std::vector<double>& coeff;
    std::vector<dem::Vec3>& u_f;
    std::vector<dem::Vec3>& force;
    dem::Vec3 gravity;
  };
  void interpolate_separable(std::size_t n);     // interp_: the fields at the particles
  void measure_lattice_response(std::size_t n);  // kappa_ up to need, response_at_ (5.6)
  // The fluid at the particle (section 4) in SI units, into pf (all but the drag coefficient).
  void fluid_at_particle(std::size_t i, double gp_scale, ParticleFluid& pf) const;
  // The drag law's coefficient (section 3) of the primary grain times cg^3 (5.3), corrected
  // for the particle's own disturbance (5.5, 5.6; records reynolds_at_[i]).
  double drag_coefficient_at(std::size_t i, const ParticleFluid& pf, bool lattice_response);
  // Pressure-gradient force and buoyancy, the drag of a fixed particle (5.2).
  void apply_fluid_forces(std::size_t i, const ParticleFluid& pf, const DemFluidForces& out);
  // Reactions of the segment just run (duration h): drag impulse, pressure-gradient force,
  // explicit drag of fixed particles; added into the solver's force field (two-way).
  // spread_now: spread them now (false for the last segment, whose reactions step() spreads in
  // the same pass as the deposition).
  void collect_reactions(double h, bool spread_now);
  void drag_stiffness();    // ExchangeTotals::max_drag_stiffness from the current c and stencils
  bool implicit_reaction() const { return cfg_.reaction == DragReaction::Implicit && cfg_.mode == CouplingMode::TwoWay; }
  bool placed_empty(std::size_t i) const { return separable_ ? sep_.empty(i) : stencils_[i].empty(); }
  // Deposition of the current placement into alpha_s_ (overwritten); with `reactions`, the
  // reaction_ momenta (times `scale`) are added into force_acc_ in the same pass (separable)
  // or into acc4_ (pair). Fills the volume and to_fluid figures of last_.
  DepositResult deposit_current(bool reactions);
  // The volume, missed and largest-solid-fraction figures of last_ from a deposition.
  void record_deposit(const DepositResult& r);

  lbm::Solver<Real>& fluid_;
  dem::DemSystem& dem_;
  Units units_;
  CouplerConfig cfg_;
  FluidCells fc_;
  FluidCells support_;                       // fc_ bounded by the DEM's planes
  std::vector<std::int32_t> support_map_;    // support_'s voxel map where it differs from fc_'s
  int substeps_ = 1;
  bool first_ = true;
  bool separable_ = false;
  std::size_t placed_ = 0;                             // particles at the last update_stencils()
  std::vector<Stencil> stencils_;                      // pair scheme
  std::vector<std::int32_t> pair_cells_;               // pair scheme: the distinct cells of stencils_
  SeparableExchange sep_;                              // separable scheme
  std::array<std::vector<double>, 8> interp_;          // separable: U (3), eps, grad p (3), nu per particle
  std::vector<double> scratch_;                        // separable: per-particle values to deposit
  // The fluid cells read, and the cells where alpha_s_, force_acc_, drag_sum_ may be non-zero
  // (the separable scheme's regions or the pair scheme's stencil cells at the last depositions),
  // so that a step touches only the cells near particles (the *_prev_ lists: the same of the step
  // before, whose cells are reset). force_cells_: separable only.
  std::vector<std::int32_t> read_list_, alpha_cells_, alpha_cells_prev_, force_cells_, force_cells_prev_, drag_cells_;
  void read_listed_cells(); // two-way: read_fluid_fields at the particles' cells only
  void read_cells(std::size_t marked);  // fields at read_list_, grad p at its first `marked`
  bool read_all_ = false;       // the last read_fluid_fields() read every cell
  bool force_written_ = false;  // the solver's force field was written whole once
  std::vector<double> alpha_s_, half_width_, volume_;
  std::vector<unsigned char> skip_, needed_;
  std::vector<std::array<double, 3>> pos_;
  CellFields fields_;
  PackedCellFields packed_;                            // fields_ interleaved per cell (the gathers)
  std::vector<double> acc4_;                           // per cell: alpha_s, reaction force density (x, y, z)
  std::vector<ParticleFluid> at_particle_;
  // Fluid forces applied explicitly per particle id (N): the pressure-gradient force, and the
  // drag of fixed particles. The DEM permutes its arrays at rebuilds and appends new particles
  // with zero external force, so the reaction is looked up by id.
  std::vector<std::array<double, 3>> explicit_force_by_id_;
  std::vector<std::array<double, 3>> reaction_;        // scratch: per-particle momentum to the fluid
  std::array<std::vector<double>, 3> force_acc_;       // lattice force density of this step
  std::vector<double> drag_sum_;                       // per cell: sum_p c_p w_p(c), kg/s
  ExchangeTotals last_, total_;
  CouplerTimes times_;
  std::vector<KernelResponse> kappa_;                  // LatticeResponse: one per half-width, measured as needed
  std::vector<double> kappa_wanted_;                   // per response: the largest kernel Reynolds number of the last step
  std::vector<std::uint32_t> response_at_;             // per particle, this linearization: its entry of kappa_
  std::vector<double> reynolds_at_;                    // per particle: the kernel Reynolds number it used
  std::uint32_t response_of(double half_width);
  // Implicit reaction (exchange/implicit_reaction.cpp). Per particle of the step's
  // linearization: a = m (1 - exp(-c h / m)) (kg, c h for a fixed particle), the momentum per
  // unit slip the exact relaxation gives over the step h, and the start velocity. Per particle
  // id: the momentum charged to the fluid this step. Per cell (lattice): the friction K and the
  // explicit force F' deposited, the interstitial velocity the collision used.
  std::vector<double> slip_mass_;
  std::vector<std::array<double, 3>> v0_, charged_by_id_;
  std::vector<double> friction_;
  std::array<std::vector<double>, 3> explicit_, u_cell_;
  std::array<double, 3> add_{0, 0, 0};                 // uniform lattice force density of the step
  std::array<double, 3> mean_reaction_{0, 0, 0};       // remove_mean_reaction: last step's per-cell mean
  std::vector<std::int32_t> solver_cells_, solver_cells_prev_;  // cells with friction or force written (this step, last)
  std::vector<unsigned char> seen_;
};

}  // namespace proppant::coupling::exchange
