// Compiled instances of the stream-collide kernel for the Regularized operator (lbm/collision.hpp).
// No code here relies on floating-point exception flags; without this, GCC will not if-convert
// (and so not vectorize) the power-law lane loop, since its compares and divisions "may trap".
// IEEE results are unchanged.
#pragma GCC optimize("no-trapping-math")
#include "lbm/kernel_select.hpp"

namespace proppant::lbm {

template KernelFn<double> select_kernel<double, Regularized>(Viscosity, ForceMode, bool, bool);
template KernelFn<float> select_kernel<float, Regularized>(Viscosity, ForceMode, bool, bool);

}  // namespace proppant::lbm
