#pragma once
// The lattice's own response to the exchange kernel (docs/coupling.md 5.6): the steady Stokes
// velocity that a unit force spread with a particle's weights produces, read back with the same
// weights, on the same LBM (collision, TRT Lambda) and exchange scheme. In lattice units the
// response is u = kappa F / nu (steady TRT solutions scale with 1/nu at fixed Lambda), so the
// dimensionless kappa depends on the half-width h (cells) and the scheme only; in SI
// u = kappa F / (mu dx). The coupler uses it to remove a particle's own disturbance from the
// velocity it reads (CouplerConfig::self_velocity = lattice_response).
#include <span>
#include <string_view>

#include "coupling/exchange/scheme.hpp"
#include "lbm/solver.hpp"

namespace proppant::coupling::exchange {

struct SelfResponseQuery {
  double half_width = 2;              // kernel half-width, cells
  ExchangeScheme scheme = ExchangeScheme::Separable;
  lbm::Collision collision = lbm::Collision::TRT;
  double trt_magic = 3.0 / 16;
  int period = 0;                     // > 0: the run is a periodic cube of that many cells
  double tau = 1.0;                   // of the calibration (kappa does not depend on it; tested)
};

struct SelfResponse {
  double kappa = 0;            // response in the run's geometry (unbounded or the periodic cube)
  double kappa_box = 0;        // measured in the calibration cube
  int box = 0;                 // its side, cells
  int steps = 0;               // LBM steps to steady state
};

// Measures kappa in a periodic cube (the run's own period when given and <= 64 cells, else
// max(16, 8h) cells) with the mean force removed, at q.tau, from a force of about 1e-8 lattice
// units on a point at (0.3, 0.2, 0.1) cells from a cell centre, to steady state (relative
// change < 1e-5 per 100 steps, at most 3 n^2 steps: kappa to about 1 %). The periodic images'
// share, -2.837 / (6 pi L) of kappa for a cube of side L (Hasimoto 1959), is added back for an
// unbounded run or exchanged for the run's period.
SelfResponse lattice_self_response(const SelfResponseQuery& q);

// The selectable self-velocity corrections (CouplerConfig::self_velocity; case key
// [coupling] self_velocity), one table for the loader, the assembly and --help.
enum class SelfVelocity;
struct SelfVelocityInfo {
  std::string_view name;
  SelfVelocity model;
  std::string_view summary;
};
std::span<const SelfVelocityInfo> self_velocity_models();
const SelfVelocityInfo* find_self_velocity(std::string_view name);  // nullptr if unknown

}  // namespace proppant::coupling::exchange
