#include "generate/jt/overlap_removal.hpp"

#include <cmath>
#include <limits>

namespace granpack {

SweepResult OverlapRemoval::sweep(const VerletList& list, double diameter, Points& x) {
  const double d2 = diameter * diameter;
  double min2 = std::numeric_limits<double>::infinity();
  std::size_t pushed = 0;
  const std::size_t n = list.size();
  moves_.assign(n, Vec3::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 xi = x[i];
    Vec3 move_i = Vec3::Zero();  // row i holds i's pairs with j > i: its own move stays in registers
    const std::uint32_t end = list.row_begin(i + 1);
    for (std::uint32_t k = list.row_begin(i); k < end; ++k) {
      const std::uint32_t e = list.entry(k);
      const std::uint32_t j = VerletList::partner(e);
      const Vec3 d = x[j] - xi + list.image_shift(e);
      const double r2 = d.squaredNorm();
      if (r2 < min2) min2 = r2;
      if (!(r2 < d2)) continue;
      ++pushed;
      const double r = std::sqrt(r2);
      // Coincident centres (never seen with random doubles) are separated along a fixed axis.
      const Vec3 half = r > 0 ? Vec3((0.5 * (diameter - r) / r) * d) : Vec3(0.5 * diameter, 0, 0);
      move_i -= half;
      moves_[j] += half;
    }
    moves_[i] += move_i;
  }
  if (pushed > 0)
    for (std::size_t i = 0; i < n; ++i) x[i] += moves_[i];
  return {pushed, std::sqrt(min2)};
}

}  // namespace granpack
