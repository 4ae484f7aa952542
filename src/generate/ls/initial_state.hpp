// The LS starting state: N uniform random points in the unit box (spheres of zero diameter, so no overlap
// test is needed) and Maxwell velocities shifted to zero total momentum and scaled to <v^2> = 1 exactly, the
// value the protocol restores after every cycle. Draw order (documented in the provenance): all positions
// (x, y, z per particle), then all velocities, from one xoshiro256** stream.
#pragma once
#include <cstdint>
#include <vector>

#include "geometry/vec3.hpp"

namespace granpack::ls {

struct InitialState {
  std::vector<Vec3> positions;   // [0, 1)^3
  std::vector<Vec3> velocities;  // zero sum, mean square speed 1
};

InitialState random_initial_state(std::size_t n, std::uint64_t seed);

constexpr const char* kInitialStateRng =
    "xoshiro256** seeded by splitmix64(seed); positions: 3 uniforms (u64 >> 11) * 2^-53 per particle, all "
    "particles first; velocities: Box-Muller standard normals, 3 per particle, then minus their mean and scaled "
    "to mean square speed 1";

}  // namespace granpack::ls
