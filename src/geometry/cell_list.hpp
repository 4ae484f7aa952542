// A cell list that moves with its particles: the unit periodic box cut into n^3 cubic cells at least one
// (final) diameter wide, each holding the particles whose centres are inside it. Unlike geometry/cell_grid.hpp,
// built once by a counting sort for static queries, it is updated in O(1) per move (the LS engine's transfer
// events). Each cell keeps its members in a fixed-capacity slot array, contiguous so that a 27-cell walk
// touches few lines; a full cell doubles the capacity of all cells (rare, at low density).
#pragma once
#include <array>
#include <cstdint>

#include "geometry/periodic_image.hpp"
#include "util/huge_pages.hpp"

namespace granpack {

class CellList {
 public:
  using Coord = std::array<std::int16_t, 3>;  // cell coordinates, 0 .. n-1 each

  CellList(int cells_per_side, std::size_t particles);

  int per_side() const { return n_; }
  double width() const { return width_; }
  std::uint32_t cell_count() const { return std::uint32_t(count_.size()); }

  // The cell coordinate (0..n-1) of a coordinate in [0, 1) (clamped against round-off at the ends).
  int coordinate(double x) const {
    int c = int(x * double(n_));
    return c < 0 ? 0 : (c >= n_ ? n_ - 1 : c);
  }
  std::uint32_t index(int cx, int cy, int cz) const { return std::uint32_t((cz * n_ + cy) * n_ + cx); }
  std::uint32_t index(const Coord& c) const { return index(c[0], c[1], c[2]); }

  // f(cell, image) for the 27 cells around c (z outermost, x innermost, offsets -1, 0, 1), image being the
  // code (geometry/periodic_image.hpp) of the box offset that brings the cell's members next to c. With
  // n = 1 or 2 a cell comes up several times, each time under another image: each is a distinct periodic copy.
  template <class F>
  void for_each_neighbour_cell(const Coord& c, F&& f) const {
    for (int dz = -1; dz <= 1; ++dz) {
      const WrappedCell z = wrap_cell(c[2] + dz, n_);
      for (int dy = -1; dy <= 1; ++dy) {
        const WrappedCell y = wrap_cell(c[1] + dy, n_);
        for (int dx = -1; dx <= 1; ++dx) {
          const WrappedCell x = wrap_cell(c[0] + dx, n_);
          f(index(x.cell, y.cell, z.cell), image_code(x.image, y.image, z.image));
        }
      }
    }
  }

  void insert(std::uint32_t particle, std::uint32_t cell);
  void remove(std::uint32_t particle, std::uint32_t cell);
  void clear();

  const std::uint32_t* members(std::uint32_t cell) const { return &slots_[std::size_t(cell) * capacity_]; }
  std::uint32_t count(std::uint32_t cell) const { return count_[cell]; }
  std::uint32_t capacity() const { return capacity_; }  // the most members a cell can hold now
  void prefetch(std::uint32_t cell) const {
    __builtin_prefetch(&count_[cell]);
    __builtin_prefetch(&slots_[std::size_t(cell) * capacity_]);
  }

 private:
  void grow();
  int n_;
  double width_;
  std::uint32_t capacity_ = 8;  // only ever doubles: the LS engine copies 4 slots of a cell whatever its count
  HugePageVector<std::uint32_t> slots_;   // cell * capacity_ + k
  HugePageVector<std::uint32_t> count_;   // per cell
  HugePageVector<std::uint32_t> where_;   // per particle: its slot within its cell
};

}  // namespace granpack
