#include "verify/lbm/common.hpp"

#include <algorithm>
#include <cmath>

#include "lbm/collision_table.hpp"

namespace proppant::app::lbm_problems {

const char* op_name(Collision c) {
  return lbm::collision_name(c).data();  // the table's names are string literals
}

VerifyRecord rec(std::string problem, std::string setting, std::string metric, double v, double tol,
                 double wall, bool passed) {
  return {std::move(problem), std::move(setting), std::move(metric), v, tol, passed, wall};
}

lbm::LabelGrid plate_channel(int N) {
  lbm::LabelGrid g({1, N + 2, 1}, 1.0, lbm::kFluid);
  g.periodic = {true, false, true};
  g.at(0, 0, 0) = lbm::kSolid;
  g.at(0, N + 1, 0) = lbm::kSolid;
  return g;
}

std::vector<double> run_to_steady(lbm::Solver<double>& s, int N, int max_steps, double rel, int& steps) {
  std::vector<double> prev(N, 0.0);
  steps = 0;
  while (steps < max_steps) {
    s.run(50);
    steps += 50;
    double change = 0, norm = 0;
    for (int j = 1; j <= N; ++j) {
      const double u = s.cell_state(s.cell_of(s.grid().index(0, j, 0))).u[0];
      change = std::max(change, std::abs(u - prev[j - 1]));
      norm = std::max(norm, std::abs(u));
      prev[j - 1] = u;
    }
    if (!std::isfinite(norm) || change < rel * norm) break;
  }
  return prev;
}

double fit_order(const std::vector<int>& Ns, const std::vector<double>& err) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double m = static_cast<double>(Ns.size());
  for (std::size_t i = 0; i < Ns.size(); ++i) {
    const double x = std::log(1.0 / Ns[i]), y = std::log(err[i]);
    sx += x; sy += y; sxx += x * x; sxy += x * y;
  }
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

}  // namespace proppant::app::lbm_problems
