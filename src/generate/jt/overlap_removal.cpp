#include "generate/jt/overlap_removal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace granpack {

SweepResult OverlapRemoval::sweep(const VerletList& list, double diameter, Points& x) {
  const double d2 = diameter * diameter;
  const double target = diameter * (1.0 + kPushMargin);
  double min2 = std::numeric_limits<double>::infinity();
  std::size_t pushed = 0;
  const std::size_t n = list.size();
  moves_.assign(n, Vec3::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 xi = x[i];
    const std::uint32_t begin = list.row_begin(i), end = list.row_begin(i + 1);
    if (end - begin > separation_.size()) {
      separation_.resize(end - begin);
      distance2_.resize(end - begin);
      partner_.resize(end - begin);
    }
    // Measure the row, keeping the overlapping pairs without a branch: whether a pair overlaps is a coin
    // toss that no branch predictor learns, and the pushes below then run without waiting on one another.
    std::uint32_t count = 0;
    for (std::uint32_t k = begin; k < end; ++k) {
      const std::uint32_t e = list.entry(k);
      const std::uint32_t j = VerletList::partner(e);
      const Vec3 d = x[j] - xi + list.image_shift(e);
      const double r2 = d.squaredNorm();
      min2 = std::min(min2, r2);
      separation_[count] = d;
      distance2_[count] = r2;
      partner_[count] = j;
      count += r2 < d2 ? 1 : 0;
    }
    pushed += count;
    Vec3 move_i = Vec3::Zero();  // row i holds i's pairs with j > i: its own move stays in registers
    for (std::uint32_t t = 0; t < count; ++t) {
      const double r = std::sqrt(distance2_[t]);
      // Coincident centres (never seen with random doubles) are separated along a fixed axis.
      const Vec3 half = r > 0 ? Vec3((0.5 * (target - r) / r) * separation_[t]) : Vec3(0.5 * target, 0, 0);
      move_i -= half;
      moves_[partner_[t]] += half;
    }
    moves_[i] += move_i;
  }
  if (pushed > 0)
    for (std::size_t i = 0; i < n; ++i) x[i] += moves_[i];
  return {pushed, std::sqrt(min2)};
}

}  // namespace granpack
