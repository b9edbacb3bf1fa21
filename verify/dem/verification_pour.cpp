#include "verify/dem/verification_pour.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dem/system.hpp"

namespace proppant::dem {

double heap_top(const ParticleData& pd, double slow) {
  double top = 0;
  for (std::size_t i = 0; i < pd.size(); ++i)
    if (!pd.parked[i] && norm2(pd.vel[i]) < slow * slow) top = std::max(top, pd.pos[i].z + pd.radius[i]);
  return top;
}

PourSchedule pour_schedule(const SlotScene& s, double dt) {
  const auto& p = s.pour;
  PourSchedule q;
  q.period_steps = std::max(1L, std::lround(p.period / dt));
  q.stage_steps = std::max(q.period_steps, std::lround(p.stage / dt));
  q.settle_steps = std::lround(p.settle / dt);
  q.per_stage = static_cast<std::size_t>(std::max(1L, std::lround(p.rate * q.stage_steps * dt)));
  q.depth = std::max(p.speed * q.period_steps * dt, s.diameter);
  return q;
}

InsertionPatch pour_patch(const SlotScene& s, double dt, double top, int k) {
  const auto q = pour_schedule(s, dt);
  InsertionPatch ip;
  ip.name = "pour";
  ip.axis = 2;
  ip.side = -1;  // the slab lies below the patch plane
  ip.position = top + s.pour.gap + q.depth;
  ip.lo = {0.5 * (s.length - s.pour.patch_width), 0, 0};
  ip.hi = {0.5 * (s.length + s.pour.patch_width), s.aperture, 0};
  ip.velocity = {0, 0, -s.pour.speed};
  ip.rate = s.pour.rate;
  ip.sizes = SizeDistribution::monodisperse(s.diameter / s.coarse_grain);
  ip.coarse_grain = s.coarse_grain;  // parcels of s.diameter
  ip.period = q.period_steps * dt;
  ip.seed = s.seed * 7919 + static_cast<std::uint64_t>(k);
  return ip;
}

std::size_t run_pour(DemSystem& sys, const SlotScene& s) {
  const double dt = sys.dt();
  const auto q = pour_schedule(s, dt);
  std::size_t poured = 0;
  for (int k = 0; poured < s.pour.count; ++k) {
    if (k > 100000) throw std::runtime_error("run_pour: the patch cannot place the particles");
    Inserter ins(pour_patch(s, dt, heap_top(sys.particles(), s.pour.slow), k), dt);
    const std::size_t quota = std::min(q.per_stage, s.pour.count - poured);
    std::size_t in_stage = 0;
    for (long n = 0; n < q.stage_steps; ++n) {
      const double t = n * dt;  // the inserter's clock starts with the stage
      if (in_stage < quota && ins.due(t)) {
        for (const auto& p : ins.place(t, sys.particles())) {
          if (in_stage == quota) break;
          sys.add_particle(p.x, p.v, p.radius, p.material);
          ++in_stage;
        }
      }
      sys.step();
    }
    poured += in_stage;
  }
  sys.run(static_cast<std::uint64_t>(q.settle_steps));
  return poured;
}

}  // namespace proppant::dem
