// Compiled instances of the stream-collide kernel for the RecursiveRegularized operator
// (lbm/collision_recursive.hpp); the pragma as in kernel_regularized.cpp.
#pragma GCC optimize("no-trapping-math")
#include "lbm/collision_recursive.hpp"
#include "lbm/kernel_select.hpp"

namespace proppant::lbm {

template KernelFn<double> select_kernel<double, RecursiveRegularized>(Viscosity, ForceMode, bool, bool);
template KernelFn<float> select_kernel<float, RecursiveRegularized>(Viscosity, ForceMode, bool, bool);

}  // namespace proppant::lbm
