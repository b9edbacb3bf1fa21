#include "verify/dem/verification.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dem/system.hpp"
#include "dem/contact_normal.hpp"
#include "dem/timestep.hpp"

namespace proppant::dem {

namespace {
Material sand_with(double e, double mu_r) {
  Material m = thesis_sand();
  m.restitution = e;
  m.rolling_friction = mu_r;
  return m;
}
Material wall_with(double e, double mu_r) {
  Material w = thesis_wall();
  w.restitution = e;
  w.rolling_friction = mu_r;
  return w;
}
}  // namespace

ImpactResult normal_impact(double e, DampingModel model, double dt_fraction, double v,
                           double radius, bool wall, double phase) {
  const Material sand = sand_with(e, 0.01);
  MaterialTable table({sand}, wall_with(e, 0.01), model);
  DemConfig cfg;
  cfg.gravity = {};
  cfg.dt = dt_fraction * rayleigh_time(radius, sand.density, sand.youngs, sand.poisson);
  cfg.threads = 1;
  WallSet walls;
  if (wall) walls.add_plane({0, 0, 0}, {0, 0, 1});
  DemSystem sys(table, walls, cfg);
  const double gap0 = (10 + phase) * v * cfg.dt;
  if (wall) {
    sys.add_particle({0, 0, radius + gap0}, {0, 0, -v}, radius);
  } else {
    sys.add_particle({-radius - 0.5 * gap0, 0, 0}, {0.5 * v, 0, 0}, radius);
    sys.add_particle({radius + 0.5 * gap0, 0, 0}, {-0.5 * v, 0, 0}, radius);
  }
  auto gap = [&] {
    const auto& p = sys.particles();
    if (wall) return p.pos[0].z - radius;
    // particles are re-sorted at rebuilds: use the distance, not the index order
    return norm(p.pos[1] - p.pos[0]) - 2 * radius;
  };
  auto normal_speed = [&] {
    const auto& p = sys.particles();
    if (wall) return p.vel[0].z;
    const Vec3 n = (1.0 / norm(p.pos[1] - p.pos[0])) * (p.pos[1] - p.pos[0]);
    return dot(p.vel[1] - p.vel[0], n);  // > 0: separating
  };
  double t_in = -1, t_out = -1, g_prev = gap(), t_prev = 0;
  for (int s = 0; s < 10000000 && t_out < 0; ++s) {
    sys.step();
    const double g = gap();
    if (t_in < 0 && g_prev > 0 && g <= 0) t_in = t_prev + cfg.dt * g_prev / (g_prev - g);
    if (t_in >= 0 && g_prev <= 0 && g > 0) t_out = t_prev + cfg.dt * (-g_prev) / (g - g_prev);
    g_prev = g;
    t_prev = sys.time();
  }
  sys.run(3);
  ImpactResult r;
  r.restitution = normal_speed() / v;
  r.contact_time = t_out - t_in;
  const PairProperties pp = wall ? table.with_wall(0) : table.pair(0, 0);
  const double m = sys.particles().mass[0];
  r.hertz_time = wall ? hertz_contact_time(m, radius, pp.e_star, v)
                      : hertz_contact_time(0.5 * m, 0.5 * radius, pp.e_star, v);
  r.steps_per_contact = r.hertz_time / cfg.dt;
  return r;
}

ImpactSpread normal_impact_phases(double e, DampingModel model, double dt_fraction, double v,
                                  double radius, bool wall, int phases) {
  ImpactSpread s;
  for (int k = 0; k < phases; ++k) {
    const ImpactResult r = normal_impact(e, model, dt_fraction, v, radius, wall, (k + 0.5) / phases);
    const double err = std::abs(r.restitution / e - 1);
    s.mean_rel_err += err / phases;
    s.max_rel_err = std::max(s.max_rel_err, err);
    s.mean.restitution += r.restitution / phases;
    s.mean.contact_time += r.contact_time / phases;
    s.mean.hertz_time = r.hertz_time;
    s.mean.steps_per_contact = r.steps_per_contact;
  }
  return s;
}

namespace {
// The Hertz-Mindlin no-slip contact of a sphere on a rigid flat wall written out for one
// sphere, integrated with `sub` symplectic-Euler substeps per Hertz contact time: the dt -> 0
// limit of the model, coded separately from the DEM kernel.
double oblique_ode(const PairProperties& pp, double m, double r, double vn0, double vt0,
                   double t_c) {
  const double inertia = 0.4 * m * r * r;
  const double h = t_c / 200000;
  double delta = 0, vn = vn0;     // overlap, approach speed
  double vt = vt0, w = 0, xi = 0; // centre tangential velocity, spin (about -y... sign below)
  for (int s = 0; s < 10000000; ++s) {
    const double arm = r - delta;
    const double vc = vt + arm * w;  // contact-point tangential velocity (w: rolling sense)
    double fn = 0, ft = 0;
    if (delta > 0) {
      const double sn = 2 * pp.e_star * std::sqrt(r * delta);
      fn = (2.0 / 3.0) * sn * delta + kDampingFactor * pp.beta * std::sqrt(sn * m) * vn;
      const double st = pp.st_over_sn * sn;
      const double gt = kDampingFactor * pp.beta * std::sqrt(st * m);
      xi += h * vc;
      ft = -st * xi - gt * vc;
      const double lim = pp.mu_s * std::abs(fn);
      if (std::abs(ft) > lim) {
        ft = ft > 0 ? lim : -lim;
        xi = -(ft + gt * vc) / st;
      }
    } else {
      xi = 0;
      if (s > 0) return vc;
    }
    vn -= h * fn / m;
    vt += h * ft / m;
    w += h * arm * ft / inertia;
    delta += h * vn;
  }
  return 0;
}
}  // namespace

double oblique_rebound(double psi1, double dt_fraction, bool reference) {
  const double r = 0.325e-3, vn = 0.5, e = 0.5;
  const Material sand = sand_with(e, 0.0);
  MaterialTable table({sand}, wall_with(e, 0.0), DampingModel::hertz_calibrated);
  const PairProperties& pp = table.with_wall(0);
  const double vt = psi1 * 3.5 * pp.mu_s * (1 + e) * vn;
  const double norm_out = 3.5 * pp.mu_s * (1 + e) * vn;
  const double m = sand.density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  if (reference) return oblique_ode(pp, m, r, vn, vt, hertz_contact_time(m, r, pp.e_star, vn)) / norm_out;
  DemConfig cfg;
  cfg.gravity = {};
  cfg.dt = dt_fraction * rayleigh_time(r, sand.density, sand.youngs, sand.poisson);
  cfg.threads = 1;
  WallSet walls;
  walls.add_plane({0, 0, 0}, {0, 0, 1});
  DemSystem sys(table, walls, cfg);
  sys.add_particle({0, 0, r * 1.01}, {vt, 0, -vn}, r);
  bool touched = false;
  for (int s = 0; s < 1000000; ++s) {
    sys.step();
    const double z = sys.particles().pos[0].z;
    if (z < r) touched = true;
    if (touched && z > r * 1.01) break;
  }
  const auto& p = sys.particles();
  return (p.vel[0].x - r * p.omega[0].y) / norm_out;  // contact point at -r e_z
}

InclineResult incline_run(double degrees, double duration) {
  const double th = degrees * std::numbers::pi / 180, g = 9.81, r = 0.325e-3;
  const Material sand = thesis_sand();
  MaterialTable table({sand}, thesis_wall());
  const PairProperties& pp = table.with_wall(0);
  DemConfig cfg;
  cfg.gravity = {0, 0, -g};
  cfg.dt = 0.2 * rayleigh_time(r, sand.density, sand.youngs, sand.poisson);
  cfg.threads = 1;
  const Vec3 n{-std::sin(th), 0, std::cos(th)};
  const Vec3 down{-std::cos(th), 0, -std::sin(th)};
  const Vec3 axis = cross(n, down);
  WallSet walls;
  walls.add_plane({0, 0, 0}, n);
  DemSystem sys(table, walls, cfg);
  sys.add_particle(r * n, {}, r);
  const auto steps = static_cast<std::uint64_t>(duration / cfg.dt);
  sys.run(steps / 4);
  const double t0 = sys.time();
  const double v0 = dot(sys.particles().vel[0], down), w0 = dot(sys.particles().omega[0], axis);
  sys.run(steps - steps / 4);
  const double t1 = sys.time();
  InclineResult res;
  res.accel = (dot(sys.particles().vel[0], down) - v0) / (t1 - t0);
  res.spin_accel = (dot(sys.particles().omega[0], axis) - w0) / (t1 - t0);
  res.g_sin = g * std::sin(th);
  const double t = std::tan(th);
  if (t <= pp.mu_r) {
    res.accel_pred = res.spin_accel_pred = 0;
  } else if (t <= (7 * pp.mu_s - 5 * pp.mu_r) / 2) {
    res.accel_pred = 5.0 / 7.0 * g * (std::sin(th) - pp.mu_r * std::cos(th));
    res.spin_accel_pred = res.accel_pred / r;
  } else {
    res.accel_pred = g * (std::sin(th) - pp.mu_s * std::cos(th));
    res.spin_accel_pred = 2.5 * (pp.mu_s - pp.mu_r) * g * std::cos(th) / r;
  }
  return res;
}

}  // namespace proppant::dem
