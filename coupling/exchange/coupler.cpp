// The coupled step (docs/coupling.md section 5).
#include "coupling/exchange/coupler.hpp"
#include "coupling/exchange/self_response.hpp"
#include "coupling/exchange/step_clock.hpp"
#include "coupling/exchange/support.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace proppant::coupling::exchange {

namespace {
double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }
}  // namespace

template <class Real>
FluidParticleCoupler<Real>::FluidParticleCoupler(lbm::Solver<Real>& fluid, dem::DemSystem& dem,
                                                 const Units& units, const CouplerConfig& cfg)
    : fluid_(fluid), dem_(dem), units_(units), cfg_(cfg) {
  if (!fluid.config().epsilon_field)
    throw std::invalid_argument("coupler: the fluid solver needs SolverConfig::epsilon_field");
  if (cfg.mode == CouplingMode::TwoWay && !fluid.config().force_field)
    throw std::invalid_argument("coupler: two-way coupling needs SolverConfig::force_field");
  if (!cfg.drag) throw std::invalid_argument("coupler: no drag law");
  if (!(cfg.kernel_width > 0) || !(cfg.min_half_width_cells > 0))
    throw std::invalid_argument("coupler: kernel width and its minimum must be positive");
  if (!(cfg.coarse_graining >= 1)) throw std::invalid_argument("coupler: coarse graining must be >= 1");
  if (!(cfg.eps_min_fluid > 0 && cfg.eps_min_fluid <= cfg.eps_min_drag && cfg.eps_min_drag < 1))
    throw std::invalid_argument("coupler: need 0 < eps_min_fluid <= eps_min_drag < 1");
  const double ratio = units.dt() / dem.dt();
  substeps_ = cfg.dem_substeps > 0 ? cfg.dem_substeps : static_cast<int>(std::lround(ratio));
  if (substeps_ < 1 || std::abs(substeps_ * dem.dt() - units.dt()) > 1e-9 * units.dt())
    throw std::invalid_argument("coupler: the LBM step (" + std::to_string(units.dt()) +
                                " s) must be an integer number of DEM steps (" + std::to_string(dem.dt()) +
                                " s); " + std::to_string(substeps_) + " sub-steps do not match");
  if (cfg.relinearize_every < 0) throw std::invalid_argument("coupler: relinearize_every must be >= 0");
  if (cfg.relinearize_every > 0 && cfg.reaction == DragReaction::Implicit && cfg.mode == CouplingMode::TwoWay)
    throw std::invalid_argument("coupler: the implicit drag reaction linearizes once per LBM step (relinearize_every = 0)");
  if (cfg.half_width_steps_per_octave < 0) throw std::invalid_argument("coupler: half_width_steps_per_octave must be >= 0");
  const auto& g = fluid.graph();
  fc_ = FluidCells::of(fluid.grid(), g.cell_of_grid, g.n_fluid);
  fc_.dx = units.dx();
  // The DEM's planes bound the kernel's support as fluid walls do (docs/coupling.md 2.1): the
  // stencils, the separable passes and the pressure gradient they read use support_; fc_ stays
  // the fluid grid (cell count, placement, the periodic images of the self-response).
  support_ = kernel_support(fc_, support_planes(dem.walls()), support_map_);
  separable_ = cfg.scheme == ExchangeScheme::Separable;
  alpha_s_.assign(g.n_fluid, 0.0);
  fields_.resize(g.n_fluid);
  if (separable_) {
    sep_.set_grid(support_);
  } else {
    packed_.pack(fields_, std::span<const unsigned char>());
    acc4_.assign(4 * g.n_fluid, 0.0);
  }
  for (auto& f : force_acc_) f.assign(g.n_fluid, 0.0);
}

template <class Real>
void FluidParticleCoupler<Real>::read_fluid_fields() {
  // Two-way reads only the cells of the stencils and their face neighbours (for grad p):
  // cell_moments() costs a pass over the populations per cell. One-way reads once, for
  // particles that will move anywhere, and the pair scheme with re-linearization moves its
  // stencils before the fields are read again: all cells.
  read_all_ = cfg_.mode == CouplingMode::OneWay || (!separable_ && cfg_.relinearize_every > 0);
  if (!read_all_) {
    read_listed_cells();
    return;
  }
  const std::size_t n = fc_.n_fluid;
  const auto eps = fluid_.epsilon();
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::size_t c = 0; c < n; ++c) {
    const lbm::CellState s = fluid_.cell_moments(c);
    fields_.rho[c] = s.rho;
    for (int a = 0; a < 3; ++a) fields_.u[a][c] = s.u[a];
    fields_.nu[c] = s.nu;
    fields_.eps[c] = eps.empty() ? 1.0 : eps[c];
  }
  pressure_gradient(support_, fields_, std::span<const unsigned char>{});
  if (!separable_) packed_.pack(fields_, std::span<const unsigned char>());
  for (auto c : read_list_) needed_[c] = 0;
  read_list_.clear();
}

template <class Real>
std::size_t FluidParticleCoupler<Real>::cells_read() const {
  return read_all_ ? fc_.n_fluid : read_list_.size();
}

template <class Real>
void FluidParticleCoupler<Real>::read_listed_cells() {
  const std::size_t n = fc_.n_fluid;
  if (needed_.size() != n) needed_.assign(n, 0);
  for (auto c : read_list_) needed_[c] = 0;
  read_list_.clear();
  if (separable_) {
    // The passes read every fluid cell of the regions (flag 1); with re-linearization the
    // particles move before the next read, by less than a cell per LBM step. Their face
    // neighbours (flag 2) for grad p.
    read_cells(sep_.mark_cells(needed_, cfg_.relinearize_every > 0 ? 1 : 0, read_list_, true));
    return;
  }
  // The stencils' cells (flag 1) and their face neighbours (flag 2), listed in cell order (the
  // populations are read at the cells' addresses: in order, the gathers stream): flag 1 first.
  for (auto c : pair_cells_) needed_[c] = 1;
  const std::size_t nx = fc_.n[0], ny = fc_.n[1];
  const auto grid_of = fluid_.graph().grid_of_cell;
  for (auto c : pair_cells_) {
    const std::size_t g = grid_of[static_cast<std::size_t>(c)];
    const long long ijk[3] = {static_cast<long long>(g % nx), static_cast<long long>((g / nx) % ny),
                              static_cast<long long>(g / (nx * ny))};
    for (int a = 0; a < 3; ++a)
      for (int sgn = -1; sgn <= 1; sgn += 2) {
        long long q[3] = {ijk[0], ijk[1], ijk[2]};
        q[a] += sgn;
        if (q[a] < 0 || q[a] >= fc_.n[a]) {
          if (!support_.periodic[a]) continue;
          q[a] = (q[a] + fc_.n[a]) % fc_.n[a];
        }
        const auto nb = support_.cell_of_grid[q[0] + nx * (q[1] + ny * q[2])];
        if (nb >= 0) needed_[nb] |= 2;
      }
  }
  for (std::size_t c = 0; c < n; ++c)
    if (needed_[c] & 1) read_list_.push_back(static_cast<std::int32_t>(c));
  const std::size_t marked = read_list_.size();
  for (std::size_t c = 0; c < n; ++c)
    if (needed_[c] == 2) read_list_.push_back(static_cast<std::int32_t>(c));
  read_cells(marked);
  packed_.pack(fields_, std::span<const std::int32_t>(read_list_).first(marked));
}

template <class Real>
void FluidParticleCoupler<Real>::read_cells(std::size_t marked) {
  const auto eps = fluid_.epsilon();
  const std::size_t m = read_list_.size();
#pragma omp parallel for schedule(static) if (m > 4096)
  for (std::size_t t = 0; t < m; ++t) {
    const std::size_t c = static_cast<std::size_t>(read_list_[t]);
    const lbm::CellState s = fluid_.cell_moments(c);
    fields_.rho[c] = s.rho;
    for (int a = 0; a < 3; ++a) fields_.u[a][c] = s.u[a];
    fields_.nu[c] = s.nu;
    fields_.eps[c] = eps.empty() ? 1.0 : eps[c];
  }
  pressure_gradient(support_, fields_, std::span<const std::int32_t>(read_list_).first(marked), fluid_.graph().grid_of_cell);
}

template <class Real>
void FluidParticleCoupler<Real>::update_stencils() {
  const auto& pd = dem_.particles();
  const std::size_t n = pd.size();
  pos_.resize(n);
  half_width_.resize(n);
  volume_.resize(n);
  skip_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    pos_[i] = {pd.pos[i].x, pd.pos[i].y, pd.pos[i].z};
    // The kernel's width follows the parcel's diameter: its volume is cg^3 grains'.
    half_width_[i] = half_width_cells(2 * pd.radius[i], fc_.dx, cfg_.kernel_width, cfg_.min_half_width_cells);
    if (separable_ && cfg_.half_width_steps_per_octave > 0) {
      const double n = cfg_.half_width_steps_per_octave;
      half_width_[i] = std::max(cfg_.min_half_width_cells, std::exp2(std::round(n * std::log2(half_width_[i])) / n));
    }
    volume_[i] = pd.parked[i] ? 0.0 : sphere_volume(pd.radius[i]);
    skip_[i] = pd.parked[i];
  }
  if (separable_) {
    sep_.set_particles(pos_, half_width_, skip_);
  } else {
    build_stencils(support_, pos_, half_width_, skip_, stencils_);
    if (seen_.size() != fc_.n_fluid) seen_.assign(fc_.n_fluid, 0);
    stencil_cells(stencils_, seen_, pair_cells_);
  }
  placed_ = n;
}

// A grain removed at an outlet during the last DEM run still owes the fluid the reaction of the
// drag it received before it left (docs/coupling.md 5.2); with the implicit reaction, the
// difference between that and what the fluid was charged for it. The DEM recorded where it left
// (past the outlet plane, at or beyond the grid's face); the momentum goes into the fluid's
// populations at once, with a one-cell bell at the nearest centre of the grid's boundary layer.
template <class Real>
void FluidParticleCoupler<Real>::give_removed_momentum() {
  auto& log = dem_.removed_log();
  if (log.empty()) return;
  const std::size_t m = log.size();
  std::vector<std::array<double, 3>> pos(m);
  for (std::size_t k = 0; k < m; ++k) {
    pos[k] = {log[k].pos.x, log[k].pos.y, log[k].pos.z};
    for (int a = 0; a < 3; ++a)
      if (!support_.periodic[a])
        pos[k][a] = std::clamp(pos[k][a], fc_.origin[a] + 0.5 * fc_.dx, fc_.origin[a] + (fc_.n[a] - 0.5) * fc_.dx);
  }
  std::vector<Stencil> st;
  build_stencils(support_, pos, std::vector<double>(m, 1.0), std::vector<unsigned char>(m, 0), st);
  const double scale = units_.force_to_lattice(1.0 / units_.dt());  // N s -> lattice momentum of a cell
  const bool implicit = implicit_reaction();
  for (std::size_t k = 0; k < m; ++k) {
    const auto& e = log[k];
    std::array<double, 3> r{e.drag_impulse.x, e.drag_impulse.y, e.drag_impulse.z};
    for (int a = 0; a < 3; ++a) last_.to_particles[a] += r[a];
    if (implicit && e.id < charged_by_id_.size()) {
      for (int a = 0; a < 3; ++a) r[a] -= charged_by_id_[e.id][a];
      charged_by_id_[e.id] = {0, 0, 0};
    }
    if (cfg_.mode != CouplingMode::TwoWay || st[k].empty()) continue;
    for (std::size_t j = 0; j < st[k].cell.size(); ++j) {
      const double w = st[k].weight[j];
      fluid_.add_momentum(static_cast<std::size_t>(st[k].cell[j]), {-r[0] * w * scale, -r[1] * w * scale, -r[2] * w * scale});
      for (int a = 0; a < 3; ++a) last_.to_fluid[a] -= r[a] * w;
    }
  }
  log.clear();
}

template <class Real>
void FluidParticleCoupler<Real>::refresh_solid_fraction() {
  update_stencils();
  record_deposit(deposit_current(false));
  if (cfg_.mode == CouplingMode::TwoWay) fluid_fraction(alpha_s_, cfg_.eps_min_fluid, fluid_.epsilon());
}

template <class Real>
void FluidParticleCoupler<Real>::record_deposit(const DepositResult& r) {
  last_.volume_particles = r.volume_particles - r.volume_missed;
  last_.volume_deposited = r.volume_deposited;
  last_.missed = r.missed;
  double mx = 0;
  for (auto c : alpha_cells_) mx = std::max(mx, alpha_s_[c]);  // alpha_s_ is zero elsewhere
  last_.max_solid_fraction = mx;
}

template <class Real>
void FluidParticleCoupler<Real>::linearize_drag() {
  auto& pd = dem_.particles();
  const std::size_t n = pd.size();
  auto& coeff = dem_.drag_coefficient();
  auto& uvel = dem_.drag_velocity();
  auto& fext = dem_.external_force();
  const DemFluidForces out{coeff, uvel, fext, dem_.config().gravity};
  at_particle_.resize(n);
  std::uint32_t max_id = 0;
  for (std::size_t i = 0; i < n; ++i) max_id = std::max(max_id, pd.id[i]);
  if (explicit_force_by_id_.size() <= max_id) explicit_force_by_id_.resize(max_id + 1, {0, 0, 0});
  const double gp_scale = units_.pressure_to_si(1.0) / units_.dx();
  if (separable_) interpolate_separable(n);
  const bool lattice_response = cfg_.self_velocity == SelfVelocity::LatticeResponse;
  if (lattice_response) measure_lattice_response(n);
#pragma omp parallel for schedule(dynamic, 16) if (n > 64)
  for (std::size_t i = 0; i < n; ++i) {
    ParticleFluid& pf = at_particle_[i];
    if (skip_[i] || placed_empty(i)) {
      pf = ParticleFluid{};
      coeff[i] = 0;
      fext[i] = {0, 0, 0};
      explicit_force_by_id_[pd.id[i]] = {0, 0, 0};
      continue;
    }
    fluid_at_particle(i, gp_scale, pf);
    pf.drag_coefficient = drag_coefficient_at(i, pf, lattice_response);
    apply_fluid_forces(i, pf, out);
  }
  if (lattice_response)
    for (std::size_t i = 0; i < n; ++i)
      kappa_wanted_[response_at_[i]] = std::max(kappa_wanted_[response_at_[i]], reynolds_at_[i]);
}

template <class Real>
void FluidParticleCoupler<Real>::interpolate_separable(std::size_t n) {
  for (auto& v : interp_) v.resize(n);
  const std::span<const double> f[8] = {fields_.u[0], fields_.u[1], fields_.u[2], fields_.eps,
                                        fields_.grad_p[0], fields_.grad_p[1], fields_.grad_p[2], fields_.nu};
  const std::span<double> o[8] = {interp_[0], interp_[1], interp_[2], interp_[3],
                                  interp_[4], interp_[5], interp_[6], interp_[7]};
  sep_.interpolate(f, o);
}

template <class Real>
void FluidParticleCoupler<Real>::measure_lattice_response(std::size_t n) {
  // The responses are measured before the particles' loop, up to the kernel Reynolds numbers
  // the last step needed (a particle beyond them uses the last measured point for this step).
  for (std::size_t r = 0; r < kappa_.size(); ++r) kappa_[r].measure_up_to(kappa_wanted_[r]);
  response_at_.resize(n);
  reynolds_at_.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) response_at_[i] = response_of(half_width_[i]);
}

template <class Real>
void FluidParticleCoupler<Real>::fluid_at_particle(std::size_t i, double gp_scale, ParticleFluid& pf) const {
  FluidAtParticle f;
  if (separable_) {
    f.eps = interp_[3][i];
    for (int a = 0; a < 3; ++a) {
      f.u_f[a] = interp_[a][i] / f.eps;
      f.grad_p[a] = interp_[4 + a][i];
    }
    f.nu = interp_[7][i];
  } else {
    f = interpolate(stencils_[i], packed_);
  }
  for (int a = 0; a < 3; ++a) {
    pf.u_f[a] = units_.velocity_to_si(f.u_f[a]);
    pf.grad_p[a] = f.grad_p[a] * gp_scale + cfg_.imposed_pressure_gradient[a];
  }
  pf.mu = units_.dynamic_viscosity_to_si(f.nu);
  pf.eps = std::clamp(f.eps, cfg_.eps_min_drag, 1.0);
}

template <class Real>
double FluidParticleCoupler<Real>::drag_coefficient_at(std::size_t i, const ParticleFluid& pf, bool lattice_response) {
  const auto& pd = dem_.particles();
  const double cg = cfg_.coarse_graining, cg3 = cg * cg * cg;
  const double rho_f = units_.rho();
  const dem::Vec3 v = pd.vel[i];
  const double sx = pf.u_f[0] - v.x, sy = pf.u_f[1] - v.y, sz = pf.u_f[2] - v.z;
  drag::DragInput in;
  in.d = 2 * pd.radius[i] / cg;  // the primary grain (docs/coupling.md 5.3)
  in.slip = std::sqrt(sx * sx + sy * sy + sz * sz);
  in.eps = pf.eps;
  in.mu = pf.mu;
  in.rho_f = rho_f;
  double c = cg3 * cfg_.drag(in);
  if (cfg_.self_velocity == SelfVelocity::None) return c;
  double k = 0;
  if (cfg_.self_velocity == SelfVelocity::StokesGaussian) {
    // Steady Stokes velocity at the centre of a Gaussian force blob, seen through the same
    // blob: u = F / (mu sigma_e) * (2/3) / (2 pi^2) * sqrt(pi/2), sigma_e = sqrt(2) sigma_b
    // (deposit and interpolation), sigma_b = h dx sqrt(1/3 - 2/pi^2) the bell's standard
    // deviation (docs/coupling.md 5.5).
    const double sigma_b = half_width_[i] * fc_.dx * std::sqrt(1.0 / 3.0 - 2.0 / (std::numbers::pi * std::numbers::pi));
    k = (2.0 / 3.0) / (2 * std::numbers::pi * std::numbers::pi) * std::sqrt(std::numbers::pi / 2) / (pf.mu * std::sqrt(2.0) * sigma_b);
  }
  // The lattice's measured response, u = kappa F / (mu dx), at the kernel Reynolds number
  // rho_f w h dx / mu of the undisturbed slip w (docs/coupling.md 5.6).
  const auto lattice_k = [&](double slip) {
    const double re = rho_f * slip * half_width_[i] * fc_.dx / pf.mu;
    reynolds_at_[i] = re;
    return kappa_[response_at_[i]].kappa(re) / (pf.mu * fc_.dx);
  };
  const double slip = std::sqrt(sx * sx + sy * sy + sz * sz);
  if (lattice_response) k = lattice_k(slip);
  // Capped at k c = 1/2.
  for (int it = 0; it < 3; ++it) {
    const double kc = std::min(k * c, 0.5);
    in.slip = slip / (1 - kc);
    const double c0 = cg3 * cfg_.drag(in);
    if (lattice_response) k = lattice_k(in.slip);
    c = c0 / (1 - std::min(k * c0, 0.5));
  }
  return c;
}

template <class Real>
void FluidParticleCoupler<Real>::apply_fluid_forces(std::size_t i, const ParticleFluid& pf, const DemFluidForces& out) {
  // Pressure-gradient force and buoyancy to the DEM's external force; the drag as the DEM's
  // linear drag (c, u_f), or applied here for a fixed particle (docs/coupling.md 5.2).
  const auto& pd = dem_.particles();
  auto& coeff = out.coeff;
  auto& uvel = out.u_f;
  auto& fext = out.force;
  const dem::Vec3 g = out.gravity;
  const double rho_f = units_.rho();
  const dem::Vec3 v = pd.vel[i];
  const double V = sphere_volume(pd.radius[i]);
  dem::Vec3 fp{0, 0, 0};
  if (cfg_.pressure_gradient) fp = {-V * pf.grad_p[0], -V * pf.grad_p[1], -V * pf.grad_p[2]};
  dem::Vec3 fb{0, 0, 0};
  if (cfg_.buoyancy) fb = (-rho_f * V) * g;
  if (pd.inv_mass[i] == 0) {  // fixed: not integrated by the DEM; drag evaluated here
    coeff[i] = 0;
    fext[i] = fp + fb;
    // With the implicit reaction the drag of the step is known after the fluid step (drag_targets()).
    const double c = implicit_reaction() ? 0.0 : pf.drag_coefficient;
    explicit_force_by_id_[pd.id[i]] = {fp.x + c * (pf.u_f[0] - v.x), fp.y + c * (pf.u_f[1] - v.y),
                                       fp.z + c * (pf.u_f[2] - v.z)};
  } else {
    explicit_force_by_id_[pd.id[i]] = {fp.x, fp.y, fp.z};
    coeff[i] = pf.drag_coefficient;
    uvel[i] = {pf.u_f[0], pf.u_f[1], pf.u_f[2]};
    fext[i] = fp + fb;
  }
}

template <class Real>
std::uint32_t FluidParticleCoupler<Real>::response_of(double h) {
  for (std::size_t r = 0; r < kappa_.size(); ++r)
    if (std::abs(kappa_[r].half_width() - h) <= 1e-9 * h) return static_cast<std::uint32_t>(r);
  SelfResponseQuery q;
  q.half_width = h;
  q.scheme = cfg_.scheme;
  q.collision = fluid_.config().collision;
  q.trt_magic = fluid_.config().trt_magic;
  // A periodic cube keeps its images: the calibration is done in a cube of the same side.
  if (fc_.periodic[0] && fc_.periodic[1] && fc_.periodic[2] && fc_.n[0] == fc_.n[1] && fc_.n[1] == fc_.n[2])
    q.period = fc_.n[0];
  kappa_.emplace_back(q);
  kappa_wanted_.push_back(0.0);
  return static_cast<std::uint32_t>(kappa_.size() - 1);
}

template <class Real>
void FluidParticleCoupler<Real>::drag_stiffness() {
  const auto eps = fluid_.epsilon();
  const double scale = units_.dt() / (units_.rho() * fc_.dx * fc_.dx * fc_.dx);
  // Only the cells of the deposition (separable regions, pair stencil cells): the sum is zero
  // elsewhere.
  if (drag_sum_.size() != fc_.n_fluid) drag_sum_.assign(fc_.n_fluid, 0.0);
  for (auto c : drag_cells_) drag_sum_[c] = 0;
  const std::size_t n = std::min(placed_, at_particle_.size());
  if (separable_) {
    scratch_.assign(placed_, 0.0);
    for (std::size_t i = 0; i < n; ++i) scratch_[i] = at_particle_[i].drag_coefficient;
    const std::span<const double> v[1] = {scratch_};
    const std::span<double> o[1] = {drag_sum_};
    sep_.deposit(v, o);
    drag_cells_ = sep_.region_fluid_cells();
  } else {
    for (std::size_t i = 0; i < stencils_.size() && i < n; ++i) {
      const Stencil& st = stencils_[i];
      for (std::size_t k = 0; k < st.cell.size(); ++k) drag_sum_[st.cell[k]] += at_particle_[i].drag_coefficient * st.weight[k];
    }
    drag_cells_ = pair_cells_;
  }
  double worst = 0;
  std::int64_t cell = -1;
  for (auto c : drag_cells_) {
    if (drag_sum_[c] == 0) continue;
    const double s = drag_sum_[c] * scale / (eps.empty() ? 1.0 : eps[c]);
    if (s > worst) { worst = s; cell = c; }
  }
  last_.max_drag_stiffness = std::max(last_.max_drag_stiffness, worst);
  if (worst >= last_.max_drag_stiffness) last_.drag_stiffness_cell = cell;
}

template <class Real>
void FluidParticleCoupler<Real>::collect_reactions(double h, bool spread_now) {
  auto& pd = dem_.particles();
  const std::size_t n = pd.size();
  auto& imp = dem_.drag_impulse();
  reaction_.assign(n, {0, 0, 0});
  std::array<double, 3> received{0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    std::array<double, 3> m{imp[i].x, imp[i].y, imp[i].z};
    imp[i] = {0, 0, 0};
    if (pd.id[i] < explicit_force_by_id_.size() && !pd.parked[i])
      for (int a = 0; a < 3; ++a) m[a] += h * explicit_force_by_id_[pd.id[i]][a];
    for (int a = 0; a < 3; ++a) {
      received[a] += m[a];
      reaction_[i][a] = -m[a];
    }
  }
  for (int a = 0; a < 3; ++a) last_.to_particles[a] += received[a];
  if (cfg_.mode != CouplingMode::TwoWay || !spread_now) return;
  // Momentum (SI, N s) -> lattice force density held over one LBM step on a unit cell:
  // force_to_lattice(momentum / dt_LBM).
  const double scale = units_.force_to_lattice(1.0 / units_.dt());
  if (separable_) {
    scratch_.resize(3 * n);
    for (std::size_t i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a) scratch_[a * n + i] = reaction_[i][a] * scale;
    const std::span<const double> v[3] = {std::span<const double>(scratch_).subspan(0, n),
                                          std::span<const double>(scratch_).subspan(n, n),
                                          std::span<const double>(scratch_).subspan(2 * n, n)};
    const std::span<double> o[3] = {force_acc_[0], force_acc_[1], force_acc_[2]};
    const auto t = sep_.deposit(v, o);
    for (int a = 0; a < 3; ++a) last_.to_fluid[a] += t[a] / scale;
    const auto& reg = sep_.region_fluid_cells();
    force_cells_.insert(force_cells_.end(), reg.begin(), reg.end());
    return;
  }
  const auto spread = spread_vectors(stencils_, reaction_, scale,
                                     {std::span<double>(force_acc_[0]), std::span<double>(force_acc_[1]),
                                      std::span<double>(force_acc_[2])});
  for (int a = 0; a < 3; ++a) last_.to_fluid[a] += spread[a] / scale;
}

template <class Real>
DepositResult FluidParticleCoupler<Real>::deposit_current(bool reactions) {
  const double cell_volume = fc_.dx * fc_.dx * fc_.dx;
  const double scale = units_.force_to_lattice(1.0 / units_.dt());
  DepositResult r;
  if (!separable_) {
    // alpha_s_ is zero outside the last deposition's stencil cells.
    alpha_cells_prev_.swap(alpha_cells_);
    if (reactions) {
      const auto ds = deposit_and_spread(stencils_, volume_, cell_volume, reaction_, scale, acc4_);
      r = ds.deposit;
      for (int a = 0; a < 3; ++a) last_.to_fluid[a] += ds.spread[a] / scale;
      for (std::size_t c = 0; c < fc_.n_fluid; ++c) alpha_s_[c] = acc4_[4 * c];
    } else {
      r = deposit_solid_fraction(stencils_, volume_, cell_volume, alpha_s_, alpha_cells_prev_);
    }
    alpha_cells_ = pair_cells_;
    return r;
  }
  const std::size_t n = placed_;
  scratch_.assign(4 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    r.volume_particles += volume_[i];
    if (sep_.empty(i)) {
      ++r.missed;
      r.volume_missed += volume_[i];
      continue;
    }
    scratch_[i] = volume_[i] / cell_volume;
    if (reactions)
      for (int a = 0; a < 3; ++a) scratch_[(1 + a) * n + i] = reaction_[i][a] * scale;
  }
  // alpha_s_ is zero outside the last deposition's region.
  alpha_cells_prev_.swap(alpha_cells_);
  for (auto c : alpha_cells_prev_) alpha_s_[c] = 0;
  const std::span<const double> all(scratch_);
  const std::span<const double> v[4] = {all.subspan(0, n), all.subspan(n, n), all.subspan(2 * n, n), all.subspan(3 * n, n)};
  const std::span<double> o[4] = {alpha_s_, force_acc_[0], force_acc_[1], force_acc_[2]};
  const int nf = reactions ? 4 : 1;
  const auto t = sep_.deposit(std::span(v, nf), std::span(o, nf));
  r.volume_deposited = t[0] * cell_volume;
  for (int a = 0; a < nf - 1; ++a) last_.to_fluid[a] += t[1 + a] / scale;
  alpha_cells_ = sep_.region_fluid_cells();
  if (reactions) force_cells_.insert(force_cells_.end(), alpha_cells_.begin(), alpha_cells_.end());
  return r;
}

template <class Real>
void FluidParticleCoupler<Real>::step() {
  if (implicit_reaction()) {
    step_implicit();
    return;
  }
  const auto t_step = std::chrono::steady_clock::now();
  double t_dem = 0, t_lbm = 0;
  last_ = ExchangeTotals{};
  const bool two_way = cfg_.mode == CouplingMode::TwoWay;
  // The parts of the coupling, timed for `bench exchange` (CouplerTimes).
  StepClock clock;
  prepare_fields(two_way, clock);
  clear_force_accumulator();
  t_dem += run_dem_segments(two_way, clock);
  // Deposition at the new positions and the last segment's reactions, in one pass.
  record_deposit(deposit_current(two_way));
  if (two_way) {
    write_fluid_forcing();
    clock.lap(times_.deposit);
    const auto t0 = std::chrono::steady_clock::now();
    fluid_.step();
    t_lbm += seconds_since(t0);
  }
  accumulate(t_step, t_dem, t_lbm);
}

template <class Real>
void FluidParticleCoupler<Real>::prepare_fields(bool two_way, StepClock& clock) {
  if (first_) {
    refresh_solid_fraction();
    clock.lap(times_.deposit);
    read_fluid_fields();
    first_ = false;
  } else {
    // Particles added or moved by hand since the last step: stencils at their positions.
    if (placed_ != dem_.particles().size()) update_stencils();
    clock.lap(times_.place);
    if (two_way) read_fluid_fields();
  }
  clock.lap(times_.read);
}

template <class Real>
void FluidParticleCoupler<Real>::clear_force_accumulator() {
  if (separable_) {  // force_acc_ is zero outside the cells of last step's depositions
    force_cells_prev_.swap(force_cells_);
    force_cells_.clear();
    for (auto& f : force_acc_)
      for (auto c : force_cells_prev_) f[c] = 0;
  } else {
    for (auto& f : force_acc_) std::fill(f.begin(), f.end(), 0.0);
  }
}

template <class Real>
double FluidParticleCoupler<Real>::run_dem_segments(bool two_way, StepClock& clock) {
  // The DEM sub-steps of the LBM step in segments of relinearize_every, each linearized at
  // its start (docs/coupling.md 5.1).
  double t_dem = 0;
  const int every = cfg_.relinearize_every > 0 ? std::min(cfg_.relinearize_every, substeps_) : substeps_;
  for (int done = 0; done < substeps_;) {
    linearize_drag();
    clock.lap(times_.interpolate);
    if (two_way) drag_stiffness();
    clock.lap(times_.stiffness);
    const int k = std::min(every, substeps_ - done);
    const auto t0 = std::chrono::steady_clock::now();
    dem_.run(static_cast<std::uint64_t>(k));
    t_dem += seconds_since(t0);
    done += k;
    clock.restart();
    give_removed_momentum();
    update_stencils();  // positions after the segment: the reactions and the next linearization
    clock.lap(times_.place);
    collect_reactions(k * dem_.dt(), done < substeps_);
    clock.lap(times_.deposit);
  }
  return t_dem;
}

template <class Real>
void FluidParticleCoupler<Real>::write_fluid_forcing() {
  // eps and the force density of the explicit reaction to the solver (docs/coupling.md 5.2),
  // with the uniform force density of the imposed pressure gradient and, for a periodic
  // suspension, minus the mean reaction.
  const double nf = static_cast<double>(fc_.n_fluid);
  std::array<double, 3> add{};
  for (int a = 0; a < 3; ++a) {
    add[a] = units_.force_density_to_lattice(-cfg_.imposed_pressure_gradient[a]);
    if (cfg_.remove_mean_reaction && nf > 0) add[a] -= last_.to_fluid[a] * units_.force_to_lattice(1.0 / units_.dt()) / nf;
  }
  if (!separable_) {
    fluid_fraction(alpha_s_, cfg_.eps_min_fluid, fluid_.epsilon());
    for (int a = 0; a < 3; ++a) {
      auto out = fluid_.force(a);
      for (std::size_t c = 0; c < fc_.n_fluid; ++c) out[c] = (force_acc_[a][c] + acc4_[4 * c + 1 + a]) + add[a];
    }
    return;
  }
  // eps and force change only where this step's or the last step's depositions wrote; a
  // uniform added force density, or the first step (the solver's force field may hold
  // values the lists do not know, e.g. after a restart), needs every cell.
  auto eps = fluid_.epsilon();
  const double lo = cfg_.eps_min_fluid;
  for (const auto* list : {&alpha_cells_prev_, &alpha_cells_})
    for (auto c : *list) eps[c] = std::max(1.0 - alpha_s_[c], lo);
  const auto& G = cfg_.imposed_pressure_gradient;
  const bool uniform_zero = !cfg_.remove_mean_reaction && G[0] == 0 && G[1] == 0 && G[2] == 0;
  for (int a = 0; a < 3; ++a) {
    auto out = fluid_.force(a);
    if (uniform_zero && force_written_) {
      for (const auto* list : {&force_cells_prev_, &force_cells_})
        for (auto c : *list) out[c] = force_acc_[a][c];
    } else {
      for (std::size_t c = 0; c < fc_.n_fluid; ++c) out[c] = force_acc_[a][c] + add[a];
    }
  }
  force_written_ = true;
}

template <class Real>
void FluidParticleCoupler<Real>::accumulate(std::chrono::steady_clock::time_point t_step, double t_dem, double t_lbm) {
  for (int a = 0; a < 3; ++a) {
    total_.to_particles[a] += last_.to_particles[a];
    total_.to_fluid[a] += last_.to_fluid[a];
  }
  total_.owed_to_fluid = last_.owed_to_fluid;
  total_.volume_particles = last_.volume_particles;
  total_.volume_deposited = last_.volume_deposited;
  total_.missed = last_.missed;
  total_.max_solid_fraction = std::max(total_.max_solid_fraction, last_.max_solid_fraction);
  if (last_.max_drag_stiffness >= total_.max_drag_stiffness) {
    total_.max_drag_stiffness = last_.max_drag_stiffness;
    total_.drag_stiffness_cell = last_.drag_stiffness_cell;
  }
  times_.dem += t_dem;
  times_.lbm += t_lbm;
  times_.coupling += seconds_since(t_step) - t_dem - t_lbm;
  ++times_.steps;
}

template class FluidParticleCoupler<double>;
template class FluidParticleCoupler<float>;

}  // namespace proppant::coupling::exchange
