// One sweep of the modified Jodrey-Tory algorithm: every pair closer than the outer diameter is pushed
// apart, symmetrically along its axis, by what would bring it to the outer diameter.
//
// The original algorithm (Jodrey & Tory 1985) moves only the closest pair per step; the modified one
// (Anikeenko, Medvedev & Aste 2008) moves all overlapping pairs. Here they move simultaneously (Jacobi):
// every pair is measured in the configuration at the start of the sweep, each sphere's displacements from
// all its overlapping pairs are summed, and the sums are applied at the end. An isolated pair ends at
// the outer diameter; a sphere with several overlaps moves by the sum of its pushes, and overshoots: above
// jamming the pack oscillates from sweep to sweep, a stirring that lets it settle denser. The result
// depends on the visiting order only through the rounding of the sums, and the smallest distance the sweep
// measures is the exact inner diameter of the configuration it started from. Against pushing pairs one
// after another (Gauss-Seidel) it gives denser packings and is faster, because no push waits for the one
// before it (docs/decisions.md, "Jodrey-Tory").
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "geometry/verlet_list.hpp"

namespace granpack {

// Pushes aim at diameter * (1 + kPushMargin): aiming at the diameter itself, rounding (~1e-15 relative)
// leaves half the pushed pairs a hair inside it, to be pushed by nothing again at every later sweep.
constexpr double kPushMargin = 1e-12;

struct SweepResult {
  std::size_t pushed = 0;   // pairs closer than the diameter
  double min_distance = 0;  // smallest distance among the listed pairs before the sweep; +inf if none
};

class OverlapRemoval {
 public:
  // One sweep over the pairs of `list` (which must cover every pair closer than `diameter`). Points may
  // leave [0, L): the list's fixed images keep the separations right until the next build. If no pair is
  // closer than `diameter`, nothing moves.
  SweepResult sweep(const VerletList& list, double diameter, Points& x);

 private:
  Points moves_;  // per-sphere sums of the pushes
  // One row's overlapping pairs: separation, squared distance, partner (scratch, kept to reuse its memory).
  Points separation_;
  std::vector<double> distance2_;
  std::vector<std::uint32_t> partner_;
};

}  // namespace granpack
