#include "generate/jt/overlap_removal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace granpack {

namespace {

// The sweep over rows of (row starts, entries) of the Verlet list, or of its near sublist; with Collect, the
// entries closer than sqrt(near2) are also copied into near_rows/near_entries (a full pass that rebuilds the
// near list). Both kinds of pass do the same arithmetic on the same pairs in the same order.
template <bool Collect>
SweepResult sweep_rows(const VerletList& list, const std::uint32_t* rows, const std::uint32_t* entries, double diameter,
                       Points& x, Points& moves, Points& separation, std::vector<double>& distance2,
                       std::vector<std::uint32_t>& partner, double near2, std::vector<std::uint32_t>& near_rows,
                       std::vector<std::uint32_t>& near_entries) {
  const double d2 = diameter * diameter;
  const double target = diameter * (1.0 + kPushMargin);
  double min2 = std::numeric_limits<double>::infinity();
  std::size_t pushed = 0;
  const std::size_t n = list.size();
  moves.assign(n, Vec3::Zero());
  std::uint32_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 xi = x[i];
    const std::uint32_t begin = rows[i], end = rows[i + 1];
    if (end - begin > separation.size()) {
      separation.resize(end - begin);
      distance2.resize(end - begin);
      partner.resize(end - begin);
    }
    if constexpr (Collect) near_rows[i] = kept;
    // Measure the row, keeping the overlapping pairs without a branch: whether a pair overlaps is a coin
    // toss that no branch predictor learns, and the pushes below then run without waiting on one another.
    std::uint32_t count = 0;
    for (std::uint32_t k = begin; k < end; ++k) {
      const std::uint32_t e = entries[k];
      const std::uint32_t j = VerletList::partner(e);
      const Vec3 d = x[j] - xi + list.image_shift(e);
      const double r2 = d.squaredNorm();
      min2 = std::min(min2, r2);
      separation[count] = d;
      distance2[count] = r2;
      partner[count] = j;
      count += r2 < d2 ? 1 : 0;
      if constexpr (Collect) {
        near_entries[kept] = e;
        kept += r2 < near2 ? 1 : 0;
      }
    }
    pushed += count;
    Vec3 move_i = Vec3::Zero();  // row i holds i's pairs with j > i: its own move stays in registers
    for (std::uint32_t t = 0; t < count; ++t) {
      const double r = std::sqrt(distance2[t]);
      // Coincident centres (never seen with random doubles) are separated along a fixed axis.
      const Vec3 half = r > 0 ? Vec3((0.5 * (target - r) / r) * separation[t]) : Vec3(0.5 * target, 0, 0);
      move_i -= half;
      moves[partner[t]] += half;
    }
    moves[i] += move_i;
  }
  if constexpr (Collect) near_rows[n] = kept;
  return {pushed, std::sqrt(min2)};
}

}  // namespace

SweepResult OverlapRemoval::sweep(const VerletList& list, double diameter, Points& x) {
  const std::size_t n = list.size();
  // The near list holds every pair closer than `diameter` while no point has moved more than half of
  // (near_cutoff_ - diameter) since it was collected; 0.9 of that leaves room for rounding.
  const double half_margin = 0.45 * (near_cutoff_ - diameter);
  const bool near_ok = near_list_build_ == list.builds() && near_reference_.size() == n && half_margin > 0 &&
                       near_moved2_ < half_margin * half_margin;
  SweepResult s;
  if (near_ok) {
    s = sweep_rows<false>(list, near_rows_.data(), near_entries_.data(), diameter, x, moves_, separation_, distance2_,
                          partner_, 0, near_rows_, near_entries_);
    ++near_sweeps_;
    ++near_served_;
  } else if (near_wait_ > 0) {
    --near_wait_;
    s = sweep_rows<false>(list, list.row_starts(), list.entries(), diameter, x, moves_, separation_, distance2_, partner_,
                          0, near_rows_, near_entries_);
  } else {
    // A near list that served no sweep cost its collection for nothing (large moves: the random start, the
    // overjammed oscillations): wait 1, 3, 7 .. 63 full sweeps before collecting the next.
    near_backoff_ = near_served_ == 0 && near_list_build_ != std::size_t(-1) ? std::min(2 * near_backoff_ + 1, 63) : 0;
    near_wait_ = near_backoff_;
    near_served_ = 0;
    near_cutoff_ = diameter + kNearSkin;
    near_rows_.resize(n + 1);
    near_entries_.resize(list.pair_count());
    s = sweep_rows<true>(list, list.row_starts(), list.entries(), diameter, x, moves_, separation_, distance2_,
                         partner_, near_cutoff_ * near_cutoff_, near_rows_, near_entries_);
    near_reference_ = x;
    near_list_build_ = list.builds();
    near_moved2_ = 0;
  }
  if (s.pushed > 0) {
    double moved2 = near_moved2_;
    for (std::size_t i = 0; i < n; ++i) {
      x[i] += moves_[i];
      moved2 = std::max(moved2, (x[i] - near_reference_[i]).squaredNorm());
    }
    near_moved2_ = moved2;
  }
  return s;
}

}  // namespace granpack
