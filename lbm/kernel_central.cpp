// Compiled instances of the stream-collide kernel for the CentralMoment operator
// (lbm/collision_central.hpp); the pragma as in kernel_regularized.cpp.
#pragma GCC optimize("no-trapping-math")
#include "lbm/collision_central.hpp"
#include "lbm/kernel_select.hpp"

namespace proppant::lbm {

template KernelFn<double> select_kernel<double, CentralMoment>(Viscosity, ForceMode, bool, bool);
template KernelFn<float> select_kernel<float, CentralMoment>(Viscosity, ForceMode, bool, bool);

}  // namespace proppant::lbm
