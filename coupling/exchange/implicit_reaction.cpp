// The coupled step with the implicit drag reaction (docs/coupling.md 5.4): the fluid first, the
// drag of every particle on it as a friction per cell taken implicitly by the collision, then
// the DEM relaxing each particle towards the velocity the fluid reached.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "coupling/exchange/coupler.hpp"
#include "coupling/exchange/step_clock.hpp"

namespace proppant::coupling::exchange {

// Per particle p with drag coefficient c and start velocity v0, over the step h the DEM's exact
// relaxation gives the momentum a (u - v0), a = m (1 - exp(-c h / m)), if nothing else acts
// (5.4a). The fluid is charged the opposite, with u the particle's interpolation of the cell
// velocities the collision solves for: per cell K = sum_p a_p w_p(c) (the friction) and
// F' = sum_p w_p(c) (a_p v0_p - h f_p - r_p) (the pressure-gradient reaction and the remainder r
// of the last step), both in lattice units (5.4b).
template <class Real>
void FluidParticleCoupler<Real>::deposit_friction() {
  const std::size_t n = dem_.particles().size();
  slip_masses();
  const std::size_t nf = fc_.n_fluid;
  if (friction_.size() != nf) {
    friction_.assign(nf, 0.0);
    for (auto& e : explicit_) e.assign(nf, 0.0);
  }
  const std::span<const double> all(scratch_);
  const std::span<const double> v[4] = {all.subspan(0, n), all.subspan(n, n), all.subspan(2 * n, n), all.subspan(3 * n, n)};
  const std::span<double> o[4] = {friction_, explicit_[0], explicit_[1], explicit_[2]};
  spread_friction(v, o);
  write_friction();
}

// Per particle: a (slip_mass_), the start velocity (v0_), and into scratch_ the values to
// deposit, a and a v0 - h f_p - r in lattice units (5.4a, 5.4b); the remainder r is taken out of
// the DEM's impulse array.
template <class Real>
void FluidParticleCoupler<Real>::slip_masses() {
  auto& pd = dem_.particles();
  const std::size_t n = pd.size();
  auto& coeff = dem_.drag_coefficient();
  auto& imp = dem_.drag_impulse();
  const double h = substeps_ * dem_.dt();
  const double fscale = units_.force_to_lattice(1.0 / units_.dt());  // N s -> lattice force density
  const double kscale = fscale * units_.velocity_to_si(1.0);          // kg (per lattice velocity)
  std::uint32_t max_id = 0;
  for (std::size_t i = 0; i < n; ++i) max_id = std::max(max_id, pd.id[i]);
  if (charged_by_id_.size() <= max_id) charged_by_id_.resize(max_id + 1, {0, 0, 0});
  slip_mass_.assign(n, 0.0);
  v0_.resize(n);
  scratch_.assign(4 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const dem::Vec3 r = imp[i];  // the remainder of the last step, owed to the fluid
    imp[i] = {0, 0, 0};
    v0_[i] = {pd.vel[i].x, pd.vel[i].y, pd.vel[i].z};
    std::array<double, 3> fp{0, 0, 0};
    if (!pd.parked[i] && i < at_particle_.size() && !skip_[i] && !placed_empty(i)) {
      const double c = pd.inv_mass[i] == 0 ? at_particle_[i].drag_coefficient : coeff[i];
      slip_mass_[i] = pd.inv_mass[i] == 0 ? c * h : -std::expm1(-c * h * pd.inv_mass[i]) / pd.inv_mass[i];
      if (pd.id[i] < explicit_force_by_id_.size()) fp = explicit_force_by_id_[pd.id[i]];
    } else if (pd.parked[i]) {
      coeff[i] = 0;
    }
    const double a = slip_mass_[i];
    scratch_[i] = a * kscale;
    const double rr[3] = {r.x, r.y, r.z};
    for (int k = 0; k < 3; ++k) scratch_[(1 + k) * n + i] = (a * v0_[i][k] - h * fp[k] - rr[k]) * fscale;
  }
}

// The particles' values v deposited into o (friction_, explicit_) at the current stencils;
// solver_cells_ becomes the distinct cells written, and the cells of the last step are reset.
template <class Real>
void FluidParticleCoupler<Real>::spread_friction(std::span<const std::span<const double>> v,
                                                 std::span<const std::span<double>> o) {
  const std::size_t n = dem_.particles().size(), nf = fc_.n_fluid;
  // The cells written this step (the deposition's) and last step's, whose values are reset.
  solver_cells_prev_.swap(solver_cells_);
  for (auto c : solver_cells_prev_) {
    friction_[c] = 0;
    for (auto& e : explicit_) e[c] = 0;
  }
  if (seen_.size() != nf) seen_.assign(nf, 0);
  if (separable_) {
    sep_.deposit(v, o);
    solver_cells_.clear();  // the distinct cells of the regions (groups' regions may overlap)
    for (auto c : sep_.region_fluid_cells())
      if (!seen_[c]) {
        seen_[c] = 1;
        solver_cells_.push_back(c);
      }
    for (auto c : solver_cells_) seen_[c] = 0;
  } else {
    solver_cells_ = pair_cells_;
    for (std::size_t i = 0; i < stencils_.size() && i < n; ++i) {
      const Stencil& st = stencils_[i];
      for (std::size_t k = 0; k < st.cell.size(); ++k)
        for (int f = 0; f < 4; ++f) o[f][st.cell[k]] += v[f][i] * st.weight[k];
    }
  }
}

// The friction K / eps and the force density F' + uniform to the solver, at the cells written
// this step and last step, or at every cell when a uniform force density is added.
template <class Real>
void FluidParticleCoupler<Real>::write_friction() {
  const std::size_t nf = fc_.n_fluid;
  // The uniform force density: the imposed pressure gradient, and for a periodic suspension
  // minus the mean reaction of the last step (that of this step depends on the fluid's response;
  // the fluid's net momentum stays bounded by one step's change of it).
  const double ncells = static_cast<double>(nf);
  for (int a = 0; a < 3; ++a) {
    add_[a] = units_.force_density_to_lattice(-cfg_.imposed_pressure_gradient[a]);
    if (cfg_.remove_mean_reaction && ncells > 0) add_[a] -= mean_reaction_[a];
  }
  const auto eps = fluid_.epsilon();
  const auto fric = fluid_.friction();
  std::array<std::span<double>, 3> force{fluid_.force(0), fluid_.force(1), fluid_.force(2)};
  const auto write = [&](std::size_t c) {
    fric[c] = friction_[c] / eps[c];  // K acts on the superficial velocity U = eps u (1.1)
    for (int a = 0; a < 3; ++a) force[a][c] = explicit_[a][c] + add_[a];
  };
  const bool uniform_zero = add_[0] == 0 && add_[1] == 0 && add_[2] == 0;
  if (uniform_zero && force_written_) {
    for (const auto* list : {&solver_cells_prev_, &solver_cells_})
      for (auto c : *list) write(static_cast<std::size_t>(c));
  } else {
    for (std::size_t c = 0; c < nf; ++c) write(c);
  }
  force_written_ = true;
}

// After the fluid step the force field holds F' - K U (lbm/solver.hpp friction()), so the cell's
// interstitial velocity is u = U / eps = (F' - F) / K where K > 0, and the fluid received
// sum_c (F - uniform) (5.4c). The drag target of a particle is sum_c w_p(c) u_c: then
// sum_p a_p u_p = sum_c K_c u_c, and the fluid received minus the particles' linear part
// a (u - v0) to round-off.
template <class Real>
void FluidParticleCoupler<Real>::drag_targets() {
  auto& pd = dem_.particles();
  const std::size_t n = pd.size(), nf = fc_.n_fluid;
  const double h = substeps_ * dem_.dt();
  const double fscale = units_.force_to_lattice(1.0 / units_.dt());
  const double to_si = units_.velocity_to_si(1.0);
  for (auto& u : u_cell_)
    if (u.size() != nf) u.assign(nf, 0.0);
  std::array<std::span<const double>, 3> force{fluid_.force(0), fluid_.force(1), fluid_.force(2)};
  std::array<double, 3> received{0, 0, 0};
  for (auto cc : solver_cells_) {  // distinct cells
    const auto c = static_cast<std::size_t>(cc);
    for (int a = 0; a < 3; ++a) {
      const double fw = explicit_[a][c] + add_[a];
      u_cell_[a][c] = friction_[c] > 0 ? (fw - force[a][c]) / friction_[c] : 0.0;
      received[a] += force[a][c] - add_[a];
    }
  }
  for (int a = 0; a < 3; ++a) {
    last_.to_fluid[a] += received[a] / fscale;
    mean_reaction_[a] = nf > 0 ? received[a] / static_cast<double>(nf) : 0.0;
  }
  // Targets (lattice, interstitial) per particle.
  scratch_.assign(3 * n, 0.0);
  if (separable_) {
    const std::span<const double> f[3] = {u_cell_[0], u_cell_[1], u_cell_[2]};
    const std::span<double> o[3] = {std::span<double>(scratch_).subspan(0, n), std::span<double>(scratch_).subspan(n, n),
                                    std::span<double>(scratch_).subspan(2 * n, n)};
    sep_.interpolate(f, o);
  } else {
    const std::size_t m = std::min(stencils_.size(), n);
#pragma omp parallel for schedule(dynamic, 16) if (m > 64)
    for (std::size_t i = 0; i < m; ++i) {
      const Stencil& st = stencils_[i];
      double u[3] = {0, 0, 0};
      for (std::size_t k = 0; k < st.cell.size(); ++k)
        for (int a = 0; a < 3; ++a) u[a] += st.weight[k] * u_cell_[a][st.cell[k]];
      for (int a = 0; a < 3; ++a) scratch_[a * n + i] = u[a];
    }
  }
  // Charged to the fluid per particle: the linear part a (u - v0) and the pressure-gradient
  // impulse h f_p. A fixed particle receives both here, as the explicit force of the step.
  auto& uvel = dem_.drag_velocity();
  for (std::size_t i = 0; i < n; ++i) {
    const double a = slip_mass_[i];  // 0 for a parked or skipped particle
    std::array<double, 3> charged{0, 0, 0};
    if (!pd.parked[i] && pd.id[i] < explicit_force_by_id_.size())
      for (int k = 0; k < 3; ++k) charged[k] = h * explicit_force_by_id_[pd.id[i]][k];
    if (a > 0) {
      const std::array<double, 3> u{scratch_[i] * to_si, scratch_[n + i] * to_si, scratch_[2 * n + i] * to_si};
      for (int k = 0; k < 3; ++k) {
        const double drag = a * (u[k] - v0_[i][k]);
        charged[k] += drag;
        if (pd.inv_mass[i] == 0) explicit_force_by_id_[pd.id[i]][k] += drag / h;
      }
      if (pd.inv_mass[i] != 0) uvel[i] = {u[0], u[1], u[2]};
      if (i < at_particle_.size()) at_particle_[i].u_f = u;
    }
    charged_by_id_[pd.id[i]] = charged;
  }
}

// What each particle received over the DEM sub-steps, and the remainder r = received - charged
// (docs/coupling.md 5.4d): what the linear relaxation does not account for (gravity, contacts,
// the drag after a removal), kept in the DEM's impulse array (saved with it in a checkpoint) for
// the next step's fluid.
template <class Real>
void FluidParticleCoupler<Real>::carry_remainders() {
  auto& pd = dem_.particles();
  auto& imp = dem_.drag_impulse();
  const double h = substeps_ * dem_.dt();
  std::array<double, 3> received{0, 0, 0}, owed{0, 0, 0};
  for (std::size_t i = 0; i < pd.size(); ++i) {
    std::array<double, 3> m{imp[i].x, imp[i].y, imp[i].z};
    if (pd.id[i] < explicit_force_by_id_.size() && !pd.parked[i])
      for (int a = 0; a < 3; ++a) m[a] += h * explicit_force_by_id_[pd.id[i]][a];
    std::array<double, 3> charged{0, 0, 0};
    if (pd.id[i] < charged_by_id_.size()) {
      charged = charged_by_id_[pd.id[i]];
      charged_by_id_[pd.id[i]] = {0, 0, 0};
    }
    const std::array<double, 3> r{m[0] - charged[0], m[1] - charged[1], m[2] - charged[2]};
    imp[i] = {r[0], r[1], r[2]};
    for (int a = 0; a < 3; ++a) {
      received[a] += m[a];
      owed[a] -= r[a];
    }
  }
  for (int a = 0; a < 3; ++a) {
    last_.to_particles[a] += received[a];
    last_.owed_to_fluid[a] = owed[a];
  }
}

template <class Real>
void FluidParticleCoupler<Real>::step_implicit() {
  const auto t_step = std::chrono::steady_clock::now();
  double t_dem = 0, t_lbm = 0;
  last_ = ExchangeTotals{};
  StepClock clock;
  const auto lap = [&clock](double& into) { clock.lap(into); };
  // The solid fraction of the current positions is in the solver (deposited at the end of the
  // last step); particles added or moved by hand since need it again.
  if (first_ || placed_ != dem_.particles().size()) {
    refresh_solid_fraction();
    first_ = false;
  }
  lap(times_.place);
  read_fluid_fields();
  lap(times_.read);
  linearize_drag();
  lap(times_.interpolate);
  drag_stiffness();
  lap(times_.stiffness);
  deposit_friction();
  lap(times_.deposit);
  {
    const auto t0 = std::chrono::steady_clock::now();
    fluid_.step();
    t_lbm += seconds_since(t0);
  }
  clock.restart();
  drag_targets();
  lap(times_.interpolate);
  {
    const auto t0 = std::chrono::steady_clock::now();
    dem_.run(static_cast<std::uint64_t>(substeps_));
    t_dem += seconds_since(t0);
  }
  clock.restart();
  give_removed_momentum();
  carry_remainders();
  update_stencils();
  lap(times_.place);
  record_deposit(deposit_current(false));
  for (const auto* list : {&alpha_cells_prev_, &alpha_cells_})  // alpha_s_ changed only there
    fluid_fraction(alpha_s_, cfg_.eps_min_fluid, fluid_.epsilon(), *list);
  lap(times_.deposit);
  accumulate(t_step, t_dem, t_lbm);
}

template void FluidParticleCoupler<double>::step_implicit();
template void FluidParticleCoupler<float>::step_implicit();
template void FluidParticleCoupler<double>::deposit_friction();
template void FluidParticleCoupler<float>::deposit_friction();
template void FluidParticleCoupler<double>::drag_targets();
template void FluidParticleCoupler<float>::drag_targets();

}  // namespace proppant::coupling::exchange
