#include "dem/material.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <map>
#include <mutex>

namespace proppant::dem {

Material thesis_sand() { return Material{}; }

Material thesis_wall() {
  Material w;
  w.name = "wall";
  w.density = 2660;
  w.poisson = 0.25;
  w.youngs = 2 * 1e10 * (1 + w.poisson);  // G = 1e10 Pa
  return w;
}

double spec_beta(double e) {
  if (e >= 1) return 0;
  const double l = std::log(e);
  return -l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

double hertz_restitution(double beta) {
  // Dimensionless Hertz contact with the sqrt(S_n m*) dashpot: x = delta/delta0, tau = t/T with
  // (k/m*) delta0^{1/2} T^2 = 1 and v0 T = delta0, k = 4/3 E* sqrt(R*). Then
  // x'' = -x^{3/2} - 2 sqrt(5/6) sqrt(3/2) beta x^{1/4} x' = -x^{3/2} - sqrt(5) beta x^{1/4} x'.
  // RK4 in tau; the contact ends when x returns to 0 (linear interpolation of the crossing).
  const double c = std::sqrt(5.0) * beta;
  auto acc = [c](double x, double v) {
    const double xp = x > 0 ? x : 0;
    return -xp * std::sqrt(xp) - c * std::sqrt(std::sqrt(xp)) * v;
  };
  const double h = 1e-4;
  double x = 0, v = 1;
  // Strong damping (beta >~ 1) makes the spheres stick: restitution 0.
  for (int it = 0; it < 500000; ++it) {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (it > 0 && xn <= 0) {
      const double f = x / (x - xn);
      return -(v + f * (vn - v));
    }
    x = xn;
    v = vn;
  }
  return 0;
}

double calibrated_beta(double e) {
  if (e >= 1) return 0;
  // Memoised: every material pair of every scene asks for the same few values.
  static std::mutex mutex;
  static std::map<double, double> cache;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto it = cache.find(e); it != cache.end()) return it->second;
  if (e <= 0) throw std::invalid_argument("calibrated_beta: restitution must be > 0");
  double lo = 0, hi = 1;
  for (int it = 0; it < 60 && hi - lo > 1e-12; ++it) {
    const double mid = 0.5 * (lo + hi);
    (hertz_restitution(mid) > e ? lo : hi) = mid;
  }
  return cache[e] = 0.5 * (lo + hi);
}

double hertz_contact_time(double m_star, double r_star, double e_star, double v) {
  // t_c = 2 (delta_max / v) int_0^1 (1 - x^{5/2})^{-1/2} dx, the integral = (2/5) B(2/5, 1/2),
  // delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^{2/5}.
  const double integral = 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  const double dmax = std::pow(15 * m_star * v * v / (16 * e_star * std::sqrt(r_star)), 0.4);
  return 2 * integral * dmax / v;
}

PairProperties pair_properties(const Material& a, const Material& b, DampingModel model) {
  PairProperties p;
  p.e_star = 1 / ((1 - a.poisson * a.poisson) / a.youngs + (1 - b.poisson * b.poisson) / b.youngs);
  p.g_star = 1 / (2 * (2 - a.poisson) * (1 + a.poisson) / a.youngs +
                  2 * (2 - b.poisson) * (1 + b.poisson) / b.youngs);
  p.restitution = 0.5 * (a.restitution + b.restitution);
  p.beta = model == DampingModel::spec_beta ? spec_beta(p.restitution)
                                            : calibrated_beta(p.restitution);
  p.mu_s = 0.5 * (a.friction + b.friction);
  p.mu_r = 0.5 * (a.rolling_friction + b.rolling_friction);
  p.cohesion = 0.5 * (a.cohesion + b.cohesion);
  p.st_over_sn = 4 * p.g_star / p.e_star;
  p.sqrt_st_over_sn = std::sqrt(p.st_over_sn);
  return p;
}

MaterialTable::MaterialTable(std::vector<Material> particles, Material wall, DampingModel model)
    : materials_(std::move(particles)), wall_(std::move(wall)), model_(model) {
  const int n = count();
  pairs_.resize(static_cast<std::size_t>(n) * n);
  walls_.resize(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) pairs_[i * n + j] = pair_properties(materials_[i], materials_[j], model);
    walls_[i] = pair_properties(materials_[i], wall_, model);
  }
}

bool MaterialTable::any_rolling() const {
  for (const auto& p : pairs_) if (p.mu_r > 0) return true;
  for (const auto& p : walls_) if (p.mu_r > 0) return true;
  return false;
}

bool MaterialTable::any_cohesion() const {
  for (const auto& p : pairs_) if (p.cohesion > 0) return true;
  for (const auto& p : walls_) if (p.cohesion > 0) return true;
  return false;
}

}  // namespace proppant::dem
