#pragma once
// DemSystem: particles + materials + walls + neighbour lists + insertion/removal, advanced by
// velocity Verlet (PHYSICS.md section 3). SI units; it knows nothing of the fluid: the coupling
// supplies per-particle external forces/torques and a linear drag (coefficient, target
// velocity) before each step, and reads back the drag impulse.
//
// One step: half kick -> drift (+ removal at outlets) -> insertion -> list rebuild if a
// particle moved more than skin/2 or particles were inserted -> contact forces -> half kick.
// The contact kernel is instantiated for the sub-models the materials use (rolling friction,
// cohesion), chosen once per run outside the loops.
//
// Threads: the particles are split into contiguous ranges of equal estimated work, one per
// thread. A thread writes the forces of its own range directly and queues the reactions
// on particles of later ranges (pairs straddling a range border, few after the spatial sort).
// `run` keeps one parallel region over all steps that need no serial work, with two barriers
// per step: drift | forces (reads everyone's positions) | queued reactions + closing half kick
// fused with the next step's drift (ranges of equal particle count for these). Steps with an
// insertion or a list rebuild leave the region for that serial work. No atomics, no races.
#include <cstdint>
#include <vector>

#include "dem/contact_batch.hpp"
#include "dem/insertion.hpp"
#include "dem/material.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/particles.hpp"
#include "dem/walls.hpp"

namespace proppant::dem {

struct DemConfig {
  Vec3 gravity{0, 0, -9.81};
  double dt = 1e-6;        // s (use auto_timestep to choose it)
  double skin = 0;         // m; 0: 0.2 x the smallest diameter present at the first rebuild
  int threads = 0;         // 0: OpenMP default
};

struct DemCounters {
  std::uint64_t created = 0;   // every particle ever added (direct or inserted)
  std::vector<std::uint64_t> inserted;  // per inlet
  std::vector<std::uint64_t> removed;   // per outlet
  std::uint64_t rebuilds = 0;
  std::uint64_t steps = 0;
  std::uint64_t pair_contacts = 0;  // in the last force evaluation
  std::uint64_t wall_contacts = 0;
};

class DemSystem {
 public:
  DemSystem(MaterialTable materials, WallSet walls, DemConfig config);

  std::size_t add_particle(const Vec3& x, const Vec3& v, double radius, int material = 0,
                           bool fixed = false);
  int add_inlet(const InsertionPatch& patch);
  int add_outlet(const OutletRegion& region);

  void step() { run(1); }
  void run(std::uint64_t steps);

  // Per-particle external loads (current particle order), held over one step; allocated on
  // first use, permuted with the particles at rebuilds, zero for new particles.
  std::vector<Vec3>& external_force();
  std::vector<Vec3>& external_torque();
  // Linear drag F = c (u - v): coefficient c (kg/s) and target velocity u per particle, and
  // the drag momentum exchanged (accumulated; the coupling resets it).
  std::vector<double>& drag_coefficient();
  std::vector<Vec3>& drag_velocity();
  std::vector<Vec3>& drag_impulse();

  const ParticleData& particles() const { return pd_; }
  ParticleData& particles() { return pd_; }
  const MaterialTable& materials() const { return table_; }
  const WallSet& walls() const { return walls_; }
  const DemCounters& counters() const { return counters_; }
  std::uint64_t inside() const { return pd_.size() - parked_; }
  const std::vector<Inserter>& inlets() const { return inlets_; }
  const std::vector<OutletRegion>& outlets() const { return outlets_; }
  double time() const { return time_; }
  double dt() const { return cfg_.dt; }
  double skin() const { return cfg_.skin; }
  int threads() const { return threads_; }
  bool rolling_enabled() const { return rolling_; }
  bool cohesion_enabled() const { return cohesion_; }
  double kinetic_energy() const;  // translational + rotational, J
  std::size_t bytes() const;      // heap bytes of particles, lists, history, buffers
  const PairList& pair_list() const { return pairs_; }
  const WallList& wall_list() const { return wall_contacts_; }
  // Recomputes lists and forces now (e.g. after moving particles by hand).
  void refresh();

 private:
  // Per-range results of the phases, read by the other threads after a barrier.
  struct alignas(64) RangeSlot {
    double max_d2 = 0;                    // largest squared displacement since the rebuild
    std::uint64_t parked = 0;             // removed at outlets in this step
    std::vector<std::uint64_t> removed;   // per outlet, this step
    std::uint64_t pair_contacts = 0, wall_contacts = 0;
  };

  template <bool Rolling, bool Cohesion> void run_steps(std::uint64_t steps);
  void rebuild();
  // Forces, then (kick) the closing half kick, in one parallel region (serial entry).
  void compute_forces(bool kick);
  template <bool Rolling, bool Cohesion> void compute_forces_t(bool kick);
  // Contact forces of the rows of range t (forces of the range zeroed beforehand).
  template <bool Rolling, bool Cohesion> void force_range(int t);
  // Opening half kick + drift + removal of range t; zeroes its force and torque. close_first:
  // close the previous step first (close_range fused into the same pass).
  void drift_range(int t, bool close_first);
  void close_range(int t);   // reactions queued for range t by earlier ranges + closing half kick
  void apply_queued(std::size_t b, std::size_t e);  // queued reactions on particles [b, e)
  void kick_one(std::size_t i, double h, bool first);
  void fold_slots();         // removal counters from the slots (after the drift)
  bool lists_stale() const;  // a contact may be missing from the lists (after the drift)
  bool serial_work_due(double t) const;  // insertion or rebuild needed (after the drift)
  void insert_due();
  void check_accounting() const;
  void resize_external(std::size_t n);

  MaterialTable table_;
  WallSet walls_;
  SurfaceIndex surfaces_;
  DemConfig cfg_;
  int threads_ = 1;
  bool rolling_ = false, cohesion_ = false;
  ParticleData pd_;
  PairList pairs_;
  WallList wall_contacts_;
  CellGrid grid_;
  std::vector<Vec3> pos_at_rebuild_;
  std::vector<std::size_t> range_;         // force ranges (one per thread) of equal work
  std::vector<std::size_t> drift_ranges_;  // drift ranges of equal particle count
  struct Spill { std::uint32_t j; Vec3 f, t; };
  std::vector<std::vector<Spill>> spill_;
  std::vector<ContactBatch> batches_;      // per force range: pairs, walls
  std::vector<RangeSlot> slots_;
  std::vector<Vec3> ext_force_, ext_torque_, drag_vel_, drag_impulse_;
  std::vector<double> drag_coeff_;
  bool has_ext_force_ = false, has_ext_torque_ = false, has_drag_ = false;
  std::vector<Inserter> inlets_;
  std::vector<OutletRegion> outlets_;
  std::vector<NewParticle> pending_;
  DemCounters counters_;
  std::uint64_t parked_ = 0;
  std::uint32_t next_id_ = 0;
  double time_ = 0;
  bool need_rebuild_ = true, forces_valid_ = false;
};

}  // namespace proppant::dem
