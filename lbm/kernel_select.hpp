#pragma once
// Builds the table of stream_collide instances for one collision operator: every combination
// of rheology (Viscosity, the name of a relaxation rate policy: RateTable in lbm/relaxation_rate.hpp),
// forcing, epsilon and parity is a separate compiled kernel, picked once per run.
//
// Instance subset (PROPPANT_KERNEL_SUBSET, on in the sanitizer tree; README.md): the tree
// compiles only the instances listed in lbm/kernels_sanitizer.txt, the ones the test suite
// selects, and asking for any other stops the program with its name (never a fallback to another
// instance), so a test that reaches one fails. The Release tree compiles all of them.
// PROPPANT_KERNEL_TRACE=<file> in the environment appends the name of every instance selected to
// <file> (tools/kernel_coverage.sh builds the list from it).
#include <cstdio>
#include <cstdlib>
#include <string>
#include <tuple>

#include "lbm/stream_collide.hpp"
#ifdef PROPPANT_KERNEL_SUBSET
#include "lbm/collision_central.hpp"  // the list names every operator
#include "lbm/collision_recursive.hpp"
#endif

namespace proppant::lbm {

// Whether the instance <Real, Op, kVisc, kFM, kEps> (both parities) is compiled in this tree.
template <class Real, class Op, Viscosity kVisc, ForceMode kFM, bool kEps>
inline constexpr bool kKernelBuilt =
#ifdef PROPPANT_KERNEL_SUBSET
    false;
#include "lbm/kernel_subset.inc"  // generated from lbm/kernels_sanitizer.txt (lbm/CMakeLists.txt)
#else
    true;
#endif

// "float, BGK, Viscosity::PowerLaw, ForceMode::Field, true": the instance's template arguments,
// read from the compiler's name of this function, as they are written in lbm/kernels_sanitizer.txt.
template <class Real, class Op, Viscosity kVisc, ForceMode kFM, bool kEps>
const char* kernel_pretty_name() {
  return __PRETTY_FUNCTION__;
}

template <class Real, class Op, Viscosity kVisc, ForceMode kFM, bool kEps>
std::string kernel_instance_name() {
  const std::string s = kernel_pretty_name<Real, Op, kVisc, kFM, kEps>();
  std::string out;
  std::size_t p = s.find("[with ");
  while (p != std::string::npos && (p = s.find(" = ", p)) != std::string::npos) {
    p += 3;
    const std::size_t e = s.find_first_of(";]", p);
    std::string arg = s.substr(p, e - p);
    for (std::size_t n; (n = arg.find("proppant::lbm::")) != std::string::npos;) arg.erase(n, 15);
    out += (out.empty() ? "" : ", ") + arg;
    p = e;
  }
  return out;
}

template <class Real, class Op, Viscosity kVisc, ForceMode kFM, bool kEps>
void trace_kernel() {
  static const char* path = std::getenv("PROPPANT_KERNEL_TRACE");
  if (!path || !*path) return;
  if (std::FILE* f = std::fopen(path, "a")) {
    std::fprintf(f, "%s\n", kernel_instance_name<Real, Op, kVisc, kFM, kEps>().c_str());
    std::fclose(f);
  }
}

template <class Real, class Op, Viscosity kVisc, ForceMode kFM, bool kEps>
[[noreturn]] void missing_kernel() {
  std::fprintf(stderr,
               "proppant: the LBM kernel instance <%s> is not compiled in this build. This tree "
               "(PROPPANT_KERNEL_SUBSET, the sanitizer tree of ./run test) compiles only the instances "
               "listed in lbm/kernels_sanitizer.txt, the ones the test suite selects; add this line "
               "there (tools/kernel_coverage.sh lists what the suite selects).\n",
               kernel_instance_name<Real, Op, kVisc, kFM, kEps>().c_str());
  std::abort();
}

template <class Real, class Op, Viscosity kPL, ForceMode kFM, bool kEps>
KernelFn<Real> pick_parity(bool odd) {
  trace_kernel<Real, Op, kPL, kFM, kEps>();
  if constexpr (kKernelBuilt<Real, Op, kPL, kFM, kEps>)
    return odd ? &stream_collide<Real, Op, RatePolicy<kPL>, kFM, kEps, true>
               : &stream_collide<Real, Op, RatePolicy<kPL>, kFM, kEps, false>;
  else
    missing_kernel<Real, Op, kPL, kFM, kEps>();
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

// The instance for the rate named visc: one row of RateTable (lbm/relaxation_rate.hpp) after the
// other. A rate built for some operators only has no instance with the others (nullptr).
template <class Real, class Op, std::size_t I = 0>
KernelFn<Real> select_rate(Viscosity visc, ForceMode fm, bool eps, bool odd) {
  if constexpr (I == std::tuple_size_v<RateTable>) {
    return nullptr;
  } else {
    using Row = std::tuple_element_t<I, RateTable>;
    if (visc == Row::kViscosity) {
      if constexpr (Row::type::template kBuiltFor<Op>) return pick_force<Real, Op, Row::kViscosity>(fm, eps, odd);
      else return nullptr;
    }
    return select_rate<Real, Op, I + 1>(visc, fm, eps, odd);
  }
}

template <class Real, class Op>
KernelFn<Real> select_kernel(Viscosity visc, ForceMode fm, bool eps, bool odd) {
  return select_rate<Real, Op>(visc, fm, eps, odd);
}

}  // namespace proppant::lbm
