// Verification problems of dem/ (PHYSICS.md sections 3 and 8), registered for `proppant verify`:
// Hertz binary and wall impacts (restitution, contact time, error vs timestep), oblique wall
// impact vs the Hertz-Mindlin rebound curve, a sphere on an incline (static / rolling /
// sliding), and, in full mode only, the settled bed and poured heap in the thesis slot
// (dem/verification_bed.cpp). Results are discussed in docs/verification_dem.md.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <numbers>
#include <optional>
#include <string>

#include "verify/report.hpp"
#include "dem/timestep.hpp"
#include "verify/dem/verification.hpp"
#include "verify/dem/verification_bed.hpp"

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
      const std::string s = fmt("e=%.2g ", e) + (cal ? "calibrated" : "spec beta") + " dt=0.1T_R";
      out.push_back(rec(name, s, "restitution_rel_err", res.mean_rel_err, 0.01, w));
      out.push_back(rec(name, s, "restitution_max_rel_err", res.max_rel_err, 0.02, w));
      if (!cal) {
        // The spec's beta is exact for a linear spring; for Hertz its continuous-time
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
    const std::string s = fmt("dt=%.2gT_R", f) + fmt(" %.1f steps/contact", el.mean.steps_per_contact);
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

std::vector<VerifyRecord> oblique_impact(const VerifyOptions& o) {
  std::vector<VerifyRecord> out;
  const auto psis = o.quick ? std::vector<double>{0.3, 3.0} : std::vector<double>{0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0, 3.0, 5.0};
  for (double psi1 : psis) {
    double sim = 0, ref = 0;
    const double w = time_call([&] {
      sim = oblique_rebound(psi1, 0.2, false);
      ref = oblique_rebound(psi1, 0.0, true);
    });
    const std::string s = fmt("psi1=%.2g", psi1);
    // At 13 steps per contact the stick-slip transitions of the discrete contact shift psi2 by
    // up to ~0.13 near psi1 = 1 (docs/verification_dem.md shows the whole curve).
    out.push_back(rec("oblique_wall_impact", s + fmt(" psi2=%.4g", sim) + fmt(" ref=%.4g", ref),
                      "abs_err_vs_ode", std::abs(sim - ref), 0.15, w));
    if (psi1 >= 3.0)  // gross sliding: Coulomb with a compressive normal force gives psi1 - 1
      out.push_back(rec("oblique_wall_impact", s + " gross sliding", "abs_err_vs_psi1-1",
                        std::abs(sim - (psi1 - 1)), 0.05, w));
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

// LIGGGHTS figures for the same scenes (bench/liggghts/scenes.sh): "scene metric value" lines.
std::map<std::string, double> liggghts_results() {
  std::map<std::string, double> m;
  std::ifstream f(std::string(PROPPANT_SOURCE_DIR) + "/bench/liggghts/results_liggghts.txt");
  std::string scene, metric;
  double v = 0;
  while (f >> scene >> metric >> v) m[scene + " " + metric] = v;
  return m;
}

VerifyRecord info(std::string problem, std::string setting, std::string metric, double value,
                  double wall) {
  VerifyRecord r{std::move(problem), std::move(setting), "info:" + metric, value, NAN, true, wall};
  return r;
}

// "scene proppant/LIGGGHTS metric" info records and, if LIGGGHTS has the figure, a comparison.
struct LiggghtsComparison {
  std::map<std::string, double> lig = liggghts_results();
  std::vector<VerifyRecord>& out;
  std::optional<double> find(const std::string& scene, const std::string& metric) const {
    const auto it = lig.find(scene + " " + metric);
    return it == lig.end() ? std::nullopt : std::optional<double>(it->second);
  }
  // Relative difference against tol (or absolute difference if `absolute`); tol = NaN: reported
  // only. `lig_scene` names the LIGGGHTS result (default: the same scene).
  void compare(const std::string& problem, const std::string& scene, const std::string& metric,
               double ours, double tol, double wall, bool absolute = false, std::string lig_scene = {}) {
    if (lig_scene.empty()) lig_scene = scene;
    out.push_back(info(problem, scene + " proppant", metric, ours, wall));
    const auto l = find(lig_scene, metric);
    if (!l) return;
    out.push_back(info(problem, lig_scene + " LIGGGHTS", metric, *l, 0));
    const std::string m = metric + (absolute ? "_abs_diff" : "_rel_diff");
    const double d = absolute ? std::abs(ours - *l) : std::abs(ours / *l - 1);
    out.push_back(std::isnan(tol) ? info(problem, scene + " vs LIGGGHTS", m, d, wall)
                                  : rec(problem, scene + " vs LIGGGHTS", m, d, tol, wall));
  }
};

// Full mode only: 14 minutes of settling (1 thread, loaded machine). Ours vs LIGGGHTS on
// identical initial states.
std::vector<VerifyRecord> slot_settled_bed(const VerifyOptions& o) {
  std::vector<VerifyRecord> out;
  if (o.quick) return out;
  LiggghtsComparison c{.out = out};
  SlotRun bed;
  const double w = time_call([&] { bed = run_slot_variant(SlotVariant::bed, 50000, o.threads); });
  c.compare("slot_settled_bed", "bed", "solid_fraction", bed.bed.solid_fraction, 0.03, w);
  c.compare("slot_settled_bed", "bed", "bed_height", bed.bed.height, 0.05, w);
  return out;
}

constexpr std::size_t kPourParticles = 6000;

// PROPPANT_HEAP_PROFILES=DIR: the final heap surface (x, height in kHeapBin bins) of each pour
// goes to DIR/<scene>.profile, for the figures of docs/verification_dem.md.
void write_profile(const std::string& name, const std::vector<double>& h) {
  const char* dir = std::getenv("PROPPANT_HEAP_PROFILES");
  if (!dir || !*dir) return;
  std::ofstream f(std::string(dir) + "/" + name + ".profile");
  for (std::size_t b = 0; b < h.size(); ++b) f << (b + 0.5) * kHeapBin << " " << h[b] << "\n";
}

// Full mode only (about 2 minutes per scene): 6000 particles poured slowly from a patch kept
// 4 d above the heap, thesis sand / mu_r = 0 / mu_s = 0.5 + mu_r = 0.1 (not the thesis
// material), on the flat floor and on the floor roughened by fixed particles, vs LIGGGHTS.
// Where LIGGGHTS finds a heap (angle > 5 deg) the angles are compared (3 deg); where the pour
// spreads into a layer the angle is meaningless and the peak height is compared (25 %).
std::vector<VerifyRecord> slot_poured_heap(const VerifyOptions& o) {
  std::vector<VerifyRecord> out;
  if (o.quick) return out;
  LiggghtsComparison c{.out = out};
  std::map<SlotVariant, double> angle;
  const std::string p = "slot_poured_heap";
  for (auto v : kPourVariants) {
    SlotRun h;
    const double w = time_call([&] { h = run_slot_variant(v, kPourParticles, o.threads); });
    const std::string scene = variant_name(v);
    write_profile(scene, h.profile);
    out.push_back(rec(p, scene + fmt(" %g poured", static_cast<double>(h.particles)), "missing_particles",
                      static_cast<double>(kPourParticles - h.particles), 0, w));
    out.push_back(info(p, scene + " proppant", "flank_fit_length/d", h.heap.fit_length / 0.65e-3, 0));
    out.push_back(info(p, scene + " proppant", "kinetic_energy_J", h.kinetic_energy, 0));
    // LIGGGHTS's cdt rolling torque between particles uses R_i R_j/(R_i+R_j), half the EDEM
    // type A arm R_i used here; a run with the particle coefficient doubled (scenes.sh
    // MATCH_ROLLING=1) has the same law and is the reference when present.
    const std::string matched = scene + ":rolling-matched";
    const std::string ref = c.find(matched, "angle") ? matched : scene;
    if (ref != scene)
      if (const auto as_is = c.find(scene, "angle"))
        out.push_back(info(p, scene + " LIGGGHTS cdt as is", "angle", *as_is, 0));
    const auto lig_angle = c.find(ref, "angle");
    const bool heap = lig_angle && *lig_angle > 5;
    c.compare(p, scene, "angle", h.heap.angle, heap ? 3.0 : NAN, w, true, ref);
    c.compare(p, scene, "peak", h.heap.peak, heap ? NAN : 0.25, w, false, ref);
    angle[v] = h.heap.angle;
  }
  // The roughened floor holds the thesis sand's pour that the flat floor lets spread.
  out.push_back(rec(p, "thesis sand: angle(flat)/angle(rough)", "angle_ratio",
                    angle[SlotVariant::pour] / angle[SlotVariant::pour_rough], 0.5, 0));
  return out;
}

// Full mode only: coarse graining s = 1, 1.5, 2 (parcels of s d, same total mass) on the settled
// bed (0.05 m slot section) and the poured heaps on the rough floor; error against run time.
std::vector<VerifyRecord> coarse_graining(const VerifyOptions& o) {
  std::vector<VerifyRecord> out;
  if (o.quick) return out;
  const std::string p = "coarse_graining";
  SlotRun ref;
  double w_ref = 0;
  for (double s : {1.0, 1.5, 2.0}) {
    SlotRun b;
    const double w = time_call([&] { b = run_slot_variant(SlotVariant::cg_bed, 30000, o.threads, s); });
    const std::string set = fmt("cg-bed s=%g", s) + fmt(" %g parcels", static_cast<double>(b.particles));
    out.push_back(info(p, set, "solid_fraction", b.bed.solid_fraction, w));
    out.push_back(info(p, set, "bed_height", b.bed.height, w));
    if (s == 1) { ref = b; w_ref = w; continue; }
    out.push_back(rec(p, set, "solid_fraction_rel_diff_vs_s1", std::abs(b.bed.solid_fraction / ref.bed.solid_fraction - 1), 0.05, w));
    out.push_back(rec(p, set, "bed_height_rel_diff_vs_s1", std::abs(b.bed.height / ref.bed.height - 1), 0.05, w));
    out.push_back(info(p, set, "run_time_saving", w_ref / w, 0));
  }
  for (auto v : {SlotVariant::pour_rough, SlotVariant::pour_rough_high_friction}) {
    for (double s : {1.0, 1.5, 2.0}) {
      SlotRun h;
      const double w = time_call([&] { h = run_slot_variant(v, kPourParticles, o.threads, s); });
      const std::string set = std::string(variant_name(v)) + fmt(" s=%g", s) + fmt(" %g parcels", static_cast<double>(h.particles));
      write_profile(std::string(variant_name(v)) + fmt("-s%g", s), h.profile);
      out.push_back(info(p, set, "angle", h.heap.angle, w));
      out.push_back(info(p, set, "peak", h.heap.peak, w));
      if (s == 1) { ref = h; w_ref = w; continue; }
      out.push_back(rec(p, set, "angle_abs_diff_vs_s1", std::abs(h.heap.angle - ref.heap.angle), 3.0, w));
      out.push_back(info(p, set, "run_time_saving", w_ref / w, 0));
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
  out.push_back({"slot_settled_bed", "DEM (full mode only, ~15 min): settled bed in the thesis slot vs LIGGGHTS",
                 slot_settled_bed});
  out.push_back({"slot_poured_heap", "DEM (full mode only, ~12 min): angle of repose of slow pours, flat and rough floor, vs LIGGGHTS",
                 slot_poured_heap});
  out.push_back({"coarse_graining", "DEM (full mode only, ~25 min): bed and heap with parcels of 1.5 d and 2 d vs 1 d",
                 coarse_graining});
}

}  // namespace proppant::app
