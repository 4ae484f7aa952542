// The periodic images of a cube's points that lie in a layer of width w around it ("ghosts"). A non-periodic
// computation over real points + ghosts sees, near the cube's faces, what it would see in the infinite
// periodic packing, as far as w reaches: this is how the Voronoi engine gets the periodic tessellation out of
// an ordinary Delaunay triangulation. One rule decides membership, in_region(), and one function computes
// an image's coordinates, position(), so the builder and every later query agree to the last bit on which
// images are present.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "geometry/box.hpp"
#include "geometry/cell_grid.hpp"
#include "geometry/vec3.hpp"

namespace granpack {

// The image of point `source` translated by shift * L.
struct PeriodicImage {
  std::uint32_t source;
  std::array<std::int8_t, 3> shift;
  bool is_real() const { return shift[0] == 0 && shift[1] == 0 && shift[2] == 0; }
};

class PeriodicGhosts {
 public:
  // x: points in [0, L)^3. width w >= 0, at most 100 L (shifts are stored in 8 bits).
  PeriodicGhosts(const Points& x, double L, double width);

  double box() const { return L_; }
  double width() const { return w_; }
  // Every image with a non-zero shift whose position lies in the region, by source then shift (deterministic).
  const std::vector<PeriodicImage>& images() const { return images_; }

  Vec3 position(const PeriodicImage& m) const {
    const Vec3& p = x_[m.source];
    return {p[0] + m.shift[0] * L_, p[1] + m.shift[1] * L_, p[2] + m.shift[2] * L_};
  }
  // The region [-w, L + w)^3: every image whose position lies here is a real point or one of images().
  bool in_region(const Vec3& p) const {
    for (int k = 0; k < 3; ++k)
      if (!(p[k] >= -w_ && p[k] < L_ + w_)) return false;
    return true;
  }

 private:
  const Points& x_;
  double L_, w_;
  std::vector<PeriodicImage> images_;
};

// The periodic images of the points within any radius r < L/2 of an arbitrary location (inside the cube or
// not): the certificate's search for images missing from a ghost layer. Cell grids with doubling cell sides
// are built when first needed, so a query scans 27 cells not much wider than its radius.
class PeriodicImageSearch {
 public:
  // base_side: the cell side of the finest grid (about the typical query radius).
  PeriodicImageSearch(const Points& x, double L, double base_side) : x_(x), L_(L), base_(base_side) {}

  // Calls f(image, position) for every image (real ones included) within distance r of c, with position
  // computed as PeriodicGhosts::position does. Returns false, calling nothing, unless r < L/2 (then each
  // point has at most one image within reach).
  template <class F>
  bool for_each_image_near(const Vec3& c, double r, F&& f) {
    if (!(r < 0.5 * L_)) return false;
    const CellGrid& grid = grid_for(r);
    grid.for_each_near(wrap(c, L_), r, [&](std::size_t j, const Vec3& d) {
      // The image of j near c: shift = round((c + d - x_j) / L), then its position exactly as the builder's.
      PeriodicImage m{static_cast<std::uint32_t>(j), {}};
      for (int k = 0; k < 3; ++k) m.shift[k] = static_cast<std::int8_t>(std::nearbyint((c[k] + d[k] - x_[j][k]) / L_));
      f(m, Vec3(x_[j][0] + m.shift[0] * L_, x_[j][1] + m.shift[1] * L_, x_[j][2] + m.shift[2] * L_));
    });
    return true;
  }

 private:
  const CellGrid& grid_for(double r);
  const Points& x_;
  double L_, base_;
  std::vector<std::unique_ptr<CellGrid>> grids_;  // grids_[k]: cell side at least base * 2^k
};

}  // namespace granpack
