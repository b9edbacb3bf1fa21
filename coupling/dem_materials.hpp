#pragma once
// Scene (SI case values) -> the DEM's material table: one particle material, the wall material
// from its shear modulus (E = 2 G (1 + nu)).
#include "coupling/scene.hpp"
#include "dem/material.hpp"

namespace proppant {

dem::MaterialTable material_table(const Scene& s);

}  // namespace proppant
