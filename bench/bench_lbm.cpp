// `proppant bench lbm`: MLUPS of the LBM kernel variants (issue 3) on a periodic box and on the
// thesis T at 1 mm voxels, with a STREAM-like triad probe measured in the same run; roofline
// MLUPS = triad bandwidth / bytes moved per fluid-cell update of the layout (docs/lbm.md).
// `proppant bench lbm-stability`: the thesis T-fracture flow run for a given physical time per
// collision operator, reporting survival, tau_min and Mach (docs/stability.md).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <omp.h>
#include <numbers>

#include "verify/report.hpp"
#include "coupling/geometry.hpp"
#include "coupling/units.hpp"
#include "coupling/dimensionless.hpp"
#include "lbm/collision_table.hpp"
#include "lbm/solver.hpp"

namespace proppant::app {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Triad a = b + s c over arrays far larger than cache; bytes counted as STREAM does (24/elem).
double triad_gbs(int threads, std::size_t n, int repeats) {
  std::vector<double> a(n), b(n), c(n);
  omp_set_num_threads(threads);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) { a[i] = 0; b[i] = 1; c[i] = 2; }
  double best = 0;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    double* pa = a.data(); const double* pb = b.data(); const double* pc = c.data();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) pa[i] = pb[i] + 3.0 * pc[i];
    best = std::max(best, 24.0 * n / seconds_since(t0) / 1e9);
  }
  if (a[n / 2] != 7.0) std::cerr << "triad probe: wrong result\n";
  return best;
}

// Thesis fluid in lattice units for inlet speed u_si at voxel dx and lattice inlet speed u_lat
// (dt = u_lat dx / u_si); the conversions are coupling/units.hpp's.
struct ThesisT {
  lbm::LabelGrid grid;
  lbm::SolverConfig cfg;
  Units units;
  double u_lat = 0;
};

ThesisT thesis_t(double u_si, lbm::Collision c, double u_lat, double dx) {
  const double rho = 1000, k = 0.0122, n = 0.727;
  ThesisT t{geom::t_fracture(0.2, 0.1, 0.008, 0.2, dx), {}, Units::from_velocity_cap(dx, u_si, u_lat, rho), u_lat};
  t.cfg.collision = c;
  t.cfg.power_law = true;
  t.cfg.power_law_params = {t.units.consistency_to_lattice(k, n), n, t.units.dynamic_viscosity_to_lattice(0.001),
                            t.units.dynamic_viscosity_to_lattice(0.6)};
  return t;
}

// Developed slot flow as the initial state of the T (primary along x, wings along y), so the
// power-law kernels do their real shear-rate work from the first timed step.
template <class Real>
void init_t_flow(lbm::Solver<Real>& s, double u, double n) {
  const auto& g = s.grid();
  const double L = 0.2, e = 0.008;
  s.initialize([&](int i, int j, int k, double& rho, lbm::Vec3& v) {
    const double x = g.origin[0] + (i + 0.5) * g.dx, y = g.origin[1] + (j + 0.5) * g.dx;
    rho = 1.0;
    const double u_max = slot_peak_velocity(u, n);
    if (x < L) v = {u_max * power_law_profile_shape(y / e - 0.5, n), 0, 0};
    else v = {0, (y > e / 2 ? 0.5 : -0.5) * u_max * power_law_profile_shape((x - L) / e - 0.5, n), 0};
  });
  for (int p = 0; p < s.num_inlets(); ++p) s.set_inlet_velocity(p, {u, 0, 0});
}

inline constexpr double kTSmagorinsky = 0.1, kTLatticeSpeed = 0.05, kTShippedLatticeSpeed = 0.1;
inline constexpr std::int64_t kTMaxStepsPerRepeat = 20;

struct Variant {
  std::string name;
  lbm::Collision c;
  bool power_law, single;
  double qr = 0;  // QR closure constant (central moment): the T's stable configuration, docs/stability.md
};

// The variants `bench lbm` times, in this order (--variant picks one).
const std::vector<Variant> kVariants = {
    {"bgk-newtonian-double", lbm::Collision::BGK, false, false},
    {"bgk-newtonian-float", lbm::Collision::BGK, false, true},
    {"trt-powerlaw-double", lbm::Collision::TRT, true, false},
    {"trt-powerlaw-float", lbm::Collision::TRT, true, true},
    {"regularized-powerlaw-double", lbm::Collision::Regularized, true, false},
    {"regularized-powerlaw-float", lbm::Collision::Regularized, true, true},
    {"recursive_regularized-powerlaw-double", lbm::Collision::RecursiveRegularized, true, false},
    {"central_moment-powerlaw-double", lbm::Collision::CentralMoment, true, false},
    {"central_moment-powerlaw-qr0.1-double", lbm::Collision::CentralMoment, true, false, 0.1},
};

template <class Real>
std::unique_ptr<lbm::Solver<Real>> make_solver(const std::string& geo, int edge, const Variant& v,
                                               lbm::CellOrder order) {
  if (geo == "t1mm") {
    ThesisT t = thesis_t(0.33, v.c, v.qr > 0 ? kTShippedLatticeSpeed : kTLatticeSpeed, 1e-3);
    t.cfg.cell_order = order;
    if (!v.power_law) { t.cfg.power_law = false; t.cfg.tau = 0.6; }
    // The thesis fluid (tau - 1/2 ~ 1e-3) started impulsively at lattice speed 0.1 diverged at
    // the inlet edge within 50-90 steps, with TRT also under the closure (docs/verification_lbm.md), so those
    // timed steps were NaN arithmetic. The power-law scenes run with the Smagorinsky closure at
    // C = 0.1 (the setup that survives the 20 s runs, docs/stability.md) at lattice speed 0.05:
    // no variant diverged within a default bench run.
    // The QR variant is the configuration the thesis case files ship (central moment, QR at
    // C = 0.1, trace relaxation 1, extrapolation outlets), at their lattice speed.
    else if (v.qr > 0) {
      t.cfg.qr = v.qr;
      t.cfg.bulk_relaxation = 1;
      t.cfg.outlet = lbm::OutletScheme::NonEquilibriumExtrapolation;
    }
    else t.cfg.smagorinsky = kTSmagorinsky;
    auto s = std::make_unique<lbm::Solver<Real>>(t.grid, t.cfg);
    init_t_flow(*s, t.u_lat, v.power_law ? 0.727 : 1.0);
    return s;
  }
  lbm::LabelGrid g({edge, edge, edge}, 1.0, lbm::kFluid);
  g.periodic = {true, true, true};
  lbm::SolverConfig cfg;
  cfg.collision = v.c;
  cfg.cell_order = order;
  cfg.tau = 0.6;
  // Power law whose Taylor-Green shear rates (~1e-3) sit on the unclamped branch.
  cfg.power_law = v.power_law;
  cfg.power_law_params = {0.01, 0.727, 1e-4, 1.0};
  if (v.qr > 0) { cfg.qr = v.qr; cfg.bulk_relaxation = 1; }
  auto s = std::make_unique<lbm::Solver<Real>>(g, cfg);
  const double w = 2 * std::numbers::pi / edge, U = 0.05;
  s->initialize([&](int i, int j, int k, double& rho, lbm::Vec3& u) {
    rho = 1.0;
    u = {U * std::sin(w * i) * std::cos(w * j) * std::cos(w * k),
         -U * std::cos(w * i) * std::sin(w * j) * std::cos(w * k), 0};
  });
  return s;
}

template <class Real>
void bench_variant(const std::string& geo, int edge, const Variant& v, const std::vector<int>& threads,
                   double bw_of(int), int repeats, double min_time, lbm::CellOrder order, int t_warmup,
                   std::vector<BenchRecord>& out) {
  for (int th : threads) {
    // A fresh start per thread count: the T's TRT scene (closure on) diverged after ~220 steps,
    // more than one thread count's timing takes.
    auto s = make_solver<Real>(geo, edge, v, order);
    omp_set_num_threads(th);
    // Warm-up: the power-law Newton solve starts cold (scalar iterations) and settles on its
    // warm start within ~10 steps; the timed steps measure the steady kernel.
    s->run(12);
    auto t0 = Clock::now();
    s->run(2);
    const double per_step = seconds_since(t0) / 2;
    std::int64_t steps = std::max<std::int64_t>(2, 2 * static_cast<std::int64_t>(min_time / per_step / 2));
    // The T's power-law scenes other than the stable configuration are timed in their first steps
    // only: TRT diverges between 74 and 134 steps from its start even with the closure
    // (docs/verification_lbm.md), and the others were not shown to last longer.
    const bool t_scene = geo == "t1mm";
    if (t_scene) steps = std::min<std::int64_t>(steps, kTMaxStepsPerRepeat);
    const std::string closure = t_scene && v.power_law && v.qr == 0 ? "-smag0.1" : "";
    const double roof = bw_of(th) * 1e9 / s->bytes_per_update() / 1e6;
    auto timed = [&](const std::string& record) {
      double best = 0;
      std::string all;
      for (int r = 0; r < repeats; ++r) {
        const auto t1 = Clock::now();
        s->run(steps);
        const double m = static_cast<double>(s->num_fluid_cells()) * steps / seconds_since(t1) / 1e6;
        best = std::max(best, m);
        all += ' ';
        all += std::to_string(m).substr(0, 6);
      }
      const auto d = s->check();
      if (!d.ok) std::cerr << "bench: " << d.message() << "\n";
      std::cerr << "  " << record << " threads " << th << ": MLUPS" << all << " (" << s->bytes_per_update()
                << " B/update, " << s->num_fluid_cells() << " cells, " << s->mixed_block_fraction() * 100
                << " % mixed blocks, " << steps << " steps each)\n";
      // A run that diverged timed NaN arithmetic, not the kernel on a flow: the record says so.
      out.push_back({"lbm", record + (d.ok ? "" : "-diverged"), th, best, "MLUPS", roof, best / roof});
      return d.ok;
    };
    const std::string record = v.name + closure + "-" + geo;
    if (!t_scene) {
      timed(record);
      continue;
    }
    if (v.qr == 0) {
      timed(record + "-startup");
      continue;
    }
    // The stable configuration runs on to a developed flow before the record that counts. Started
    // from the slot profile, the T's junction and wings adjust for several hundred steps, and in
    // that time many blocks take the power-law solve's bracketed retry (docs/lbm.md "Power law"):
    // the first 50 steps run at 0.4-0.7 of the developed rate. The start-up rate is kept as a
    // record of its own, because a run pays it once.
    if (!timed(record + "-startup")) continue;
    s->run(t_warmup);
    timed(record);
  }
}

struct BenchOpts {
  int threads = 0, edge = 128, repeats = 3, t_warmup = 1000;
  double min_time = 0.6;
  bool json = false;
  std::string geometry = "both", cell_order = "longest_run", variant;
};

double g_bw[3] = {0, 0, 0};
double bw_lookup(int th) { return g_bw[std::clamp(th, 1, 2)]; }

void run_bench(const BenchOpts& o) {
  std::vector<int> threads = o.threads > 0 ? std::vector<int>{o.threads} : std::vector<int>{1, 2};
  std::vector<BenchRecord> out;
  for (int th : threads) {
    g_bw[std::clamp(th, 1, 2)] = triad_gbs(th, 40'000'000, 5);
    out.push_back({"membw", "triad-3x320MB", th, g_bw[std::clamp(th, 1, 2)], "GB/s", std::nullopt, std::nullopt});
    std::cerr << "  triad threads " << th << ": " << g_bw[std::clamp(th, 1, 2)] << " GB/s\n";
  }
  std::vector<std::string> geos;
  if (o.geometry == "box" || o.geometry == "both") geos.push_back("box" + std::to_string(o.edge));
  if (o.geometry == "t" || o.geometry == "both") geos.push_back("t1mm");
  const auto order = o.cell_order == "scan" ? lbm::CellOrder::Scan : lbm::CellOrder::LongestRun;
  for (const auto& geo : geos)
    for (const auto& v : kVariants) {
      if (!o.variant.empty() && v.name != o.variant) continue;
      if (v.single) bench_variant<float>(geo, o.edge, v, threads, bw_lookup, o.repeats, o.min_time, order, o.t_warmup, out);
      else bench_variant<double>(geo, o.edge, v, threads, bw_lookup, o.repeats, o.min_time, order, o.t_warmup, out);
    }
  // The T's rate over the box's, per variant and thread count, from this run (issue target >= 0.8).
  const std::size_t n = out.size();
  for (std::size_t a = 0; a < n; ++a) {
    const auto& r = out[a];
    const bool startup = r.variant.ends_with("-t1mm-startup");
    if (r.bench != "lbm" || !(startup || r.variant.ends_with("-t1mm"))) continue;
    const std::string scene = startup ? "-t1mm-startup" : "-t1mm";
    const auto cut = r.variant.find("-smag0.1-t1mm");
    const std::string base = r.variant.substr(0, cut != std::string::npos ? cut : r.variant.size() - scene.size());
    for (std::size_t b = 0; b < n; ++b)
      if (out[b].bench == "lbm" && out[b].threads == r.threads &&
          out[b].variant == base + "-box" + std::to_string(o.edge))
        out.push_back({"lbm", base + scene + "/box", r.threads, r.value / out[b].value, "ratio (target >= 0.8)",
                       std::nullopt, std::nullopt});
  }
  print_bench(std::cout, out, o.json);
}

struct StabilityOpts {
  double velocity = 0.33, time = 20.0, u_lat = 0.1, max_wall = 1e30, ramp = 0.0, magic = 3.0 / 16;
  double newtonian_mu = 0;  // > 0: Newtonian fluid of this viscosity (Pa s) instead of the power law
  double smagorinsky = 0, voxel = 1e-3;
  std::string collision = "all", profile = "plug", outlet = "extrapolation";
  int check_every = 200, threads = 0;
  bool json = false;
};

// The thesis T for one collision operator with the run's options (outlet, closure, fluid).
ThesisT stability_case(const StabilityOpts& o, lbm::Collision c) {
  ThesisT t = thesis_t(o.velocity, c, o.u_lat, o.voxel);
  t.cfg.trt_magic = o.magic;
  t.cfg.smagorinsky = o.smagorinsky;
  t.cfg.outlet = o.outlet == "abb" ? lbm::OutletScheme::AntiBounceBack : lbm::OutletScheme::NonEquilibriumExtrapolation;
  if (o.newtonian_mu > 0) {
    t.cfg.power_law = false;
    t.cfg.tau = t.units.tau_of_viscosity(o.newtonian_mu);
    std::cerr << "Newtonian mu = " << o.newtonian_mu << " Pa s: tau = " << t.cfg.tau << "\n";
  }
  return t;
}

// Inlet: plug, or the developed power-law profile across the aperture (y in [0, e]), scaled to
// a mean of u over the inlet voxels; its magnitude ramps as (1 - cos)/2 over `ramp` seconds from
// rest when asked. Also the inlet's gauge pressure and the outlets' split.
class StabilityInlet {
 public:
  StabilityInlet(lbm::Solver<double>& s, const ThesisT& t, const StabilityOpts& o)
      : s_(s), t_(t), o_(o), inlet_(s.inlet_voxels(0)) {
    const auto& g = s_.grid();
    for (auto v : inlet_) mean_ += shape(static_cast<int>((v / g.n[0]) % g.n[1]), static_cast<int>(v / (g.n[0] * g.n[1])));
    mean_ /= inlet_.size();
  }
  void set(double factor) {
    s_.set_inlet_profile(0, [&](int, int j, int k) { return lbm::Vec3{factor * t_.u_lat * shape(j, k) / mean_, 0, 0}; });
  }
  // Inlet gauge pressure (Pa; the outlets are held at 0): mean over the fluid cells next to
  // the inlet voxels of c_s^2 (rho - 1) in lattice units, converted to SI.
  double pressure() const {
    double sum = 0;
    int cnt = 0;
    for (auto v : inlet_) {
      if (const auto cell = s_.cell_of(v + 1); cell >= 0) { sum += s_.cell_state(cell).rho - 1; ++cnt; }
    }
    return t_.units.pressure_to_si(sum / std::max(cnt, 1) / 3);
  }
  double split() const { return s_.outlet_flux(0) / (s_.outlet_flux(0) + s_.outlet_flux(1)); }

 private:
  // "tapered" also applies the slot profile's wall layer (width e/2) at the floor and ceiling,
  // rescaled so the mean stays u: no velocity jump at any inlet edge.
  double shape(int j, int k) const {
    const auto& g = s_.grid();
    const double y = g.origin[1] + (j + 0.5) * g.dx, z = g.origin[2] + (k + 0.5) * g.dx;
    if (o_.profile == "plug") return 1.0;
    double v = slot_peak_velocity(1.0, 0.727) * power_law_profile_shape(y / 0.008 - 0.5, 0.727);
    const double dz = std::min(z, 0.1 - z) / 0.004;
    if (o_.profile == "tapered" && dz < 1) v *= power_law_profile_shape(0.5 * (1 - dz), 0.727);
    return v;
  }
  lbm::Solver<double>& s_;
  const ThesisT& t_;
  const StabilityOpts& o_;
  std::vector<std::size_t> inlet_;
  double mean_ = 0;
};

// What a stability run reached: steps done, the last diagnosis and the last good one, the
// extremes over the checks, wall time.
struct StabilityRun {
  std::int64_t steps = 0, done = 0;
  lbm::Diagnosis d, last;
  double tau_min = 1e300, mach_max = 0, wall = 0;
};

// Steps until the physical time, a divergence or the wall limit, checking every check_every
// steps (docs/stability.md).
StabilityRun run_checked(lbm::Solver<double>& s, const ThesisT& t, const StabilityOpts& o, StabilityInlet& inlet,
                         const std::string& name) {
  StabilityRun r;
  const auto ramp_steps = static_cast<std::int64_t>(o.ramp / t.units.dt());
  inlet.set(ramp_steps > 0 ? 0.0 : 1.0);
  s.initialize_uniform();
  r.steps = static_cast<std::int64_t>(std::ceil(o.time / t.units.dt()));
  const auto t0 = Clock::now();
  std::cerr << "stability " << name << " Smagorinsky C=" << o.smagorinsky << ", dx=" << o.voxel << " m, u=" << o.velocity << " m/s, " << o.profile << " inlet, ramp " << o.ramp << " s: dt=" << t.units.dt() << " s, "
            << r.steps << " steps, nu_lat in [" << t.cfg.power_law_params.nu_min << ", "
            << t.cfg.power_law_params.nu_max << "], tau_min bound "
            << 0.5 + 3 * t.cfg.power_law_params.nu_min << "\n";
  while (r.done < r.steps && seconds_since(t0) < o.max_wall) {
    const std::int64_t n = std::min<std::int64_t>(o.check_every, r.steps - r.done);
    if (r.done < ramp_steps) {
      for (std::int64_t i = 0; i < n; ++i, ++r.done) {
        inlet.set(0.5 - 0.5 * std::cos(std::numbers::pi * std::min(1.0, double(r.done + 1) / ramp_steps)));
        s.step();
      }
    } else {
      s.run(n);
      r.done += n;
    }
    r.d = s.check();
    if (!r.d.ok) break;
    r.last = r.d;
    r.tau_min = std::min(r.tau_min, r.d.min_tau);
    r.mach_max = std::max(r.mach_max, r.d.max_mach);
    if (r.done % (50 * o.check_every) == 0)
      std::cerr << "  step " << r.done << " t=" << r.done * t.units.dt() << " s: max Mach " << r.d.max_mach
                << ", tau in [" << r.d.min_tau << ", " << r.d.max_tau << "], outflow "
                << s.outlet_flux(0) << " / " << s.outlet_flux(1) << " (split " << inlet.split() << "), inlet pressure "
                << inlet.pressure() << " Pa, wall " << seconds_since(t0) << " s\n";
  }
  r.wall = seconds_since(t0);
  return r;
}

// The run's verdict on stderr and its records (survival, tau_min, Mach, pressure, split, speed).
void report_stability(const std::string& name, const StabilityOpts& o, const ThesisT& t, const lbm::Solver<double>& s,
                      const StabilityInlet& inlet, const StabilityRun& r, std::vector<BenchRecord>& out) {
  const auto& d = r.d;
  const bool survived = d.ok && r.done == r.steps;
  std::cerr << "  " << name << ": " << (survived ? "survived" : d.ok ? "stopped (wall limit)" : "DIVERGED")
            << " after " << r.done << " steps = " << r.done * t.units.dt() << " s physical, wall " << r.wall << " s\n";
  if (!d.ok) std::cerr << "  " << d.message() << "\n  last good check: max Mach " << r.last.max_mach
                       << ", tau_min " << r.last.min_tau << "\n";
  std::string v = name + "-u" + std::to_string(o.velocity).substr(0, 4);
  if (o.smagorinsky > 0) v += "-smag" + std::to_string(o.smagorinsky).substr(0, 4);
  if (o.voxel != 1e-3) v += "-dx" + std::to_string(o.voxel * 1e3).substr(0, 4) + "mm";
  const int th = omp_get_max_threads();
  out.push_back({"lbm-stability", v + (survived ? "-survived" : d.ok ? "-incomplete" : "-diverged"), th,
                 r.done * t.units.dt(), "s simulated", o.time, r.done * t.units.dt() / o.time});
  out.push_back({"lbm-stability", v + "-tau_min", th, d.ok ? r.tau_min : std::min(r.tau_min, d.tau), "lattice", std::nullopt, std::nullopt});
  out.push_back({"lbm-stability", v + "-max_mach", th, d.ok ? r.mach_max : d.max_mach, "lattice", std::nullopt, std::nullopt});
  if (d.ok) {
    out.push_back({"lbm-stability", v + "-inlet_pressure", th, inlet.pressure(), "Pa", std::nullopt, std::nullopt});
    out.push_back({"lbm-stability", v + "-split", th, inlet.split(), "outlet 0 share", std::nullopt, std::nullopt});
  }
  out.push_back({"lbm-stability", v + "-wall", th, r.wall, "s", std::nullopt, std::nullopt});
  out.push_back({"lbm-stability", v + "-mlups", th, s.num_fluid_cells() * double(r.done) / r.wall / 1e6, "MLUPS", std::nullopt, std::nullopt});
}

void run_stability(const StabilityOpts& o) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  std::vector<std::pair<std::string, lbm::Collision>> ops;
  for (const auto& row : lbm::kCollisionTable)
    if (o.collision == "all" || o.collision == row.name) ops.emplace_back(std::string(row.name), row.op);
  std::vector<BenchRecord> out;
  for (const auto& [name, c] : ops) {
    const ThesisT t = stability_case(o, c);
    lbm::Solver<double> s(t.grid, t.cfg);
    StabilityInlet inlet(s, t, o);
    const StabilityRun r = run_checked(s, t, o, inlet, name);
    report_stability(name, o, t, s, inlet, r, out);
  }
  print_bench(std::cout, out, o.json);
}

}  // namespace

void add_lbm_bench(CLI::App& bench) {
  auto* cmd = bench.add_subcommand("lbm", "LBM MLUPS per variant (box and thesis T) with triad roofline");
  auto o = std::make_shared<BenchOpts>();
  cmd->add_option("--threads", o->threads, "OpenMP threads (default: 1 and 2)")->check(CLI::PositiveNumber);
  cmd->add_flag("--json", o->json, "Print one JSON array of records");
  cmd->add_option("--size", o->edge, "Periodic box edge in cells")->check(CLI::Range(8, 512));
  cmd->add_option("--repeat", o->repeats, "Timed repetitions per variant (best is reported)")->check(CLI::Range(1, 50));
  cmd->add_option("--min-time", o->min_time, "Seconds per timed repetition")->check(CLI::PositiveNumber);
  cmd->add_option("--geometry", o->geometry, "box, t or both")->check(CLI::IsMember({"box", "t", "both"}));
  std::string names;
  for (const auto& v : kVariants) names += (names.empty() ? "" : ", ") + v.name;
  cmd->add_option("--variant", o->variant, "Run this variant only: " + names)
      ->check([](const std::string& n) {
        for (const auto& v : kVariants)
          if (v.name == n) return std::string();
        return "not a variant of bench lbm: " + n;
      });
  cmd->add_option("--t-warmup", o->t_warmup,
                  "Steps the T's stable configuration runs before its developed-flow record (default 1000)")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--cell-order", o->cell_order, "Fluid cell numbering: longest_run (the product's) or scan (x fastest, for A/B)")
      ->check(CLI::IsMember({"longest_run", "scan"}));
  cmd->callback([o] { run_bench(*o); });

  auto* st = bench.add_subcommand("lbm-stability", "Thesis T-fracture flow for a physical time, per collision operator");
  auto so = std::make_shared<StabilityOpts>();
  st->add_option("--velocity", so->velocity, "Inlet velocity, m/s")->check(CLI::PositiveNumber);
  st->add_option("--time", so->time, "Physical time to simulate, s")->check(CLI::PositiveNumber);
  st->add_option("--u-lattice", so->u_lat, "Lattice inlet velocity (sets dt)")->check(CLI::Range(0.001, 0.3));
  std::vector<std::string> collisions;
  for (const auto& row : lbm::kCollisionTable) collisions.emplace_back(row.name);
  collisions.emplace_back("all");
  st->add_option("--collision", so->collision, "bgk, trt, regularized, recursive_regularized or all")
      ->check(CLI::IsMember(collisions));
  st->add_option("--outlet", so->outlet, "Pressure outlet: extrapolation (non-equilibrium, default) or abb (anti-bounce-back)")
      ->check(CLI::IsMember({"extrapolation", "abb"}));
  st->add_option("--ramp", so->ramp, "Ramp the inlet from rest over this many physical seconds")->check(CLI::NonNegativeNumber);
  st->add_option("--profile", so->profile,
                 "Inlet profile: plug, developed (power law across the aperture) or tapered (also at floor/ceiling)")
      ->check(CLI::IsMember({"plug", "developed", "tapered"}));
  st->add_option("--newtonian-mu", so->newtonian_mu, "Newtonian viscosity (Pa s) instead of the thesis power law")
      ->check(CLI::PositiveNumber);
  st->add_option("--magic", so->magic, "TRT magic parameter Lambda")->check(CLI::PositiveNumber);
  st->add_option("--smagorinsky", so->smagorinsky, "Smagorinsky constant C_s (0 = no closure)")->check(CLI::Range(0.0, 1.0));
  st->add_option("--voxel", so->voxel, "Voxel size, m (1e-3 = 8 cells across the aperture)")->check(CLI::Range(2e-4, 2e-3));
  st->add_option("--check-every", so->check_every, "Divergence check interval, steps")->check(CLI::PositiveNumber);
  st->add_option("--max-wall", so->max_wall, "Stop each operator after this many wall seconds")->check(CLI::PositiveNumber);
  st->add_option("--threads", so->threads, "OpenMP threads")->check(CLI::PositiveNumber);
  st->add_flag("--json", so->json, "Print one JSON array of records");
  st->callback([so] { run_stability(*so); });
}

}  // namespace proppant::app
