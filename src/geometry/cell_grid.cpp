#include "geometry/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "util/error.hpp"
#include "util/huge_pages.hpp"

namespace granpack {

CellGrid::CellGrid(const Points& x, std::optional<double> box, double min_cell_side, std::size_t max_cells)
    : box_(box) {
  if (x.size() >= std::size_t(UINT32_MAX)) throw Error("too many points for the cell grid (at most 2^32 - 2)");
  Vec3 extent;
  if (box_) {
    lo_ = Vec3::Zero();
    extent = Vec3::Constant(*box_);
  } else {
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const auto& p : x) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    if (x.empty()) lo = hi = Vec3::Zero();
    lo_ = lo;
    extent = (hi - lo).cwiseMax(Vec3::Constant(1e-300));
  }
  // Cells at least min_cell_side wide, with a relative slack of 1e-9 so that rounding in assigning points
  // to cells can never put two points closer than min_cell_side two cells apart; at most max_cells cells.
  double side = std::max(min_cell_side * (1 + 1e-9), 1e-300);
  const double cube = std::cbrt(extent[0] * extent[1] * extent[2] / double(std::max<std::size_t>(max_cells, 1)));
  side = std::max(side, cube);
  for (int k = 0; k < 3; ++k) {
    double n = std::floor(extent[k] / side);
    n = std::min(n, 1e6);
    int nk = std::max(1, int(n));
    if (nk < 3) nk = 1;  // an axis has 1 cell or at least 3, so the 27 neighbour cells are distinct
    nc_[k] = nk;
    side_[k] = extent[k] / nk;
    inverse_side_[k] = nk / extent[k];
  }
  round_images_ = box_ && (nc_[0] < 3 || nc_[1] < 3 || nc_[2] < 3);
  const std::size_t cells = std::size_t(nc_[0]) * nc_[1] * nc_[2];
  cell_start_ = huge_vector<std::uint32_t>(cells + 1, 0);
  std::vector<std::uint32_t> cell_of_point = huge_vector<std::uint32_t>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    cell_of_point[i] = static_cast<std::uint32_t>(cell_of(x[i]));
    ++cell_start_[cell_of_point[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  reserve_huge(sorted_, x.size());
  sorted_.resize(x.size());
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < x.size(); ++i) sorted_[fill[cell_of_point[i]]++] = static_cast<std::uint32_t>(i);
  reserve_huge(xs_, x.size());
  xs_.resize(x.size());
  for (std::size_t r = 0; r < x.size(); ++r) xs_[r] = x[sorted_[r]];
}

std::array<int, 3> CellGrid::cell_coords(const Vec3& p) const {
  std::array<int, 3> c{};
  for (int k = 0; k < 3; ++k) {
    double u = p[k];
    if (box_ && !(u >= 0 && u < *box_)) u = wrap_coordinate(u, *box_);
    // Truncation is floor here (f >= 0 when it is converted); NaN lands in cell 0.
    const double f = (u - lo_[k]) * inverse_side_[k];
    c[k] = !(f >= 1) ? 0 : f >= nc_[k] - 1 ? nc_[k] - 1 : int(f);
  }
  return c;
}

std::size_t CellGrid::cell_of(const Vec3& p) const {
  const auto c = cell_coords(p);
  return index(c[0], c[1], c[2]);
}

std::size_t CellGrid::max_cell_occupancy() const {
  std::uint32_t most = 0;
  for (std::size_t c = 0; c + 1 < cell_start_.size(); ++c) most = std::max(most, cell_start_[c + 1] - cell_start_[c]);
  return most;
}

CellGrid::RankPair CellGrid::closest_pair_within(double radius) const {
  // The forward search with a bound that shrinks as closer pairs turn up: the comparison is almost never
  // true, so this costs little more than reading the candidates.
  RankPair best{radius * radius, 0, 0};
  const double L = box_ ? *box_ : 0.0;
  Range ranges[27];
  for (int a = 0; a < nc_[0]; ++a)
    for (int b = 0; b < nc_[1]; ++b)
      for (int c = 0; c < nc_[2]; ++c) {
        const std::size_t cell = index(a, b, c);
        const std::uint32_t s0 = cell_start_[cell], s1 = cell_start_[cell + 1];
        if (s0 == s1) continue;
        const int n = forward_ranges(a, b, c, ranges);
        for (std::uint32_t s = s0; s < s1; ++s) {
          const Vec3 xi = xs_[s];
          for (int k = 0; k < n; ++k) {
            const Range& g = ranges[k];
            for (std::uint32_t t = k == 0 ? s + 1 : g.t0; t < g.t1; ++t) {
              Vec3 d = (xs_[t] - xi) + g.shift;
              if (round_images_) d = min_image(d, L);
              const double d2 = d.squaredNorm();
              if (d2 < best.distance2) best = {d2, s, t};
            }
          }
        }
      }
  return best;
}

ClosestPair closest_pair(const Points& x, std::optional<double> box) {
  ClosestPair best{std::numeric_limits<double>::infinity(), 0, 0};
  if (x.size() < 2) return best;
  double volume, reach;
  if (box) {
    volume = *box * *box * *box;
    reach = 0.499 * *box;
  } else {
    Vec3 lo = x[0], hi = x[0];
    for (const auto& p : x) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const Vec3 e = hi - lo;
    volume = std::max({e[0] * e[1] * e[2], e.maxCoeff() * e.maxCoeff() * e.maxCoeff() * 1e-9, 1e-300});
    reach = e.norm();  // every pair lies within the bounding box's diagonal
  }
  // Disjoint balls of diameter r_min around the points fill at most 0.7405 of the volume, so
  // r_min <= 1.1225 (V/N)^(1/3): a first search radius of 1.2 (V/N)^(1/3) almost always finds it; if it
  // finds no pair at all (bounded samples are not space-filling), double the radius, up to the reach of
  // every pair; past it (or if the squares cannot be represented) all pairs are compared directly, so the
  // search always ends.
  double r = 1.2 * std::cbrt(volume / double(x.size()));
  for (int round = 0; round < 200 && r > 0 && std::isfinite(r * r) && std::isfinite(reach); ++round) {
    if (box) r = std::min(r, reach);
    const CellGrid grid(x, box, r, std::max<std::size_t>(x.size(), 27));
    const CellGrid::RankPair p = grid.closest_pair_within(r);
    if (p.r != p.s) {
      const std::size_t i = grid.sorted_index()[p.r], j = grid.sorted_index()[p.s];
      return {std::sqrt(p.distance2), std::min(i, j), std::max(i, j)};
    }
    if (r >= reach) break;
    r *= 2;
  }
  // Fewer points than half-box spacing, or coordinates beyond what a squared distance can hold.
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      const Vec3 d = box ? min_image(x[j] - x[i], *box) : Vec3(x[j] - x[i]);
      double dist = d.norm();
      if (!std::isfinite(dist)) dist = d.stableNorm();
      if (dist < best.distance) best = {dist, i, j};
    }
  return best;
}

}  // namespace granpack
