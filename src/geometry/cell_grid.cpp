#include "geometry/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace granpack {

CellGrid::CellGrid(const Points& x, std::optional<double> box, double min_cell_side, std::size_t max_cells)
    : x_(x), box_(box) {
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
  // Cells at least min_cell_side wide; no more than max_cells of them.
  double side = std::max(min_cell_side, 1e-300);
  const double cube = std::cbrt(extent[0] * extent[1] * extent[2] / double(std::max<std::size_t>(max_cells, 1)));
  side = std::max(side, cube);
  for (int k = 0; k < 3; ++k) {
    double n = std::floor(extent[k] / side);
    n = std::min(n, 1e6);
    int nk = std::max(1, int(n));
    if (nk < 3) nk = 1;  // an axis has 1 cell or at least 3, so the 27 neighbour cells are distinct
    nc_[k] = nk;
    side_[k] = extent[k] / nk;
  }
  const std::size_t cells = std::size_t(nc_[0]) * nc_[1] * nc_[2];
  cell_start_.assign(cells + 1, 0);
  cell_of_point_.resize(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    cell_of_point_[i] = static_cast<std::uint32_t>(cell_of(x[i]));
    ++cell_start_[cell_of_point_[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  sorted_.resize(x.size());
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < x.size(); ++i) sorted_[fill[cell_of_point_[i]]++] = static_cast<std::uint32_t>(i);
}

std::array<int, 3> CellGrid::cell_coords(const Vec3& p) const {
  std::array<int, 3> c{};
  for (int k = 0; k < 3; ++k) {
    double u = p[k];
    if (box_) u = wrap_coordinate(u, *box_);
    int ck = int(std::floor((u - lo_[k]) / side_[k]));
    c[k] = std::clamp(ck, 0, nc_[k] - 1);
  }
  return c;
}

std::size_t CellGrid::cell_of(const Vec3& p) const {
  const auto c = cell_coords(p);
  return index(c[0], c[1], c[2]);
}

ClosestPair closest_pair(const Points& x, std::optional<double> box) {
  ClosestPair best{std::numeric_limits<double>::infinity(), 0, 0};
  if (x.size() < 2) return best;
  double volume;
  if (box) {
    volume = *box * *box * *box;
  } else {
    Vec3 lo = x[0], hi = x[0];
    for (const auto& p : x) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const Vec3 e = hi - lo;
    volume = std::max({e[0] * e[1] * e[2], e.maxCoeff() * e.maxCoeff() * e.maxCoeff() * 1e-9, 1e-300});
  }
  // Disjoint balls of diameter r_min around the points fill at most 0.7405 of the volume, so
  // r_min <= 1.1225 (V/N)^(1/3): a first search radius of 1.2 (V/N)^(1/3) almost always finds it; if it
  // finds no pair at all (bounded samples are not space-filling), double the radius.
  double r = 1.2 * std::cbrt(volume / double(x.size()));
  while (true) {
    if (box) r = std::min(r, 0.499 * *box);
    CellGrid grid(x, box, r, std::max<std::size_t>(x.size(), 27));
    grid.for_each_pair(r, [&](std::size_t i, std::size_t j, const Vec3& d) {
      const double dist = d.norm();
      if (dist < best.distance) best = {dist, i, j};
    });
    if (std::isfinite(best.distance)) return best;
    if (box && r >= 0.499 * *box) {
      // Fewer points than half-box spacing: brute force over all pairs.
      for (std::size_t i = 0; i < x.size(); ++i)
        for (std::size_t j = i + 1; j < x.size(); ++j) {
          const double dist = min_image(x[j] - x[i], *box).norm();
          if (dist < best.distance) best = {dist, i, j};
        }
      return best;
    }
    r *= 2;
  }
}

}  // namespace granpack
