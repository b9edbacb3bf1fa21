// The verification problems of dem/ (docs/physics.md sections 3 and 8), one file each in verify/dem/,
// registered for `proppant verify` in this order: Hertz binary and wall impacts (restitution,
// contact time, error vs timestep), oblique wall impact vs the Hertz-Mindlin rebound curve, a
// sphere on an incline (static / rolling / sliding), and, in full mode only, the settled bed and
// poured heap in the thesis slot (verify/dem/verification_bed.cpp). Results are discussed in docs/verification_dem.md.
#include "verify/dem/common.hpp"

namespace proppant::app {

using namespace dem_problems;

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
