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
#include <vector>

#include "coupling/exchange/scheme.hpp"
#include "lbm/solver.hpp"

namespace proppant::coupling::exchange {

struct SelfResponseQuery {
  double half_width = 2;              // kernel half-width, cells
  ExchangeScheme scheme = ExchangeScheme::Separable;
  lbm::Collision collision = lbm::Collision::TRT;
  double trt_magic = 3.0 / 16;
  int period = 0;                     // > 0: the run is a periodic cube of that many cells
  double tau = 1.0;                   // of the calibration at reynolds = 0 (kappa does not depend on it; tested)
  // Kernel Reynolds number U h / nu of the point's motion through the fluid (U its speed, h the
  // half-width in cells, lattice units): 0 is the steady Stokes response; above it the point
  // moves at 0.03 cells per step and nu = 0.03 h / reynolds (tau is then not used), and the
  // velocity it reads is averaged over 100 steps (3 cells: its sub-cell positions repeat).
  double reynolds = 0;
};

struct SelfResponse {
  double kappa = 0;            // response in the run's geometry (unbounded or the periodic cube)
  double kappa_box = 0;        // measured in the calibration cube
  int box = 0;                 // its side, cells
  int steps = 0;               // LBM steps to steady state
};

// Measures kappa in a periodic cube (the run's own period when given and <= 64 cells, else
// max(16, 8h) cells) with the mean force removed, from a small force (1e-3 times the point's
// speed, lattice units) on a point starting at (0.3, 0.2, 0.1) cells from a cell centre, to
// steady state (relative change < 1e-5 per 100 steps, at most 0.5 n^2 / nu steps, twenty decay
// times of the cube's slowest mode: kappa to about 1 %). The periodic images' share,
// -2.837 / (6 pi L) of kappa for a cube of side L (Hasimoto 1959, Stokes flow), is added back
// for an unbounded run or exchanged for the run's period (at reynolds > 0 that is the Stokes
// images' share, an approximation; a run that is itself a periodic cube keeps its images exactly).
SelfResponse lattice_self_response(const SelfResponseQuery& q);

// The response of one half-width over the kernel Reynolds number (docs/coupling.md 5.6): measured
// at the grid points kKernelReynolds as a run needs them, interpolated linearly in log(1 + Re)
// between them; beyond the last measured point (or the grid) its value is used.
inline constexpr double kKernelReynolds[] = {0, 1, 2, 4, 8, 16, 32};
class KernelResponse {
 public:
  explicit KernelResponse(const SelfResponseQuery& base);  // measures Re = 0
  double half_width() const { return base_.half_width; }
  double kappa(double reynolds) const;
  // Measures the grid points up to the first at or above `reynolds` (at most the grid's last).
  void measure_up_to(double reynolds);
  std::span<const double> measured() const { return kappa_; }  // at kKernelReynolds[0..]

 private:
  SelfResponseQuery base_;
  std::vector<double> kappa_;
};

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
