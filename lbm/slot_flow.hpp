#pragma once
// Fully developed power-law flow between parallel plates (PHYSICS.md section 8), used for
// inlet profiles and as the exact answer of the plane Poiseuille verification.
//   unclamped:  u(s) = u_max (1 - |s|^((n+1)/n)),  u_max = u_mean (2n+1)/(n+1),  s = 2y/e in [-1, 1]
//   clamped:    with the viscosity clamp [nu_min, nu_max] the stress sigma = G * distance from the
//               mid-plane is inverted branch by branch (Newtonian - power law - Newtonian) and
//               integrated in closed form from the wall.
#include <cmath>

#include "lbm/power_law.hpp"

namespace proppant::lbm {

// Velocity at s = 2y/e in [-1, 1] for mean velocity u_mean (unclamped power law).
inline double power_law_slot_profile(double n, double u_mean, double s) {
  const double umax = u_mean * (2 * n + 1) / (n + 1);
  return umax * (1.0 - std::pow(std::abs(s), (n + 1) / n));
}

// Exact clamped-power-law Poiseuille velocity driven by a body force (per unit mass) G between
// walls at distance e, at distance d from the mid-plane. Lattice or any consistent units.
class ClampedPoiseuille {
 public:
  ClampedPoiseuille(const PowerLawParams& p, double G, double e) : p_(p), G_(G), h_(0.5 * e) {
    if (p.n == 1.0) {  // Newtonian: one branch
      nu_lo_ = nu_hi_ = std::fmin(std::fmax(p.k, p.nu_min), p.nu_max);
      s_lo_ = s_hi_ = 1e300;
      return;
    }
    const PowerLaw pl(p);
    const bool thinning = p.n < 1.0;
    nu_lo_ = thinning ? p.nu_max : p.nu_min;
    nu_hi_ = thinning ? p.nu_min : p.nu_max;
    s_lo_ = p.k * std::pow(pl.gamma_lo, p.n);
    s_hi_ = p.k * std::pow(pl.gamma_hi, p.n);
  }
  double operator()(double d) const { return (antiderivative(G_ * h_) - antiderivative(G_ * std::abs(d))) / G_; }

 private:
  // Integral of the shear rate gamma(sigma) from 0 to sigma.
  double antiderivative(double s) const {
    const double a = 1.0 + 1.0 / p_.n;
    auto branch = [&](double x) { return std::pow(x / p_.k, 1.0 / p_.n) * x / a; };
    const double at_lo = s_lo_ > 0 ? s_lo_ * s_lo_ / (2.0 * nu_lo_) : 0.0;
    if (s <= s_lo_) return s * s / (2.0 * nu_lo_);
    if (s <= s_hi_) return at_lo + branch(s) - branch(s_lo_);
    return at_lo + branch(s_hi_) - branch(s_lo_) + (s * s - s_hi_ * s_hi_) / (2.0 * nu_hi_);
  }
  PowerLawParams p_;
  double G_, h_, nu_lo_ = 0, nu_hi_ = 0, s_lo_ = 0, s_hi_ = 0;
};

}  // namespace proppant::lbm
