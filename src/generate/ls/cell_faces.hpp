// When a particle leaves its LS cell: the face its velocity heads for on each axis, the distance to it and
// the first crossing, written without branches on the signs of the velocity (near jamming they are coin
// flips, and the mispredicted branches cost more than the arithmetic: docs/decisions-ls.md). The face ahead
// on axis k is e = c_k + (v_k > 0), at e w.
#pragma once
#include <cstdint>

#include "generate/ls/pair_prediction.hpp"

namespace granpack::ls {

// The distance from x to the face ahead, >= 0 unless x is a rounding error past it. x - e w is exactly
// -(e w - x), so this is the value of the two-way expression "v > 0 ? (c + 1) w - x : x - c w" (a zero may
// come out with the other sign; the callers only compare it).
inline double distance_to_face_ahead(double x, double v, int c, double w) {
  const int ahead = v > 0;
  return (double(c + ahead) * w - x) * double(2 * ahead - 1);
}

// The delay until the centre x (velocity v, cell c, width w) first crosses a face, and which face (2k for
// the lower, 2k + 1 for the upper face on axis k; left unchanged if no axis moves, the delay then kNever).
// Bit for bit "(face ahead - x) / v" per moving axis, the least kept, the lower axis on a tie.
inline double delay_to_face(const double x[3], const double v[3], const std::int16_t c[3], double w,
                            std::uint8_t& face) {
  double best = kNever;
  for (int k = 0; k < 3; ++k) {
    if (v[k] == 0) continue;  // never in practice: a well-predicted branch
    const int ahead = v[k] > 0;
    const double tk = (double(c[k] + ahead) * w - x[k]) / v[k];
    const bool sooner = tk < best;  // which axis comes first is as unpredictable: selects, not a branch
    const double pick[2] = {best, tk};
    best = pick[sooner];
    face = std::uint8_t(face ^ ((face ^ (2 * k + ahead)) & -int(sooner)));
  }
  return best;
}

}  // namespace granpack::ls
