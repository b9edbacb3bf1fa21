#pragma once
// Builds the table of stream_collide instances for one collision operator: every combination
// of rheology (Viscosity), forcing, epsilon and parity is a separate compiled kernel, picked once per run.
#include "lbm/stream_collide.hpp"

namespace proppant::lbm {

template <class Real, class Op, Viscosity kPL, ForceMode kFM, bool kEps>
KernelFn<Real> pick_parity(bool odd) {
  return odd ? &stream_collide<Real, Op, kPL, kFM, kEps, true>
             : &stream_collide<Real, Op, kPL, kFM, kEps, false>;
}

template <class Real, class Op, Viscosity kPL, ForceMode kFM>
KernelFn<Real> pick_eps(bool eps, bool odd) {
  return eps ? pick_parity<Real, Op, kPL, kFM, true>(odd) : pick_parity<Real, Op, kPL, kFM, false>(odd);
}

template <class Real, class Op, Viscosity kPL>
KernelFn<Real> pick_force(ForceMode fm, bool eps, bool odd) {
  switch (fm) {
    case ForceMode::None: return pick_eps<Real, Op, kPL, ForceMode::None>(eps, odd);
    case ForceMode::Constant: return pick_eps<Real, Op, kPL, ForceMode::Constant>(eps, odd);
    default: return pick_eps<Real, Op, kPL, ForceMode::Field>(eps, odd);
  }
}

template <class Real, class Op>
KernelFn<Real> select_kernel(Viscosity visc, ForceMode fm, bool eps, bool odd) {
  switch (visc) {
    case Viscosity::Newtonian: return pick_force<Real, Op, Viscosity::Newtonian>(fm, eps, odd);
    case Viscosity::PowerLaw: return pick_force<Real, Op, Viscosity::PowerLaw>(fm, eps, odd);
    default: return pick_force<Real, Op, Viscosity::PowerLawSmagorinsky>(fm, eps, odd);
  }
}

}  // namespace proppant::lbm
