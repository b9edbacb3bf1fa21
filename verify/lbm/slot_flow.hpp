#pragma once
// Exact answers of the plane Poiseuille verifications: fully developed flow between parallel
// plates (docs/physics.md section 8). The unclamped power-law profile, which the inlets use too,
// is coupling/dimensionless.hpp's.
//   clamped:    with the viscosity clamp [nu_min, nu_max] the stress sigma = G * distance from the
//               mid-plane is inverted branch by branch (Newtonian - power law - Newtonian) and
//               integrated in closed form from the wall.
//   closure:    the power law (or a Newtonian fluid) plus the Smagorinsky eddy viscosity, as the
//               solver runs it (lbm/smagorinsky.hpp): the stress -> shear-rate law is inverted
//               numerically and integrated by quadrature (SmagorinskyPoiseuille).
#include <cmath>

#include "lbm/power_law.hpp"
#include "lbm/smagorinsky.hpp"

namespace proppant::lbm {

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

// Exact steady Poiseuille profile of the closure law, lattice units (dx = dt = 1): body force G
// per unit mass, walls at distance e. The law is parametrised by A = gamma tau (the invariant
// the kernel computes): tau(A) = smagorinsky_tau(tau_0(A), A, C^2), gamma = A / tau, and the
// kinematic shear stress nu gamma = (A - gamma / 2) / 3 rises monotonically with A. The stress
// at distance y from the mid-plane is G y, so u(d) = integral from |d| to e/2 of gamma(G y) dy,
// here by composite Simpson on `intervals` panels with A found by bisection at each node.
class SmagorinskyPoiseuille {
 public:
  // n == 1 is a Newtonian fluid of viscosity clamp(k, nu_min, nu_max), as lbm::Solver runs it.
  SmagorinskyPoiseuille(const PowerLawParams& p, double c2, double G, double e, int intervals = 2000)
      : c2_(c2), G_(G), h_(0.5 * e), intervals_(intervals) {
    PowerLawParams q = p;
    if (p.n == 1.0) {
      const double nu = std::fmin(std::fmax(p.k, p.nu_min), p.nu_max);
      q = {nu, 1.0, nu, nu};
    }
    pl_ = PowerLaw(q);
  }
  double operator()(double d) const {
    const double a = std::fabs(d), w = (h_ - a) / intervals_;
    double sum = 0;
    for (int i = 0; i <= intervals_; ++i) {
      const double c = (i == 0 || i == intervals_) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      sum += c * shear_rate_at_stress(G_ * (a + i * w));
    }
    return sum * w / 3.0;
  }
  double tau_of_A(double A) const {
    double tau0 = 0;
    pl_.shear_rate(A, 0.0, tau0);
    return smagorinsky_tau(tau0, A, c2_);
  }

 private:
  double stress_of_A(double A) const { return (A - 0.5 * A / tau_of_A(A)) / 3.0; }
  double shear_rate_at_stress(double sigma) const {
    if (sigma <= 0) return 0.0;
    // A = 3 sigma + gamma / 2 >= 3 sigma brackets the root from below.
    double lo = 3.0 * sigma, hi = 6.0 * sigma;
    while (stress_of_A(hi) < sigma) { lo = hi; hi *= 2; }
    for (int it = 0; it < 200 && hi - lo > 1e-14 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      (stress_of_A(mid) < sigma ? lo : hi) = mid;
    }
    const double A = 0.5 * (lo + hi);
    return A / tau_of_A(A);
  }
  PowerLaw pl_;
  double c2_, G_, h_;
  int intervals_;
};

}  // namespace proppant::lbm
