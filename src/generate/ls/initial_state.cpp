#include "generate/ls/initial_state.hpp"

#include <cmath>

#include "util/rng.hpp"

namespace granpack::ls {

InitialState random_initial_state(std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  InitialState s;
  s.positions.resize(n);
  s.velocities.resize(n);
  for (auto& x : s.positions)
    for (int k = 0; k < 3; ++k) x[k] = rng.uniform();
  Vec3 mean = Vec3::Zero();
  for (auto& v : s.velocities) {
    for (int k = 0; k < 3; ++k) v[k] = rng.normal();
    mean += v;
  }
  mean /= double(n);
  double square = 0;
  for (auto& v : s.velocities) {
    v -= mean;
    square += v.squaredNorm();
  }
  const double scale = 1.0 / std::sqrt(square / double(n));
  for (auto& v : s.velocities) v *= scale;
  return s;
}

}  // namespace granpack::ls
