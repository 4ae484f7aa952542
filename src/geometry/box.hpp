// Periodic cube geometry: wrapping into [0, L) and the minimum-image displacement. Every stage that looks
// across the periodic boundary goes through these two functions.
#pragma once
#include <cmath>

#include "geometry/vec3.hpp"

namespace granpack {

// x wrapped into [0, L) per coordinate (exactly L is mapped to 0).
inline double wrap_coordinate(double x, double L) {
  double y = x - L * std::floor(x / L);
  if (y >= L) y -= L;  // x slightly below a multiple of L can round up to L
  if (y < 0) y = 0;
  return y;
}

inline Vec3 wrap(const Vec3& x, double L) {
  return {wrap_coordinate(x[0], L), wrap_coordinate(x[1], L), wrap_coordinate(x[2], L)};
}

// The displacement d (e.g. x_j - x_i) replaced by its nearest periodic image.
inline Vec3 min_image(Vec3 d, double L) {
  for (int k = 0; k < 3; ++k) d[k] -= L * std::nearbyint(d[k] / L);
  return d;
}

}  // namespace granpack
