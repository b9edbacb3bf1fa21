#include "dem/system.hpp"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <omp.h>

#include "dem/buffers.hpp"
#include "dem/chunk_queue.hpp"
#include "dem/integrator.hpp"
#include "dem/yield_barrier.hpp"

namespace proppant::dem {

DemSystem::DemSystem(MaterialTable materials, WallSet walls, DemConfig config)
    : table_(std::move(materials)), walls_(std::move(walls)), surfaces_(walls_), cfg_(config) {
  threads_ = cfg_.threads > 0 ? cfg_.threads : omp_get_max_threads();
  rolling_ = table_.any_rolling();
  cohesion_ = table_.any_cohesion();
  scratch_.resize(threads_);
  chunk_.assign(2, 0);
  split_chunks();
  profile_.reset(threads_);
}

std::size_t DemSystem::add_particle(const Vec3& x, const Vec3& v, double radius, int material,
                                    bool fixed) {
  const double rho = table_.material(material).density;
  const std::size_t i = pd_.add(x, v, radius, rho, material, next_id_++, time_, fixed);
  resize_external(pd_.size());
  ++counters_.created;
  need_rebuild_ = true;
  forces_valid_ = false;
  return i;
}

int DemSystem::add_inlet(const InsertionPatch& patch) {
  inlets_.emplace_back(patch, cfg_.dt);
  counters_.inserted.push_back(0);
  return static_cast<int>(inlets_.size()) - 1;
}

int DemSystem::add_outlet(const OutletRegion& region) {
  outlets_.push_back(region);
  counters_.removed.push_back(0);
  return static_cast<int>(outlets_.size()) - 1;
}

void DemSystem::resize_external(std::size_t n) {
  if (has_ext_force_) ext_force_.resize(n);
  if (has_ext_torque_) ext_torque_.resize(n);
  if (has_drag_) {
    drag_coeff_.resize(n, 0.0);
    drag_vel_.resize(n);
    drag_impulse_.resize(n);
  }
}

std::vector<Vec3>& DemSystem::external_force() {
  has_ext_force_ = true;
  ext_force_.resize(pd_.size());
  return ext_force_;
}
std::vector<Vec3>& DemSystem::external_torque() {
  has_ext_torque_ = true;
  ext_torque_.resize(pd_.size());
  return ext_torque_;
}
std::vector<double>& DemSystem::drag_coefficient() { has_drag_ = true; resize_external(pd_.size()); return drag_coeff_; }
std::vector<Vec3>& DemSystem::drag_velocity() { has_drag_ = true; resize_external(pd_.size()); return drag_vel_; }
std::vector<Vec3>& DemSystem::drag_impulse() { has_drag_ = true; resize_external(pd_.size()); return drag_impulse_; }

void DemSystem::rebuild() {
  // The buffers are members: they keep their memory from rebuild to rebuild (dem/buffers.hpp).
  auto& scratch = rebuild_scratch_;
  const auto reorder_all = [&](const std::vector<std::uint32_t>& order) {
    pd_.permute(order, scratch);
    for (auto* a : {&ext_force_, &ext_torque_, &drag_vel_, &drag_impulse_}) gather_in_place(*a, order, scratch);
    gather_in_place(drag_coeff_, order, scratch);
  };
  // 1. Contacts to carry over, by old index.
  save_pair_contacts(pairs_, saved_pairs_);
  save_wall_contacts(wall_contacts_, saved_walls_);
  // 2. Drop removed (parked) particles.
  auto& old_to_new = old_to_new_;
  {
    auto& keep = order_;
    keep.clear();
    for (std::size_t i = 0; i < pd_.size(); ++i)
      if (!pd_.parked[i]) keep.push_back(static_cast<std::uint32_t>(i));
    old_to_new.assign(pd_.size(), -1);
    for (std::size_t k = 0; k < keep.size(); ++k) old_to_new[keep[k]] = static_cast<std::int64_t>(k);
    if (keep.size() != pd_.size()) reorder_all(keep);
    parked_ = 0;
  }
  // 3. Pending inserted particles are appended (no history).
  for (const auto& p : pending_) {
    pd_.add(p.x, p.v, p.radius, table_.material(p.material).density, p.material, next_id_++, time_);
    ++counters_.created;
  }
  pending_.clear();
  resize_external(pd_.size());
  if (cfg_.skin <= 0 && pd_.size() > 0)
    cfg_.skin = 0.4 * *std::min_element(pd_.radius.begin(), pd_.radius.end());
  // 4. Sort along the Morton curve of the cells.
  const double r_max = pd_.size() ? *std::max_element(pd_.radius.begin(), pd_.radius.end()) : 1.0;
  order_ = cell_sort_order(pd_, 2 * r_max + cfg_.skin, grid_, threads_);
  reorder_all(order_);
  auto& sorted_pos = sorted_pos_;
  sorted_pos.resize(order_.size());
  for (std::size_t k = 0; k < order_.size(); ++k) sorted_pos[order_[k]] = static_cast<std::int64_t>(k);
  for (auto& m : old_to_new)
    if (m >= 0) m = sorted_pos[m];
  // 5. Lists, then the carried-over history.
  const double t_lists = cfg_.profile ? PhaseProfile::now() : 0;
  build_pair_list(pd_, grid_, cfg_.skin, pairs_, threads_);
  build_wall_list(pd_, walls_, surfaces_, cfg_.skin, wall_contacts_, threads_);
  if (cfg_.profile) profile_.rebuild_lists += PhaseProfile::now() - t_lists;
  restore_pair_contacts(saved_pairs_, old_to_new, pairs_);
  restore_wall_contacts(saved_walls_, old_to_new, wall_contacts_);
  pos_at_rebuild_ = pd_.pos;
  split_chunks();
  ++counters_.rebuilds;
  need_rebuild_ = false;
}

void DemSystem::split_chunks() {
  // Equal estimated work per chunk: a constant per particle, the list entries and wall
  // candidates, and the pairs touching now, which cost far more than a distance check. About
  // 1000 particles per chunk, at most 16 chunks: enough for the threads to even out, few
  // enough that most pairs stay inside a chunk (no queued reaction).
  constexpr std::size_t kChunkParticles = 1024, kMaxChunks = 16;
  const std::size_t n = pd_.size();
  const std::size_t nc = std::clamp<std::size_t>(n / kChunkParticles, 1, kMaxChunks);
  constexpr double kTouching = 12, kWall = 4, kParticle = 4;
  auto& work = chunk_work_;
  work.assign(n + 1, 0.0);
  for (std::size_t i = 0; i < n && nc > 1; ++i) {
    double w = kParticle + (pairs_.offset[i + 1] - pairs_.offset[i]) +
               kWall * (wall_contacts_.offset[i + 1] - wall_contacts_.offset[i]);
    for (std::uint32_t k = pairs_.offset[i]; k < pairs_.offset[i + 1]; ++k) {
      const std::uint32_t j = pairs_.partner[k];
      const double rs = pd_.radius[i] + pd_.radius[j];
      if (norm2(pd_.pos[j] - pd_.pos[i]) < rs * rs) w += kTouching;
    }
    work[i + 1] = work[i] + w;
  }
  chunk_.assign(nc + 1, n);
  chunk_[0] = 0;
  std::size_t i = 0;
  for (std::size_t c = 1; c < nc; ++c) {
    while (i < n && work[i] < work[n] * static_cast<double>(c) / static_cast<double>(nc)) ++i;
    chunk_[c] = i;
  }
  spill_.resize(nc);
  spill_start_.resize(nc);
  for (auto& s : spill_) s.clear();
  for (auto& s : spill_start_) s.assign(nc + 1, 0);
  slots_.resize(nc);
}

void DemSystem::refresh() {
  rebuild();
  compute_forces(false);
  forces_valid_ = true;
}

inline void DemSystem::kick_one(std::size_t i, double h, bool first) {
  const double im = pd_.inv_mass[i];
  Vec3 f = pd_.force[i] + pd_.mass[i] * cfg_.gravity;
  if (has_ext_force_) f += ext_force_[i];
  Vec3 t = pd_.torque[i];
  if (has_ext_torque_) t += ext_torque_[i];
  const Vec3 v = has_drag_ && drag_coeff_[i] > 0
                     ? kick_with_drag(pd_.vel[i], f, im, drag_coeff_[i], drag_vel_[i], h, drag_impulse_[i])
                     : kick(pd_.vel[i], f, im, h);
  const Vec3 dw = (h * pd_.inv_inertia[i]) * t;
  if (first) {
    pd_.dvel[i] = v - pd_.vel[i];
    pd_.domega[i] = dw;
  }
  pd_.vel[i] = v;
  pd_.omega[i] += dw;
}

void DemSystem::apply_queued(int c) {
  for (int s = 0; s < c; ++s)
    for (std::uint32_t q = spill_start_[s][c]; q < spill_start_[s][c + 1]; ++q) {
      const Spill& r = spill_[s][q];
      pd_.force[r.j] += r.f;
      pd_.torque[r.j] += r.t;
    }
}

void DemSystem::close_chunk(int c) {
  apply_queued(c);
  const double h = 0.5 * cfg_.dt;
  for (std::size_t i = chunk_[c]; i < chunk_[c + 1]; ++i)
    if (pd_.inv_mass[i] != 0) kick_one(i, h, false);
}

void DemSystem::drift_chunk(int c, bool close_first) {
  // close_first: the closing half kick of the previous step (after its queued reactions) in
  // the same pass; both half kicks use the same forces, so this equals close_chunk + drift.
  const std::size_t b = chunk_[c], e = chunk_[c + 1];
  if (close_first) apply_queued(c);
  const double dt = cfg_.dt, h = 0.5 * dt;
  const int no = static_cast<int>(outlets_.size());
  RangeSlot& slot = slots_[c];
  slot.removed.assign(no, 0);
  slot.parked = 0;
  slot.log.clear();
  double max_d2 = 0;
  for (std::size_t i = b; i < e; ++i) {
    if (pd_.inv_mass[i] != 0) {  // not fixed or parked
      if (close_first) kick_one(i, h, false);
      kick_one(i, h, true);
      pd_.pos[i] += dt * pd_.vel[i];
      for (int k = 0; k < no; ++k)
        if (outlets_[k].contains(pd_.pos[i])) {
          ++slot.removed[k];
          ++slot.parked;
          if (has_drag_) {
            slot.log.push_back({pd_.id[i], pd_.pos[i], drag_impulse_[i]});
            drag_impulse_[i] = {};
          }
          pd_.park(i);
          pos_at_rebuild_[i] = pd_.pos[i];
          break;
        }
      max_d2 = std::max(max_d2, norm2(pd_.pos[i] - pos_at_rebuild_[i]));
    }
    pd_.force[i] = pd_.torque[i] = Vec3{};  // the force loop accumulates into them
  }
  slot.max_d2 = max_d2;
}

void DemSystem::fold_slots() {
  for (const auto& s : slots_) {
    for (std::size_t k = 0; k < s.removed.size(); ++k) counters_.removed[k] += s.removed[k];
    parked_ += s.parked;
    removed_log_.insert(removed_log_.end(), s.log.begin(), s.log.end());
  }
}

bool DemSystem::lists_stale() const {
  // A particle moved more than half the skin since the last rebuild (docs/physics.md section 3).
  double max_d2 = 0;
  for (const auto& s : slots_) max_d2 = std::max(max_d2, s.max_d2);
  return need_rebuild_ || 4 * max_d2 > cfg_.skin * cfg_.skin;
}

bool DemSystem::serial_work_due(double t) const {
  if (lists_stale()) return true;
  for (const auto& in : inlets_)
    if (in.due(t)) return true;
  return false;
}

struct DemSystem::Region {
  explicit Region(int threads) : barrier(threads), drift_q(threads), force_q(threads) {}
  YieldBarrier barrier;
  ChunkQueue drift_q, force_q;  // the chunks of the two phases
  bool prof = false;
};

template <bool Rolling, bool Cohesion>
void DemSystem::run_steps(std::uint64_t steps) {
  if (!forces_valid_) refresh();
  if (cfg_.profile && profile_.threads.size() < static_cast<std::size_t>(threads_)) profile_.reset(threads_);
  std::uint64_t done = 0;
  // The step that left the region for serial work still needs its forces: the next region
  // starts with them (its first iteration skips the drift), instead of a region of its own.
  bool forces_first = false;
  while (done < steps) {
    const std::uint64_t in_region = run_region<Rolling, Cohesion>(steps - done, forces_first);
    done += in_region;
    tally_region(in_region);
    forces_first = done < steps;
    // The step whose drift asked for serial work: insertion and rebuild here, its forces and
    // closing kick in the next region.
    if (forces_first) serial_step();
  }
}

template <bool Rolling, bool Cohesion>
std::uint64_t DemSystem::run_region(std::uint64_t budget, bool forces_first) {
  Region r(threads_);
  r.prof = cfg_.profile;
  r.drift_q.reset(chunks(), threads_);
  r.force_q.reset(chunks(), threads_);
  std::uint64_t in_region = 0;
  const double t_region = r.prof ? PhaseProfile::now() : 0;
#pragma omp parallel num_threads(threads_)
  {
    const std::uint64_t mine = region_thread<Rolling, Cohesion>(r, budget, forces_first);
#pragma omp master
    in_region = mine;
  }
  if (r.prof) {
    profile_.region += PhaseProfile::now() - t_region;
    ++profile_.regions;
  }
  return in_region;
}

void DemSystem::fit_team(Region& r, int nth) {
#pragma omp barrier
#pragma omp master
  {
    r.barrier.reset(nth);
    r.drift_q.reset(chunks(), nth);
    r.force_q.reset(chunks(), nth);
  }
#pragma omp barrier
}

template <bool Rolling, bool Cohesion>
std::uint64_t DemSystem::region_thread(Region& r, std::uint64_t budget, bool forces_first) {
  const int tid = omp_get_thread_num(), nth = omp_get_num_threads();
  if (nth != r.barrier.threads()) fit_team(r, nth);
  // Every thread takes the same decisions from the same shared data, so all leave together.
  double time = time_;
  std::uint64_t mine = 0;
  bool close_first = false, skip_drift = forces_first;
  PhaseProfile::Thread tp;
  PhaseProfile::Lap lap(r.prof);
  while (true) {
    if (!skip_drift && drift_phase(r, tid, close_first, time, tp, lap)) break;
    skip_drift = false;
    force_phase<Rolling, Cohesion>(r, tid, tp, lap);
    ++mine;
    if (mine == budget) {
      for (int c = tid; c < chunks(); c += nth) close_chunk(c);
      break;
    }
    close_first = true;
  }
  lap(tp.drift);
  if (r.prof) {
    auto& p = profile_.threads[tid];
    p.drift += tp.drift; p.drift_wait += tp.drift_wait;
    p.force += tp.force; p.force_wait += tp.force_wait;
    p.chunks += tp.chunks;
  }
  return mine;
}

bool DemSystem::drift_phase(Region& r, int tid, bool close_first, double& time,
                            PhaseProfile::Thread& tp, PhaseProfile::Lap& lap) {
  for (int c; (c = r.drift_q.take(tid)) >= 0; ++tp.chunks) drift_chunk(c, close_first);
  lap(tp.drift);
  r.barrier.wait();
  lap(tp.drift_wait);
  time += cfg_.dt;
  const bool leave = serial_work_due(time);
#pragma omp master
  {
    // Counters are reset in the phase that does not use them (a barrier on each side).
    r.drift_q.reset(chunks(), omp_get_num_threads());
    fold_slots();
    time_ = time;
    if (!leave) check_accounting();
  }
  return leave;
}

template <bool Rolling, bool Cohesion>
void DemSystem::force_phase(Region& r, int tid, PhaseProfile::Thread& tp, PhaseProfile::Lap& lap) {
  for (int c; (c = r.force_q.take(tid)) >= 0; ++tp.chunks) force_chunk<Rolling, Cohesion>(c, tid);
  lap(tp.force);
  r.barrier.wait();
  lap(tp.force_wait);
#pragma omp master
  r.force_q.reset(chunks(), omp_get_num_threads());
}

void DemSystem::tally_region(std::uint64_t steps) {
  counters_.steps += steps;
  if (steps == 0) return;
  counters_.pair_contacts = counters_.wall_contacts = 0;
  for (const auto& s : slots_) {
    counters_.pair_contacts += s.pair_contacts;
    counters_.wall_contacts += s.wall_contacts;
  }
}

void DemSystem::serial_step() {
  PhaseProfile::Lap lap(cfg_.profile);
  insert_due();
  lap(profile_.other_serial);
  if (lists_stale()) rebuild();
  lap(profile_.rebuild);
  check_accounting();
  ++profile_.serial_steps;
}

void DemSystem::run(std::uint64_t steps) {
  if (rolling_ && cohesion_) run_steps<true, true>(steps);
  else if (rolling_) run_steps<true, false>(steps);
  else if (cohesion_) run_steps<false, true>(steps);
  else run_steps<false, false>(steps);
}

void DemSystem::insert_due() {
  for (std::size_t k = 0; k < inlets_.size(); ++k) {
    if (!inlets_[k].due(time_)) continue;
    auto batch = inlets_[k].place(time_, pd_);
    counters_.inserted[k] += batch.size();
    if (!batch.empty()) need_rebuild_ = true;
    pending_.insert(pending_.end(), batch.begin(), batch.end());
  }
}

void DemSystem::check_accounting() const {
#ifndef NDEBUG
  // created = inside + removed, with `inside` counted independently of the counters.
  std::uint64_t present = 0, removed = 0;
  for (std::size_t i = 0; i < pd_.size(); ++i) present += pd_.parked[i] ? 0 : 1;
  for (auto r : counters_.removed) removed += r;
  assert(present == inside());
  assert(counters_.created == present + removed);
  std::uint64_t ins = 0;
  for (auto c : counters_.inserted) ins += c;
  for (const auto& in : inlets_) ins -= in.inserted();
  assert(ins == 0);
#endif
}

double DemSystem::kinetic_energy() const {
  double e = 0;
  for (std::size_t i = 0; i < pd_.size(); ++i) {
    if (pd_.inv_mass[i] == 0) continue;
    e += 0.5 * pd_.mass[i] * norm2(pd_.vel[i]) + 0.5 / pd_.inv_inertia[i] * norm2(pd_.omega[i]);
  }
  return e;
}

std::size_t DemSystem::bytes() const {
  std::size_t b = pd_.bytes() + pairs_.bytes() + wall_contacts_.bytes() + grid_.bytes() +
                  pos_at_rebuild_.capacity() * sizeof(Vec3) +
                  (ext_force_.capacity() + ext_torque_.capacity() + drag_vel_.capacity() +
                   drag_impulse_.capacity()) * sizeof(Vec3) +
                  drag_coeff_.capacity() * sizeof(double);
  for (const auto& s : spill_) b += s.capacity() * sizeof(Spill);
  for (const auto& s : scratch_)
    b += s.spill.capacity() * sizeof(Spill) + s.pairs.bytes() + s.walls.bytes();
  for (const auto& s : spill_start_) b += s.capacity() * sizeof(std::uint32_t);
  b += (saved_pairs_.capacity() + saved_walls_.capacity()) * sizeof(SavedContact) +
       rebuild_scratch_.capacity() + order_.capacity() * 4 +
       (old_to_new_.capacity() + sorted_pos_.capacity()) * 8 + chunk_work_.capacity() * 8;
  return b;
}

}  // namespace proppant::dem
