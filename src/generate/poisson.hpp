// Poisson points: N independent uniform centres in a periodic cube, the rho -> 0 (ideal gas) limit of the
// paper's k figure. Without a box side, the cube is sized so that unit spheres would fill 1e-6 of it.
#pragma once
#include <cstdint>
#include <optional>

#include "io/packing.hpp"

namespace granpack {

constexpr double kPoissonDefaultFraction = 1e-6;

Packing generate_poisson(std::size_t n, std::uint64_t seed, std::optional<double> box_side);

}  // namespace granpack
