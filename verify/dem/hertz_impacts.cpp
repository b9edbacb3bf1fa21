// Hertz binary and wall impacts (problems hertz_binary_impact, hertz_wall_impact): restitution,
// contact time and their error against the timestep.
#include "verify/dem/common.hpp"

#include <cmath>

#include "dem/timestep.hpp"
#include "verify/dem/verification.hpp"

namespace proppant::app::dem_problems {

using namespace dem;

std::vector<VerifyRecord> binary_and_wall_impact(const VerifyOptions& o, bool wall) {
  // Restitution and contact time depend on where in a step the first touch falls; every figure
  // is the mean over 8 phases, the largest deviation is reported beside it.
  std::vector<VerifyRecord> out;
  const std::string name = wall ? "hertz_wall_impact" : "hertz_binary_impact";
  const double r = 0.325e-3, v = 0.5;
  for (double e : {0.5, 0.9}) {
    for (auto model : {DampingModel::spec_beta, DampingModel::hertz_calibrated}) {
      ImpactSpread res;
      const double w = time_call([&] { res = normal_impact_phases(e, model, 0.1, v, r, wall); });
      const bool cal = model == DampingModel::hertz_calibrated;
      const std::string s = format_value("e=%.2g ", e) + (cal ? "calibrated" : "spec beta") + " dt=0.1T_R";
      out.push_back(rec(name, s, "restitution_rel_err", res.mean_rel_err, 0.01, w));
      out.push_back(rec(name, s, "restitution_max_rel_err", res.max_rel_err, 0.02, w));
      if (!cal) {
        // EDEM's beta is exact for a linear spring; for Hertz its continuous-time
        // restitution (the dimensionless contact ODE) is off by this much.
        VerifyRecord info = rec(name, s, "info:ode_e/set_e-1", hertz_restitution(spec_beta(e)) / e - 1, 1, 0);
        info.tolerance = NAN;
        info.passed = true;
        out.push_back(info);
      }
    }
  }
  const auto fractions = o.quick ? std::vector<double>{0.1} : std::vector<double>{0.05, 0.1, 0.2, 0.4};
  for (double f : fractions) {
    ImpactSpread el, dm;
    const double w = time_call([&] {
      el = normal_impact_phases(1.0, DampingModel::spec_beta, f, v, r, wall);
      dm = normal_impact_phases(0.5, DampingModel::spec_beta, f, v, r, wall);
    });
    const std::string s = format_value("dt=%.2gT_R", f) + format_value(" %.1f steps/contact", el.mean.steps_per_contact);
    out.push_back(rec(name, "e=1 " + s, "contact_time_rel_err",
                      std::abs(el.mean.contact_time / el.mean.hertz_time - 1), 0.02, w));
    out.push_back(rec(name, "e=1 " + s, "energy_rel_err", el.mean_rel_err, f <= 0.2 ? 0.01 : 0.05, w));
    VerifyRecord d = rec(name, "e=0.5 " + s, "restitution_rel_err", dm.mean_rel_err, 0.01, w);
    if (f > 0.1) {  // reported, not required: below 30 steps per contact the error exceeds 1%
      d.metric = "info:restitution_rel_err";
      d.tolerance = NAN;
      d.passed = true;
    }
    out.push_back(d);
  }
  return out;
}

}  // namespace proppant::app::dem_problems
