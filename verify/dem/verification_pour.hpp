#pragma once
// A slow pour onto the floor of the thesis slot, for the angle of repose (docs/verification_dem.md):
// particles fall from a small patch (SlotScene::pour) whose lower face is moved, every stage, to a
// fixed gap above the current heap top, so the drop height stays a few diameters while the heap
// grows. The same stages are written for LIGGGHTS (bench/liggghts_io.hpp write_liggghts_pour, bench/liggghts/pour.in):
// the same patch, rate, batch period, velocity and heap-top rule; only the random positions
// differ (each code's own generator).
//
// Insertion goes through DemSystem::add_particle between steps (the patch moves, which the
// system's fixed inlets cannot). add_particle makes the next step recompute the forces once at
// unchanged positions, which adds one extra tangential-spring increment (v_t dt) to the contacts
// present, once per batch (every `period`, 138 steps at the thesis dt): a 0.7 % faster spring
// loading during the pour, nothing after it.
#include <string>

#include "dem/insertion.hpp"
#include "verify/dem/scenes.hpp"

namespace proppant::dem {

// Highest particle top (z + r) among particles slower than `slow` (fixed ones included), or
// the floor (0) if there is none: the heap top, ignoring particles still falling.
double heap_top(const ParticleData& pd, double slow);

// Steps between insertion batches and per stage, and the particles of one stage.
struct PourSchedule {
  long period_steps = 0, stage_steps = 0, settle_steps = 0;
  std::size_t per_stage = 0;
  double depth = 0;  // thickness of the insertion slab, m (as Inserter: max(v period, d))
};
PourSchedule pour_schedule(const SlotScene& s, double dt);

// The insertion patch of stage k with the heap top at `top`.
InsertionPatch pour_patch(const SlotScene& s, double dt, double top, int k);

// Pours s.pour.count particles into `sys` (walls and floor already there) and lets them settle;
// returns the number poured. Every stage inserts at most per_stage; stages repeat until all are in.
std::size_t run_pour(DemSystem& sys, const SlotScene& s);

}  // namespace proppant::dem
