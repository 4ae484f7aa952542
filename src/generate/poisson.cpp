#include "generate/poisson.hpp"

#include <cmath>

#include "geometry/box.hpp"
#include "util/error.hpp"
#include "util/rng.hpp"

namespace granpack {

Packing generate_poisson(std::size_t n, std::uint64_t seed, std::optional<double> box_side) {
  if (n < 2) throw UsageError("--n must be at least 2");
  if (box_side && !(*box_side > 0)) throw UsageError("--box must be positive");
  const double L = box_side ? *box_side : std::cbrt(double(n) * (M_PI / 6.0) / kPoissonDefaultFraction);
  Rng rng(seed);
  Packing p;
  p.box = L;
  p.positions.resize(n);
  for (auto& x : p.positions)
    for (int k = 0; k < 3; ++k) x[k] = wrap_coordinate(rng.uniform() * L, L);
  p.provenance = base_provenance("poisson");
  p.provenance.set("n", static_cast<long long>(n));
  p.provenance.set("seed", static_cast<long long>(seed));
  p.provenance.set("box_side", L);
  p.provenance.set("box_side_given", box_side ? 1 : 0);
  p.provenance.set("rng", "xoshiro256** seeded by splitmix64; uniform = (u64 >> 11) * 2^-53");
  p.summary.set("packing_fraction", p.packing_fraction());
  return p;
}

}  // namespace granpack
