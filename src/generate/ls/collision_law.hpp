// The LS collision law (Donev, Torquato & Stillinger 2005; the Skoge et al. 2006 code): at contact the two
// equal masses exchange the normal components of their velocities and receive a growth kick of 2G each along
// the normal, so that afterwards the centres separate at u + 4G (u = approach speed before), faster than the
// contact distance grows (2G). Tangential components are unchanged, momentum is conserved exactly (equal and
// opposite changes), and the kinetic energy changes only through the kick: dK = 2G (u + 2G), zero at G = 0.
//
// The collision virial that gives the pressure is u * distance: the normal momentum exchanged per particle
// without the kick (the 2006 code's "xmomentum"; at G = 0 it is the textbook hard-sphere virial).
//
// Round-off guard. A collision is only ever processed for a pair that was predicted to be closing in the
// growth-adjusted sense. If, at processing time, the pair is found already separating faster than its
// contact grows (w >= 2G sigma/|x|: possible only at the 1e-16 level), nothing is done (a "spurious" contact,
// no virial). If the exchanged velocities would still not open the pair (possible only when w is within 1e-16
// of 2G), the separation speed is raised to twice the growth-adjusted threshold. Either way the pair is
// guaranteed to open, so it can never be predicted again at the same instant: no infinite collision loop.
// Both are counted as recoveries.
#pragma once

namespace granpack::ls {

struct CollisionOutcome {
  double impulse;  // velocity change of i along n (j gets minus this): (w' - w) / 2
  double virial;   // normal momentum exchanged without the kick: u = -w for a normal collision
  bool recovered;  // the round-off guard acted
};

// w: normal relative velocity (v_i - v_j).n before, positive when separating (n points from j to i).
// distance: |x_i - x_j|; sigma: contact distance; growth_rate: G (each radius grows at G).
inline CollisionOutcome collision_outcome(double w, double distance, double sigma, double growth_rate) {
  const double opening = 2.0 * growth_rate * (sigma / distance);  // separation speed at which the gap holds
  if (w >= opening) return {0.0, 0.0, true};
  const double w_after = 4.0 * growth_rate - w;
  if (w_after <= opening && growth_rate > 0.0) {
    const double impulse = 0.5 * (2.0 * opening - w);
    return {impulse, impulse - 2.0 * growth_rate, true};
  }
  return {0.5 * (w_after - w), -w, false};
}

}  // namespace granpack::ls
