#pragma once
// The throughputs `proppant check` plans a run's wall time with (docs/robustness.md "Cost
// estimate"): measured on 2 threads of the project's quiet 2-core machine, each row with the
// scene it was measured on. A configuration that has an accuracy row (accuracy_table.hpp) uses
// that row's rate for the fluid instead.
#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

namespace proppant::app {

// Fluid: million fluid-cell updates per second of the operator, and where that was measured
// (docs/verification_lbm.md "Speed", docs/accuracy.md).
struct LbmThroughput {
  std::string_view collision;
  double mlups;
  std::string_view measured_on;
};

inline constexpr std::array<LbmThroughput, 5> kLbmThroughput{{
    {"bgk", 161.5, "the 128^3 box, Newtonian; a fracture runs slower"},
    {"trt", 70.7, "the 128^3 box, power law; a fracture runs slower"},
    {"regularized", 69.0, "the 128^3 box, power law; a fracture runs slower"},
    {"recursive_regularized", 69.0, "not measured: the regularized operator's box rate"},
    {"central_moment", 57.3, "the thesis T, power law with the QR closure, 3 s of `proppant run` with its outputs"},
}};

// The row of an operator (kLbmThroughput.size() if it has none); every operator of
// lbm::kCollisionTable has one, checked in setup.cpp at compile time, so a new operator cannot
// plan with another's rate. An index, not a pointer: GCC 12 with -fsanitize does not take a
// pointer test as a constant expression.
constexpr std::size_t lbm_throughput_row(std::string_view collision) {
  std::size_t i = 0;
  while (i < kLbmThroughput.size() && kLbmThroughput[i].collision != collision) ++i;
  return i;
}
inline const LbmThroughput& lbm_throughput(std::string_view collision) {
  const std::size_t i = lbm_throughput_row(collision);
  if (i == kLbmThroughput.size()) throw std::logic_error("no throughput row for the collision operator " + std::string(collision));
  return kLbmThroughput[i];
}

// DEM: particle-steps per second of the dense settled slot of `proppant bench coupled` (20 000
// grains, 2 threads; docs/coupled-run.md "Figures"): the slowest of five runs on the project's
// current VM (43.1-57.7 M; the machine's speed moves by that much from one run to the next).
inline constexpr double kDemParticleStepsPerS = 43.1e6;

// Exchange (deposition, interpolation, drag, spreading): seconds per fluid cell and LBM step,
// the quickstart's coupling time over its cell updates in `proppant bench coupled` (parcels of 3
// grains' diameter: 21.0 s per simulated second over 123 200 cells x 4383 steps; docs/coupled-run.md
// "Figures"). It grows with
// the parcels inside and their stencils; this is the scale of it, not a bound.
inline constexpr double kExchangeSecondsPerCellStep = 3.9e-8;

}  // namespace proppant::app
