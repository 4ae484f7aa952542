// The numbers `granpack voronoi` reports for a tessellation: k-gamma statistics of the cells that count,
// the local packing fraction, and the bookkeeping (flagged grains, overlaps), as the ordered attributes that
// go both into V.h5's /summary and into --json. Units: volumes in d^3, lengths in d.
#pragma once
#include "analyze/kgamma.hpp"
#include "analyze/voronoi.hpp"
#include "io/attributes.hpp"

namespace granpack {

struct VoronoiSummary {
  std::size_t grains = 0;   // all grains of the packing
  std::size_t cells = 0;    // grains with a cell (all, when periodic)
  double vmin = kVoronoiVmin;
  KGammaFit fit;            // of the cells' volumes
  double volume_sum = 0;    // sum of the cells' volumes, d^3
  double packing_fraction = 0;  // cells (pi/6) / volume_sum (local; global when periodic)
  // Entropy per grain in units of k_B, S = k [1 + ln(chi / Lambda^3)] (Aste & Di Matteo), with the constant
  // Lambda = d; NaN where k is undefined.
  double entropy_moment = 0, entropy_mle = 0;
  double min_distance = 0;  // closest pair of grains, d (below 1: overlaps)
};

VoronoiSummary summarize_voronoi(const VoronoiCells& cells);

// cells mean_volume sigma_v k_moment k_mle chi_moment chi_mle ks_distance packing_fraction volume_sum
// cells_below_vmin, then ks_fit k_mle_stderr entropy_moment entropy_mle vmin grains flagged min_distance.
// Undefined numbers are NaN (null in JSON).
Attributes summary_attributes(const VoronoiSummary& s);

}  // namespace granpack
