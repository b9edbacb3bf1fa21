#pragma once
// Case file (TOML) -> validated Scene (docs/case-format.md).
#include <optional>
#include <string>
#include <vector>

#include "coupling/scene.hpp"

namespace proppant::app {

// Reads, validates and builds the scene; throws InputError (exit 2) with file:line:column,
// key path and expectation on any problem.
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

// US standard sieve opening (ASTM E11) in m for a mesh number, or nullopt if not in the table.
std::optional<double> sieve_opening(int mesh);

}  // namespace proppant::app
