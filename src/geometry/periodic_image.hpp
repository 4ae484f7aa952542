// The periodic images of the unit box that an event-driven neighbour search needs: the 27 boxes around it,
// named by a code 0..26, the nearest image of a coordinate difference, and the wrap of a cell coordinate that
// steps across the boundary. (geometry/box.hpp does the same jobs for a box of any side, without codes.)
#pragma once
#include <cstdint>

namespace granpack {

// The image offset m in {-1, 0, 1}^3 box sides as one byte: (mx + 1) + 3 (my + 1) + 9 (mz + 1); 13 is m = 0.
constexpr std::uint8_t image_code(int mx, int my, int mz) {
  return std::uint8_t((mx + 1) + 3 * (my + 1) + 9 * (mz + 1));
}
inline void image_offset(std::uint8_t code, double m[3]) {
  m[0] = double(code % 3) - 1.0;
  m[1] = double((code / 3) % 3) - 1.0;
  m[2] = double(code / 9) - 1.0;
}
// The image of j seen from i is the opposite of that of i seen from j.
constexpr std::uint8_t opposite_image(std::uint8_t code) { return std::uint8_t(26 - code); }

// The box offset (-1, 0, 1) that brings a coordinate difference d of two points of [0, 1) within 1/2, and
// the nearest-image difference itself (valid for |d| < 3/2, which two points of [0, 1), each a rounding
// error outside at most, always satisfy).
inline int image_shift(double d) { return d > 0.5 ? 1 : (d < -0.5 ? -1 : 0); }
inline double nearest_image(double d) { return d > 0.5 ? d - 1.0 : (d < -0.5 ? d + 1.0 : d); }
// The same value to the bit (d - 0.0 is d, d - -1.0 is d + 1.0), without a branch: for loops where a wrapped
// pair is rare but unpredictable.
inline double nearest_image_branchless(double d) { return d - double(int(d > 0.5) - int(d < -0.5)); }

// A cell coordinate c in -1 .. n (one step outside 0 .. n-1 at most) of a grid of n cells per side: the box
// offset it lies in (-1, 0, 1) and the coordinate inside the box, c - offset * n.
struct WrappedCell {
  int cell;
  int image;
};
inline WrappedCell wrap_cell(int c, int n) {
  const int m = c < 0 ? -1 : (c >= n ? 1 : 0);
  return {c - m * n, m};
}

}  // namespace granpack
