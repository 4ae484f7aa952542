#include "analyze/cna.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/cell_grid.hpp"
#include "geometry/convex_hull.hpp"
#include "util/decimal.hpp"
#include "util/error.hpp"
#include "util/huge_pages.hpp"

namespace granpack {

double CnaCutoff::p(std::size_t q) const {
  if (pairs == 0) return std::numeric_limits<double>::quiet_NaN();
  return q < q_counts.size() ? double(q_counts[q]) / double(pairs) : 0.0;
}

double CnaCutoff::delta() const {
  const double den = p(2) * p(4);
  if (!(den > 0)) return std::numeric_limits<double>::quiet_NaN();
  return p(3) * p(5) / den;
}

namespace {

constexpr std::size_t kMaxCutoffs = 64;

// The neighbour graph at the largest cutoff, in the grid's rank (cell) order, as forward lists: the
// neighbours s > r of rank r are next[start[r] .. start[r+1]), increasing. With several cutoffs, level[e]
// is the index, among the cutoffs in increasing order, of the smallest cutoff that contains pair e.
struct ForwardGraph {
  std::vector<std::uint32_t> start;
  std::vector<std::uint32_t> next;
  std::vector<std::uint8_t> level;  // empty with one cutoff
  double min_distance2 = std::numeric_limits<double>::infinity();
};

ForwardGraph neighbour_graph(const CellGrid& grid, const std::vector<double>& sorted_cutoffs, double volume) {
  const std::size_t n = grid.size();
  const std::size_t m = sorted_cutoffs.size();
  double c2[kMaxCutoffs];
  for (std::size_t l = 0; l < m; ++l) c2[l] = sorted_cutoffs[l] * sorted_cutoffs[l];
  ForwardGraph g;
  g.start = huge_vector<std::uint32_t>(n + 1);
  // Room for 1.3 times the pairs of uniform points at this density (packings have about as many), so
  // that the lists are rarely reallocated.
  const double cmax = sorted_cutoffs.back();
  const double expected = 0.5 * double(n) * double(n) / volume * (4.0 / 3.0) * M_PI * cmax * cmax * cmax;
  const std::size_t room = std::size_t(std::min(1.3 * expected, 64.0 * double(n))) + 16;
  reserve_huge(g.next, room);
  if (m > 1) reserve_huge(g.level, room);
  std::uint32_t row = 0;
  g.start[0] = 0;
  auto close_rows = [&](std::uint32_t upto) {
    if (g.next.size() >= std::size_t(UINT32_MAX)) throw Error("too many neighbour pairs (2^32 or more)");
    while (row < upto) g.start[++row] = std::uint32_t(g.next.size());
  };
  grid.for_each_forward_pair(cmax, [&](std::uint32_t r, std::uint32_t s, const Vec3& d) {
    if (row < r) close_rows(r);
    const double d2 = d.squaredNorm();
    g.min_distance2 = std::min(g.min_distance2, d2);
    g.next.push_back(s);
    if (m > 1) {
      std::uint8_t l = 0;
      while (d2 >= c2[l]) ++l;  // ends at m - 1: the grid compared d2 with the same cmax * cmax
      g.level.push_back(l);
    }
  });
  close_rows(std::uint32_t(n));
  return g;
}

// In a periodic box smaller than three cutoffs, the three sides of an index triangle r, s, t can be minimum
// images that do not close (t near r through one image, near s through another): not a geometric triangle.
bool closes(const Points& xs, double L, std::uint32_t r, std::uint32_t s, std::uint32_t t) {
  const Vec3 rs = min_image(xs[s] - xs[r], L), st = min_image(xs[t] - xs[s], L), rt = min_image(xs[t] - xs[r], L);
  return (rs + st - rt).squaredNorm() < 0.25 * L * L;  // otherwise it is off by a lattice vector, |.| >= L
}

// Counts, for each pair e and each level l, the triangles on e present from level l on: cnt[e * m + l].
// Each triangle r < s < t is found once, from its side (r, s), by merging the lists of r (after s) and s.
template <bool kCheckImages>
void count_triangles(const ForwardGraph& g, std::size_t m, const Points& xs, double L, std::uint16_t* cnt) {
  const std::uint32_t* next = g.next.data();
  const std::uint8_t* level = g.level.data();
  const std::uint32_t* start = g.start.data();
  const std::size_t n = g.start.size() - 1;
  for (std::uint32_t r = 0; r < n; ++r) {
    const std::uint32_t er = start[r + 1];
    for (std::uint32_t e = start[r]; e < er; ++e) {
      const std::uint32_t s = next[e];
      std::uint32_t i = e + 1, j = start[s];
      const std::uint32_t es = start[s + 1];
      // Branch-free where the images need no check: whether a step finds a common neighbour is
      // unpredictable, so its outcome is added (0 or 1), not tested.
      if (!kCheckImages && m == 1) {
        std::uint16_t on_e = 0;
        while (i < er && j < es) {
          const std::uint32_t a = next[i], b = next[j];
          const std::uint16_t hit = a == b;
          on_e += hit, cnt[i] += hit, cnt[j] += hit;
          i += a <= b;
          j += b <= a;
        }
        cnt[e] += on_e;
        continue;
      }
      if (!kCheckImages) {
        const std::size_t le = level[e];
        while (i < er && j < es) {
          const std::uint32_t a = next[i], b = next[j];
          const std::uint16_t hit = a == b;
          const std::size_t l = std::max({le, std::size_t(level[i]), std::size_t(level[j])});
          cnt[std::size_t(e) * m + l] += hit, cnt[std::size_t(i) * m + l] += hit, cnt[std::size_t(j) * m + l] += hit;
          i += a <= b;
          j += b <= a;
        }
        continue;
      }
      while (i < er && j < es) {
        const std::uint32_t a = next[i], b = next[j];
        if (a == b && closes(xs, L, r, s, a)) {
          if (m == 1) {
            ++cnt[e], ++cnt[i], ++cnt[j];
          } else {
            const std::size_t l = std::max({level[e], level[i], level[j]});
            ++cnt[std::size_t(e) * m + l], ++cnt[std::size_t(i) * m + l], ++cnt[std::size_t(j) * m + l];
          }
        }
        i += a <= b;
        j += b <= a;
      }
    }
  }
}

// Everything both analyses need: the grid (for its rank order), the graph at the largest cutoff, and the
// triangle counts of each pair and level.
struct Triangles {
  CellGrid grid;
  ForwardGraph graph;
  std::vector<std::uint16_t> cnt;
};

void check_cutoff(double c) {
  if (!(std::isfinite(c) && c > 0)) throw Error("cutoff must be positive and finite, got " + shortest_decimal(c));
}

Triangles count_all(const Packing& p, const std::vector<double>& sorted_cutoffs) {
  const double cmax = sorted_cutoffs.back();
  const std::size_t n = p.size();
  double volume;
  if (p.box) {
    const double L = *p.box;
    if (!(L > 2 * cmax))
      throw Error("the periodic box (side " + shortest_decimal(L) +
                  " d) must be larger than twice the largest cutoff (" + shortest_decimal(cmax) + " d)");
    volume = L * L * L;
  } else {
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const auto& x : p.positions) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
    volume = n > 0 ? std::max((hi - lo).prod(), 1e-300) : 1.0;
  }
  Triangles t{CellGrid(p.positions, p.box, cmax, std::max<std::size_t>(2 * n, 27)), {}, {}};
  t.graph = neighbour_graph(t.grid, sorted_cutoffs, volume);
  const std::size_t m = sorted_cutoffs.size(), edges = t.graph.next.size();
  // q of a pair is below the degree of its grains: 16-bit counters hold it if every degree does. All of a
  // grain's neighbours lie in its own cell and the 26 around it, which bounds the degree without counting.
  if (27 * t.grid.max_cell_occupancy() > 65536) {
    std::vector<std::uint32_t> degree(n, 0);
    for (std::uint32_t r = 0; r < n; ++r) {
      degree[r] += t.graph.start[r + 1] - t.graph.start[r];
      for (std::uint32_t e = t.graph.start[r]; e < t.graph.start[r + 1]; ++e) ++degree[t.graph.next[e]];
    }
    if (*std::max_element(degree.begin(), degree.end()) > 65536)
      throw Error("cutoff " + shortest_decimal(cmax) + " d is too large: a grain has more than 65536 neighbours");
  }
  t.cnt = huge_vector<std::uint16_t>(edges * m, 0);
  if (p.box && *p.box < 3 * cmax) count_triangles<true>(t.graph, m, t.grid.sorted_positions(), *p.box, t.cnt.data());
  else count_triangles<false>(t.graph, m, t.grid.sorted_positions(), 0.0, t.cnt.data());
  return t;
}

}  // namespace

CnaResult common_neighbours(const Packing& p, const std::vector<double>& cutoffs, double margin) {
  if (cutoffs.empty()) throw Error("no cutoff given");
  if (cutoffs.size() > kMaxCutoffs) throw Error("at most " + std::to_string(kMaxCutoffs) + " cutoffs at once");
  for (double c : cutoffs) check_cutoff(c);
  std::vector<double> sorted = cutoffs;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t l = 1; l < sorted.size(); ++l)
    if (sorted[l] == sorted[l - 1]) throw Error("cutoff " + shortest_decimal(sorted[l]) + " is given twice");
  const std::size_t n = p.size(), m = sorted.size();

  // Which grains count, by index; checked before the (longer) search.
  std::vector<bool> counted(n, true);
  if (!p.box) {
    if (!(std::isfinite(margin) && margin >= 0))
      throw Error("margin must be non-negative and finite, got " + shortest_decimal(margin));
    counted = interior_mask(p.positions, margin);
    if (std::none_of(counted.begin(), counted.end(), [](bool b) { return b; }))
      throw Error("no grain lies at least " + shortest_decimal(margin) + " d inside the sample's convex hull");
  }

  const Triangles t = count_all(p, sorted);
  const ForwardGraph& g = t.graph;
  std::vector<std::uint8_t> counted_rank = huge_vector<std::uint8_t>(n);
  for (std::size_t r = 0; r < n; ++r) counted_rank[r] = counted[t.grid.sorted_index()[r]];

  // Per level: q histogram of counted pairs that first appear at that level or earlier, and neighbours of
  // counted grains among pairs that first appear at exactly that level.
  std::vector<std::vector<std::int64_t>> hist(m);
  std::vector<std::int64_t> incident(m, 0);
  const std::uint16_t* cnt = t.cnt.data();
  auto tally = [](std::vector<std::int64_t>& h, std::size_t q) {
    if (q >= h.size()) h.resize(q + 1, 0);
    ++h[q];
  };
  for (std::uint32_t r = 0; r < n; ++r)
    for (std::uint32_t e = g.start[r]; e < g.start[r + 1]; ++e) {
      const std::uint32_t s = g.next[e];
      const int w = counted_rank[r] + counted_rank[s];
      if (m == 1) {
        incident[0] += w;
        if (w == 2) tally(hist[0], cnt[e]);
        continue;
      }
      const std::size_t lv = g.level[e];
      incident[lv] += w;
      if (w != 2) continue;
      std::size_t q = 0;
      for (std::size_t l = 0; l < m; ++l) {
        q += cnt[std::size_t(e) * m + l];
        if (l >= lv) tally(hist[l], q);
      }
    }

  CnaResult out;
  out.periodic = p.periodic();
  out.margin = p.box ? std::numeric_limits<double>::quiet_NaN() : margin;
  out.grains = n;
  out.counted_grains = std::size_t(std::count(counted.begin(), counted.end(), true));
  out.min_distance = g.next.empty() ? closest_pair(p.positions, p.box).distance : std::sqrt(g.min_distance2);
  std::vector<CnaCutoff> by_level(m);
  std::int64_t incident_sum = 0;
  for (std::size_t l = 0; l < m; ++l) {
    CnaCutoff& c = by_level[l];
    c.cutoff = sorted[l];
    c.q_counts = hist[l];
    for (auto k : c.q_counts) c.pairs += k;
    incident_sum += incident[l];
    c.mean_neighbours = double(incident_sum) / double(out.counted_grains);
  }
  for (double c : cutoffs)
    out.cutoffs.push_back(by_level[std::size_t(std::lower_bound(sorted.begin(), sorted.end(), c) - sorted.begin())]);
  return out;
}

double crystalline_fraction(const Packing& p, double cutoff) {
  check_cutoff(cutoff);
  const std::size_t n = p.size();
  if (n == 0) return 0.0;
  const Triangles t = count_all(p, {cutoff});
  const ForwardGraph& g = t.graph;
  std::vector<std::uint32_t> degree(n, 0);
  std::vector<std::uint8_t> other(n, 0);  // some pair of the grain has q != 4
  for (std::uint32_t r = 0; r < n; ++r)
    for (std::uint32_t e = g.start[r]; e < g.start[r + 1]; ++e) {
      const std::uint32_t s = g.next[e];
      ++degree[r], ++degree[s];
      if (t.cnt[e] != 4) other[r] = other[s] = 1;
    }
  std::size_t crystalline = 0;
  for (std::size_t r = 0; r < n; ++r) crystalline += degree[r] == 12 && !other[r];
  return double(crystalline) / double(n);
}

}  // namespace granpack
