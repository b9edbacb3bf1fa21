#include "verify/dem/common.hpp"

#include <cmath>

#include "verify/dem/verification_bed.hpp"

namespace proppant::app::dem_problems {

using namespace dem;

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
    const std::string set = format_value("cg-bed s=%g", s) + format_value(" %g parcels", static_cast<double>(b.particles));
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
      const std::string set = std::string(variant_name(v)) + format_value(" s=%g", s) + format_value(" %g parcels", static_cast<double>(h.particles));
      write_profile(std::string(variant_name(v)) + format_value("-s%g", s), h.profile);
      out.push_back(info(p, set, "angle", h.heap.angle, w));
      out.push_back(info(p, set, "peak", h.heap.peak, w));
      if (s == 1) { ref = h; w_ref = w; continue; }
      out.push_back(rec(p, set, "angle_abs_diff_vs_s1", std::abs(h.heap.angle - ref.heap.angle), 3.0, w));
      out.push_back(info(p, set, "run_time_saving", w_ref / w, 0));
    }
  }
  return out;
}

}  // namespace proppant::app::dem_problems
