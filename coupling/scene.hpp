#pragma once
// A validated scene, in SI units, as read from a case file by coupling/app/case_loader (docs/case-format.md). Nothing here is
// in lattice units; coupling/units.hpp converts. The initializers are the case file's defaults
// (the loader reads them from here).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "coupling/geometry.hpp"
#include "lbm/labels.hpp"

namespace proppant {

struct InletSpec {
  std::string name;
  double velocity = 0;          // m/s, mean normal velocity into the domain
  std::string profile = "plug"; // "plug" or "power_law" (developed across the aperture)
  double ramp_time = 0.02;      // s; velocity rises as (1 - cos(pi t / ramp)) / 2, no impulsive start
};

struct OutletSpec {
  std::string name;
  double pressure = 0;          // Pa, gauge
};

struct FluidSpec {
  double density = 1000;        // kg/m^3
  bool power_law = true;
  double viscosity = 1e-3;      // Pa s (Newtonian)
  double consistency = 0.0122;  // k, Pa s^n
  double flow_index = 0.727;    // n
  double mu_min = 1e-3, mu_max = 0.6;  // Pa s, clamp of the power law
};

struct LatticeSpec {
  std::string collision = "trt";  // "bgk", "trt", "regularized", "recursive_regularized", "central_moment"
  double trt_magic = 3.0 / 16.0;
  double smagorinsky = 0;           // C_s of the sub-grid closure (lbm/smagorinsky.hpp); 0 = off
  double qr = 0;                    // C of the QR closure (lbm/qr_closure.hpp, central_moment); 0 = off
  double bulk_relaxation = 0;       // trace relaxation rate (lbm/collision.hpp bulk_correction); 0 = off
  std::string outlet = "anti_bounce_back";  // or "extrapolation" (lbm/boundary.hpp)
  double u_lattice_max = 0.1;
  std::optional<double> dt;         // s; else from u_lattice_max / velocity_scale
  std::optional<double> velocity_scale;  // m/s, largest expected velocity
  std::string precision = "double";
};

struct SizeClass {
  double d_min = 0, d_max = 0;  // m; equal for a single sieve size
  double mass_fraction = 1;
  std::string label;            // as written: "30/70", "40", "0.65 mm"
};

struct MaterialSpec {
  double density = 2660, youngs_modulus = 2.5e7, poisson_ratio = 0.25;
  double restitution = 0.5, friction = 0.1, rolling_friction = 0.01;
  double cohesion_energy_density = 0;  // J/m^3; 0 = no cohesion (none of its code runs)
};

struct ParticleSpec {
  bool enabled = false;
  MaterialSpec material;
  std::vector<SizeClass> sizes;     // monodisperse: one class with d_min == d_max
  std::optional<double> rate;       // particles/s
  std::optional<double> loading_lb_per_gal;
  std::string inlet;                // name of the inlet patch particles enter through
  double coarse_graining = 1;
};

struct WallSpec {
  double shear_modulus = 1e10, poisson_ratio = 0.25;
  double friction = 0.1, rolling_friction = 0.01, restitution = 0.5;
};

struct DemSpec {
  double timestep_fraction = 0.2;
  std::optional<double> timestep;   // s
  std::optional<double> max_impact_speed;  // m/s; default: the largest inlet velocity
  double skin = 0.3;                // Verlet skin, in smallest-particle diameters
};

struct CouplingSpec {
  std::string drag = "gidaspow";   // a name of coupling::drag::drag_laws()
  double kernel_width = 3;         // smoothing half-width, in particle diameters
  std::string exchange = "separable";  // a name of coupling::exchange::exchange_schemes()
  std::string mode = "two_way";    // "two_way" or "one_way" (fluid frozen)
  int dem_substeps = 0;            // DEM steps per LBM step; 0 = dt_LBM / dt_DEM
  int relinearize_every = 0;       // DEM sub-steps between drag re-linearizations; 0 = once per LBM step
  std::string reaction = "implicit";  // a name of coupling::exchange::drag_reactions()
  std::string slurry_viscosity = "none";  // "none", "krieger_dougherty"
  std::string self_velocity = "none";     // a name of coupling::exchange::self_velocity_models()
};

struct RunSpec {
  double end_time = 0;          // s
  double output_interval = 0;   // s; 0 = only at the end
  double monitor_interval = 0;  // s; 0 = a tenth of the output interval
  long long seed = 1;
  int threads = 0;
  double checkpoint_interval = 0;  // s of simulated time between checkpoints; 0 = none (docs/robustness.md)
};

struct OutputSpec {
  std::string dir;              // default: runs/<case name>
  bool fluid = true, particles = true, geometry = true;
};

struct Scene {
  std::string name, description, file;
  double voxel_size = 0;
  std::vector<geom::Box> boxes;     // empty if read from a voxel file
  std::vector<geom::Patch> patches; // box faces of the inlets then the outlets (empty for a voxel file)
  lbm::LabelGrid grid;              // built or read; labels final
  std::vector<InletSpec> inlets;    // index k = inlet label 64 + k
  std::vector<OutletSpec> outlets;  // index k = outlet label 128 + k
  FluidSpec fluid;
  LatticeSpec lattice;
  ParticleSpec particles;
  WallSpec walls;
  DemSpec dem;
  CouplingSpec coupling;
  RunSpec run;
  OutputSpec output;
  std::vector<std::string> notes;   // valid but unused keys, printed by check/run
};


}  // namespace proppant
