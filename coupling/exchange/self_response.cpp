// Lattice self-response of the exchange kernel (self_response.hpp, docs/coupling.md 5.6).
#include "coupling/exchange/self_response.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>

#include "coupling/exchange/coupler.hpp"
#include "dem/system.hpp"

namespace proppant::coupling::exchange {

namespace {
// A constant drag coefficient (lattice units): the fixed particle's force c (u_f - v) is then
// linear in the fluid velocity it reads.
double unit_coefficient(const drag::DragInput&) { return 1e-3; }
constexpr double kHasimoto = 2.837;
}  // namespace

SelfResponse lattice_self_response(const SelfResponseQuery& q) {
  SelfResponse r;
  r.box = q.period > 0 && q.period <= 64 ? q.period
                                         : std::max(16, 2 * static_cast<int>(std::ceil(4 * q.half_width)));
  const int n = r.box;
  lbm::LabelGrid grid({n, n, n}, 1.0, lbm::kFluid);
  grid.periodic = {true, true, true};
  lbm::SolverConfig sc;
  sc.collision = q.collision;
  sc.trt_magic = q.trt_magic;
  // At a kernel Reynolds number the point moves at 0.03 cells per step (well below the lattice's
  // speed of sound) and the viscosity gives the Reynolds number.
  const double speed = q.reynolds > 0 ? 0.03 : 1e-5;
  const double nu = q.reynolds > 0 ? speed * q.half_width / q.reynolds : (q.tau - 0.5) / 3;
  sc.tau = 0.5 + 3 * nu;
  sc.epsilon_field = true;
  sc.force_field = true;
  lbm::Solver<double> fluid(grid, sc);
  dem::DemConfig dc;
  dc.gravity = {0, 0, 0};
  dc.dt = 1.0;
  dc.threads = 1;
  // A grain of 1e-3 cells carries the kernel of half-width h (kernel_width h / 1e-3 diameters)
  // and deposits no noticeable volume. It moves at v with an inertia so large that the drag
  // c (u_f - v) leaves v unchanged to 1e-4 over the run: its force on the fluid is c (v - u_f).
  dem::Material heavy = dem::thesis_sand();
  heavy.density = 1e15;
  dem::DemSystem dem(dem::MaterialTable({heavy}, dem::thesis_wall()), dem::WallSet{}, dc);
  const double d = 1e-3, v = speed;
  const double c0 = 0.5 * n + 0.3;
  dem.add_particle({c0, 0.5 * n + 0.2, 0.5 * n + 0.1}, {0, 0, v}, d / 2);
  CouplerConfig cc;
  cc.drag = &unit_coefficient;
  cc.kernel_width = q.half_width / d;
  cc.min_half_width_cells = std::min(1.0, q.half_width);
  cc.scheme = q.scheme;
  cc.pressure_gradient = false;
  cc.buoyancy = false;
  cc.remove_mean_reaction = true;
  // The steady response to a steady force, measured with the explicit reaction: its mean
  // reaction is removed in the step it acts (the implicit one removes the last step's).
  cc.reaction = DragReaction::Explicit;
  FluidParticleCoupler<double> cp(fluid, dem, Units(1, 1, 1), cc);
  double prev = 0, k = 0, u_sum = 0, f_sum = 0;
  // The slowest mode of the cube decays in n^2 / (4 pi^2 nu) steps: 0.5 n^2 / nu steps are 20
  // of those (the steady state to ~1e-9).
  const int max_steps = static_cast<int>(std::ceil(0.5 * n * n / nu));
  for (int s = 1; s <= max_steps; ++s) {
    cp.step();
    r.steps = s;
    const double u = cp.particle_fluid()[0].u_f[2];
    u_sum += u;
    f_sum += unit_coefficient({}) * (dem.particles().vel[0].z - u);  // on the fluid
    if (s % 100 != 0) continue;
    k = nu * u_sum / f_sum;
    u_sum = f_sum = 0;
    if (std::abs(k - prev) < 1e-5 * std::abs(k)) break;
    prev = k;
  }
  r.kappa_box = k;
  const double unbounded = k + kHasimoto / (6 * std::numbers::pi * n);
  r.kappa = q.period > 0 ? unbounded - kHasimoto / (6 * std::numbers::pi * q.period) : unbounded;
  return r;
}

KernelResponse::KernelResponse(const SelfResponseQuery& base) : base_(base) {
  base_.reynolds = 0;
  kappa_.push_back(lattice_self_response(base_).kappa);
}

void KernelResponse::measure_up_to(double reynolds) {
  constexpr std::size_t kGrid = std::size(kKernelReynolds);
  while (kappa_.size() < kGrid && kKernelReynolds[kappa_.size() - 1] < reynolds) {
    SelfResponseQuery q = base_;
    q.reynolds = kKernelReynolds[kappa_.size()];
    kappa_.push_back(lattice_self_response(q).kappa);
  }
}

double KernelResponse::kappa(double reynolds) const {
  const std::size_t m = kappa_.size();
  const double x = std::log1p(std::max(reynolds, 0.0));
  for (std::size_t j = 1; j < m; ++j) {
    const double x1 = std::log1p(kKernelReynolds[j]);
    if (x == x1) return kappa_[j];  // a grid point: its measured value
    if (x < x1) {
      const double x0 = std::log1p(kKernelReynolds[j - 1]);
      return kappa_[j - 1] + (kappa_[j] - kappa_[j - 1]) * (x - x0) / (x1 - x0);
    }
  }
  return kappa_[m - 1];
}

namespace {
constexpr SelfVelocityInfo kModels[] = {
    {"none", SelfVelocity::None, "no correction: the drag sees the interpolated velocity, own disturbance included"},
    {"stokes_gaussian", SelfVelocity::StokesGaussian,
     "steady unbounded Stokes response of a Gaussian of the bell's width (over-corrects, docs/verification_coupled.md)"},
    {"lattice_response", SelfVelocity::LatticeResponse,
     "the LBM's own response to the kernel at the grain's kernel Reynolds number, measured per half-width as the run needs it"},
};
}  // namespace

std::span<const SelfVelocityInfo> self_velocity_models() { return kModels; }

const SelfVelocityInfo* find_self_velocity(std::string_view name) {
  for (const auto& m : kModels)
    if (m.name == name) return &m;
  return nullptr;
}

}  // namespace proppant::coupling::exchange
