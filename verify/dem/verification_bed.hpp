#pragma once
// Settled bed and poured heap in the thesis slot (0.2 x 0.008 x 0.1 m, 0.65 mm thesis sand),
// the long verification scenes of `proppant verify` (full mode), compared with LIGGGHTS on
// identical initial states (bench/liggghts/scenes.sh). The measurements take plain positions
// and radii, so a LIGGGHTS dump is measured by the same code.
//
// Bed: particles on a jittered lattice over the whole slot settle; solid fraction phi(z) from
// the exact sphere-slice volumes in 1/4-diameter slices over the interior 0.02 <= x <= 0.18 m;
// phi_bed = mean of phi over the bed interior (3 d above the floor to 3 d below the top); bed
// height = where phi falls below phi_bed / 2.
// Heap (column release): a narrow column of particles above the slot centre (x in 0.1 +- 5 mm)
// is released and collapses onto the floor (flat, or roughened by fixed particles).
// Pour: particles poured slowly from a small patch kept a few diameters above the growing heap
// (verify/dem/verification_pour.hpp) with thesis sand, mu_r = 0, or a higher-friction sand (mu_s = 0.5,
// mu_r = 0.1 for particles and walls: NOT the thesis material, it shows the model can heap).
// Heap measure: the surface height (top of the highest particle above the floor) in 2 mm bins;
// each flank is fitted by least squares over the bins between 20% and 80% of the peak height;
// the angle of repose is the mean of the two flank angles.
// Coarse graining: every scene can be built with parcels of s times the diameter and the same
// total mass (particles / s^3, pour rate / s^3); the rough floor keeps the real diameter.
#include <string>
#include <vector>

#include "verify/dem/scenes.hpp"

namespace proppant::dem {

struct BedMeasure {
  double solid_fraction = 0, height = 0;
};
struct HeapMeasure {
  double angle_left = 0, angle_right = 0, angle = 0, peak = 0;  // degrees, m
  double fit_length = 0;  // mean horizontal extent of the fitted bins of a flank, m
};

inline constexpr double kHeapBin = 2e-3;  // m
// Height of the highest particle top above the floor in kHeapBin bins along x.
std::vector<double> heap_profile(const std::vector<Vec3>& x, const std::vector<double>& r,
                                 const SlotScene& s);
BedMeasure measure_bed(const std::vector<Vec3>& x, const std::vector<double>& r,
                       const SlotScene& s);
HeapMeasure measure_heap(const std::vector<Vec3>& x, const std::vector<double>& r,
                         const SlotScene& s);

enum class SlotVariant {
  bed, heap, heap_no_rolling, heap_rough,
  pour, pour_no_rolling, pour_high_friction, pour_rough, pour_rough_no_rolling, pour_rough_high_friction,
  cg_bed  // settled bed in a 0.05 m long slot section, deep enough for parcels of 2 d
};
inline constexpr SlotVariant kPourVariants[] = {
    SlotVariant::pour, SlotVariant::pour_no_rolling, SlotVariant::pour_high_friction,
    SlotVariant::pour_rough, SlotVariant::pour_rough_no_rolling, SlotVariant::pour_rough_high_friction};
const char* variant_name(SlotVariant v);
bool parse_variant(const std::string& name, SlotVariant& v);
bool is_pour(SlotVariant v);
bool is_bed(SlotVariant v);
// Scene and materials of a variant; `particles` free (or poured) particles at s = 1, and the
// coarse-graining factor s (parcels of s d, particles / s^3).
SlotScene variant_scene(SlotVariant v, std::size_t particles, double coarse_grain = 1);
MaterialTable variant_materials(SlotVariant v);
double variant_end_time(SlotVariant v);  // simulated seconds until the pile is at rest (pours: 6000 particles)

struct SlotRun {
  BedMeasure bed;
  HeapMeasure heap;
  double kinetic_energy = 0;
  std::size_t particles = 0;
  std::uint64_t steps = 0;
  double dt = 0;
  std::vector<double> profile;  // heap_profile of the final state (heaps only)
};
SlotRun run_slot_variant(SlotVariant v, std::size_t particles, int threads, double coarse_grain = 1);

}  // namespace proppant::dem
