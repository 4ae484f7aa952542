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
//
// Most listed pairs are far from touching (the Verlet list reaches d_out + 0.5), so a sweep that measures every
// pair collects those closer than d_out + kNearSkin into a near list, in the list's order, and the next sweeps
// measure only those until some point has moved more than about half of kNearSkin. The near list is a
// subsequence of the list that holds every pair closer than the diameter, so each sphere's pushes are summed
// in the same order as over the whole list: the same bits, fewer pairs.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "geometry/verlet_list.hpp"

namespace granpack {

// Pushes aim at diameter * (1 + kPushMargin): aiming at the diameter itself, rounding (~1e-15 relative)
// leaves half the pushed pairs a hair inside it, to be pushed by nothing again at every later sweep.
constexpr double kPushMargin = 1e-12;

// Extra reach of the near list beyond the diameter, in initial outer diameters: the fastest of 0.1, 0.25, 0.4
// at N = 2000 (a wider list measures more pairs, a narrower one is collected more often).
constexpr double kNearSkin = 0.25;

struct SweepResult {
  std::size_t pushed = 0;   // pairs closer than the diameter
  // Smallest distance among the pairs measured, before the sweep: the smallest of all pairs when pushed > 0
  // (that pair is closer than the diameter, so it is measured); otherwise at least the diameter, or +inf.
  double min_distance = 0;
};

class OverlapRemoval {
 public:
  // One sweep over the pairs of `list` (which must cover every pair closer than `diameter`). Points may
  // leave [0, L): the list's fixed images keep the separations right until the next build. If no pair is
  // closer than `diameter`, nothing moves.
  SweepResult sweep(const VerletList& list, double diameter, Points& x);

  std::size_t near_sweeps() const { return near_sweeps_; }  // sweeps that measured only the near list

 private:
  Points moves_;  // per-sphere sums of the pushes
  // The near list (rows and entries like the Verlet list's), the points when it was collected, its reach,
  // the build of the Verlet list it came from, and the largest squared move of a point since then.
  std::vector<std::uint32_t> near_rows_, near_entries_;
  Points near_reference_;
  double near_cutoff_ = 0;
  std::size_t near_list_build_ = std::size_t(-1);
  double near_moved2_ = 0;
  std::size_t near_sweeps_ = 0;
  int near_served_ = 0, near_backoff_ = 0, near_wait_ = 0;  // sweeps the current list served; collection backoff
  // One row's overlapping pairs: separation, squared distance, partner (scratch, kept to reuse its memory).
  Points separation_;
  std::vector<double> distance2_;
  std::vector<std::uint32_t> partner_;
};

}  // namespace granpack
