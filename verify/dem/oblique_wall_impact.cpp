// Oblique wall impact against the Hertz-Mindlin rebound curve (problem oblique_wall_impact).
#include "verify/dem/common.hpp"

#include <cmath>

#include "verify/dem/verification.hpp"

namespace proppant::app::dem_problems {

using namespace dem;

std::vector<VerifyRecord> oblique_impact(const VerifyOptions& o) {
  std::vector<VerifyRecord> out;
  const auto psis = o.quick ? std::vector<double>{0.3, 3.0} : std::vector<double>{0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0, 3.0, 5.0};
  for (double psi1 : psis) {
    double sim = 0, ref = 0;
    const double w = time_call([&] {
      sim = oblique_rebound(psi1, 0.2, false);
      ref = oblique_rebound(psi1, 0.0, true);
    });
    const std::string s = format_value("psi1=%.2g", psi1);
    // At 13 steps per contact the stick-slip transitions of the discrete contact shift psi2 by
    // up to ~0.13 near psi1 = 1 (docs/verification_dem.md shows the whole curve).
    out.push_back(rec("oblique_wall_impact", s + format_value(" psi2=%.4g", sim) + format_value(" ref=%.4g", ref),
                      "abs_err_vs_ode", std::abs(sim - ref), 0.15, w));
    if (psi1 >= 3.0)  // gross sliding: Coulomb with a compressive normal force gives psi1 - 1
      out.push_back(rec("oblique_wall_impact", s + " gross sliding", "abs_err_vs_psi1-1",
                        std::abs(sim - (psi1 - 1)), 0.05, w));
  }
  return out;
}

}  // namespace proppant::app::dem_problems
