// A uniform cell grid over a periodic cube or over the bounding box of a bounded sample: the one
// neighbour-search structure of the project (common neighbours, minimum distance, duplicate checks, the
// Voronoi ghost layer, generators' overlap search). Points are bucketed by a counting sort, so each cell's
// points are contiguous in sorted_index().
//
// Pair queries need cutoff <= cell side (set at construction); periodic queries also need cutoff < L/2 so
// that the minimum image is the only image within reach (callers check and report "box too small").
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "geometry/box.hpp"
#include "geometry/vec3.hpp"

namespace granpack {

class CellGrid {
 public:
  // box: periodic side (points must lie in [0, L)), or nullopt for a bounded sample.
  // min_cell_side: the largest cutoff that will be queried. The grid is capped at max_cells cells.
  CellGrid(const Points& x, std::optional<double> box, double min_cell_side, std::size_t max_cells = 1u << 24);

  int cells_per_side(int axis) const { return nc_[axis]; }
  double cell_side(int axis) const { return side_[axis]; }
  std::size_t cell_count() const { return cell_start_.size() - 1; }
  std::size_t cell_of(const Vec3& p) const;

  // Calls f(i, j, d) once for each unordered pair i < j... (in no particular order) with |d| < cutoff,
  // where d = x[j] - x[i] (minimum image when periodic).
  template <class F>
  void for_each_pair(double cutoff, F&& f) const;

  // Calls f(j, d) for every point j with |x[j] - p| < cutoff, d = x[j] - p (minimum image when periodic).
  template <class F>
  void for_each_near(const Vec3& p, double cutoff, F&& f) const;

 private:
  std::array<int, 3> cell_coords(const Vec3& p) const;
  std::size_t index(int a, int b, int c) const { return (std::size_t(a) * nc_[1] + b) * nc_[2] + c; }
  bool neighbour_cell(const std::array<int, 3>& c, int da, int db, int dc, std::size_t& out) const;

  const Points& x_;
  std::optional<double> box_;
  Vec3 lo_;
  std::array<int, 3> nc_{};
  std::array<double, 3> side_{};
  std::vector<std::uint32_t> cell_start_;  // size cells+1
  std::vector<std::uint32_t> sorted_;      // point indices grouped by cell
  std::vector<std::uint32_t> cell_of_point_;
};

// The smallest distance between two points (minimum image when periodic), with the pair; +inf if n < 2.
struct ClosestPair {
  double distance;
  std::size_t i, j;
};
ClosestPair closest_pair(const Points& x, std::optional<double> box);

// ---- implementation of the templates ----

inline bool CellGrid::neighbour_cell(const std::array<int, 3>& c, int da, int db, int dc, std::size_t& out) const {
  int q[3] = {c[0] + da, c[1] + db, c[2] + dc};
  const int d[3] = {da, db, dc};
  for (int k = 0; k < 3; ++k) {
    if (nc_[k] < 3 && d[k] != 0) return false;  // a thin axis is a single cell: all its points are "same cell"
    if (q[k] < 0 || q[k] >= nc_[k]) {
      if (!box_) return false;
      q[k] = (q[k] + nc_[k]) % nc_[k];
    }
  }
  out = index(q[0], q[1], q[2]);
  return true;
}

template <class F>
void CellGrid::for_each_pair(double cutoff, F&& f) const {
  const double c2 = cutoff * cutoff;
  // Half shell: the cell itself (pairs i<j by sorted position) and 13 of its 26 neighbours.
  static constexpr int kHalf[13][3] = {{1, 0, 0},  {1, 1, 0},  {0, 1, 0},  {-1, 1, 0}, {1, 0, 1},
                                       {1, 1, 1},  {0, 1, 1},  {-1, 1, 1}, {1, -1, 1}, {0, -1, 1},
                                       {-1, -1, 1}, {-1, 0, 1}, {0, 0, 1}};
  for (int a = 0; a < nc_[0]; ++a)
    for (int b = 0; b < nc_[1]; ++b)
      for (int c = 0; c < nc_[2]; ++c) {
        const std::size_t cell = index(a, b, c);
        const std::uint32_t s0 = cell_start_[cell], s1 = cell_start_[cell + 1];
        for (std::uint32_t s = s0; s < s1; ++s) {
          const std::uint32_t i = sorted_[s];
          for (std::uint32_t t = s + 1; t < s1; ++t) {
            const std::uint32_t j = sorted_[t];
            Vec3 d = x_[j] - x_[i];
            if (box_) d = min_image(d, *box_);
            if (d.squaredNorm() < c2) f(i < j ? i : j, i < j ? j : i, i < j ? d : Vec3(-d));
          }
        }
        for (const auto& h : kHalf) {
          std::size_t other;
          if (!neighbour_cell({a, b, c}, h[0], h[1], h[2], other)) continue;
          const std::uint32_t t0 = cell_start_[other], t1 = cell_start_[other + 1];
          for (std::uint32_t s = s0; s < s1; ++s) {
            const std::uint32_t i = sorted_[s];
            for (std::uint32_t t = t0; t < t1; ++t) {
              const std::uint32_t j = sorted_[t];
              Vec3 d = x_[j] - x_[i];
              if (box_) d = min_image(d, *box_);
              if (d.squaredNorm() < c2) f(i < j ? i : j, i < j ? j : i, i < j ? d : Vec3(-d));
            }
          }
        }
      }
}

template <class F>
void CellGrid::for_each_near(const Vec3& p, double cutoff, F&& f) const {
  const double c2 = cutoff * cutoff;
  const auto c = cell_coords(p);
  // A thin axis (fewer than 3 cells) is scanned once, not three times.
  const int r0 = nc_[0] < 3 ? 0 : 1, r1 = nc_[1] < 3 ? 0 : 1, r2 = nc_[2] < 3 ? 0 : 1;
  for (int da = -r0; da <= r0; ++da)
    for (int db = -r1; db <= r1; ++db)
      for (int dc = -r2; dc <= r2; ++dc) {
        std::size_t other;
        if (!neighbour_cell(c, da, db, dc, other)) continue;
        for (std::uint32_t t = cell_start_[other]; t < cell_start_[other + 1]; ++t) {
          const std::uint32_t j = sorted_[t];
          Vec3 d = x_[j] - p;
          if (box_) d = min_image(d, *box_);
          if (d.squaredNorm() < c2) f(j, d);
        }
      }
}

}  // namespace granpack
