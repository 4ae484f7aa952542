// A uniform cell grid over a periodic cube or over the bounding box of a bounded sample: the one
// neighbour-search structure of the project (common neighbours, minimum distance, duplicate checks, the
// Voronoi ghost layer, generators' overlap search). Points are bucketed by a counting sort into cell order
// ("ranks"); the grid keeps its own copy of the positions in that order, so that a pair search streams
// through memory instead of jumping across the caller's array, crosses the periodic boundary by adding the
// neighbour cell's image shift instead of rounding every displacement, and scans each row of three
// neighbour cells as one contiguous run of ranks.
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
  // The grid copies what it needs: x may go away afterwards.
  CellGrid(const Points& x, std::optional<double> box, double min_cell_side, std::size_t max_cells = 1u << 24);

  int cells_per_side(int axis) const { return nc_[axis]; }
  double cell_side(int axis) const { return side_[axis]; }
  std::size_t cell_count() const { return cell_start_.size() - 1; }
  std::size_t cell_of(const Vec3& p) const;
  std::size_t size() const { return xs_.size(); }
  std::size_t max_cell_occupancy() const;  // the most points in one cell

  // Cell order: the point of rank r is x[sorted_index()[r]], stored at sorted_positions()[r]; each cell's
  // points have consecutive ranks, cells in row-major order.
  const std::vector<std::uint32_t>& sorted_index() const { return sorted_; }
  const Points& sorted_positions() const { return xs_; }

  // Calls f(i, j, d) once for each unordered pair i < j (in no particular order) with |d| < cutoff,
  // where d = x[j] - x[i] (minimum image when periodic).
  template <class F>
  void for_each_pair(double cutoff, F&& f) const;

  // The same search in rank order: for r = 0, 1, ... and, for each r, increasing s > r, calls f(r, s, d)
  // for every pair with |d| < cutoff, d = sorted_positions()[s] - sorted_positions()[r] (minimum image when
  // periodic). So the calls spell out forward neighbour lists (compressed sparse rows) in order, with no sorting.
  template <class F>
  void for_each_forward_pair(double cutoff, F&& f) const;

  // Calls f(j, d) for every point j with |x[j] - p| < cutoff, d = x[j] - p (minimum image when periodic).
  template <class F>
  void for_each_near(const Vec3& p, double cutoff, F&& f) const;

  // The closest pair among pairs closer than `radius` (<= cell side), as (squared distance, rank, rank);
  // squared distance radius^2 and ranks 0, 0 if there is none.
  struct RankPair {
    double distance2;
    std::uint32_t r, s;
  };
  RankPair closest_pair_within(double radius) const;

 private:
  // A run of consecutive ranks in neighbouring cells, seen through one periodic image shift.
  struct Range {
    std::uint32_t t0, t1;
    Vec3 shift;
  };
  // The cell (a, b, c) itself, then its neighbour cells that come after it in cell order, as ranges in
  // increasing rank order (cells consecutive in cell order with the same shift merge). Returns the count.
  int forward_ranges(int a, int b, int c, Range* out) const;
  template <bool kRound, class F>
  void forward_pairs(double cutoff, F& f) const;
  std::array<int, 3> cell_coords(const Vec3& p) const;
  std::size_t index(int a, int b, int c) const { return (std::size_t(a) * nc_[1] + b) * nc_[2] + c; }
  // The cell at offset (da, db, dc) from c, and the image shift to add to displacements towards its points
  // (nonzero only across a periodic boundary). False if there is no such cell (bounded edge, thin axis).
  bool neighbour_cell(const std::array<int, 3>& c, int da, int db, int dc, std::size_t& out, Vec3& shift) const;

  std::optional<double> box_;
  bool round_images_ = false;  // periodic with a single-cell axis: displacements need min_image
  Vec3 lo_;
  std::array<int, 3> nc_{};
  std::array<double, 3> side_{}, inverse_side_{};
  std::vector<std::uint32_t> cell_start_;  // size cells+1, ranks
  std::vector<std::uint32_t> sorted_;      // rank -> point index
  Points xs_;                              // positions by rank
};

// The smallest distance between two points (minimum image when periodic), with the pair; +inf if n < 2.
struct ClosestPair {
  double distance;
  std::size_t i, j;
};
ClosestPair closest_pair(const Points& x, std::optional<double> box);

// ---- implementation of the templates ----

inline bool CellGrid::neighbour_cell(const std::array<int, 3>& c, int da, int db, int dc, std::size_t& out,
                                     Vec3& shift) const {
  int q[3] = {c[0] + da, c[1] + db, c[2] + dc};
  const int d[3] = {da, db, dc};
  shift.setZero();
  for (int k = 0; k < 3; ++k) {
    if (nc_[k] < 3 && d[k] != 0) return false;  // a thin axis is a single cell: all its points are "same cell"
    if (q[k] < 0 || q[k] >= nc_[k]) {
      if (!box_) return false;
      // Across the boundary: the neighbour's points are seen through their image one box side away.
      shift[k] = q[k] < 0 ? -*box_ : *box_;
      q[k] = q[k] < 0 ? q[k] + nc_[k] : q[k] - nc_[k];
    }
  }
  out = index(q[0], q[1], q[2]);
  return true;
}

inline int CellGrid::forward_ranges(int a, int b, int c, Range* out) const {
  const std::uint32_t* cs = cell_start_.data();
  const std::size_t cell = index(a, b, c);
  int n = 0;
  if (a > 0 && a < nc_[0] - 1 && b > 0 && b < nc_[1] - 1 && c > 0 && c < nc_[2] - 1) {
    // Away from every boundary: the cell with its successor, then the four rows of three after it.
    const std::size_t row = std::size_t(nc_[2]), plane = std::size_t(nc_[1]) * nc_[2];
    out[n++] = {cs[cell], cs[cell + 2], Vec3::Zero()};
    for (const std::size_t mid : {cell + row, cell + plane - row, cell + plane, cell + plane + row})
      out[n++] = {cs[mid - 1], cs[mid + 2], Vec3::Zero()};
    return n;
  }
  // Near a boundary: per axis, the neighbour coordinates (wrapped when periodic, dropped when bounded) in
  // increasing order with their image shifts, so that the nested loops visit cells by increasing index. A
  // thin (single-cell) axis offers only the cell itself.
  const int abc[3] = {a, b, c};
  int q[3][3], count[3];
  double sh[3][3];
  for (int k = 0; k < 3; ++k) {
    count[k] = 0;
    if (nc_[k] < 3) {
      q[k][0] = abc[k], sh[k][0] = 0.0, count[k] = 1;
      continue;
    }
    for (int o = -1; o <= 1; ++o) {
      int v = abc[k] + o;
      double shift = 0.0;
      if (v < 0 || v >= nc_[k]) {
        if (!box_) continue;
        shift = v < 0 ? -*box_ : *box_;
        v = v < 0 ? v + nc_[k] : v - nc_[k];
      }
      int at = count[k]++;
      for (; at > 0 && q[k][at - 1] > v; --at) q[k][at] = q[k][at - 1], sh[k][at] = sh[k][at - 1];
      q[k][at] = v, sh[k][at] = shift;
    }
  }
  for (int i0 = 0; i0 < count[0]; ++i0)
    for (int i1 = 0; i1 < count[1]; ++i1)
      for (int i2 = 0; i2 < count[2]; ++i2) {
        const std::size_t other = index(q[0][i0], q[1][i1], q[2][i2]);
        if (other < cell) continue;
        const Vec3 shift(sh[0][i0], sh[1][i1], sh[2][i2]);
        if (n > 0 && out[n - 1].t1 == cs[other] && out[n - 1].shift == shift) out[n - 1].t1 = cs[other + 1];
        else out[n++] = {cs[other], cs[other + 1], shift};
      }
  return n;
}

template <class F>
void CellGrid::for_each_forward_pair(double cutoff, F&& f) const {
  if (round_images_) forward_pairs<true>(cutoff, f);
  else forward_pairs<false>(cutoff, f);
}

template <bool kRound, class F>
void CellGrid::forward_pairs(double cutoff, F& f) const {
  const double c2 = cutoff * cutoff;
  const double L = box_ ? *box_ : 0.0;
  const Vec3* xs = xs_.data();
  Range ranges[27];
  struct Hit {
    Vec3 d;
    std::uint32_t t;
  };
  std::vector<Hit> hits;
  for (int a = 0; a < nc_[0]; ++a)
    for (int b = 0; b < nc_[1]; ++b)
      for (int c = 0; c < nc_[2]; ++c) {
        const std::size_t cell = index(a, b, c);
        const std::uint32_t s0 = cell_start_[cell], s1 = cell_start_[cell + 1];
        if (s0 == s1) continue;
        const int n = forward_ranges(a, b, c, ranges);
        std::size_t candidates = 0;
        for (int k = 0; k < n; ++k) candidates += ranges[k].t1 - ranges[k].t0;
        if (hits.size() < candidates) hits.resize(candidates);
        // ranges[0] starts with this cell: each of its points pairs with the ranks after it. Whether a
        // candidate is close enough is unpredictable, so every candidate is written and the count advanced
        // by the outcome (no branch); f then runs over the pairs found.
        for (std::uint32_t s = s0; s < s1; ++s) {
          const Vec3 xi = xs[s];
          Hit* h = hits.data();
          std::size_t found = 0;
          for (int k = 0; k < n; ++k) {
            const Range& g = ranges[k];
            for (std::uint32_t t = k == 0 ? s + 1 : g.t0; t < g.t1; ++t) {
              // (x_t - x_s) + shift rounds exactly as min_image does for a pair across the boundary.
              Vec3 d = (xs[t] - xi) + g.shift;
              if (kRound) d = min_image(d, L);
              h[found].d = d;
              h[found].t = t;
              found += d.squaredNorm() < c2;
            }
          }
          for (std::size_t k = 0; k < found; ++k) f(s, h[k].t, h[k].d);
        }
      }
}

template <class F>
void CellGrid::for_each_pair(double cutoff, F&& f) const {
  for_each_forward_pair(cutoff, [&](std::uint32_t r, std::uint32_t s, const Vec3& d) {
    const std::uint32_t i = sorted_[r], j = sorted_[s];
    if (i < j) f(std::size_t(i), std::size_t(j), d);
    else f(std::size_t(j), std::size_t(i), Vec3(-d));
  });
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
        Vec3 shift;
        if (!neighbour_cell(c, da, db, dc, other, shift)) continue;
        for (std::uint32_t t = cell_start_[other]; t < cell_start_[other + 1]; ++t) {
          // p may lie outside [0, L): the full minimum image, not the cell shift.
          Vec3 d = xs_[t] - p;
          if (box_) d = min_image(d, *box_);
          if (d.squaredNorm() < c2) f(std::size_t(sorted_[t]), d);
        }
      }
}

}  // namespace granpack
