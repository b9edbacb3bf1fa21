#pragma once
// The selectable collision operators (docs/physics.md section 2.3), one row each: the name a case
// file, `proppant bench` and the verification records use, and the operator. Adding an operator
// is its collision struct, its kernel_*.cpp, one row here and its test.
#include <array>
#include <optional>
#include <string_view>

#include "lbm/collision.hpp"

namespace proppant::lbm {

struct CollisionRow {
  std::string_view name;
  Collision op;
};

inline constexpr std::array<CollisionRow, 5> kCollisionTable{{
    {"bgk", Collision::BGK},
    {"trt", Collision::TRT},
    {"regularized", Collision::Regularized},
    {"recursive_regularized", Collision::RecursiveRegularized},
    {"central_moment", Collision::CentralMoment},
}};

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
