// Force evaluation of DemSystem: the particle-particle half list and the particle-wall
// candidates of one thread range through the templated contact kernel (contact_kernel.hpp).
#include <omp.h>

#include "dem/contact_kernel.hpp"
#include "dem/system.hpp"

namespace proppant::dem {

template <bool Rolling, bool Cohesion>
void DemSystem::force_range(int t) {
  const double dt = cfg_.dt;
  const int nm = table_.count();
  const auto& prims = walls_.primitives();
  const Vec3* pos = pd_.pos.data();
  const Vec3* vel = pd_.vel.data();
  const Vec3* omg = pd_.omega.data();
  const Vec3* dvel = pd_.dvel.data();
  const Vec3* domg = pd_.domega.data();
  const double* rad = pd_.radius.data();
  const double* im = pd_.inv_mass.data();
  const double* ii = pd_.inv_inertia.data();
  const std::uint16_t* mat = pd_.material.data();
  const std::uint32_t* offset = pairs_.offset.data();
  const std::uint32_t* partner = pairs_.partner.data();
  Vec3* history = pairs_.history.data();
  std::uint8_t* active = pairs_.active.data();
  Vec3* force = pd_.force.data();
  Vec3* torque = pd_.torque.data();
  const std::size_t b = range_[t], e = range_[t + 1];
  auto& spill = spill_[t];
  spill.clear();
  std::uint64_t pair_contacts = 0, wall_contacts = 0;
  for (std::size_t i = b; i < e; ++i) {
    Vec3 fi, ti;
    const Vec3 xi = pos[i];
    const double ri = rad[i];
    for (std::uint32_t k = offset[i]; k < offset[i + 1]; ++k) {
      const std::uint32_t j = partner[k];
      const Vec3 d = pos[j] - xi;
      const double rs = ri + rad[j];
      const double d2 = norm2(d);
      if (d2 >= rs * rs) {
        if (active[k]) {  // contact opened: the tangential spring is reset
          history[k] = Vec3{};
          active[k] = 0;
        }
        continue;
      }
      active[k] = 1;
      ++pair_contacts;
      const double dist = std::sqrt(d2);
      const Vec3 nrm = (1.0 / dist) * d;
      const double overlap = rs - dist;
      const double arm_i = ri - 0.5 * overlap, arm_j = rad[j] - 0.5 * overlap;
      // Mid-step relative velocity of the contact points, and its end-of-step prediction.
      const Vec3 v_h = vel[i] - vel[j] + cross(arm_i * omg[i] + arm_j * omg[j], nrm);
      const Vec3 v_c = v_h + dvel[i] - dvel[j] + cross(arm_i * domg[i] + arm_j * domg[j], nrm);
      const PairProperties& pp = table_.pair(mat[i], nm > 1 ? mat[j] : mat[i]);
      const auto r = contact_law<Rolling, Cohesion>(
          pp, nrm, overlap, ri * rad[j] / rs, 1 / (im[i] + im[j]), arm_i, arm_j, v_c, v_h,
          omg[i] + domg[i] - omg[j] - domg[j], ri * ii[i] + rad[j] * ii[j], ri, rad[j], history[k], dt);
      fi += r.force;
      ti += r.torque_i;
      if (j < e) {
        force[j] -= r.force;
        torque[j] += r.torque_j;
      } else {
        spill.push_back({j, -r.force, r.torque_j});
      }
    }
    if (im[i] > 0 && wall_contacts_.offset[i] < wall_contacts_.offset[i + 1]) {
      const PairProperties& pw = table_.with_wall(mat[i]);
      for (std::uint32_t k = wall_contacts_.offset[i]; k < wall_contacts_.offset[i + 1]; ++k) {
        const int s = wall_contacts_.surface[k];
        WallHit hit;
        bool found = false;
        for (std::uint32_t q = surfaces_.offset[s]; q < surfaces_.offset[s + 1] && !found; ++q)
          found = wall_hit(prims[surfaces_.prim[q]], xi, ri, hit);
        if (!found) {
          wall_contacts_.history[k] = Vec3{};
          continue;
        }
        ++wall_contacts;
        const Vec3 v_h = vel[i] + cross(hit.distance * omg[i], hit.n);
        const Vec3 w_c = omg[i] + domg[i];
        const Vec3 v_c = vel[i] + dvel[i] + cross(hit.distance * w_c, hit.n);
        const auto r = contact_law<Rolling, Cohesion>(
            pw, hit.n, hit.overlap, ri, 1 / im[i], hit.distance, 0.0, v_c, v_h, w_c,
            ri * ii[i], ri, 0.0, wall_contacts_.history[k], dt);
        fi += r.force;
        ti += r.torque_i;
      }
    }
    force[i] += fi;
    torque[i] += ti;
  }
  slots_[t].pair_contacts = pair_contacts;
  slots_[t].wall_contacts = wall_contacts;
}

template <bool Rolling, bool Cohesion>
void DemSystem::compute_forces_t(bool kick) {
#pragma omp parallel num_threads(threads_)
  {
    // Range t is owned by one thread; if OpenMP gives fewer threads, a thread takes several
    // ranges in turn (reactions on later ranges always go through their queue).
    const int tid = omp_get_thread_num(), nth = omp_get_num_threads();
    for (int t = tid; t < threads_; t += nth) {
      for (std::size_t i = range_[t]; i < range_[t + 1]; ++i) pd_.force[i] = pd_.torque[i] = Vec3{};
      force_range<Rolling, Cohesion>(t);
    }
    if (kick) {
#pragma omp barrier
      for (int t = tid; t < threads_; t += nth) close_range(t);
    }
  }
  if (!kick)
    for (const auto& spill : spill_)
      for (const auto& s : spill) {
        pd_.force[s.j] += s.f;
        pd_.torque[s.j] += s.t;
      }
  counters_.pair_contacts = counters_.wall_contacts = 0;
  for (const auto& s : slots_) {
    counters_.pair_contacts += s.pair_contacts;
    counters_.wall_contacts += s.wall_contacts;
  }
}

void DemSystem::compute_forces(bool kick) {
  if (rolling_ && cohesion_) compute_forces_t<true, true>(kick);
  else if (rolling_) compute_forces_t<true, false>(kick);
  else if (cohesion_) compute_forces_t<false, true>(kick);
  else compute_forces_t<false, false>(kick);
}

template void DemSystem::force_range<true, true>(int);
template void DemSystem::force_range<true, false>(int);
template void DemSystem::force_range<false, true>(int);
template void DemSystem::force_range<false, false>(int);

}  // namespace proppant::dem
