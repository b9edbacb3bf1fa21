#pragma once
// Scene (SI case values) -> the DEM's inputs: material table (one particle material, the wall
// material from its shear modulus, E = 2 G (1 + nu)) and size distribution.
#include "coupling/scene.hpp"
#include "dem/material.hpp"
#include "dem/size_distribution.hpp"

namespace proppant {

dem::MaterialTable material_table(const Scene& s);

// The scene's size classes as the DEM's distribution: one diameter, one uniform range ("30/70"),
// or several classes with mass fractions (a class given as a range stands at its mid diameter).
dem::SizeDistribution size_distribution(const ParticleSpec& p);

}  // namespace proppant
