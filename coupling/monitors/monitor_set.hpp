#pragma once
// All monitors of a coupled run, sampled together at each monitor interval and written as CSV
// (docs/coupled-run.md "Monitors"):
//   monitors.csv       one row per sample: time, primary fracture volumes injected, particles
//                      injected / inside / removed per outlet, sand mass per segment, dune
//                      maximum and its position per segment, zone counts, flow per patch,
//                      pressure drop, and whether each segment's dune has reached equilibrium;
//   dune_profiles.csv  long format: time, segment, s, h(s) of the resting bed and of the deposit
//                      (bed + rolling layer).
// Sampling also stores each grain's zone in the particle data (written to the .vtp).
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "coupling/monitors/counts.hpp"
#include "coupling/monitors/dune_profile.hpp"
#include "coupling/monitors/equilibrium.hpp"
#include "coupling/monitors/flow.hpp"
#include "coupling/monitors/segments.hpp"
#include "coupling/monitors/zones.hpp"
#include "dem/system.hpp"

namespace proppant::monitors {

struct MonitorConfig {
  std::vector<Segment> segments;
  std::vector<std::string> inlet_names, outlet_names;  // fluid patches
  std::vector<std::string> removal_names;              // DEM outlet regions
  ZoneCriteria zones;
  double equilibrium_window = 1.0;   // s
  double equilibrium_tol = 0.02;     // relative growth of h_max over the window
  double equilibrium_floor = 0;      // m; below this height a dune is not "in equilibrium"
  double primary_volume = 0;         // m^3, L H e of the primary fracture (segment 0)
  double inlet_flow_rate = 0;        // m^3/s, clean-fluid flow through the particle inlet
};

struct MonitorSample {
  double time = 0;
  ParticleCounts counts;
  std::vector<double> mass;          // kg per segment
  std::vector<DuneProfile> dunes;    // per segment, resting bed
  std::vector<DuneProfile> deposits; // per segment, bed + rolling layer
  ZoneCounts zones;
  FlowSample flow;
};

class MonitorSet {
 public:
  // Opens out_dir/monitors.csv and out_dir/dune_profiles.csv and writes their headers.
  MonitorSet(MonitorConfig cfg, const std::string& out_dir);
  // Computes every monitor now (zones written into dem's particle data) and appends the rows.
  const MonitorSample& sample(double t, long long step, dem::DemSystem& dem, const FlowSample& flow);
  const MonitorSample& last() const { return last_; }
  std::optional<double> equilibrium_time(std::size_t segment) const { return eq_[segment].time(); }
  const MonitorConfig& config() const { return cfg_; }

 private:
  MonitorConfig cfg_;
  std::ofstream csv_, dunes_;
  std::vector<Equilibrium> eq_;
  MonitorSample last_;
};

}  // namespace proppant::monitors
