// Force evaluation of DemSystem: the particle-particle half list and the particle-wall
// candidates of one thread range through the templated contact kernel (contact_kernel.hpp),
// the pairs in batches of touching pairs (contact_batch.hpp).
#include <algorithm>
#include <omp.h>

#include "dem/contact_batch.hpp"
#include "dem/contact_kernel.hpp"
#include "dem/system.hpp"

namespace proppant::dem {

namespace {

// Read-only particle arrays the contact law needs.
struct ParticleView {
  const Vec3 *pos, *vel, *omg, *dvel, *domg;
  const double *rad, *im, *ii;
  const std::uint16_t* mat;
};

// Pass 1 for the pairs of rows [i0, i1): touching pairs into `cb`, with their springs; the
// springs of contacts that opened are reset. Returns the number of touching pairs.
std::size_t collect_pairs(const ParticleView& p, PairList& list, std::size_t i0, std::size_t i1,
                          ContactBatch& cb) {
  const std::uint32_t* offset = list.offset.data();
  const std::uint32_t* partner = list.partner.data();
  Vec3* history = list.history.data();
  std::uint8_t* active = list.active.data();
  cb.reserve(offset[i1] - offset[i0], i1 - i0);
  std::uint32_t *ci = cb.i.data(), *cj = cb.j.data(), *ck = cb.k.data();
  double *hx = cb.hx.data(), *hy = cb.hy.data(), *hz = cb.hz.data();
  std::size_t n = 0;
  for (std::size_t i = i0; i < i1; ++i) {
    const Vec3 xi = p.pos[i];
    const double ri = p.rad[i];
    for (std::uint32_t k = offset[i]; k < offset[i + 1]; ++k) {
      const std::uint32_t j = partner[k];
      const double rs = ri + p.rad[j];
      const std::uint8_t touching = norm2(p.pos[j] - xi) < rs * rs;
      // One test, true only for an opened contact (rare): no branch on `touching` itself.
      if (active[k] > touching) history[k] = Vec3{};
      active[k] = touching;
      ci[n] = static_cast<std::uint32_t>(i);
      cj[n] = j;
      ck[n] = k;
      hx[n] = history[k].x;
      hy[n] = history[k].y;
      hz[n] = history[k].z;
      n += touching;
    }
    cb.row_end[i - i0] = static_cast<std::uint32_t>(n);
  }
  return n;
}

// Pass 1 for the wall candidates of rows [i0, i1): contacts (the primitive of the surface that
// claims the sphere) into `wb` with their geometry and springs; springs of open ones reset.
std::size_t collect_walls(const ParticleView& p, WallList& list, const SurfaceIndex& surfaces,
                          const std::vector<WallPrimitive>& prims, std::size_t i0,
                          std::size_t i1, ContactBatch& wb) {
  const std::uint32_t* offset = list.offset.data();
  wb.reserve(offset[i1] - offset[i0], i1 - i0);
  std::size_t n = 0;
  for (std::size_t i = i0; i < i1; ++i) {
    if (offset[i] != offset[i + 1] && p.im[i] > 0) {  // most particles have no candidate
      for (std::uint32_t k = offset[i]; k < offset[i + 1]; ++k) {
        const int s = list.surface[k];
        WallHit hit;
        bool found = false;
        for (std::uint32_t q = surfaces.offset[s]; q < surfaces.offset[s + 1] && !found; ++q)
          found = wall_hit(prims[surfaces.prim[q]], p.pos[i], p.rad[i], hit);
        if (!found) {
          list.history[k] = Vec3{};
          continue;
        }
        wb.i[n] = static_cast<std::uint32_t>(i);
        wb.k[n] = k;
        wb.set_spring(n, list.history[k]);
        wb.nx[n] = hit.n.x;
        wb.ny[n] = hit.n.y;
        wb.nz[n] = hit.n.z;
        wb.overlap[n] = hit.overlap;
        wb.arm[n] = hit.distance;
        ++n;
      }
    }
    wb.row_end[i - i0] = static_cast<std::uint32_t>(n);
  }
  return n;
}

// Pass 2: the contact law for the collected pairs [0, n) of `cb`, one pair per SIMD lane.
// OneMaterial: every pair has the properties `pp0` (no per-pair table lookup).
template <bool Rolling, bool Cohesion, bool OneMaterial>
void pair_law(const ParticleView p, const MaterialTable& table, const PairProperties pp0,
              ContactBatch& cb, std::size_t n, double dt) {
  const std::uint32_t *bi = cb.i.data(), *bj = cb.j.data();
  const int nm = table.count();
  // Pairs are independent (each writes only its own batch slots). Not `omp simd`: GCC 12 turns
  // the Vec3 locals of such a loop into per-lane arrays, which blocks vectorization.
#pragma GCC ivdep
  for (std::size_t c = 0; c < n; ++c) {
    const std::size_t i = bi[c], j = bj[c];
    const double ri = p.rad[i], rj = p.rad[j];
    const Vec3 d = p.pos[j] - p.pos[i];
    const double rs = ri + rj;
    const double dist = std::sqrt(norm2(d));
    const Vec3 nrm = (1.0 / dist) * d;
    const double overlap = rs - dist;
    const double arm_i = ri - 0.5 * overlap, arm_j = rj - 0.5 * overlap;
    // Mid-step relative velocity of the contact points, and its end-of-step prediction.
    const Vec3 v_h = p.vel[i] - p.vel[j] + cross(arm_i * p.omg[i] + arm_j * p.omg[j], nrm);
    const Vec3 v_c = v_h + p.dvel[i] - p.dvel[j] + cross(arm_i * p.domg[i] + arm_j * p.domg[j], nrm);
    const PairProperties& pp = OneMaterial ? pp0 : table.pair(p.mat[i], nm > 1 ? p.mat[j] : p.mat[i]);
    Vec3 h = cb.spring(c);
    const auto r = contact_law<Rolling, Cohesion>(
        pp, {nrm, overlap, ri * rj / rs, arm_i, arm_j},
        {v_c, v_h, p.omg[i] + p.domg[i] - p.omg[j] - p.domg[j]},
        {1 / (p.im[i] + p.im[j]), ri * p.ii[i] + rj * p.ii[j], ri, rj}, h, dt);
    cb.set_spring(c, h);
    cb.store(c, r.force, r.torque_i, r.torque_j);
  }
}

// Pass 2 for wall contacts: the particle law with the wall material, R* = R_i, m* = m_i.
template <bool Rolling, bool Cohesion, bool OneMaterial>
void wall_law(const ParticleView p, const MaterialTable& table, const PairProperties pw0,
              ContactBatch& wb, std::size_t n, double dt) {
  const std::uint32_t* bi = wb.i.data();
#pragma GCC ivdep
  for (std::size_t c = 0; c < n; ++c) {
    const std::size_t i = bi[c];
    const double ri = p.rad[i], arm = wb.arm[c];
    const Vec3 nrm{wb.nx[c], wb.ny[c], wb.nz[c]};
    const Vec3 v_h = p.vel[i] + cross(arm * p.omg[i], nrm);
    const Vec3 w_c = p.omg[i] + p.domg[i];
    const Vec3 v_c = p.vel[i] + p.dvel[i] + cross(arm * w_c, nrm);
    const PairProperties& pw = OneMaterial ? pw0 : table.with_wall(p.mat[i]);
    Vec3 h = wb.spring(c);
    const auto r = contact_law<Rolling, Cohesion>(pw, {nrm, wb.overlap[c], ri, arm, 0.0}, {v_c, v_h, w_c},
                                                  {1 / p.im[i], ri * p.ii[i], ri, 0.0}, h, dt);
    wb.set_spring(c, h);
    wb.store(c, r.force, r.torque_i, r.torque_j);
  }
}

}  // namespace

template <bool Rolling, bool Cohesion>
void DemSystem::force_chunk(int chunk, int tid) {
  const double dt = cfg_.dt;
  const ParticleView p{pd_.pos.data(), pd_.vel.data(), pd_.omega.data(), pd_.dvel.data(),
                       pd_.domega.data(), pd_.radius.data(), pd_.inv_mass.data(),
                       pd_.inv_inertia.data(), pd_.material.data()};
  const bool one = table_.count() == 1;
  const PairProperties pp0 = one ? table_.pair(0, 0) : PairProperties{};
  const PairProperties pw0 = one ? table_.with_wall(0) : PairProperties{};
  const std::uint32_t* offset = pairs_.offset.data();
  Vec3* force = pd_.force.data();
  Vec3* torque = pd_.torque.data();
  const std::size_t b = chunk_[chunk], e = chunk_[chunk + 1];
  auto& spill = scratch_[tid].spill;
  auto& cb = scratch_[tid].pairs;
  auto& wb = scratch_[tid].walls;
  spill.clear();
  std::uint64_t pair_contacts = 0, wall_contacts = 0;
  for (std::size_t i0 = b; i0 < e;) {
    // A block: rows [i0, i1) with at most kEntries list entries (or one longer row).
    std::size_t i1 = i0 + 1;
    while (i1 < e && offset[i1 + 1] - offset[i0] <= ContactBatch::kEntries) ++i1;
    const std::size_t n = collect_pairs(p, pairs_, i0, i1, cb);
    const std::size_t nw = collect_walls(p, wall_contacts_, surfaces_, walls_.primitives(), i0, i1, wb);
    if (one) {
      pair_law<Rolling, Cohesion, true>(p, table_, pp0, cb, n, dt);
      wall_law<Rolling, Cohesion, true>(p, table_, pw0, wb, nw, dt);
    } else {
      pair_law<Rolling, Cohesion, false>(p, table_, pp0, cb, n, dt);
      wall_law<Rolling, Cohesion, false>(p, table_, pw0, wb, nw, dt);
    }
    pair_contacts += n;
    wall_contacts += nw;
    // Pass 3: sums in row order, as the one-contact-at-a-time loop makes them.
    std::size_t c = 0, cw = 0;
    for (std::size_t i = i0; i < i1; ++i) {
      Vec3 fi, ti;
      for (; c < cb.row_end[i - i0]; ++c) {
        const Vec3 f = cb.force(c), tj = cb.torque_j(c);
        fi += f;
        ti += cb.torque_i(c);
        pairs_.history[cb.k[c]] = cb.spring(c);
        const std::uint32_t j = cb.j[c];
        if (j < e) {
          force[j] -= f;
          torque[j] += tj;
        } else {
          spill.push_back({j, -f, tj});
        }
      }
      for (; cw < wb.row_end[i - i0]; ++cw) {
        fi += wb.force(cw);
        ti += wb.torque_i(cw);
        wall_contacts_.history[wb.k[cw]] = wb.spring(cw);
      }
      force[i] += fi;
      torque[i] += ti;
    }
    i0 = i1;
  }
  slots_[chunk].pair_contacts = pair_contacts;
  slots_[chunk].wall_contacts = wall_contacts;
  queue_reactions(chunk, spill);
}

void DemSystem::queue_reactions(int chunk, const std::vector<Spill>& spill) {
  // Stable counting sort by target chunk, so that a target adds its reactions in the order
  // they were made.
  const int nc = chunks();
  auto& start = spill_start_[chunk];
  start.assign(nc + 1, 0);
  const auto target = [&](std::uint32_t j) {
    return static_cast<int>(std::upper_bound(chunk_.begin(), chunk_.end(), j) - chunk_.begin()) - 1;
  };
  for (const auto& r : spill) ++start[target(r.j) + 1];
  for (int c = 0; c < nc; ++c) start[c + 1] += start[c];
  auto& out = spill_[chunk];
  out.resize(spill.size());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (const auto& r : spill) out[fill[target(r.j)]++] = r;
}

template <bool Rolling, bool Cohesion>
void DemSystem::compute_forces_t(bool kick) {
  const int nc = chunks();
#pragma omp parallel num_threads(threads_)
  {
    const int tid = omp_get_thread_num();
#pragma omp for schedule(dynamic, 1)
    for (int c = 0; c < nc; ++c) {
      for (std::size_t i = chunk_[c]; i < chunk_[c + 1]; ++i) pd_.force[i] = pd_.torque[i] = Vec3{};
      force_chunk<Rolling, Cohesion>(c, tid);
    }
    if (kick) {
#pragma omp for schedule(dynamic, 1)
      for (int c = 0; c < nc; ++c) close_chunk(c);
    } else {
#pragma omp for schedule(dynamic, 1)
      for (int c = 0; c < nc; ++c) apply_queued(c);
    }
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

template void DemSystem::force_chunk<true, true>(int, int);
template void DemSystem::force_chunk<true, false>(int, int);
template void DemSystem::force_chunk<false, true>(int, int);
template void DemSystem::force_chunk<false, false>(int, int);


}  // namespace proppant::dem
