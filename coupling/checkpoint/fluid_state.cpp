#include "coupling/checkpoint/fluid_state.hpp"

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace proppant::checkpoint {

namespace {

std::string g(double v) { return round_trip_text(v); }
std::string opt(const std::optional<double>& v) { return v ? g(*v) : "auto"; }

volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_stop_signal(int sig) { g_signal = sig; }

}  // namespace

std::string case_fingerprint(const Scene& s, const Units& u) {
  std::ostringstream f;
  const auto& G = s.grid;
  char h[20];
  std::snprintf(h, sizeof h, "%016llx", static_cast<unsigned long long>(fnv1a(G.label.data(), G.size())));
  f << "grid = " << G.n[0] << " x " << G.n[1] << " x " << G.n[2] << "\n"
    << "grid.dx = " << g(G.dx) << "\n"
    << "grid.origin = " << g(G.origin[0]) << " " << g(G.origin[1]) << " " << g(G.origin[2]) << "\n"
    << "grid.labels (FNV-1a) = " << h << "\n"
    << "lattice.dt = " << g(u.dt()) << "\n"
    << "lattice = " << s.lattice.collision << " magic " << g(s.lattice.trt_magic) << " smagorinsky "
    << g(s.lattice.smagorinsky) << (s.lattice.qr > 0 ? " qr " + g(s.lattice.qr) : std::string()) << " precision " << s.lattice.precision << "\n"
    << "fluid = rho " << g(s.fluid.density) << (s.fluid.power_law ? " power_law k " : " newtonian mu ")
    << (s.fluid.power_law ? g(s.fluid.consistency) + " n " + g(s.fluid.flow_index) + " mu in [" + g(s.fluid.mu_min) +
                                ", " + g(s.fluid.mu_max) + "]"
                          : g(s.fluid.viscosity))
    << "\n";
  for (std::size_t k = 0; k < s.inlets.size(); ++k)
    f << "inlet." << k << " = " << s.inlets[k].name << " " << g(s.inlets[k].velocity) << " m/s " << s.inlets[k].profile
      << " ramp " << g(s.inlets[k].ramp_time) << "\n";
  for (std::size_t k = 0; k < s.outlets.size(); ++k)
    f << "outlet." << k << " = " << s.outlets[k].name << " " << g(s.outlets[k].pressure) << " Pa\n";
  const auto& P = s.particles;
  f << "particles.enabled = " << (P.enabled ? "true" : "false") << "\n";
  if (P.enabled) {
    const auto& M = P.material;
    f << "particles.material = rho " << g(M.density) << " E " << g(M.youngs_modulus) << " nu " << g(M.poisson_ratio)
      << " e " << g(M.restitution) << " mu " << g(M.friction) << " mu_r " << g(M.rolling_friction) << " cohesion "
      << g(M.cohesion_energy_density) << "\n";
    for (std::size_t k = 0; k < P.sizes.size(); ++k)
      f << "particles.size." << k << " = [" << g(P.sizes[k].d_min) << ", " << g(P.sizes[k].d_max) << "] fraction "
        << g(P.sizes[k].mass_fraction) << "\n";
    f << "particles.injection = rate " << opt(P.rate) << " loading " << opt(P.loading_lb_per_gal) << " inlet "
      << P.inlet << " coarse_graining " << g(P.coarse_graining) << "\n";
    f << "walls = G " << g(s.walls.shear_modulus) << " nu " << g(s.walls.poisson_ratio) << " mu " << g(s.walls.friction)
      << " mu_r " << g(s.walls.rolling_friction) << " e " << g(s.walls.restitution) << "\n";
    f << "dem = fraction " << g(s.dem.timestep_fraction) << " dt " << opt(s.dem.timestep) << " v_impact "
      << opt(s.dem.max_impact_speed) << " skin " << g(s.dem.skin) << "\n";
    f << "coupling = " << s.coupling.mode << " " << s.coupling.drag << " width " << g(s.coupling.kernel_width)
      << " substeps " << s.coupling.dem_substeps << " relinearize " << s.coupling.relinearize_every << " "
      << s.coupling.slurry_viscosity << " exchange " << s.coupling.exchange << " self_velocity "
      << s.coupling.self_velocity << " reaction " << s.coupling.reaction << "\n";
    f << "run.seed = " << s.run.seed << "\n";
  }
  return f.str();
}

Header make_header(const Scene& s, const Units& u, std::int64_t step, double time) {
  Header h;
  h.program_version = PROPPANT_VERSION;
  h.fingerprint = case_fingerprint(s, u);
  h.step = step;
  h.time = time;
  return h;
}

std::string checkpoint_path(const std::string& out_dir) {
  return (std::filesystem::path(out_dir) / kFileName).string();
}

namespace {
// The populations are stored in the solver's cell order (lbm/fluid_graph.hpp CellOrder): a hash
// of that order (FNV-1a over the grid index of every cell), so that a checkpoint written with
// another numbering is refused instead of restored into the wrong cells.
template <class Real>
std::uint64_t cell_layout_hash(const lbm::Solver<Real>& solver) {
  std::uint64_t h = 1469598103934665603ull;
  for (const std::uint32_t g : solver.graph().grid_of_cell)
    for (int b = 0; b < 4; ++b) h = (h ^ ((g >> (8 * b)) & 0xFFu)) * 1099511628211ull;
  return h;
}
}  // namespace

template <class Real>
void save_solver(Writer& w, lbm::Solver<Real>& solver) {
  auto a = solver.state_arrays();
  w.add_value("lbm.real_bytes", std::uint32_t(sizeof(Real)));
  w.add_value("lbm.cell_layout", cell_layout_hash(solver));
  w.add_value("lbm.step", std::int64_t(solver.time_step()));
  w.add("lbm.populations", a.populations.data(), a.populations.size_bytes());
  w.add("lbm.warm_start", a.warm_start.data(), a.warm_start.size_bytes());
  w.add("lbm.epsilon", a.epsilon.data(), a.epsilon.size_bytes());
  w.add("lbm.force", a.force.data(), a.force.size_bytes());
  w.add("lbm.flux", a.flux.data(), a.flux.size_bytes());
  w.add("lbm.outlet_rho", a.outlet_rho.data(), a.outlet_rho.size_bytes());
  w.add("lbm.link_u", a.link_u.data(), a.link_u.size_bytes());
}

namespace {
template <class T>
void restore_into(const Reader& r, const std::string& name, std::span<T> dst) {
  const auto v = r.vector<T>(name, dst.size());
  std::copy(v.begin(), v.end(), dst.begin());
}
}  // namespace

template <class Real>
void restore_solver(const Reader& r, lbm::Solver<Real>& solver) {
  const auto bytes = r.value<std::uint32_t>("lbm.real_bytes");
  if (bytes != sizeof(Real))
    throw CheckpointError(r.where() + ": populations stored in " + std::to_string(bytes * 8) + "-bit precision, the case runs " +
                          std::to_string(sizeof(Real) * 8) + "-bit");
  if (r.value<std::uint64_t>("lbm.cell_layout") != cell_layout_hash(solver))
    throw CheckpointError(r.where() + ": the populations are stored in another numbering of the fluid cells than this "
                          "program uses (written by a build with another cell order); restart with the build that wrote it");
  auto a = solver.state_arrays();
  restore_into(r, "lbm.populations", a.populations);
  restore_into(r, "lbm.warm_start", a.warm_start);
  restore_into(r, "lbm.epsilon", a.epsilon);
  restore_into(r, "lbm.force", a.force);
  restore_into(r, "lbm.flux", a.flux);
  restore_into(r, "lbm.outlet_rho", a.outlet_rho);
  restore_into(r, "lbm.link_u", a.link_u);
  solver.set_time_step(r.value<std::int64_t>("lbm.step"));
}

template void save_solver(Writer&, lbm::Solver<double>&);
template void save_solver(Writer&, lbm::Solver<float>&);
template void restore_solver(const Reader&, lbm::Solver<double>&);
template void restore_solver(const Reader&, lbm::Solver<float>&);

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  std::signal(SIGXFSZ, SIG_IGN);
}

int stop_signal() { return g_signal; }
void request_stop(int signal) { g_signal = signal; }

}  // namespace proppant::checkpoint
