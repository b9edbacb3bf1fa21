#include "verify/lbm/common.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace proppant::app::lbm_problems {

namespace {

// Decaying shear wave u_x = U sin(2 pi y / N) in a periodic box: amplitude ~ exp(-nu k^2 t).
double shear_wave_nu(int N, double tau, Collision c) {
  lbm::LabelGrid g({1, N, 1}, 1.0, lbm::kFluid);
  g.periodic = {true, true, true};
  lbm::SolverConfig cfg;
  cfg.collision = c;
  cfg.tau = tau;
  lbm::Solver<double> s(g, cfg);
  const double kw = 2 * std::numbers::pi / N, U = 1e-3;
  s.initialize([&](int, int j, int, double& rho, lbm::Vec3& u) { rho = 1; u = {U * std::sin(kw * (j + 0.0)), 0, 0}; });
  auto amp = [&] {
    double a = 0;
    for (int j = 0; j < N; ++j) a += s.cell_state(s.cell_of(g.index(0, j, 0))).u[0] * std::sin(kw * j);
    return 2 * a / N;
  };
  const double nu = (tau - 0.5) / 3;
  const int t1 = static_cast<int>(0.2 / (nu * kw * kw)) + 2, t2 = static_cast<int>(1.2 / (nu * kw * kw)) + 2;
  s.run(t1);
  const double a1 = amp();
  s.run(t2 - t1);
  const double a2 = amp();
  return std::log(a1 / a2) / (kw * kw * (t2 - t1));
}

}  // namespace

std::vector<VerifyRecord> run_shear_wave(const VerifyOptions& o) {
  std::vector<VerifyRecord> out;
  // The decay rate carries an O(k^2) lattice error: 1 % is required from N = 64 on, with the
  // bound scaled as 1/N^2 below that.
  const std::vector<int> Ns = o.quick ? std::vector<int>{64} : std::vector<int>{16, 32, 64, 128};
  for (Collision c : {Collision::BGK, Collision::TRT, Collision::Regularized, Collision::RecursiveRegularized})
    for (double tau : {0.51, 0.8, 1.5})
      for (int N : Ns) {
        double nu_m = 0;
        const double wall = time_call([&] { nu_m = shear_wave_nu(N, tau, c); });
        const double nu = (tau - 0.5) / 3, err = std::abs(nu_m / nu - 1);
        const double tol = 0.01 * std::max(1.0, 64.0 * 64.0 / (N * N));
        out.push_back(rec("shear_wave_decay", std::string(op_name(c)) + format_value(" tau=%.3g", tau) + " N=" + std::to_string(N),
                          "rel_error_viscosity", err, tol, wall, err <= tol));
      }
  return out;
}

}  // namespace proppant::app::lbm_problems
