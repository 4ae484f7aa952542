// A Verlet pair list (a neighbour list with a skin) in a periodic cube, for iterative movers such as the
// Jodrey-Tory generator: they need every pair closer than a cutoff after every sweep of small moves, and
// rebuilding the CellGrid each sweep would cost more than the sweep itself.
//
// build() collects, with the CellGrid, every pair closer than cutoff + skin and remembers which periodic
// image each pair was found through. Between builds the points move freely (they need not stay in [0, L)):
// the list still holds every pair closer than `cutoff` as long as no point has moved more than
// (list_cutoff - cutoff) / 2 since the build, the classical Verlet criterion, which covers() checks. Because
// the image of each pair is fixed at build time, separation() is one subtraction and one addition, with no
// minimum-image rounding in the inner loop.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "geometry/vec3.hpp"

namespace granpack {

class VerletList {
 public:
  struct Pair {
    std::uint32_t i, j;     // i < j
    std::uint32_t image;    // index into the 27 periodic shifts: x[j] + shift - x[i] is the separation
  };

  // box: the periodic cube side. skin > 0 is added to the cutoff of each build.
  VerletList(double box, double skin);

  // Every pair closer than cutoff + skin, found with the CellGrid. x must lie in [0, L), and
  // cutoff + skin must be below L/2 (so that one image per pair is in reach; throws Error otherwise).
  void build(const Points& x, double cutoff);

  // True if the list still holds every pair of x closer than cutoff (cutoff <= the build cutoff + skin):
  // no point moved more than half the margin since the last build. O(n).
  bool covers(const Points& x, double cutoff) const;

  const std::vector<Pair>& pairs() const { return pairs_; }
  double list_cutoff() const { return list_cutoff_; }
  std::size_t builds() const { return builds_; }

  // x[p.j] - x[p.i] through the image fixed at the last build.
  Vec3 separation(const Points& x, const Pair& p) const { return x[p.j] - x[p.i] + shift_[p.image]; }

 private:
  double box_, skin_;
  double list_cutoff_ = 0;
  std::size_t builds_ = 0;
  std::array<Vec3, 27> shift_;
  std::vector<Pair> pairs_;
  Points reference_;  // the points at the last build
};

}  // namespace granpack
