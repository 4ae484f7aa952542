// Common-neighbour analysis (Clarke & Jonsson 1993; Aste & Di Matteo): two grains are neighbours when their
// centres are closer than a cutoff; for each neighbour pair, q is the number of grains that are neighbours
// of both. The distribution p(q) over pairs, and Delta = p(3)p(5) / (p(2)p(4)), tell crystalline order
// (FCC and HCP: every pair has q = 4) from disorder (q = 3 and 5, impossible in close-packed crystals).
//
// One neighbour search at the largest cutoff serves every cutoff: each pair remembers the smallest cutoff
// that contains it, each triangle of neighbours (found once, as a triangle r < s < t in the grid's cell
// order) is present from the largest cutoff among its three sides on, and adds one to the q of each side.
//
// Bounded samples: a pair counts only if both grains lie at least `margin` inside the convex hull of the
// centres (their neighbourhoods are then complete); their common neighbours may be any grains.
#pragma once
#include <cstdint>
#include <vector>

#include "io/packing.hpp"

namespace granpack {

constexpr double kCnaDefaultCutoff = 1.255;  // d; Hales' "near" distance, as in the paper
constexpr double kCnaDefaultMargin = 2.0;    // d; as for Voronoi cells

// The statistics at one cutoff.
struct CnaCutoff {
  double cutoff = 0;                   // d
  std::int64_t pairs = 0;              // neighbour pairs counted (both grains counted)
  std::vector<std::int64_t> q_counts;  // pairs with q = 0, 1, ..., qmax common neighbours (qmax = size - 1)
  double mean_neighbours = 0;          // neighbours (any grain) per counted grain

  double p(std::size_t q) const;  // q_counts[q] / pairs (0 beyond qmax; NaN without pairs)
  double delta() const;           // p(3)p(5) / (p(2)p(4)); NaN when p(2)p(4) = 0
};

struct CnaResult {
  std::vector<CnaCutoff> cutoffs;  // in the order asked for
  bool periodic = false;
  double margin = 0;               // d, bounded samples; NaN when periodic
  std::size_t grains = 0;          // grains in the packing
  std::size_t counted_grains = 0;  // all of them (periodic) or the interior ones (bounded)
  double min_distance = 0;         // smallest centre distance over all pairs of grains (d)
};

// The common-neighbour statistics of p at each cutoff (d; each > 0 and finite, no repeats). Periodic: every
// grain counts; the box side must exceed twice the largest cutoff. Bounded: grains at least `margin` (d)
// inside the convex hull count. Throws Error (one line) for bad cutoffs, a box too small, a bad margin, a
// bounded sample with no interior grain, or a grain with 65536 or more neighbours.
CnaResult common_neighbours(const Packing& p, const std::vector<double>& cutoffs, double margin = kCnaDefaultMargin);

// The fraction of all grains that have exactly 12 neighbours within `cutoff` and share q = 4 common neighbours
// with each of them: the FCC/HCP-like (close-packed crystalline) grains. In a bounded sample the grains near
// the boundary lack neighbours, so they count as not crystalline.
double crystalline_fraction(const Packing& p, double cutoff = kCnaDefaultCutoff);

}  // namespace granpack
