// When two hard spheres whose contact distance grows touch: the kinematic core of the Lubachevsky-Stillinger
// (LS) generator. Free flight is a straight line and the contact distance grows linearly, so contact is a root
// of a quadratic; the root must be taken in the form that does not cancel, because near jamming the gaps are
// ~1e-12 d and the naive formula loses every digit of them.
//
// With relative position x (i minus the image of j), relative velocity v, contact distance sigma growing at
// sigma_rate (= 2G for two radii growing at G):
//   f(tau) = |x + v tau|^2 - (sigma + sigma_rate tau)^2 = a tau^2 + 2 b tau + c,
//   a = v.v - sigma_rate^2,  b = x.v - sigma sigma_rate,  c = x.x - sigma^2.
// The collision is the first root where f goes from + to -: the pair closes faster than the contact grows.
#pragma once
#include <cmath>
#include <limits>

namespace granpack::ls {

constexpr double kNever = std::numeric_limits<double>::infinity();

// The first contact time tau >= 0 from the coefficients above, or kNever.
//  - c <= 0 (touching, or overlapping by round-off) and closing (b < 0): collide now (tau = 0). This is the
//    recovery from round-off at jamming: a pair found inside contact and still closing is resolved at once
//    instead of being allowed to sink deeper. A pair found inside contact and opening (b >= 0) can only open
//    further, so it is left alone: a < 0 would mean |v| < sigma_rate, and then x.v >= sigma sigma_rate forces
//    |x| > sigma, i.e. c > 0; so c <= 0 and b >= 0 give a >= 0, and f only grows.
//  - b < 0: closing; contact at tau = c / (sqrt(b^2 - ac) - b) when the discriminant allows (never cancels).
//  - b >= 0, a < 0: opening, but the contact distance grows faster than the pair separates, so it catches
//    up: tau = (b + sqrt(b^2 - ac)) / (-a) (no cancellation either: b >= 0).
inline double first_contact_time(double a, double b, double c) {
  if (c <= 0.0) return b < 0.0 ? 0.0 : kNever;
  if (b < 0.0) {
    const double disc = b * b - a * c;
    if (disc < 0.0) return kNever;  // a > 0 here: the closest approach stays outside contact
    return c / (std::sqrt(disc) - b);
  }
  if (a < 0.0) return (b + std::sqrt(b * b - a * c)) / (-a);
  return kNever;
}

// a, b, c from the raw relative state (x, v as 3-vectors of doubles).
struct ContactCoefficients {
  double a, b, c;
};
inline ContactCoefficients contact_coefficients(const double x[3], const double v[3], double sigma,
                                                double sigma_rate) {
  return {v[0] * v[0] + v[1] * v[1] + v[2] * v[2] - sigma_rate * sigma_rate,
          x[0] * v[0] + x[1] * v[1] + x[2] * v[2] - sigma * sigma_rate,
          x[0] * x[0] + x[1] * x[1] + x[2] * x[2] - sigma * sigma};
}

// The contact time from the raw relative state.
inline double contact_time(const double x[3], const double v[3], double sigma, double sigma_rate) {
  const ContactCoefficients k = contact_coefficients(x, v, sigma, sigma_rate);
  return first_contact_time(k.a, k.b, k.c);
}

// True when the contact time of a closing pair (b < 0, a > 0, c > 0) is certainly not below `limit`, without
// the square root: the root c / (sqrt(b^2 - ac) - b) exceeds c / (2|b|) when ac > 0. It only strengthens as
// `limit` falls. Written with & so that it compiles without branches (candidate_screen.hpp relies on it).
inline bool cannot_beat(double a, double b, double c, double limit) {
  return (a > 0.0) & (c > 0.0) & (b < 0.0) & (c >= -2.0 * b * limit);
}

}  // namespace granpack::ls
