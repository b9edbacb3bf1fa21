#pragma once
// The selectable collision operators (docs/physics.md section 2.3), one row each: the name a case
// file, `proppant bench` and the verification records use, the operator, a one-line summary for
// --help, and the stability record `proppant check` refuses scenes by. Read by the case loader,
// the setup check, the fluid configuration, verify, bench and --help. Adding an operator is its
// collision struct, its kernel_*.cpp, one row here and its test.
#include <array>
#include <optional>
#include <string_view>

#include "lbm/collision.hpp"

namespace proppant::lbm {

// What the operator has been seen to survive in the thesis T (docs/stability.md, "Current
// state"): the smallest tau - 1/2 without a closure, with the Smagorinsky closure at C >= 0.1
// and with the QR closure at C >= 0.1 (lbm/qr_closure.hpp; central_moment only, the others
// repeat their closure-free value), and the largest lattice speed. Below these `proppant check`
// refuses (--force runs).
struct StabilityRecord {
  double tau_minus_half_min;
  double tau_minus_half_min_closure;
  double u_lattice_max;
  double tau_minus_half_min_qr;
};

struct CollisionRow {
  std::string_view name;
  Collision op;
  std::string_view summary;
  StabilityRecord stability;
};

// Stability records: regularized ran the half-scale thesis T (power law, mu_min = 0.01 Pa s,
// tau_min - 1/2 = 6.4e-3) for 1 s; recursive regularized with the closure at C = 0.1 ran the
// thesis T for 20 s at 0.33 and 0.44 m/s (tau_min - 1/2 = 9.1e-4 and 6.8e-4); TRT and BGK
// diverged in the T at every tau_min - 1/2 tried up to 1.3e-2; central_moment is right in the
// developed duct but without a closure has not been seen to survive a T scene, so it gets the
// conservative limit of BGK and TRT; with the QR closure at C = 0.1 it ran the reduced thesis
// T (0.03 m tall) for 6 s at 0.33 and 0.44 m/s and the thesis T (the shipped case files) for 20 s
// at both (tau_min - 1/2 = 9.1e-4 and 6.8e-4; docs/lbm-qr-closure.md, docs/stability.md).
inline constexpr std::array<CollisionRow, 5> kCollisionTable{{
    {"bgk", Collision::BGK, "single relaxation time", {0.1, 0.1, 0.3, 0.1}},
    {"trt", Collision::TRT, "two relaxation times (lattice.trt_magic)", {0.1, 0.1, 0.3, 0.1}},
    {"regularized", Collision::Regularized, "second-order regularized (projected Pi^neq)", {6e-3, 6e-3, 0.3, 6e-3}},
    {"recursive_regularized", Collision::RecursiveRegularized,
     "recursive regularized (third-order Hermite terms from Pi^neq)", {6e-3, 6.8e-4, 0.3, 6e-3}},
    {"central_moment", Collision::CentralMoment,
     "central-moment regularized (third and fourth central moments at their Maxwellian values)", {0.1, 0.1, 0.3, 6.8e-4}},
}};

constexpr const CollisionRow* find_collision(std::string_view name) {
  for (const auto& r : kCollisionTable)
    if (r.name == name) return &r;
  return nullptr;
}

constexpr std::string_view collision_name(Collision c) {
  for (const auto& r : kCollisionTable)
    if (r.op == c) return r.name;
  return "?";
}

constexpr std::optional<Collision> collision_from_name(std::string_view name) {
  for (const auto& r : kCollisionTable)
    if (r.name == name) return r.op;
  return std::nullopt;
}

}  // namespace proppant::lbm
