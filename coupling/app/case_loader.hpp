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

}  // namespace proppant::app
