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
// Heap: a narrow column of particles above the slot centre (x in 0.1 +- 5 mm) is released and
// pours onto the floor (flat, or roughened by fixed particles). The surface height in 2 mm
// bins; each flank is fitted by least squares between 20% and 80% of the peak height; the angle
// of repose is the mean of the two flank angles.
#include <string>
#include <vector>

#include "dem/scenes.hpp"

namespace proppant::dem {

struct BedMeasure {
  double solid_fraction = 0, height = 0;
};
struct HeapMeasure {
  double angle_left = 0, angle_right = 0, angle = 0, peak = 0;  // degrees, m
};

BedMeasure measure_bed(const std::vector<Vec3>& x, const std::vector<double>& r,
                       const SlotScene& s);
HeapMeasure measure_heap(const std::vector<Vec3>& x, const std::vector<double>& r,
                         const SlotScene& s);

enum class SlotVariant { bed, heap, heap_no_rolling, heap_rough };
const char* variant_name(SlotVariant v);
bool parse_variant(const std::string& name, SlotVariant& v);
// Scene and materials of a variant; `particles` free particles.
SlotScene variant_scene(SlotVariant v, std::size_t particles);
MaterialTable variant_materials(SlotVariant v);
double variant_end_time(SlotVariant v);  // simulated seconds until the pile is at rest

struct SlotRun {
  BedMeasure bed;
  HeapMeasure heap;
  double kinetic_energy = 0;
  std::size_t particles = 0;
};
SlotRun run_slot_variant(SlotVariant v, std::size_t particles, int threads);

// Positions and radii of the free particles of a LIGGGHTS `dump custom ... id type radius x y z`.
bool read_liggghts_dump(const std::string& path, std::vector<Vec3>& x, std::vector<double>& r,
                        std::string& error);

}  // namespace proppant::dem
