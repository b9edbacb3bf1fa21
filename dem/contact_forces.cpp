// Force evaluation of DemSystem: the particle-particle half list and the particle-wall
// candidates through the templated contact kernel (contact_kernel.hpp).
#include <omp.h>

#include "dem/contact_kernel.hpp"
#include "dem/system.hpp"

namespace proppant::dem {

template <bool Rolling, bool Cohesion>
void DemSystem::contact_forces(bool kick) {
  const double dt = cfg_.dt;
  const int nm = table_.count();
  const auto& prims = walls_.primitives();
  std::uint64_t pair_contacts = 0, wall_contacts = 0;
  const Vec3* pos = pd_.pos.data();
  const Vec3* vel = pd_.vel.data();
  const Vec3* omg = pd_.omega.data();
  const Vec3* dvel = pd_.dvel.data();
  const Vec3* domg = pd_.domega.data();
  const double* rad = pd_.radius.data();
  const double* im = pd_.inv_mass.data();
  const double* ii = pd_.inv_inertia.data();
  const std::uint16_t* mat = pd_.material.data();
  Vec3* force = pd_.force.data();
  Vec3* torque = pd_.torque.data();
#pragma omp parallel num_threads(threads_) reduction(+ : pair_contacts, wall_contacts)
  {
    // Range t is owned by one thread; if OpenMP gives fewer threads, a thread takes several
    // ranges in turn (reactions on later ranges always go through their queue).
    for (int t = omp_get_thread_num(); t < threads_; t += omp_get_num_threads()) {
      const std::size_t b = range_[t], e = range_[t + 1];
      auto& spill = spill_[t];
      spill.clear();
      for (std::size_t i = b; i < e; ++i) force[i] = torque[i] = Vec3{};
      for (std::size_t i = b; i < e; ++i) {
        Vec3 fi, ti;
        const Vec3 xi = pos[i];
        const double ri = rad[i];
        for (std::uint32_t k = pairs_.offset[i]; k < pairs_.offset[i + 1]; ++k) {
          const std::uint32_t j = pairs_.partner[k];
          const Vec3 d = pos[j] - xi;
          const double rs = ri + rad[j];
          const double d2 = norm2(d);
          if (d2 >= rs * rs) {
            pairs_.history[k] = Vec3{};  // contact open: the tangential spring is reset
            continue;
          }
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
              omg[i] + domg[i] - omg[j] - domg[j], ri * ii[i] + rad[j] * ii[j], ri, rad[j], pairs_.history[k], dt);
          fi += r.force;
          ti += r.torque_i;
          if (j < e) {
            force[j] -= r.force;
            torque[j] += r.torque_j;
          } else {
            spill.push_back({j, -r.force, r.torque_j});
          }
        }
        if (im[i] > 0) {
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
    }
    if (kick) {
      // Each range adds the reactions queued for it by earlier ranges, then kicks its particles.
#pragma omp barrier
      for (int t = omp_get_thread_num(); t < threads_; t += omp_get_num_threads()) {
        const std::size_t b = range_[t], e = range_[t + 1];
        for (const auto& spill : spill_)
          for (const auto& s : spill)
            if (s.j >= b && s.j < e) {
              force[s.j] += s.f;
              torque[s.j] += s.t;
            }
        for (std::size_t i = b; i < e; ++i) kick_one(i, 0.5 * dt, false);
      }
    }
  }
  if (!kick)
    for (const auto& spill : spill_)
      for (const auto& s : spill) {
        force[s.j] += s.f;
        torque[s.j] += s.t;
      }
  counters_.pair_contacts = pair_contacts;
  counters_.wall_contacts = wall_contacts;
}

void DemSystem::compute_forces(bool kick) {
  if (rolling_ && cohesion_) contact_forces<true, true>(kick);
  else if (rolling_) contact_forces<true, false>(kick);
  else if (cohesion_) contact_forces<false, true>(kick);
  else contact_forces<false, false>(kick);
}

}  // namespace proppant::dem
