#include "generate/jt/overlap_removal.hpp"

#include <cmath>
#include <limits>

namespace granpack {

SweepResult push_apart_sweep(const VerletList& list, double diameter, Points& x) {
  const double d2 = diameter * diameter;
  double min2 = std::numeric_limits<double>::infinity();
  std::size_t pushed = 0;
  for (const auto& p : list.pairs()) {
    const Vec3 d = list.separation(x, p);
    const double r2 = d.squaredNorm();
    if (r2 < min2) min2 = r2;
    if (!(r2 < d2)) continue;
    ++pushed;
    const double r = std::sqrt(r2);
    // Coincident centres (never seen with random doubles) are separated along a fixed axis.
    const Vec3 half = r > 0 ? Vec3((0.5 * (diameter - r) / r) * d) : Vec3(0.5 * diameter, 0, 0);
    x[p.i] -= half;
    x[p.j] += half;
  }
  return {pushed, std::sqrt(min2)};
}

}  // namespace granpack
