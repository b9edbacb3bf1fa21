#include "verify/dem/verification_pour.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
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

namespace {
bool is_prime(long n) {
  if (n < 2) return false;
  for (long f = 2; f * f <= n; ++f)
    if (n % f == 0) return false;
  return true;
}
long prime_from(long n) {
  while (!is_prime(n)) ++n;
  return n;
}
}  // namespace

void write_liggghts_pour(const SlotScene& s, double dt, double density, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  const auto q = pour_schedule(s, dt);
  const auto& p = s.pour;
  const double r = 0.5 * s.diameter, eps = 0.01 * s.diameter;
  f.precision(12);
  f << "# Pour stages written by proppant (dem/verification_pour.cpp): the heap top c_top is the\n"
       "# highest particle top among particles slower than " << p.slow << " m/s; the region's lower face\n"
       "# sits " << p.gap << " m above it. Needs the group `moving` (type 1) and ${dumpfile}.\n";
  f << "variable slowtop atom \"(vx*vx+vy*vy+vz*vz<" << p.slow * p.slow << ")*(z+" << r << ")\"\n"
    << "compute top all reduce max v_slowtop\n"
    << "thermo_style custom step atoms ke c_top\n"
    << "thermo " << q.stage_steps << "\n";
  f << "fix pts all particletemplate/sphere 15485863 atom_type 1 density constant " << density
    << " radius constant " << r << "\n";
  f << "fix pdd all particledistribution/discrete 32452843 1 pts 1.0\n";
  f << "run 0\n";
  const double x0 = 0.5 * (s.length - p.patch_width), x1 = 0.5 * (s.length + p.patch_width);
  // As run_pour: each stage asks for min(per_stage, particles still missing), so a shortfall
  // (LIGGGHTS drops the particles it cannot place) is made up by later stages; a few spare
  // stages run only while particles are missing.
  f << "variable need equal \"(" << p.count << "-count(moving)<" << q.per_stage << ")*(" << p.count
    << "-count(moving))+(" << p.count << "-count(moving)>=" << q.per_stage << ")*" << q.per_stage << "\"\n";
  const std::size_t stages = (p.count + q.per_stage - 1) / q.per_stage + 3;
  for (std::size_t k = 0; k < stages; ++k) {
    f << "# stage " << k << "\n"
      << "variable zb equal \"(c_top>0)*c_top+" << p.gap - eps << "\"\n"
      << "variable zt equal \"(c_top>0)*c_top+" << p.gap + q.depth + eps << "\"\n"
      << "region ins block " << x0 << " " << x1 << " 0 " << s.aperture << " ${zb} ${zt} units box\n"
      << "if \"${need} > 0\" then \"fix ins moving insert/rate/region seed " << prime_from(100003 + 1000L * static_cast<long>(k))
      << " distributiontemplate pdd nparticles ${need} particlerate " << p.rate
      << " insert_every " << q.period_steps << " overlapcheck yes all_in yes maxattempt 500 vel constant 0 0 "
      << -p.speed << " region ins ntry_mc 10000\" \"run " << q.stage_steps << "\" \"unfix ins\"\n"
      << "region ins delete\n";
  }
  f << "# settling\n"
    << "dump final all custom " << q.settle_steps << " ${dumpfile} id type radius x y z\n"
    << "run " << q.settle_steps << "\n";
}

}  // namespace proppant::dem
