// A Verlet pair list (a neighbour list with a skin) in a periodic cube, for iterative movers such as the
// Jodrey-Tory generator: they need every pair closer than a cutoff after every sweep of small moves, and
// rebuilding the CellGrid each sweep would cost more than the sweep itself.
//
// build() collects, with the CellGrid, every pair closer than cutoff + skin and remembers through which
// periodic image each pair was found. Between builds the points move freely (they need not stay in [0, L)):
// the list still holds every pair closer than `cutoff` as long as no point has moved more than
// (list_cutoff - cutoff) / 2 since the build, the classical Verlet criterion, which covers() checks. Because
// the image of each pair is fixed at build time, a separation costs one subtraction and one addition, with
// no minimum-image rounding in the inner loop.
//
// Layout: compressed rows. Each pair {i, j}, i < j, is stored once, in row i, as one 32-bit word holding j
// and the image; a sweep over rows keeps x[i] in registers while it visits i's partners.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "geometry/vec3.hpp"

namespace granpack {

class VerletList {
 public:
  // box: the periodic cube side. skin > 0 is added to the cutoff of each build.
  VerletList(double box, double skin);

  // Every pair closer than cutoff + skin, found with the CellGrid. x must lie in [0, L), hold fewer than
  // 2^27 points, and cutoff + skin must be below L/2 so that one image per pair is in reach (throws Error).
  void build(const Points& x, double cutoff);

  // True if the list still holds every pair of x closer than cutoff (cutoff <= the build cutoff + skin):
  // no point moved more than half the margin since the last build. O(n).
  bool covers(const Points& x, double cutoff) const;

  std::size_t size() const { return rows_.empty() ? 0 : rows_.size() - 1; }  // points
  std::size_t pair_count() const { return entries_.size(); }
  double list_cutoff() const { return list_cutoff_; }
  std::size_t builds() const { return builds_; }

  // Row i: entries row_begin(i) .. row_begin(i + 1) - 1, each a partner j > i with its image.
  std::uint32_t row_begin(std::size_t i) const { return rows_[i]; }
  std::uint32_t entry(std::uint32_t k) const { return entries_[k]; }
  static std::uint32_t partner(std::uint32_t entry) { return entry >> kImageBits; }
  // x[j] - x[i] + image_shift(entry) is the separation of the pair through its image.
  const Vec3& image_shift(std::uint32_t entry) const { return shift_[entry & kImageMask]; }
  // The same rows as arrays: size() + 1 row starts, and pair_count() entries.
  const std::uint32_t* row_starts() const { return rows_.data(); }
  const std::uint32_t* entries() const { return entries_.data(); }

 private:
  static constexpr int kImageBits = 5;  // 27 images
  static constexpr std::uint32_t kImageMask = (1u << kImageBits) - 1;

  double box_, skin_;
  double list_cutoff_ = 0;
  std::size_t builds_ = 0;
  std::array<Vec3, 27> shift_;
  std::vector<std::uint32_t> rows_;     // n + 1 row starts
  std::vector<std::uint32_t> entries_;  // partner << kImageBits | image
  Points reference_;                    // the points at the last build
  std::vector<std::uint32_t> first_, word_, fill_;  // build scratch, kept to reuse its memory
};

}  // namespace granpack
