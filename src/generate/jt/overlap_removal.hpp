// One sweep of the modified Jodrey-Tory algorithm: every pair closer than the outer diameter is pushed
// apart, symmetrically along its axis, to exactly the outer diameter.
//
// The original algorithm (Jodrey & Tory 1985) moves only the closest pair per step; the modified one
// (Anikeenko, Medvedev & Aste 2008) moves all overlapping pairs. Here the moves are combined Gauss-Seidel
// fashion: the sweep visits the pairs of the Verlet list in its fixed order and pushes each pair that is
// closer than the diameter at the moment of the visit, from the current positions (already moved by the
// pairs before it). Each move is a projection that leaves its pair at exactly the diameter, so a sphere with
// many overlaps cannot overshoot the way summed (Jacobi) displacements do, and an overlap created early in
// the sweep is removed later in the same sweep. The order is that of the list, fixed by the positions at
// its build: same input, same result.
//
// min_distance is the smallest distance the sweep met (each pair measured just before its own push). When
// no pair was pushed no point moved, so it is then the exact smallest distance of the listed pairs.
#pragma once
#include <cstddef>

#include "geometry/verlet_list.hpp"

namespace granpack {

struct SweepResult {
  std::size_t pushed = 0;  // pairs closer than the diameter when visited
  double min_distance = 0; // smallest distance met; +inf if the list is empty
};

// Points may leave [0, L): the list's fixed images keep the separations right until the next build.
SweepResult push_apart_sweep(const VerletList& list, double diameter, Points& x);

}  // namespace granpack
