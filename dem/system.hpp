#pragma once
// DemSystem: particles + materials + walls + neighbour lists + insertion/removal, advanced by
// velocity Verlet (docs/physics.md section 3). SI units; it knows nothing of the fluid: the coupling
// supplies per-particle external forces/torques and a linear drag (coefficient, target
// velocity) before each step, and reads back the drag impulse.
//
// One step: half kick -> drift (+ removal at outlets) -> insertion -> list rebuild if a
// particle moved more than skin/2 or particles were inserted -> contact forces -> half kick.
// The contact kernel is instantiated for the sub-models the materials use (rolling friction,
// cohesion), chosen once per run outside the loops.
//
// Threads: the particles are split into contiguous chunks of equal estimated work, their number
// set by N alone; in each phase the threads take chunks one at a time (an atomic counter), so a
// thread that the OS deschedules holds up only the chunk it is in. The forces of a chunk's rows
// are written directly for its own particles; reactions on particles of later chunks are
// queued per chunk and added, in chunk order, when the target chunk is next touched, so the
// sums do not depend on the thread count or the schedule. `run` keeps one parallel region over
// all steps that need no serial work, with two barriers per step: drift | forces (reads
// everyone's positions) | queued reactions + closing half kick fused with the next step's
// drift. Steps with an insertion or a list rebuild leave the region for that serial work.
#include <cstdint>
#include <vector>

#include "dem/contact_batch.hpp"
#include "dem/insertion.hpp"
#include "dem/material.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/particles.hpp"
#include "dem/phase_profile.hpp"
#include "dem/walls.hpp"

namespace proppant::dem {

struct DemConfig {
  Vec3 gravity{0, 0, -9.81};
  double dt = 1e-6;        // s (use auto_timestep to choose it)
  double skin = 0;         // m; 0: 0.2 x the smallest diameter present at the first rebuild
  int threads = 0;         // 0: OpenMP default
  bool profile = false;    // time the phases of run() per thread (DemSystem::profile())
};

// A particle removed at an outlet, as it was when it crossed into the outlet region (its own
// position is moved out of the way when it is parked): recorded only when drag is in use, for
// the caller to hand the drag momentum it received on to the fluid.
struct RemovedParticle {
  std::uint32_t id = 0;
  Vec3 pos{};
  Vec3 drag_impulse{};  // drag_impulse() of the particle at its removal (its entry is then zeroed)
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
  // Particles removed at outlets (with drag in use) since the caller last cleared the list.
  std::vector<RemovedParticle>& removed_log() { return removed_log_; }

  const ParticleData& particles() const { return pd_; }
  ParticleData& particles() { return pd_; }
  const MaterialTable& materials() const { return table_; }
  const WallSet& walls() const { return walls_; }
  const DemCounters& counters() const { return counters_; }
  // Phase times accumulated since the last reset_profile() (only with DemConfig::profile).
  const PhaseProfile& profile() const { return profile_; }
  void reset_profile() { profile_.reset(threads_); }
  std::uint64_t inside() const { return pd_.size() - parked_; }
  const std::vector<Inserter>& inlets() const { return inlets_; }
  const std::vector<OutletRegion>& outlets() const { return outlets_; }
  double time() const { return time_; }
  double dt() const { return cfg_.dt; }
  const DemConfig& config() const { return cfg_; }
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
  friend struct StateAccess;  // dem/checkpoint.cpp: saves and restores every member below
  // Per-chunk results of the phases, read by the other threads after a barrier.
  struct alignas(64) RangeSlot {
    double max_d2 = 0;                    // largest squared displacement since the rebuild
    std::uint64_t parked = 0;             // removed at outlets in this step
    std::vector<RemovedParticle> log;     // those removed, with drag in use
    std::vector<std::uint64_t> removed;   // per outlet, this step
    std::uint64_t pair_contacts = 0, wall_contacts = 0;
  };

  // The step loop (docs/dem.md, "Neighbour search": one parallel region over the steps that
  // need no serial work, two barriers per step, serial insertion and rebuild in between).
  template <bool Rolling, bool Cohesion> void run_steps(std::uint64_t steps);
  struct Region;  // the barrier and chunk queues the threads of one parallel region share
  // One parallel region of at most `budget` steps; returns the steps it completed.
  // forces_first: the previous step's drift is done, its forces are not.
  template <bool Rolling, bool Cohesion>
  std::uint64_t run_region(std::uint64_t budget, bool forces_first);
  // One thread's part of a region (called inside it); returns the steps completed.
  template <bool Rolling, bool Cohesion>
  std::uint64_t region_thread(Region& r, std::uint64_t budget, bool forces_first);
  void fit_team(Region& r, int nth);  // OpenMP gave fewer threads than asked for
  // Phase 1 of a step: fused closing kick, opening kick and drift of the chunks, barrier, and
  // the decision to leave for serial work; returns that decision (the same in every thread).
  bool drift_phase(Region& r, int tid, bool close_first, double& time, PhaseProfile::Thread& tp,
                   PhaseProfile::Lap& lap);
  // Phase 2: contact forces of the chunks, barrier.
  template <bool Rolling, bool Cohesion>
  void force_phase(Region& r, int tid, PhaseProfile::Thread& tp, PhaseProfile::Lap& lap);
  void tally_region(std::uint64_t steps);  // step and contact counters after a region
  void serial_step();  // insertion and rebuild between regions
  void rebuild();
  // Forces, then (kick) the closing half kick, in one parallel region (serial entry).
  void compute_forces(bool kick);
  template <bool Rolling, bool Cohesion> void compute_forces_t(bool kick);
  // Contact forces of the rows of chunk c (forces of the chunk zeroed beforehand), by the
  // thread `tid` (its batch buffers); reactions on later chunks queued, by target chunk.
  template <bool Rolling, bool Cohesion> void force_chunk(int c, int tid);
  // Opening half kick + drift + removal of chunk c; zeroes its force and torque. close_first:
  // close the previous step first (close_chunk fused into the same pass).
  void drift_chunk(int c, bool close_first);
  void close_chunk(int c);   // reactions queued for chunk c by earlier chunks + closing half kick
  void apply_queued(int c);  // reactions queued for chunk c, in the order of their sources
  struct Spill { std::uint32_t j; Vec3 f, t; };
  void queue_reactions(int chunk, const std::vector<Spill>& spill);  // sorted into spill_[chunk]
  int chunks() const { return static_cast<int>(chunk_.size()) - 1; }
  void split_chunks();       // chunk_ and its buffers for the current lists (at a rebuild)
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
  // Rebuild buffers, kept from rebuild to rebuild (no fresh pages: dem/buffers.hpp).
  std::vector<SavedContact> saved_pairs_, saved_walls_;
  std::vector<unsigned char> rebuild_scratch_;
  std::vector<std::uint32_t> order_;
  std::vector<std::int64_t> old_to_new_, sorted_pos_;
  std::vector<double> chunk_work_;
  // Chunks: contiguous particle ranges of equal estimated work, a number that depends on N
  // only (not on the threads), handed out to the threads one at a time in each phase.
  std::vector<std::size_t> chunk_;
  std::vector<std::vector<Spill>> spill_;  // per chunk: queued reactions, sorted by target chunk
  std::vector<std::vector<std::uint32_t>> spill_start_;  // per chunk: start per target chunk
  // Per thread: contact batches (pairs, walls) and reactions before the sort, each thread's on
  // cache lines of its own: a vector's header (its end pointer) is written at every push_back,
  // and unpadded neighbours made the two threads pass those lines back and forth thousands
  // of times per step (docs/journal/dem-throughput.md).
  struct alignas(64) ThreadScratch {
    ContactBatch pairs, walls;
    std::vector<Spill> spill;
  };
  std::vector<ThreadScratch> scratch_;
  std::vector<RangeSlot> slots_;           // per chunk
  std::vector<Vec3> ext_force_, ext_torque_, drag_vel_, drag_impulse_;
  std::vector<double> drag_coeff_;
  std::vector<RemovedParticle> removed_log_;
  bool has_ext_force_ = false, has_ext_torque_ = false, has_drag_ = false;
  std::vector<Inserter> inlets_;
  std::vector<OutletRegion> outlets_;
  std::vector<NewParticle> pending_;
  DemCounters counters_;
  PhaseProfile profile_;
  std::uint64_t parked_ = 0;
  std::uint32_t next_id_ = 0;
  double time_ = 0;
  bool need_rebuild_ = true, forces_valid_ = false;
};

}  // namespace proppant::dem
