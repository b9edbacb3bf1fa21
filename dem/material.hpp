#pragma once
// Materials and the pair properties of docs/physics.md section 3, derived once per material pair so
// that the contact kernels only read a small table.
//
// Damping. The EDEM/LIGGGHTS beta = -ln e / sqrt(ln^2 e + pi^2) (docs/physics.md 3.2) is exact
// for a linear spring-dashpot. With the Hertz spring and the sqrt(S_n m*) dashpot the collision
// is self-similar (the restitution depends on beta only, not on speed, size or stiffness), but
// the restitution it gives is not e. `hertz_restitution(beta)` integrates the dimensionless
// contact x'' = -x^{3/2} - sqrt(5) beta x^{1/4} x' to find it, and `calibrated_beta(e)` inverts
// it, so DampingModel::hertz_calibrated reproduces the set e exactly (docs/dem.md).
#include <string>
#include <vector>

namespace proppant::dem {

struct Material {
  std::string name = "sand";
  double density = 2660;        // kg/m^3
  double youngs = 2.5e7;        // E, Pa
  double poisson = 0.25;        // nu
  double restitution = 0.5;     // e
  double friction = 0.1;        // mu_s (Coulomb)
  double rolling_friction = 0.01;  // mu_r (EDEM type A)
  double cohesion = 0;          // cohesion energy density k_c, J/m^3 (0: none)
};

// Thesis materials (docs/physics.md section 3): sand E = 2.5e7 Pa (G = 1e7 Pa), walls G = 1e10 Pa.
Material thesis_sand();
Material thesis_wall();

enum class DampingModel { spec_beta, hertz_calibrated };

// Coefficients of one contact pair (particle-particle or particle-wall).
struct PairProperties {
  double e_star = 0;   // 1/E* = (1-nu_i^2)/E_i + (1-nu_j^2)/E_j
  double g_star = 0;   // 1/G* = 2(2-nu_i)(1+nu_i)/E_i + 2(2-nu_j)(1+nu_j)/E_j
  double beta = 0;     // damping ratio entering 2 sqrt(5/6) beta sqrt(S m*)
  double mu_s = 0;
  double mu_r = 0;
  double cohesion = 0;
  double restitution = 0;  // the e that was asked for
  double st_over_sn = 0;    // S_t / S_n = 4 G*/E* (both scale with sqrt(R* delta))
  double sqrt_st_over_sn = 0;
};

// Pair of materials: e, mu_s, mu_r, cohesion are the arithmetic means of the two materials
// (equal materials give their own values); the elastic moduli combine as in docs/physics.md section 3.1.
PairProperties pair_properties(const Material& a, const Material& b, DampingModel model);

double spec_beta(double e);              // -ln e / sqrt(ln^2 e + pi^2)
double hertz_restitution(double beta);   // restitution of the Hertz contact with that beta
double calibrated_beta(double e);        // beta with hertz_restitution(beta) == e
// Hertz elastic contact duration at approach speed v: 2.868 (m*^2/(R* E*^2 v))^{1/5}, with the
// constant evaluated exactly (usually rounded to 2.87, docs/physics.md section 8).
double hertz_contact_time(double m_star, double r_star, double e_star, double v);

// All pair properties of a scene: materials[k] for particles, one wall material.
class MaterialTable {
 public:
  MaterialTable() = default;
  MaterialTable(std::vector<Material> particles, Material wall,
                DampingModel model = DampingModel::spec_beta);
  int count() const { return static_cast<int>(materials_.size()); }
  const Material& material(int k) const { return materials_[k]; }
  const Material& wall() const { return wall_; }
  const PairProperties& pair(int a, int b) const { return pairs_[a * count() + b]; }
  const PairProperties& with_wall(int a) const { return walls_[a]; }
  DampingModel damping() const { return model_; }
  bool any_rolling() const;
  bool any_cohesion() const;

 private:
  std::vector<Material> materials_;
  Material wall_;
  DampingModel model_ = DampingModel::spec_beta;
  std::vector<PairProperties> pairs_, walls_;
};

}  // namespace proppant::dem
