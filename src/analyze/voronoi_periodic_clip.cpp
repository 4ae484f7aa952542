// The periodic Voronoi tessellation cell by cell: each grain's cell is clipped (voronoi_cell.hpp) by its
// periodic neighbours, nearest shells of a cell grid first, until no unseen neighbour can reach it: a
// neighbour r cuts a cell of radius R only if |r| < 2R, and every point outside the shells searched so far
// is at least as far as the searched block's faces. Each cell is computed in its grain's frame (neighbours
// as differences of doubles), so accuracy is set by the cell size, not by the coordinates' magnitude.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "analyze/voronoi.hpp"
#include "analyze/voronoi_cell.hpp"
#include "util/error.hpp"
#include "util/huge_pages.hpp"
#include "util/progress.hpp"

namespace granpack {

namespace {

struct Candidate {
  double r2;
  Vec3 r;  // from the grain to the neighbour's image
};

// Points binned into m^3 cells of side h = L / m, about four grains to a cell (the fastest
// measured: docs/decisions.md), grain ids in cell order.
struct Grid {
  int m = 1;
  double h = 0;
  HugePageVector<std::uint32_t> start;  // m^3 + 1
  HugePageVector<Vec3> pos;
  HugePageVector<std::uint32_t> id;

  Grid(const Points& x, double L) {
    const std::size_t n = x.size();
    m = std::max(1, static_cast<int>(std::min(256.0, std::floor(std::cbrt(double(n) * 0.25)))));
    h = L / m;
    HugePageVector<std::uint32_t> cell(n);
    start.assign(std::size_t(m) * m * m + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      int c[3];
      for (int k = 0; k < 3; ++k) c[k] = std::clamp(static_cast<int>(x[i][k] / h), 0, m - 1);
      cell[i] = static_cast<std::uint32_t>((std::size_t(c[2]) * m + c[1]) * m + c[0]);
      ++start[cell[i] + 1];
    }
    for (std::size_t c = 0; c + 1 < start.size(); ++c) start[c + 1] += start[c];
    pos.resize(n), id.resize(n);
    HugePageVector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = fill[cell[i]]++;
      pos[k] = x[i], id[k] = static_cast<std::uint32_t>(i);
    }
  }

  // Grid coordinate u (any integer) as the cell coordinate in [0, m) and the number of box sides crossed.
  void wrap(int u, int& q, int& shift) const {
    shift = 0;
    while (u < 0) u += m, --shift;
    while (u >= m) u -= m, ++shift;
    q = u;
  }
};

// One grain's neighbour search: the grid cells of one shell around its cell at a time.
class Search {
 public:
  Search(const Grid& g, double L) : g_(g), L_(L) {}

  // Grain i (in grid order) in cell (cx, cy, cz): its place in the cell.
  void start(std::size_t i, const int c[3]) {
    i_ = i;
    xi_ = g_.pos[i];
    for (int k = 0; k < 3; ++k) c_[k] = c[k], lo_[k] = xi_[k] - c[k] * g_.h, hi_[k] = g_.h - lo_[k];
    gap0_ = std::min({lo_[0], lo_[1], lo_[2], hi_[0], hi_[1], hi_[2]});
    n_ = 0;
  }
  // The distance below which shells 0 .. s-1 hold every grain.
  double covered(int s) const { return gap0_ + (s - 1) * g_.h; }

  // Appends the grains of shell s within `reach` (squared: reach2) of grain i, and beyond sqrt(skip2) (grains
  // already seen): the rows of grid cells along
  // x that the shell holds (whole rows on its faces y, z = +-s, the two end cells elsewhere), each row one
  // run of memory where it does not wrap.
  void gather(int s, double reach2, double skip2 = -1) {
    for (int oz = -s; oz <= s; ++oz) {
      const double gz = gap(2, oz);
      if (gz * gz > reach2) continue;
      for (int oy = -s; oy <= s; ++oy) {
        const double gy = gap(1, oy), gyz = gz * gz + gy * gy;
        if (gyz > reach2) continue;
        int qy, sy, qz, sz;
        g_.wrap(c_[1] + oy, qy, sy);
        g_.wrap(c_[2] + oz, qz, sz);
        const std::size_t row = (std::size_t(qz) * g_.m + qy) * g_.m;
        if (s == 0 || std::abs(oz) == s || std::abs(oy) == s) {
          row_range(-s, s, row, sy, sz, gyz, reach2, skip2);
        } else {
          row_range(-s, -s, row, sy, sz, gyz, reach2, skip2);
          row_range(s, s, row, sy, sz, gyz, reach2, skip2);
        }
      }
    }
  }

  // The gathered grains to f(r2, r), nearer first if `ordered`: by buckets of |r|^2 a quarter of a grid
  // cell's h^2 wide (a counting sort; their order within a bucket is the gathering's), for the first batch,
  // whose grains lie within 2 sqrt 3 h. f returns false when the grain was too far to matter: in order,
  // every later bucket is farther still. Then forgotten.
  template <class F>
  void visit(bool ordered, F&& f) {
    if (!ordered) {
      for (std::size_t a = 0; a < n_; ++a) f(cand_[a].r2, cand_[a].r);
    } else {
      constexpr int kBuckets = 48;
      const double scale = 4 / (g_.h * g_.h);
      int count[kBuckets + 1] = {};
      bucket_.resize(n_);
      for (std::size_t a = 0; a < n_; ++a) {
        const int b = static_cast<int>(std::min(kBuckets - 1.0, cand_[a].r2 * scale));
        bucket_[a] = b;
        ++count[b + 1];
      }
      for (int b = 0; b < kBuckets; ++b) count[b + 1] += count[b];
      order_.resize(n_);
      for (std::size_t a = 0; a < n_; ++a) order_[count[bucket_[a]]++] = cand_[a];
      // count[b] is now the end of bucket b. A grain too far in bucket b is nearer than every grain of the
      // later buckets, and the limit only falls: they are all too far.
      std::size_t a = 0;
      for (int b = 0; b < kBuckets; ++b) {
        bool far = false;
        for (; a < std::size_t(count[b]); ++a) far |= !f(order_[a].r2, order_[a].r);
        if (far) break;
      }
    }
    n_ = 0;
  }

  // Distance along axis k from the grain to the grid cells at offset o.
  double gap(int k, int o) const {
    return o > 0 ? (o - 1) * g_.h + hi_[k] : o < 0 ? (-o - 1) * g_.h + lo_[k] : 0.0;
  }

  // The cells at x offsets o0 .. o1 of one row (row: its first cell's index; sy, sz: its images' shifts).
  void row_range(int o0, int o1, std::size_t row, int sy, int sz, double gyz, double reach2, double skip2) {
    while (o0 <= o1 && gyz + gap(0, o0) * gap(0, o0) > reach2) ++o0;  // trim the ends out of reach
    while (o1 >= o0 && gyz + gap(0, o1) * gap(0, o1) > reach2) --o1;
    if (o0 > o1) return;
    const int u0 = c_[0] + o0, u1 = c_[0] + o1;
    if (u0 >= 0 && u1 < g_.m) {  // no wrap along x: one run
      points(g_.start[row + u0], g_.start[row + u1 + 1], 0, sy, sz, reach2, skip2);
      return;
    }
    for (int u = u0; u <= u1; ++u) {
      int qx, sx;
      g_.wrap(u, qx, sx);
      points(g_.start[row + qx], g_.start[row + qx + 1], sx, sy, sz, reach2, skip2);
    }
  }

  // Branch-free: whether a grain is in reach is a coin flip. The grain itself (same image) is dropped by
  // giving it an infinite distance.
  void points(std::size_t j0, std::size_t j1, int sx, int sy, int sz, double reach2, double skip2) {
    if (cand_.size() < n_ + (j1 - j0)) cand_.resize(2 * (n_ + (j1 - j0)));
    Candidate* out = cand_.data();
    const Vec3 offset(sx * L_, sy * L_, sz * L_);
    const std::size_t self = sx == 0 && sy == 0 && sz == 0 ? i_ : j1;
    const Vec3* pos = g_.pos.data();
    std::size_t n = n_;
    bool duplicate = false;
    for (std::size_t j = j0; j < j1; ++j) {
      const Vec3 r = (pos[j] - xi_) + offset;
      double r2 = r.squaredNorm();
      r2 = j == self ? std::numeric_limits<double>::infinity() : r2;
      duplicate |= r2 == 0;
      out[n].r2 = r2, out[n].r = r;
      n += (r2 <= reach2) & (r2 > skip2);
    }
    if (duplicate) throw Error("voronoi: two grains at the same position");
    n_ = n;
  }

  const Grid& g_;
  double L_;
  std::size_t i_ = 0;
  Vec3 xi_;
  int c_[3] = {0, 0, 0};
  double lo_[3] = {0, 0, 0}, hi_[3] = {0, 0, 0}, gap0_ = 0;
  std::vector<Candidate> cand_, order_;
  std::size_t n_ = 0;  // gathered: cand_[0, n_)
  std::vector<int> bucket_;
};

}  // namespace

VoronoiCells voronoi_periodic(const Points& x, double L) {
  const std::size_t n = x.size();
  if (n < 1) throw Error("voronoi: no points");
  if (!(L > 0) || !std::isfinite(L)) throw Error("voronoi: the box side must be positive and finite");
  if (n >= std::numeric_limits<std::uint32_t>::max()) throw Error("voronoi: too many points for 32-bit indices");
  const Grid g(x, L);
  const int m = g.m;
  VoronoiCells out;
  out.volume.assign(n, 0.0);
  out.has_cell.assign(n, 1);
  double min_r2 = std::numeric_limits<double>::infinity();
  voronoi_detail::ClippedCell cell;
  Search search(g, L);
  Progress progress("voronoi");
  std::size_t done = 0;
  double last_reach = 1e150;  // the first grain: every grain (squares stay finite; the grain itself is at inf)
  // One gathered grain: the closest pair's candidate, then a cut if it can still reach the cell.
  const auto clip = [&](double r2, const Vec3& r) {
    min_r2 = std::min(min_r2, r2);
    const double lim = 2 * cell.radius();
    if (r2 > lim * lim) return false;
    cell.clip(r);
    return true;
  };
  for (int cz = 0; cz < m; ++cz)
    for (int cy = 0; cy < m; ++cy)
      for (int cx = 0; cx < m; ++cx) {
        const std::size_t c = (std::size_t(cz) * m + cy) * m + cx;
        const int ci[3] = {cx, cy, cz};
        for (std::size_t i = g.start[c]; i < g.start[c + 1]; ++i) {
          search.start(i, ci);
          cell.reset(L);
          // Shells 0 and 1 together, the nearest grains first, within the last cell's reach and a quarter
          // (neighbouring cells are alike; the rest of the two shells follows if this cell reaches farther);
          // then one shell at a time, only the grains that can still cut, until every grain not yet seen is
          // beyond twice the cell's radius.
          const double guess2 = last_reach * last_reach * (1.25 * 1.25);
          search.gather(0, guess2);
          search.gather(1, guess2);
          search.visit(true, clip);
          if (2 * cell.radius() > std::sqrt(guess2)) {
            const double reach = 2 * cell.radius();
            search.gather(0, reach * reach, guess2);
            search.gather(1, reach * reach, guess2);
          }
          for (int s = 2;; ++s) {
            // The outer grains mostly miss the cell: their order matters little.
            search.visit(false, clip);
            const double reach = 2 * cell.radius();
            if (search.covered(s) > reach) break;
            search.gather(s, reach * reach);
          }
          if (cell.unbounded()) throw Error("voronoi: internal error: a cell kept a face of its initial cube");
          last_reach = 2 * cell.radius();
          out.volume[g.id[i]] = cell.volume();
          out.exact_circumcentres += cell.exact_vertices();
          out.exact_tests += cell.exact_tests();
          out.cell_vertices += cell.vertices();
          if (progress.enabled() && ++done % 8192 == 0)
            progress.update(double(done) / n, std::to_string(done) + " of " + std::to_string(n) + " cells");
        }
      }
  out.min_distance = std::sqrt(min_r2);
  return out;
}

}  // namespace granpack
