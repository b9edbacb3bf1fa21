#include "dem/insertion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dem/particles.hpp"

namespace proppant::dem {

double particle_rate_from_loading(double lb_per_gal, double flow_rate, double density,
                                  const SizeDistribution& sizes) {
  const double mass_rate = lb_per_gal * kLbPerGal * flow_rate;
  const double mean_mass = density * std::numbers::pi / 6 * sizes.mean_cube();
  return mass_rate / mean_mass;
}

Inserter::Inserter(InsertionPatch patch, double dt) : patch_(std::move(patch)), rng_(patch_.seed) {
  period_ = patch_.period > 0 ? patch_.period : 100 * dt;
  next_ = 0;
  last_ = 0;
}

std::vector<NewParticle> Inserter::place(double t, const ParticleData& pd) {
  const auto& p = patch_;
  owed_ += p.rate * (t - last_);
  last_ = t;
  next_ = t + period_;
  const int n = static_cast<int>(std::floor(owed_ + 1e-9));
  std::vector<NewParticle> out;
  if (n <= 0) return out;
  const int a = p.axis, u = (a + 1) % 3, v = (a + 2) % 3;
  const double s = p.coarse_grain;
  const double r_max = 0.5 * s * p.sizes.max_diameter();
  const double depth = std::max(std::abs(p.velocity[a]) * period_, 2 * r_max);
  // Existing particles that can touch the insertion slab.
  std::vector<std::size_t> near;
  for (std::size_t i = 0; i < pd.size(); ++i) {
    const double along = (pd.pos[i][a] - p.position) * p.side;
    const double reach = pd.radius[i] + 2 * r_max;
    if (along > -reach && along < depth + reach && pd.pos[i][u] > p.lo[u] - reach &&
        pd.pos[i][u] < p.hi[u] + reach && pd.pos[i][v] > p.lo[v] - reach &&
        pd.pos[i][v] < p.hi[v] + reach)
      near.push_back(i);
  }
  for (int k = 0; k < n; ++k) {
    const double r = 0.5 * s * p.sizes.sample(rng_.uniform());
    if (p.hi[u] - p.lo[u] < 2 * r || p.hi[v] - p.lo[v] < 2 * r) break;  // patch too small
    for (int tries = 0; tries < p.max_tries; ++tries) {
      Vec3 x;
      x[a] = p.position + p.side * (r + rng_.uniform() * std::max(depth - 2 * r, 0.0));
      x[u] = p.lo[u] + r + rng_.uniform() * (p.hi[u] - p.lo[u] - 2 * r);
      x[v] = p.lo[v] + r + rng_.uniform() * (p.hi[v] - p.lo[v] - 2 * r);
      bool free = true;
      for (std::size_t i : near) {
        const double c = r + pd.radius[i];
        if (norm2(pd.pos[i] - x) < c * c) { free = false; break; }
      }
      for (std::size_t q = 0; q < out.size() && free; ++q) {
        const double c = r + out[q].radius;
        if (norm2(out[q].x - x) < c * c) free = false;
      }
      if (free) {
        out.push_back({x, p.velocity, r, p.material});
        break;
      }
    }
  }
  owed_ -= static_cast<double>(out.size());
  inserted_ += out.size();
  return out;
}

}  // namespace proppant::dem
