#pragma once
// Particle sizes (docs/physics.md section 3): monodisperse, a US mesh range "30/70" (passes the 30
// sieve, retained on the 70: diameters uniform by number between the two openings), or a list
// of mesh sizes with mass fractions "10:0.5,40:0.5" (each mesh size stands for the opening of its
// sieve, as the thesis's 10/20/40 mesh = 2.00/0.841/0.420 mm). Openings: ASTM E11 (the table in
// /work/shared/reference/sieve_us.csv).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace proppant::dem {

// Opening in metres of US sieve `mesh`, or nullopt if the mesh number is not in the table.
std::optional<double> sieve_opening(int mesh);

class SizeDistribution {
 public:
  enum class Kind { mono, range, list };
  static SizeDistribution monodisperse(double d);
  static SizeDistribution uniform_range(double d_min, double d_max);
  // Discrete diameters with MASS fractions (normalised); stored as number fractions.
  static SizeDistribution mass_fractions(std::vector<double> d, std::vector<double> mass_frac);

  Kind kind() const { return kind_; }
  double min_diameter() const;
  double max_diameter() const;
  double mean_cube() const;  // E[d^3] by number: mean particle mass = rho pi/6 E[d^3]
  // Diameter for a uniform random number u in [0, 1) and another u2 (used by the range).
  double sample(double u) const;
  const std::vector<double>& diameters() const { return d_; }
  const std::vector<double>& number_fractions() const { return p_; }

 private:
  Kind kind_ = Kind::mono;
  std::vector<double> d_, p_;  // mono: d_[0]; range: d_[0..1]; list: diameters, number fractions
};

struct SizeParse {
  std::optional<SizeDistribution> value;
  std::string error;  // empty on success
};
// Parses "30/70", "40" (one mesh size), "10:0.3333,20:0.3333,40:0.3334" (mass fractions, must
// sum to 1 within 1e-3), or "0.65mm" / "6.5e-4" (a diameter: mm with the suffix, m without).
SizeParse parse_size_distribution(const std::string& text);

}  // namespace proppant::dem
