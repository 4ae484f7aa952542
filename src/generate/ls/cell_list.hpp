// The LS engine's cell list: the unit periodic box cut into n^3 cubic cells at least one (final) diameter
// wide, each holding the particles whose centres are inside it. Membership changes by events (a particle
// crossing a face is a "transfer" event of the engine), so unlike geometry/cell_grid.hpp, which is built once
// by a counting sort for static queries, this one is updated in O(1) per move.
//
// Each cell stores its members in a fixed-capacity slot array (contiguous, so scanning 27 cells touches few
// cache lines); a full cell doubles the capacity of all cells (rare: at most a few times per run, at low
// density where occupancy is Poisson). The 27 neighbour cells of a cell come with the periodic image offset
// (-1, 0, +1 box sides per axis) that brings their members next to it, which also makes n = 1 and n = 2 correct:
// the same cell is then visited under several images, each a distinct periodic copy that can touch.
#pragma once
#include <cstdint>
#include <vector>

#include "util/huge_pages.hpp"

namespace granpack::ls {

class CellList {
 public:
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
  std::uint32_t capacity_ = 8;
  HugePageVector<std::uint32_t> slots_;   // cell * capacity_ + k
  HugePageVector<std::uint32_t> count_;   // per cell
  HugePageVector<std::uint32_t> where_;   // per particle: its slot within its cell
};

}  // namespace granpack::ls
