// The modified Jodrey-Tory generator: dense random packings of equal spheres in a periodic cube, from random
// loose (fast contraction) to above random close packing, where crystallites form (slow contraction).
//
// Jodrey & Tory (1985), modified as in Anikeenko, Medvedev & Aste (2008):
//  1. N uniform random centres in a cube of side L; the outer (nominal) diameter d_out starts where the
//     nominal packing fraction N pi d_out^3 / (6 L^3) equals the initial fraction PHI0; the inner diameter
//     d_in is the current smallest pair distance (so phi_in <= phi_out).
//  2. Each sweep pushes every pair closer than d_out apart towards d_out, all pairs at once
//     (overlap_removal.hpp), then shrinks d_out by the JT schedule (contraction_schedule.hpp) with rate C.
//  3. Stop when no pair is closer than d_out (d_in >= d_out), and rescale so that the closest pair is at 1.
//  4. Report the crystalline fraction of the packing (analyze/cna.hpp).
//
// One addition: the contraction starts once the pushes alone stop making progress, when d_in has not reached
// a new maximum for kJtPatience sweeps in a row (d_in, a minimum over all pairs, jitters from sweep to sweep
// even while it rises). Until then the sweeps only relax the overlaps at PHI0. If they remove every overlap
// first, PHI0 was below the density this contraction would have reached: the packing keeps PHI0's density
// (phi >= PHI0, since d_out never moved), `contracted` is false, and the caller should warn. In a run
// started above that density d_in stalls within tens of sweeps, against thousands of contracting sweeps at
// the useful rates (docs/decisions.md, "Jodrey-Tory"); the schedule is JT's from then on.
#pragma once
#include <cstdint>
#include <functional>

#include "io/packing.hpp"

namespace granpack {

// The rate that reaches phi >= 0.646 at N = 10^4 (docs/decisions.md, "Jodrey-Tory").
constexpr double kJtDefaultContraction = 5e-6;
// Near the FCC density pi/sqrt(18) = 0.7405, above what any random packing reaches: by default every run
// contracts.
constexpr double kJtDefaultInitialFraction = 0.74;
// Sweeps without a new maximum of d_in after which the relaxation counts as stalled and contraction begins.
constexpr long kJtPatience = 10;
// Verlet skin, in initial outer diameters.
constexpr double kJtSkin = 0.5;

struct JtParameters {
  std::size_t n = 0;
  std::uint64_t seed = 0;
  double contraction = kJtDefaultContraction;            // C, 0 < C < 1
  double initial_fraction = kJtDefaultInitialFraction;   // PHI0, 0 < PHI0 <= 1
  long max_sweeps = 0;  // stop after this many sweeps (0: no cap), the packing rescaled as it stands
};

// What an observer sees after each sweep (for progress reports).
struct JtStatus {
  long sweep;
  double phi_out, phi_in;   // nominal and actual packing fractions
  std::size_t pushed;       // pairs pushed apart in the sweep
  bool contracting;
};

struct JtResult {
  Packing packing;   // d = 1, periodic; provenance and summary filled in
  long sweeps = 0;
  double packing_fraction = 0;
  double min_distance = 0;  // closest pair of the stored packing, d (>= 1 - 1e-12)
  // Grains whose 12 neighbours within 1.255 d all share q = 4 common neighbours with them (FCC/HCP-like),
  // from analyze/cna.hpp; NaN when the box is too narrow for that cutoff (N below ~20).
  double crystalline_fraction = 0;
  bool contracted = true;
  bool sweep_limit = false;  // stopped by max_sweeps with overlaps left (rescaled away: less dense)
  std::size_t list_builds = 0;
};

// Throws UsageError for n < 2, C outside (0, 1), PHI0 outside (0, 1], or a box too narrow for the periodic
// images (side below 2.1 d_out: fewer than 14 spheres at PHI0 = 0.74).
JtResult generate_jt(const JtParameters& params, const std::function<void(const JtStatus&)>& observe = {});

}  // namespace granpack
