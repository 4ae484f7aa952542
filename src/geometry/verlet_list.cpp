#include "geometry/verlet_list.hpp"

#include <cmath>

#include "geometry/cell_grid.hpp"
#include "util/error.hpp"
#include "util/json.hpp"

namespace granpack {

VerletList::VerletList(double box, double skin) : box_(box), skin_(skin) {
  if (!(box > 0) || !(skin > 0)) throw Error("Verlet list: box side and skin must be positive");
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int c = 0; c < 3; ++c) shift_[(a * 3 + b) * 3 + c] = Vec3(a - 1, b - 1, c - 1) * box;
}

void VerletList::build(const Points& x, double cutoff) {
  list_cutoff_ = cutoff + skin_;
  if (!(list_cutoff_ < 0.5 * box_))
    throw Error("Verlet list: cutoff + skin " + format_double(list_cutoff_) + " is not below half the box side " +
                format_double(0.5 * box_));
  if (x.size() >= (std::size_t(1) << (32 - kImageBits)))
    throw Error("Verlet list: " + std::to_string(x.size()) + " points is more than it can index");
  // Pairs in the grid's (deterministic) order, then bucketed by their first point: a counting sort.
  first_.clear();
  word_.clear();
  const CellGrid grid(x, box_, list_cutoff_);
  grid.for_each_pair(list_cutoff_, [&](std::size_t i, std::size_t j, const Vec3& d) {
    // d is the minimum image of x[j] - x[i]; what was added to it is a whole number of box sides per axis.
    const Vec3 shift = d - (x[j] - x[i]);
    int k[3];
    for (int a = 0; a < 3; ++a) k[a] = int(shift[a] / box_ + 1.5);  // -L, 0, +L (to rounding) -> 0, 1, 2
    first_.push_back(std::uint32_t(i));
    word_.push_back(std::uint32_t(j) << kImageBits | std::uint32_t((k[0] * 3 + k[1]) * 3 + k[2]));
  });
  rows_.assign(x.size() + 1, 0);
  for (const std::uint32_t i : first_) ++rows_[i + 1];
  for (std::size_t i = 0; i < x.size(); ++i) rows_[i + 1] += rows_[i];
  entries_.resize(word_.size());
  fill_.assign(rows_.begin(), rows_.end() - 1);
  for (std::size_t k = 0; k < word_.size(); ++k) entries_[fill_[first_[k]]++] = word_[k];
  reference_ = x;
  ++builds_;
}

bool VerletList::covers(const Points& x, double cutoff) const {
  if (reference_.size() != x.size() || cutoff > list_cutoff_) return false;
  const double half_margin = 0.5 * (list_cutoff_ - cutoff);
  const double limit2 = half_margin * half_margin;
  for (std::size_t i = 0; i < x.size(); ++i)
    if ((x[i] - reference_[i]).squaredNorm() > limit2) return false;
  return true;
}

}  // namespace granpack
