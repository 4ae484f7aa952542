#include "geometry/periodic_ghosts.hpp"

#include <string>

#include "util/error.hpp"

namespace granpack {

PeriodicGhosts::PeriodicGhosts(const Points& x, double L, double width) : x_(x), L_(L), w_(width) {
  if (!(L > 0) || !(width >= 0) || !(width <= 100 * L))
    throw Error("periodic ghost layer: need L > 0 and 0 <= width <= 100 L (width " + std::to_string(width) + ")");
  const int K = static_cast<int>(std::ceil(width / L));  // the largest |shift| that can land in the region
  std::vector<int> shifts[3];
  for (std::uint32_t i = 0; i < x.size(); ++i) {
    // Per axis, the shifts whose coordinate falls in [-w, L + w); the region is their product.
    for (int k = 0; k < 3; ++k) {
      shifts[k].clear();
      for (int s = -K; s <= K; ++s) {
        const double u = x[i][k] + s * L;
        if (u >= -w_ && u < L_ + w_) shifts[k].push_back(s);
      }
    }
    for (int a : shifts[0])
      for (int b : shifts[1])
        for (int c : shifts[2]) {
          if (a == 0 && b == 0 && c == 0) continue;
          images_.push_back({i, {std::int8_t(a), std::int8_t(b), std::int8_t(c)}});
        }
  }
}

const CellGrid& PeriodicImageSearch::grid_for(double r) {
  for (std::size_t k = 0;; ++k) {
    if (k == grids_.size()) grids_.push_back(std::make_unique<CellGrid>(x_, L_, std::ldexp(base_, int(k))));
    const CellGrid& g = *grids_[k];
    bool fits = true;
    for (int a = 0; a < 3; ++a) fits = fits && (g.cells_per_side(a) < 3 || r <= g.cell_side(a));
    if (fits) return g;
  }
}

}  // namespace granpack
