#include "lbm/solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <omp.h>
#include <stdexcept>

#include "lbm/boundary.hpp"
#include "lbm/collision_central.hpp"
#include "lbm/collision_recursive.hpp"
#include "lbm/equilibrium.hpp"

namespace proppant::lbm {

namespace {
constexpr std::size_t kParallelCells = 4096;

// The face a patch link of fluid cell x crosses: the axis a for which the voxel straight across,
// x - c_a e_a, belongs to the patch (label). -1 when no axis or two do (an edge shared by two
// faces of the patch). For a diagonal link the rest of c_q is the side offset of its voxel.
int link_face_normal(const LabelGrid& grid, const int x[3], int q, Label label) {
  int normal = -1, across = 0;
  for (int a = 0; a < 3; ++a) {
    if (kC[q][a] == 0) continue;
    int v[3] = {x[0], x[1], x[2]};
    v[a] -= kC[q][a];
    if (grid.inside(v[0], v[1], v[2]) && grid.at(v[0], v[1], v[2]) == label) { normal = a; ++across; }
  }
  return across == 1 ? normal : -1;
}
}  // namespace

std::string Diagnosis::message() const {
  if (ok) return "ok";
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "LBM diverged at step %lld: %s at cell (%d, %d, %d): rho = %.6g, tau = %.6g, "
                "Mach = %.4g, shear rate = %.4g (lattice); domain max Mach %.4g, tau in [%.6g, %.6g]",
                static_cast<long long>(step), reason.c_str(), ijk[0], ijk[1], ijk[2], rho, tau,
                mach, shear_rate, max_mach, min_tau, max_tau);
  return buf;
}

template <class Real>
Solver<Real>::Solver(const LabelGrid& grid, const SolverConfig& cfg)
    : grid_(grid), cfg_(cfg), g_(build_fluid_graph(grid, cfg.cell_order)) {
  if (!(cfg.smagorinsky >= 0 && cfg.smagorinsky <= 1))
    throw std::invalid_argument("lbm::Solver: Smagorinsky constant must lie in [0, 1]");
  smagorinsky_ = cfg.smagorinsky > 0;
  if (!(cfg.qr >= 0 && cfg.qr <= 1)) throw std::invalid_argument("lbm::Solver: QR closure constant must lie in [0, 1]");
  qr_ = cfg.qr > 0;
  if (qr_ && smagorinsky_) throw std::invalid_argument("lbm::Solver: the QR and Smagorinsky closures exclude each other");
  if (qr_ && cfg.collision != Collision::CentralMoment)
    throw std::invalid_argument("lbm::Solver: the QR closure is built for the central_moment operator only");
  power_law_ = cfg.power_law && cfg.power_law_params.n != 1.0;
  if (cfg.power_law && !power_law_)
    tau_ = 0.5 + 3.0 * std::clamp(cfg.power_law_params.k, cfg.power_law_params.nu_min,
                                  cfg.power_law_params.nu_max);
  else
    tau_ = cfg.tau;
  if ((smagorinsky_ || qr_) && !power_law_) {
    // A Newtonian fluid under the closure runs the power-law kernel with both clamps at its one
    // viscosity: tau_0 is then the clamp value on both branches, no Newton step matters.
    if (!(tau_ > 0.5)) throw std::invalid_argument("lbm::Solver: tau must exceed 1/2");
    const double nu = (tau_ - 0.5) / 3.0;
    pl_ = PowerLaw(PowerLawParams{nu, 1.0, nu, nu});
    power_law_ = true;
  } else if (power_law_) {
    const auto& p = cfg.power_law_params;
    if (!(p.k > 0) || !(p.n > 0) || !(p.nu_min <= p.nu_max))
      throw std::invalid_argument("lbm::Solver: power law needs k > 0, n > 0, nu_min <= nu_max");
    pl_ = PowerLaw(p);
  } else if (!(tau_ > 0.5)) {
    throw std::invalid_argument("lbm::Solver: tau must exceed 1/2");
  }
  const std::size_t np = g_.n_pad;
  f_.assign(kQ * np, Real(0));
  if (power_law_) log_gamma_.assign(np, Real(-1e30));
  if (cfg.epsilon_field) eps_.assign(np, 1.0);
  if (cfg.force_field) force_.assign(3 * np, 0.0);
  if (cfg.force_field) friction_.assign(np, 0.0);
  link_u_.assign(g_.links.size(), Vec3{0, 0, 0});
  outlet_rho_.assign(g_.n_outlets, 1.0);
  build_extrapolation_sources();
  flux_.assign(g_.n_inlets + g_.n_outlets, 0.0);
  kd_.pop = population_arrays(f_.data(), g_);
  kd_.cell.eps = eps_.empty() ? nullptr : eps_.data();
  kd_.cell.force = force_.empty() ? nullptr : force_.data();
  kd_.cell.friction = friction_.empty() ? nullptr : friction_.data();
  kd_.cell.gamma = log_gamma_.empty() ? nullptr : log_gamma_.data();
  kd_.rate.magic = cfg.trt_magic;
  kd_.rate.omega = 1.0 / tau_;
  kd_.rate.omega_minus = 1.0 / (0.5 + cfg.trt_magic / (tau_ - 0.5));
  kd_.rate.power_law = &pl_;
  kd_.rate.smagorinsky_c2 = cfg.smagorinsky * cfg.smagorinsky;
  kd_.rate.qr_c = cfg.qr;
  if (!(cfg.bulk_relaxation >= 0 && cfg.bulk_relaxation < 2))
    throw std::invalid_argument("lbm::Solver: bulk relaxation rate must lie in [0, 2)");
  kd_.rate.omega_bulk = cfg.bulk_relaxation;
  select_kernels();
  initialize_uniform();
}

template <class Real>
void Solver<Real>::select_kernels() {
  for (int a = 0; a < 3; ++a) kd_.fconst[a] = cfg_.body_force[a];
  const bool any_const = cfg_.body_force[0] != 0 || cfg_.body_force[1] != 0 || cfg_.body_force[2] != 0;
  const ForceMode fm = cfg_.force_field ? ForceMode::Field : any_const ? ForceMode::Constant : ForceMode::None;
  const Viscosity v = smagorinsky_ ? Viscosity::PowerLawSmagorinsky
                     : qr_          ? Viscosity::PowerLawQR
                     : power_law_  ? Viscosity::PowerLaw
                                   : Viscosity::Newtonian;
  for (int odd = 0; odd < 2; ++odd) {
    switch (cfg_.collision) {
      case Collision::BGK: kernel_[odd] = select_kernel<Real, BGK>(v, fm, cfg_.epsilon_field, odd); break;
      case Collision::TRT: kernel_[odd] = select_kernel<Real, TRT>(v, fm, cfg_.epsilon_field, odd); break;
      case Collision::Regularized: kernel_[odd] = select_kernel<Real, Regularized>(v, fm, cfg_.epsilon_field, odd); break;
      case Collision::CentralMoment: kernel_[odd] = select_kernel<Real, CentralMoment>(v, fm, cfg_.epsilon_field, odd); break;
      default: kernel_[odd] = select_kernel<Real, RecursiveRegularized>(v, fm, cfg_.epsilon_field, odd);
    }
  }
}

template <class Real>
std::array<int, 3> Solver<Real>::ijk_of(std::size_t cell) const {
  const std::size_t g = g_.grid_of_cell[cell];
  const std::size_t nx = grid_.n[0], ny = grid_.n[1];
  return {static_cast<int>(g % nx), static_cast<int>((g / nx) % ny), static_cast<int>(g / (nx * ny))};
}

template <class Real>
void Solver<Real>::set_inlet_velocity(int patch, const Vec3& u) {
  set_inlet_profile(patch, [&](int, int, int) { return u; });
}

template <class Real>
void Solver<Real>::set_inlet_profile(int patch, const std::function<Vec3(int, int, int)>& u_at) {
  if (patch < 0 || patch >= g_.n_inlets) throw std::out_of_range("lbm::Solver: no such inlet patch");
  // A link carries the inlet velocity where it crosses the inlet face, half-way between the cell
  // and its inlet voxel x - c_q. For a diagonal link that voxel lies one column to the side, so the
  // crossing point lies half a column from the cell's own column: the link takes the mean of the
  // two columns' velocities (docs/physics.md section 2.7). Taking the side voxel's alone shifts
  // every diagonal's share of a sheared profile by half a cell toward the wall it comes from.
  const std::size_t nx = grid_.n[0], ny = grid_.n[1];
  const Label label = inlet_label(patch);
  for (std::size_t l = 0; l < g_.links.size(); ++l) {
    const auto& lk = g_.links[l];
    if (lk.outlet || lk.patch != patch) continue;
    const std::size_t v = lk.voxel;
    const int p[3] = {static_cast<int>(v % nx), static_cast<int>((v / nx) % ny), static_cast<int>(v / (nx * ny))};
    Vec3 u = u_at(p[0], p[1], p[2]);
    const int x[3] = {p[0] + kC[lk.q][0], p[1] + kC[lk.q][1], p[2] + kC[lk.q][2]};  // the cell
    const int normal = link_face_normal(grid_, x, lk.q, label);
    const int nonzero = (kC[lk.q][0] != 0) + (kC[lk.q][1] != 0) + (kC[lk.q][2] != 0);
    if (normal >= 0 && nonzero > 1) {  // the own column's voxel: x - c_normal e_normal
      int o[3] = {x[0], x[1], x[2]};
      o[normal] -= kC[lk.q][normal];
      const Vec3 w = u_at(o[0], o[1], o[2]);
      for (int c = 0; c < 3; ++c) u[c] = 0.5 * (u[c] + w[c]);
    }
    link_u_[l] = u;
  }
}

template <class Real>
std::vector<std::size_t> Solver<Real>::inlet_voxels(int patch) const {
  std::vector<std::size_t> v;
  for (const auto& lk : g_.links)
    if (!lk.outlet && lk.patch == patch) v.push_back(lk.voxel);
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

template <class Real>
void Solver<Real>::set_outlet_density(int patch, double rho) {
  if (patch < 0 || patch >= g_.n_outlets) throw std::out_of_range("lbm::Solver: no such outlet patch");
  outlet_rho_[patch] = rho;
}

template <class Real>
void Solver<Real>::set_body_force(const Vec3& f) {
  cfg_.body_force = f;
  select_kernels();
}

template <class Real>
void Solver<Real>::initialize(const std::function<void(int, int, int, double&, Vec3&)>& state) {
  const std::size_t np = g_.n_pad;
  for (std::size_t x = 0; x < np; ++x) {
    double rho = 1.0;
    Vec3 u{0, 0, 0};
    if (x < g_.n_fluid) {
      const auto p = ijk_of(x);
      state(p[0], p[1], p[2], rho, u);
    }
    const double ie = eps_.empty() ? 1.0 : 1.0 / eps_[x];
    for (int q = 0; q < kQ; ++q) f_[q * np + x] = Real(equilibrium<double>(q, rho, u[0], u[1], u[2], ie));
  }
  if (!log_gamma_.empty()) std::fill(log_gamma_.begin(), log_gamma_.end(), Real(-1e30));
  t_ = 0;
}

template <class Real>
void Solver<Real>::initialize_uniform(double rho, const Vec3& u) {
  initialize([&](int, int, int, double& r, Vec3& v) { r = rho; v = u; });
}

template <class Real>
void Solver<Real>::step() {
  const KernelFn<Real> fn = kernel_[t_ & 1];
  const std::size_t nblocks = g_.n_pad / kLanes;
  // Small grids run on one thread: a fork/join per step costs more than it saves there, and
  // far more when the cores are oversubscribed.
#pragma omp parallel if (g_.n_pad >= kParallelCells)
  {
    const std::size_t nt = omp_get_num_threads(), id = omp_get_thread_num();
    const std::size_t b0 = nblocks * id / nt, b1 = nblocks * (id + 1) / nt;
    fn(kd_, b0 * kLanes, b1 * kLanes);
  }
  ++t_;
  apply_boundaries();
}

template <class Real>
Vec3 Solver<Real>::cell_force(std::size_t x) const {
  Vec3 F = cfg_.body_force;
  if (!force_.empty())
    for (int a = 0; a < 3; ++a) F[a] += force_[a * g_.n_pad + x];
  return F;
}

// The extrapolation outlet copies, for each link, the state of the fluid cell that faces the
// link's outlet voxel across the outlet face (lbm/boundary.hpp): for the link normal to the face
// that is the cell itself; for a diagonal link, whose outlet voxel lies one cell to the side, it
// is the neighbour on that side. Taking the cell's own velocity for a diagonal link instead feeds
// the slow cells next to a wall too much mass and the fast ones too little (the velocity differs
// across the aperture from one cell to the next): in a developed channel of 8 cells the last
// cells then sat 4.6 cells' pressure drop off the interior's line and the outlet drove a jet
// through the centre (tests/lbm/test_solver.cpp). A side neighbour that is not a fluid cell next
// to the same outlet falls back to the cell itself.
template <class Real>
void Solver<Real>::build_extrapolation_sources() {
  const std::size_t nb = g_.boundary_cells.size();
  std::vector<std::int64_t> bc_of_cell(g_.n_pad, -1);
  for (std::size_t b = 0; b < nb; ++b) bc_of_cell[g_.boundary_cells[b].cell] = static_cast<std::int64_t>(b);
  nee_src_.assign(g_.links.size(), 0);
  for (std::size_t b = 0; b < nb; ++b) {
    const auto& bc = g_.boundary_cells[b];
    const std::uint32_t gx = g_.grid_of_cell[bc.cell];
    const int p[3] = {static_cast<int>(gx % grid_.n[0]), static_cast<int>((gx / grid_.n[0]) % grid_.n[1]),
                      static_cast<int>(gx / (std::size_t(grid_.n[0]) * grid_.n[1]))};
    for (std::uint32_t l = bc.first; l < bc.first + bc.count; ++l) {
      const auto& lk = g_.links[l];
      nee_src_[l] = static_cast<std::uint32_t>(b);
      if (!lk.outlet) continue;
      const int normal = link_face_normal(grid_, p, lk.q, outlet_label(lk.patch));
      if (normal < 0) continue;  // an edge shared by two outlet faces
      int s[3] = {p[0], p[1], p[2]};
      for (int a = 0; a < 3; ++a)
        if (a != normal) s[a] -= kC[lk.q][a];
      if (!grid_.inside(s[0], s[1], s[2])) continue;
      const std::int32_t cell = g_.cell_of_grid[grid_.index(s[0], s[1], s[2])];
      if (cell < 0 || bc_of_cell[cell] < 0) continue;
      nee_src_[l] = static_cast<std::uint32_t>(bc_of_cell[cell]);
    }
  }
}

// Inlet/outlet links, after the kernel of step t_-1 (docs/physics.md section 2.7, lbm/boundary.hpp).
// The slot q*np + x holds the bounced value f*_opp(q)(x) on both parities; it is replaced by the
// patch condition. The cell's post-collision populations fs give rho and u (u = (sum f* c - F/2)/rho)
// and, for the extrapolation outlet, the non-equilibrium part.
template <class Real>
void Solver<Real>::apply_boundaries() {
  const std::size_t np = g_.n_pad, nb = g_.boundary_cells.size();
  const bool after_odd = (t_ & 1) == 0;
  const int nflux = static_cast<int>(flux_.size());
  if (nflux == 0) return;
  std::vector<double> flux(nflux, 0.0);
  double* fl = flux.data();
  Real* f = f_.data();
  const std::uint32_t* addr = g_.addr.data();
  const bool nee = cfg_.outlet == OutletScheme::NonEquilibriumExtrapolation;
  // Pass 1: every boundary cell's post-collision state, before any link is rewritten, so that an
  // extrapolation link can read the state of the cell its outlet voxel faces (nee_src_).
  bc_state_.resize(nb * kBoundaryState);
  double* st = bc_state_.data();
#pragma omp parallel for schedule(static) if (nb >= kParallelCells / 16)
  for (std::size_t b = 0; b < nb; ++b) {
    const std::size_t x = g_.boundary_cells[b].cell;
    double* s = st + b * kBoundaryState;  // fs[19], rho, u[3], 1/eps
    double rho = 0, m[3] = {0, 0, 0};
    for (int j = 0; j < kQ; ++j) {
      const std::size_t a = j == 0 ? x : after_odd ? addr[(opposite(j) - 1) * np + x] : opposite(j) * np + x;
      const double v = f[a];
      s[j] = v;
      rho += v;
      for (int c = 0; c < 3; ++c) m[c] += kC[j][c] * v;
    }
    const Vec3 F = cell_force(x);
    s[kQ] = rho;
    for (int c = 0; c < 3; ++c) s[kQ + 1 + c] = (m[c] - 0.5 * F[c]) / rho;
    s[kQ + 4] = eps_.empty() ? 1.0 : 1.0 / eps_[x];
  }
#pragma omp parallel for schedule(static) reduction(+ : fl[:nflux]) if (nb >= kParallelCells / 16)
  for (std::size_t b = 0; b < nb; ++b) {
    const auto& bc = g_.boundary_cells[b];
    const std::size_t x = bc.cell;
    const double* s = st + b * kBoundaryState;
    const double* u = s + kQ + 1;
    for (std::uint32_t l = bc.first; l < bc.first + bc.count; ++l) {
      const auto& lk = g_.links[l];
      Real& slot = f[lk.q * np + x];
      const double old = slot;
      double nu;
      if (!lk.outlet) nu = velocity_bounce_back(lk.q, old, link_u_[l].data());
      else if (nee) {
        const double* o = st + std::size_t(nee_src_[l]) * kBoundaryState;
        nu = pressure_extrapolation(lk.q, o[lk.q], o[kQ], o + kQ + 1, outlet_rho_[lk.patch], o[kQ + 4]);
      } else nu = anti_bounce_back(lk.q, old, outlet_rho_[lk.patch], u);
      slot = Real(nu);
      fl[(lk.outlet ? g_.n_inlets : 0) + lk.patch] += old - nu;
    }
  }
  flux_ = flux;
}

template <class Real>
void Solver<Real>::load(std::size_t x, double* f) const {
  const std::size_t np = g_.n_pad;
  if ((t_ & 1) == 0) {
    for (int q = 0; q < kQ; ++q) f[q] = f_[q * np + x];
  } else {
    f[0] = f_[x];
    for (int q = 1; q < kQ; ++q) f[q] = f_[g_.addr[(q - 1) * np + x]];
  }
}

template <class Real>
void Solver<Real>::add_momentum(std::size_t x, const Vec3& dj) {
  // The populations the next step reads, in the slots load() reads them from.
  const std::size_t np = g_.n_pad;
  for (int q = 1; q < kQ; ++q) {
    const double d = 3.0 * kW[q] * (kC[q][0] * dj[0] + kC[q][1] * dj[1] + kC[q][2] * dj[2]);
    const std::size_t a = (t_ & 1) == 0 ? q * np + x : g_.addr[(q - 1) * np + x];
    f_[a] = Real(double(f_[a]) + d);
  }
}

template <class Real>
CellState Solver<Real>::state_from(std::size_t x, const double* f) const {
  CellState s;
  double j[3] = {0, 0, 0};
  for (int q = 0; q < kQ; ++q) {
    s.rho += f[q];
    for (int c = 0; c < 3; ++c) j[c] += kC[q][c] * f[q];
  }
  const Vec3 F = cell_force(x);
  for (int c = 0; c < 3; ++c) s.u[c] = (j[c] + 0.5 * F[c]) / s.rho;
  const double ie = eps_.empty() ? 1.0 : 1.0 / eps_[x];
  std::array<double, 6> p{0, 0, 0, 0, 0, 0};
  for (int q = 1; q < kQ; ++q) {
    const double ne = f[q] - equilibrium<double>(q, s.rho, s.u[0], s.u[1], s.u[2], ie);
    for (int m = 0; m < 6; ++m) p[m] += kC[q][kPiA[m]] * kC[q][kPiB[m]] * ne;
  }
  // The kernel's invariants (lbm/strain_rate.hpp) and its tau (lbm/relaxation_rate.hpp).
  const StrainInvariant si = strain_invariant<true>(p, s.rho, s.u, F, ie);
  const double A = si.A;
  const auto add_closure = [&](const auto& closure) {
    const auto& d = si.dev;
    s.tau = closure.total_tau(s.tau, closure.input(A, d[0], d[1], d[2], d[3], d[4], d[5], s.rho));
    s.shear_rate = A / s.tau;
  };
  if (power_law_) {
    s.shear_rate = pl_.shear_rate(A, std::exp(double(log_gamma_[x])), s.tau);
    if (smagorinsky_) add_closure(SmagorinskyClosure(kd_.rate));
    if (qr_) add_closure(QRClosure(kd_.rate));
  } else {
    s.tau = tau_;
    s.shear_rate = A / tau_;
  }
  s.nu = (s.tau - 0.5) / 3.0;
  return s;
}

template <class Real>
CellState Solver<Real>::cell_state(std::size_t cell) const {
  double f[kQ];
  load(cell, f);
  return state_from(cell, f);
}

template <class Real>
CellState Solver<Real>::cell_moments(std::size_t cell) const {
  double f[kQ];
  load(cell, f);
  if (power_law_ && double(log_gamma_[cell]) < -1e29) return state_from(cell, f);
  CellState s;
  double j[3] = {0, 0, 0};
  for (int q = 0; q < kQ; ++q) {
    s.rho += f[q];
    for (int c = 0; c < 3; ++c) j[c] += kC[q][c] * f[q];
  }
  const Vec3 F = cell_force(cell);
  for (int c = 0; c < 3; ++c) s.u[c] = (j[c] + 0.5 * F[c]) / s.rho;
  s.nu = power_law_ ? pl_.viscosity(std::exp(double(log_gamma_[cell]))) : (tau_ - 0.5) / 3.0;
  return s;
}

template <class Real>
GridFields Solver<Real>::grid_fields() const {
  GridFields gf;
  gf.n = grid_.n;
  const std::size_t ng = grid_.size();
  gf.density.assign(ng, 0.0);
  gf.pressure.assign(ng, 0.0);
  gf.velocity.assign(3 * ng, 0.0);
  gf.viscosity.assign(ng, 0.0);
  gf.shear_rate.assign(ng, 0.0);
  gf.epsilon.assign(ng, 0.0);
  gf.label.resize(ng);
  for (std::size_t i = 0; i < ng; ++i) gf.label[i] = grid_.label[i];
  const std::size_t nf = g_.n_fluid;
#pragma omp parallel for schedule(static) if (nf >= kParallelCells)
  for (std::size_t x = 0; x < nf; ++x) {
    double f[kQ];
    load(x, f);
    const CellState s = state_from(x, f);
    const std::size_t gi = g_.grid_of_cell[x];
    const double eps = eps_.empty() ? 1.0 : eps_[x];
    gf.density[gi] = s.rho;
    gf.pressure[gi] = kCs2 * (s.rho / eps - 1.0);
    for (int c = 0; c < 3; ++c) gf.velocity[3 * gi + c] = s.u[c];
    gf.viscosity[gi] = s.nu;
    gf.shear_rate[gi] = s.shear_rate;
    gf.epsilon[gi] = eps;
  }
  return gf;
}

template <class Real>
Diagnosis Solver<Real>::check(TauRange range) const {
  Diagnosis d;
  const bool with_tau = range == TauRange::always;
  d.step = t_;
  const std::size_t nf = g_.n_fluid;
  std::size_t bad = nf;
  double max_mach = 0, min_tau = 1e300, max_tau = 0;
#pragma omp parallel for schedule(static) reduction(min : bad, min_tau) reduction(max : max_mach, max_tau) if (nf >= kParallelCells)
  for (std::size_t x = 0; x < nf; ++x) {
    double f[kQ];
    load(x, f);
    double rho = 0, j2 = 0, j[3] = {0, 0, 0};
    bool finite = true;
    for (int q = 0; q < kQ; ++q) {
      finite = finite && std::isfinite(f[q]);
      rho += f[q];
      for (int c = 0; c < 3; ++c) j[c] += kC[q][c] * f[q];
    }
    for (int c = 0; c < 3; ++c) j2 += j[c] * j[c];
    const double mach = std::sqrt(3.0 * j2) / rho;
    const bool ok = finite && rho >= cfg_.rho_min && rho <= cfg_.rho_max && mach <= cfg_.mach_max;
    if (!ok) { bad = std::min(bad, x); continue; }
    max_mach = std::max(max_mach, mach);
    if (!with_tau) continue;
    // With the closure the relaxation time includes the eddy viscosity, which needs the cell's
    // Pi^neq: the full state.
    const double tau = smagorinsky_ || qr_ ? state_from(x, f).tau
                       : power_law_ ? 0.5 + 3.0 * pl_.viscosity(std::exp(double(log_gamma_[x])))
                                    : tau_;
    min_tau = std::min(min_tau, tau);
    max_tau = std::max(max_tau, tau);
  }
  d.max_mach = max_mach;
  d.min_tau = with_tau ? min_tau : 0;
  d.max_tau = with_tau ? max_tau : 0;
  if (bad == nf) return d;
  if (!with_tau) {
    const Diagnosis full = check(TauRange::always);
    d.min_tau = full.min_tau;
    d.max_tau = full.max_tau;
  }
  d.ok = false;
  d.ijk = ijk_of(bad);
  double f[kQ];
  load(bad, f);
  bool finite = true;
  for (int q = 0; q < kQ; ++q) finite = finite && std::isfinite(f[q]);
  const CellState s = state_from(bad, f);
  d.rho = s.rho;
  d.tau = s.tau;
  d.shear_rate = s.shear_rate;
  d.mach = std::sqrt(3.0 * (s.u[0] * s.u[0] + s.u[1] * s.u[1] + s.u[2] * s.u[2]));
  d.reason = !finite || !std::isfinite(s.rho) ? "NaN/Inf"
             : (s.rho < cfg_.rho_min || s.rho > cfg_.rho_max) ? "density out of bounds"
                                                              : "Mach above limit";
  return d;
}

template <class Real>
double Solver<Real>::total_mass() const {
  double m = 0;
  const std::size_t np = g_.n_pad, nf = g_.n_fluid;
  for (int q = 0; q < kQ; ++q) {
    double s = 0;
    for (std::size_t x = 0; x < nf; ++x) s += f_[q * np + x];
    m += s;
  }
  return m;
}

template <class Real>
double Solver<Real>::bytes_estimate(std::size_t fluid_cells, std::size_t voxels, bool power_law, bool epsilon_field,
                                    bool force_field) {
  // Per cell: populations, 18 addresses, the block table, the mixed blocks' copy of the addresses
  // (as if every block were mixed), the voxel of each cell, the fields.
  double cell = kQ * sizeof(Real) + 2 * 18 * sizeof(std::uint32_t) + 18.0 * sizeof(std::uint32_t) / kLanes +
                sizeof(std::uint32_t);
  if (power_law) cell += sizeof(Real);
  if (epsilon_field) cell += sizeof(double);
  if (force_field) cell += 4 * sizeof(double);  // force and friction
  // Per voxel: the cell of each voxel and the label grid the solver keeps.
  const double voxel = sizeof(std::int32_t) + sizeof(Label);
  return static_cast<double>(fluid_cells) * cell + static_cast<double>(voxels) * voxel;
}

template <class Real>
std::size_t Solver<Real>::bytes() const {
  auto b = [](const auto& v) { return v.size() * sizeof(typename std::decay_t<decltype(v)>::value_type); };
  return b(f_) + b(log_gamma_) + b(eps_) + b(force_) + b(friction_) + b(link_u_) + b(outlet_rho_) + b(flux_) +
         b(nee_src_) + b(bc_state_) + b(grid_.label) + b(g_.grid_of_cell) + b(g_.cell_of_grid) + b(g_.addr) +
         b(g_.block_addr) + b(g_.mixed_blocks) + b(g_.mixed_addr) + b(g_.boundary_cells) + b(g_.links);
}

// Average over an even and an odd step: both read and write 19 populations; the odd step also
// reads the block table (18 addresses per block) and, for the (block, q) pairs that gather, the
// per-cell addresses (from mixed_addr); fields are read (gamma also written) every step.
template <class Real>
double Solver<Real>::bytes_per_update() const {
  const double gathered = static_cast<double>(g_.n_gather_dirs) * kLanes / g_.n_pad;  // per cell
  double b = 2.0 * kQ * sizeof(Real) + 0.5 * sizeof(std::uint32_t) * (18.0 / kLanes + gathered);
  if (!log_gamma_.empty()) b += 2 * sizeof(Real);
  if (!eps_.empty()) b += sizeof(double);
  if (!force_.empty()) b += 7 * sizeof(double);  // force and friction read, the applied force written
  return b;
}

template class Solver<double>;
template class Solver<float>;

}  // namespace proppant::lbm
