#pragma once
// The one object that knows both SI and lattice units (docs/physics.md section 1). Lattice units:
// length dx (voxel size), time dt, density rho_f (lattice density 1 = fluid density). Every
// conversion between the case file's SI values and the solver's lattice values goes through here.
#include <cmath>

namespace proppant {

class Units {
 public:
  Units(double dx, double dt, double rho) : dx_(dx), dt_(dt), rho_(rho) {}

  // dt from a lattice-velocity cap: the largest expected velocity u_max (m/s) maps to u_lattice_max.
  static Units from_velocity_cap(double dx, double u_max, double u_lattice_max, double rho) {
    return Units(dx, u_lattice_max * dx / u_max, rho);
  }

  double dx() const { return dx_; }
  double dt() const { return dt_; }
  double rho() const { return rho_; }

  double length_to_lattice(double x) const { return x / dx_; }
  double time_to_lattice(double t) const { return t / dt_; }
  double velocity_to_lattice(double u) const { return u * dt_ / dx_; }
  double velocity_to_si(double u) const { return u * dx_ / dt_; }
  double kinematic_viscosity_to_lattice(double nu) const { return nu * dt_ / (dx_ * dx_); }
  double dynamic_viscosity_to_lattice(double mu) const { return kinematic_viscosity_to_lattice(mu / rho_); }
  double dynamic_viscosity_to_si(double nu_lat) const { return nu_lat * dx_ * dx_ / dt_ * rho_; }
  double shear_rate_to_lattice(double g) const { return g * dt_; }
  double shear_rate_to_si(double g) const { return g / dt_; }
  // Pressure: p = c_s^2 rho (lattice), c_s^2 = 1/3; gauge pressure from the lattice density deviation.
  double pressure_to_si(double p_lat) const { return p_lat * rho_ * dx_ * dx_ / (dt_ * dt_); }
  double pressure_to_lattice(double p) const { return p / (rho_ * dx_ * dx_ / (dt_ * dt_)); }
  double gauge_pressure_from_density(double rho_lat) const { return pressure_to_si((rho_lat - 1.0) / 3.0); }
  double density_from_gauge_pressure(double p) const { return 1.0 + 3.0 * pressure_to_lattice(p); }
  // Body-force density N/m^3 <-> lattice (force per lattice volume).
  double force_density_to_lattice(double f) const { return f * dt_ * dt_ / (rho_ * dx_); }
  double force_density_to_si(double f) const { return f * rho_ * dx_ / (dt_ * dt_); }
  double force_to_lattice(double f) const { return force_density_to_lattice(f) / (dx_ * dx_ * dx_); }
  double force_to_si(double f) const { return force_density_to_si(f) * dx_ * dx_ * dx_; }
  double acceleration_to_lattice(double a) const { return a * dt_ * dt_ / dx_; }
  // Relaxation time of a kinematic viscosity: tau = 3 nu_lat + 1/2.
  double tau_of_viscosity(double mu) const { return 3.0 * dynamic_viscosity_to_lattice(mu) + 0.5; }
  // Power law eta = k gamma^(n-1): nu_lat = k_lat gamma_lat^(n-1) with k_lat = k/rho dt^(2-n)/dx^2.
  double consistency_to_lattice(double k, double n) const {
    return k / rho_ * std::pow(dt_, 2.0 - n) / (dx_ * dx_);
  }

 private:
  double dx_, dt_, rho_;
};

}  // namespace proppant
