// The LS engine's neighbour lists (bounding spheres; used near jamming, where every sphere rattles in a cage
// of the same ~10 neighbours while the 27 cells hold ~40 candidates). Each particle owns a bounding sphere
// that contains its core until its exit event; its list holds the particles whose bounding spheres overlap its
// own, the only ones that can touch it before one of the two exits. Lists are symmetric (a pair is linked and
// unlinked in both) and exact: they are rebuilt at exits from the 27 cells, and the skin rho - r is capped at
// (w - 2r)/3 (w: cell width) at every rebuild, which keeps every overlapping sphere within the 27 cells. This
// file holds the sphere geometry and the list store; the engine fills the lists from its cells.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "geometry/periodic_image.hpp"
#include "util/huge_pages.hpp"

namespace granpack::ls {

struct BoundingSphere {
  double c[3];  // centre, in the frame of the particle's position
  double rho;   // radius (box units)
};

// True when two bounding spheres overlap (nearest image; a 1e-12 margin keeps a touching pair listed).
inline bool spheres_overlap(const BoundingSphere& a, const BoundingSphere& b) {
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double d = nearest_image(a.c[k] - b.c[k]);
    d2 += d * d;
  }
  const double reach = (a.rho + b.rho) * (1.0 + 1e-12);
  return d2 < reach * reach;
}

// The time from now until a core (centre x, velocity v, radius r growing at g) leaves its sphere s, made a
// hair early (an early rebuild is harmless, a late one is not); 0 if it is at the boundary already. With
// D = x - c and M = rho - r, the core is out when |D + v tau| = M - g tau, a quadratic with f(0) <= 0.
inline double exit_delay(const double x[3], const double v[3], double r, double g, const BoundingSphere& s) {
  const double d[3] = {x[0] - s.c[0], x[1] - s.c[1], x[2] - s.c[2]};
  const double m = s.rho - r;
  const double a = v[0] * v[0] + v[1] * v[1] + v[2] * v[2] - g * g;
  const double q = d[0] * v[0] + d[1] * v[1] + d[2] * v[2] + m * g;
  const double c = d[0] * d[0] + d[1] * d[1] + d[2] * d[2] - m * m;
  if (!(m > 0) || c >= 0) return 0.0;
  double tau;
  if (q > 0) tau = -c / (q + std::sqrt(std::max(0.0, q * q - a * c)));
  else if (a > 0) tau = (std::sqrt(q * q - a * c) - q) / a;
  else tau = g > 0 ? m / g : std::numeric_limits<double>::infinity();
  if (g > 0 && tau > m / g) tau = m / g;  // the skin is used up by growth alone by then
  return tau * (1.0 - 1e-9);
}

// False only if the core certainly stays inside s for the next tau, without a square root: f(t) =
// |D + v t|^2 - (M - g t)^2 is negative at 0, and if it is convex (|v| >= g) and still clearly negative at tau
// with margin left, it is negative on all of [0, tau]. True means "maybe": exit_delay decides.
inline bool exit_within(const double x[3], const double v[3], double r, double g, const BoundingSphere& s,
                        double tau) {
  const double a = v[0] * v[0] + v[1] * v[1] + v[2] * v[2] - g * g;
  const double left = s.rho - r - g * tau;
  if (!(a >= 0) || !(left > 0)) return true;
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double d = x[k] - s.c[k] + v[k] * tau;
    d2 += d * d;
  }
  return !(d2 < left * left * (1.0 - 1e-9));
}

class NeighbourLists {
 public:
  // n empty lists.
  void assign(std::size_t n);
  // Particle i's neighbours: count(i) of them from members(i).
  std::uint32_t count(std::uint32_t i) const { return of(i)[0]; }
  const std::uint32_t* members(std::uint32_t i) const { return of(i) + 1; }
  void prefetch(std::uint32_t i) const { __builtin_prefetch(of(i)); }

  // Lists i and j as neighbours of each other.
  void link(std::uint32_t i, std::uint32_t j) {
    add(i, j);
    add(j, i);
  }
  // Removes i from its neighbours' lists and empties its own.
  void unlink_all(std::uint32_t i);
  // After a renumbering of the particles (new index k was old index order[k]).
  void renumber(const std::vector<std::uint32_t>& order);

 private:
  // Particle i's list: of(i)[0] = count, then the neighbours; stride_ words per particle, a multiple of one
  // cache line (16 words), so a list of up to 15 neighbours is a single line. Every word past a count is a
  // zero or a former neighbour, an index below n: the engine prefetches the first eight entries whatever the
  // count, so keep it so (fresh lines are zeroed, removals leave the old last entry behind).
  struct alignas(64) Line {
    std::uint32_t word[16];
  };
  std::uint32_t* of(std::uint32_t i) { return lines_[0].word + std::size_t(i) * stride_; }
  const std::uint32_t* of(std::uint32_t i) const { return lines_[0].word + std::size_t(i) * stride_; }
  void add(std::uint32_t i, std::uint32_t j) {
    if (of(i)[0] == stride_ - 1) grow();
    std::uint32_t* l = of(i);
    l[++l[0]] = j;
  }
  void remove(std::uint32_t i, std::uint32_t j);
  void grow();  // doubles every list's room

  std::size_t n_ = 0;
  std::uint32_t stride_ = 16;
  HugePageVector<Line> lines_;
};

}  // namespace granpack::ls
