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
#include <cstdint>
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

// Where a restarted run continues its tables (docs/robustness.md): their lengths after the last
// row of the checkpointed state and each segment's equilibrium accumulator.
struct MonitorResume {
  std::uint64_t csv_bytes = 0, dune_bytes = 0;
  std::vector<Equilibrium::State> equilibrium;
};

class MonitorSet {
 public:
  // Opens out_dir/monitors.csv and out_dir/dune_profiles.csv and writes their headers; with
  // `resume`, cuts both back to the lengths it gives (rows written after the checkpoint go) and
  // appends to them. Throws std::runtime_error if a table is shorter than that (rows missing).
  MonitorSet(MonitorConfig cfg, const std::string& out_dir, const MonitorResume* resume = nullptr);
  // The state a checkpoint saves to resume from (lengths of the tables as written so far).
  MonitorResume resume_state() const;
  // Computes every monitor now (zones written into dem's particle data) and appends the rows.
  const MonitorSample& sample(double t, long long step, dem::DemSystem& dem, const FlowSample& flow);
  const MonitorSample& last() const { return last_; }
  std::optional<double> equilibrium_time(std::size_t segment) const { return eq_[segment].time(); }
  const MonitorConfig& config() const { return cfg_; }

 private:
  MonitorConfig cfg_;
  static void append(std::ofstream& f, const std::string& path, std::uint64_t& bytes, const std::string& text);
  std::string csv_path_, dunes_path_;
  std::ofstream csv_, dunes_;
  std::uint64_t csv_bytes_ = 0, dune_bytes_ = 0;
  std::vector<Equilibrium> eq_;
  MonitorSample last_;
};

}  // namespace proppant::monitors
