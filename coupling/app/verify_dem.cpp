// Verification problems of dem/ (PHYSICS.md sections 3 and 8), registered for `proppant verify`:
// Hertz binary and wall impacts (restitution, contact time, error vs timestep), oblique wall
// impact vs the Hertz-Mindlin rebound curve, a sphere on an incline (static / rolling /
// sliding), and, in full mode only, the settled bed and poured heap in the thesis slot
// (dem/verification_bed.cpp). Results are discussed in docs/verification_dem.md.
#include <cmath>
#include <numbers>
#include <string>

#include "coupling/app/report.hpp"
#include "dem/timestep.hpp"
#include "dem/verification.hpp"

namespace proppant::app {

namespace {

using namespace dem;

std::string fmt(const char* f, double v) {
  char b[96];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

VerifyRecord rec(std::string problem, std::string setting, std::string metric, double value,
                 double tol, double wall) {
  return {std::move(problem), std::move(setting), std::move(metric), value, tol,
          std::isfinite(value) && value <= tol, wall};
}

std::vector<VerifyRecord> binary_and_wall_impact(const VerifyOptions& o, bool wall) {
  std::vector<VerifyRecord> out;
  const std::string name = wall ? "hertz_wall_impact" : "hertz_binary_impact";
  const double r = 0.325e-3, v = 0.5;
  // Restitution, both damping choices.
  for (double e : {0.5, 0.9}) {
    for (auto model : {dem::DampingModel::spec_beta, dem::DampingModel::hertz_calibrated}) {
      ImpactResult res;
      const double w = time_call([&] { res = normal_impact(e, model, 0.2, v, r, wall); });
      const bool cal = model == dem::DampingModel::hertz_calibrated;
      const std::string s = fmt("e=%.2g ", e) + (cal ? "calibrated beta" : "spec beta") + " dt=0.2T_R";
      if (cal) {
        out.push_back(rec(name, s, "restitution_rel_err", std::abs(res.restitution - e) / e, 0.01, w));
      } else {
        // The spec formula is exact for a linear spring only: check the code against what the
        // formula gives for Hertz (the dimensionless contact ODE), and report its offset from e.
        const double expect = dem::hertz_restitution(dem::spec_beta(e));
        out.push_back(rec(name, s, "rest_err_vs_hertz_ode", std::abs(res.restitution - expect) / expect, 0.01, w));
        VerifyRecord info = rec(name, s, "info:spec_e_minus_set_e", res.restitution - e, 1, w);
        info.tolerance = NAN;
        info.passed = true;
        out.push_back(info);
      }
    }
  }
  // Contact time in the elastic limit, and errors vs the timestep fraction.
  const auto fractions = o.quick ? std::vector<double>{0.2} : std::vector<double>{0.05, 0.1, 0.2, 0.4};
  for (double f : fractions) {
    ImpactResult el, dm;
    const double w = time_call([&] {
      el = normal_impact(1.0, dem::DampingModel::spec_beta, f, v, r, wall);
      dm = normal_impact(0.5, dem::DampingModel::hertz_calibrated, f, v, r, wall);
    });
    const std::string s = fmt("dt=%.2gT_R", f) + fmt(" (%.1f steps/contact)", el.steps_per_contact);
    out.push_back(rec(name, "e=1 " + s, "contact_time_rel_err", std::abs(el.contact_time / el.hertz_time - 1),
                      f <= 0.2 ? 0.02 : 0.05, w));
    out.push_back(rec(name, "e=1 " + s, "energy_rel_err", std::abs(el.restitution - 1), f <= 0.2 ? 0.01 : 0.05, w));
    out.push_back(rec(name, "e=0.5 cal " + s, "restitution_rel_err", std::abs(dm.restitution - 0.5) / 0.5,
                      f <= 0.2 ? 0.01 : 0.05, w));
  }
  return out;
}

std::vector<VerifyRecord> oblique_impact(const VerifyOptions& o) {
  std::vector<VerifyRecord> out;
  const auto psis = o.quick ? std::vector<double>{0.3, 2.0} : std::vector<double>{0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0, 3.0, 5.0};
  for (double psi1 : psis) {
    double sim = 0, ref = 0;
    const double w = time_call([&] {
      sim = oblique_rebound(psi1, 0.2, false);
      ref = oblique_rebound(psi1, 0.0, true);
    });
    const std::string s = fmt("psi1=%.2g", psi1);
    out.push_back(rec("oblique_wall_impact", s + fmt(" psi2=%.4g", sim) + fmt(" ref=%.4g", ref), "abs_err_vs_ode", std::abs(sim - ref), 0.02, w));
    if (psi1 >= 2.0)  // gross sliding throughout: psi2 = psi1 - 1 exactly
      out.push_back(rec("oblique_wall_impact", s + " gross sliding", "abs_err_vs_psi1-1", std::abs(sim - (psi1 - 1)), 0.02, w));
  }
  return out;
}

std::vector<VerifyRecord> incline(const VerifyOptions& o) {
  std::vector<VerifyRecord> out;
  struct Case { double deg; const char* regime; };
  for (Case c : {Case{0.3, "static"}, Case{10, "rolling"}, Case{25, "sliding"}}) {
    InclineResult res;
    const double w = time_call([&] { res = incline_run(c.deg, o.quick ? 0.02 : 0.05); });
    const std::string s = fmt("theta=%.3g deg ", c.deg) + c.regime;
    if (std::string(c.regime) == "static") {
      out.push_back(rec("sphere_on_incline", s, "a/(g sin)", std::abs(res.accel) / res.g_sin, 0.02, w));
    } else {
      out.push_back(rec("sphere_on_incline", s + fmt(" a=%.4g", res.accel) + fmt(" pred=%.4g", res.accel_pred),
                        "accel_rel_err", std::abs(res.accel / res.accel_pred - 1), 0.01, w));
      out.push_back(rec("sphere_on_incline", s + fmt(" pred=%.4g", res.spin_accel_pred), "spin_accel_rel_err",
                        std::abs(res.spin_accel / res.spin_accel_pred - 1), 0.01, w));
    }
  }
  return out;
}

}  // namespace

void add_dem_verify_problems(std::vector<VerifyProblem>& out) {
  out.push_back({"hertz_binary_impact", "DEM: two spheres at 0.5 m/s: restitution, Hertz contact time, error vs dt",
                 [](const VerifyOptions& o) { return binary_and_wall_impact(o, false); }});
  out.push_back({"hertz_wall_impact", "DEM: sphere on a wall at 0.5 m/s: restitution, contact time, error vs dt",
                 [](const VerifyOptions& o) { return binary_and_wall_impact(o, true); }});
  out.push_back({"oblique_wall_impact", "DEM: rebound tangential velocity vs incidence (Hertz-Mindlin no-slip)",
                 oblique_impact});
  out.push_back({"sphere_on_incline", "DEM: static / rolling / sliding sphere vs Coulomb + rolling friction",
                 incline});
}

}  // namespace proppant::app
