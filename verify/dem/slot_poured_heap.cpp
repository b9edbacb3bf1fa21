#include "verify/dem/common.hpp"

#include <cmath>
#include <map>

#include "verify/dem/verification_bed.hpp"

namespace proppant::app::dem_problems {

using namespace dem;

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
    out.push_back(rec(p, scene + format_value(" %g poured", static_cast<double>(h.particles)), "missing_particles",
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

}  // namespace proppant::app::dem_problems
