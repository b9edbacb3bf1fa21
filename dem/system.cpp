#include "dem/system.hpp"

#include <algorithm>
#include <cassert>
#include <omp.h>

#include "dem/integrator.hpp"

namespace proppant::dem {

DemSystem::DemSystem(MaterialTable materials, WallSet walls, DemConfig config)
    : table_(std::move(materials)), walls_(std::move(walls)), surfaces_(walls_), cfg_(config) {
  threads_ = cfg_.threads > 0 ? cfg_.threads : omp_get_max_threads();
  rolling_ = table_.any_rolling();
  cohesion_ = table_.any_cohesion();
  spill_.resize(threads_);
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

namespace {
template <class T>
void reorder(std::vector<T>& a, const std::vector<std::uint32_t>& order) {
  if (a.empty()) return;
  std::vector<T> b(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) b[k] = a[order[k]];
  a.swap(b);
}
}  // namespace

void DemSystem::rebuild() {
  // 1. Contacts to carry over, by old index.
  const auto saved_pairs = save_pair_contacts(pairs_);
  const auto saved_walls = save_wall_contacts(wall_contacts_);
  // 2. Drop removed (parked) particles.
  std::vector<std::int64_t> old_to_new;
  {
    std::vector<std::uint32_t> keep;
    keep.reserve(pd_.size());
    for (std::size_t i = 0; i < pd_.size(); ++i)
      if (!pd_.parked[i]) keep.push_back(static_cast<std::uint32_t>(i));
    old_to_new.assign(pd_.size(), -1);
    for (std::size_t k = 0; k < keep.size(); ++k) old_to_new[keep[k]] = static_cast<std::int64_t>(k);
    if (keep.size() != pd_.size()) {
      pd_.permute(keep);
      reorder(ext_force_, keep); reorder(ext_torque_, keep); reorder(drag_coeff_, keep);
      reorder(drag_vel_, keep); reorder(drag_impulse_, keep);
    }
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
  const auto order = cell_sort_order(pd_, 2 * r_max + cfg_.skin, grid_, threads_);
  pd_.permute(order);
  reorder(ext_force_, order); reorder(ext_torque_, order); reorder(drag_coeff_, order);
  reorder(drag_vel_, order); reorder(drag_impulse_, order);
  std::vector<std::int64_t> sorted_pos(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) sorted_pos[order[k]] = static_cast<std::int64_t>(k);
  for (auto& m : old_to_new)
    if (m >= 0) m = sorted_pos[m];
  // 5. Lists, then the carried-over history.
  build_pair_list(pd_, grid_, cfg_.skin, pairs_, threads_);
  build_wall_list(pd_, walls_, surfaces_, cfg_.skin, wall_contacts_, threads_);
  restore_pair_contacts(saved_pairs, old_to_new, pairs_);
  restore_wall_contacts(saved_walls, old_to_new, wall_contacts_);
  pos_at_rebuild_ = pd_.pos;
  // 6. Thread ranges of equal work (list entries + a constant per particle).
  const std::size_t n = pd_.size();
  range_.assign(threads_ + 1, n);
  range_[0] = 0;
  const double total = static_cast<double>(pairs_.offset[n] + wall_contacts_.offset[n] + 2 * n);
  std::size_t i = 0;
  for (int t = 1; t < threads_; ++t) {
    const double target = total * t / threads_;
    while (i < n && static_cast<double>(pairs_.offset[i] + wall_contacts_.offset[i] + 2 * i) < target) ++i;
    range_[t] = i;
  }
  ++counters_.rebuilds;
  need_rebuild_ = false;
}

void DemSystem::refresh() {
  rebuild();
  compute_forces(false);
  forces_valid_ = true;
}

void DemSystem::kick_one(std::size_t i, double h, bool first) {
  const double im = pd_.inv_mass[i];
  if (im == 0) return;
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

double DemSystem::kick_drift_remove() {
  const double dt = cfg_.dt;
  const std::size_t n = pd_.size();
  const int no = static_cast<int>(outlets_.size());
  double max_d2 = 0;
  std::vector<std::uint64_t> removed(no, 0);
  std::uint64_t parked = 0;
#pragma omp parallel num_threads(threads_) reduction(max : max_d2) reduction(+ : parked)
  {
    std::vector<std::uint64_t> mine(no, 0);
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (pd_.inv_mass[i] == 0) continue;  // fixed or parked
      kick_one(i, 0.5 * dt, true);
      pd_.pos[i] += dt * pd_.vel[i];
      for (int k = 0; k < no; ++k)
        if (outlets_[k].contains(pd_.pos[i])) {
          ++mine[k];
          ++parked;
          pd_.park(i);
          pos_at_rebuild_[i] = pd_.pos[i];
          break;
        }
      max_d2 = std::max(max_d2, norm2(pd_.pos[i] - pos_at_rebuild_[i]));
    }
    for (int k = 0; k < no; ++k)
      if (mine[k]) {
#pragma omp atomic
        removed[k] += mine[k];
      }
  }
  for (int k = 0; k < no; ++k) counters_.removed[k] += removed[k];
  parked_ += parked;
  return max_d2;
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

void DemSystem::step() {
  if (!forces_valid_) refresh();
  const double max_d2 = kick_drift_remove();
  time_ += cfg_.dt;
  insert_due();
  if (need_rebuild_ || 4 * max_d2 > cfg_.skin * cfg_.skin) rebuild();
  compute_forces(true);
  ++counters_.steps;
  check_accounting();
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
  return b;
}

}  // namespace proppant::dem
