#include "verify/dem/common.hpp"

#include "verify/dem/verification_bed.hpp"

namespace proppant::app::dem_problems {

using namespace dem;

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

}  // namespace proppant::app::dem_problems
