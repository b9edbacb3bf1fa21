#pragma once
// The fluid's measured error against the FV reference, one row per configuration measured
// (docs/accuracy.md "The thesis geometries against the FV"): what `proppant check` prints as
// the expected error and speed of a case at those settings. A row holds for the thesis fluid
// only; another fluid or setting gets "not measured", never an extrapolation.
#include <array>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "coupling/scene.hpp"

namespace proppant::app {

struct AccuracyRow {
  // Settings the figures were measured at.
  std::string_view collision;
  double qr, smagorinsky, bulk_relaxation;
  std::string_view outlet;
  int cells_across;          // aperture / voxel_size
  double u_lattice_max;      // lattice speed of the developed slot peak at this inlet speed
  double inlet_velocity;     // m/s
  std::string_view inlet_profile;  // the inlet's profile ("plug": its edges are singular, and the drop is measured next to them)
  std::string_view scene;    // what it was measured on, and the reference
  // Errors against the finest FV mesh, in %: centreline p(0.05 m) - p(0.15 m); the largest of
  // the centreline velocities at x = 0.05, 0.10, 0.15 m; the largest aperture-profile error at
  // x = 0.1 m as a share of the profile's peak; the inlet-to-outlet pressure drop.
  double centre_dp, centre_u, profile, drop;
  double mlups;              // fluid-only `proppant run` of the T, 2 threads, quiet machine
  double seconds_to_steady;  // simulated time after which the drop changes by < 0.1 %; 0: it did not within the run
};

// Measured with the commands of docs/accuracy.md (fluid-only `proppant run` of the case file for
// 20 s, then `proppant compare` against bench/openfoam/run.sh's finest mesh of that scene).
inline constexpr std::array<AccuracyRow, 4> kAccuracyTable{{
    {"central_moment", 0.1, 0, 1, "extrapolation", 8, 0.142, 0.33, "plug",
     "thesis case 2 (T) at 0.33 m/s against the 24-cell FV", 2.6, 2.8, 3.8, 29, 57, 8},
    {"central_moment", 0.1, 0, 1, "extrapolation", 8, 0.142, 0.44, "plug",
     "thesis case 2 (T) at 0.44 m/s against the 16-cell FV", 1.1, 4.1, 5.1, 25, 57, 0},
    {"central_moment", 0.1, 0, 1, "extrapolation", 8, 0.142, 0.33, "plug",
     "thesis case 1 (planar slot) at 0.33 m/s against the 24-cell FV", 0.95, 3.0, 3.8, 10, 57, 4},
    // 8 s, not 20: the drop's mean over 6-8 s (it swings by +-1 % there); the profile from the
    // FV's lines at 1 mm (tools/compare_lines.py); the rate is the 8-cell run's.
    {"central_moment", 0.1, 0, 1, "extrapolation", 12, 0.142, 0.33, "power_law",
     "thesis case 2 (T) at 0.33 m/s, developed inlet, against the 24-cell 1 mm FV (converged in N)", 4.4, 0.66, 1.5,
     10.2, 57, 0},
}};

// The thesis fluid is FluidSpec's default (coupling/scene.hpp).
inline bool thesis_fluid(const FluidSpec& f) {
  const FluidSpec t;
  auto near = [](double a, double b) { return std::abs(a - b) <= 1e-3 * std::abs(b); };
  return f.power_law && near(f.consistency, t.consistency) && near(f.flow_index, t.flow_index) &&
         near(f.mu_min, t.mu_min) && near(f.mu_max, t.mu_max) && near(f.density, t.density);
}

// The rows measured at this scene's settings (fluid, operator, closures, cells across the
// aperture, lattice speed, inlet speed and profile), each on its own scene.
inline std::vector<const AccuracyRow*> find_accuracy(const Scene& s, double aperture) {
  std::vector<const AccuracyRow*> found;
  if (!thesis_fluid(s.fluid) || s.lattice.dt || s.lattice.velocity_scale || s.inlets.size() != 1) return found;
  const double inlet_velocity = s.inlets[0].velocity;
  const int cells = static_cast<int>(std::lround(aperture / s.voxel_size));
  for (const auto& r : kAccuracyTable)
    if (r.collision == s.lattice.collision && r.qr == s.lattice.qr && r.smagorinsky == s.lattice.smagorinsky &&
        r.bulk_relaxation == s.lattice.bulk_relaxation && r.outlet == s.lattice.outlet && r.cells_across == cells &&
        s.lattice.precision == "double" &&
        std::abs(r.u_lattice_max - s.lattice.u_lattice_max) <= 1e-6 &&
        std::abs(r.inlet_velocity - inlet_velocity) <= 1e-6 && r.inlet_profile == s.inlets[0].profile)
      found.push_back(&r);
  return found;
}

}  // namespace proppant::app
