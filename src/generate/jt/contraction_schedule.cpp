#include "generate/jt/contraction_schedule.hpp"

#include <algorithm>
#include <cmath>

namespace granpack {

int contraction_exponent(double phi_out, double phi_in) {
  const double gap = phi_out - phi_in;
  if (!(gap > 0)) return 0;  // the caller stops before this; no contraction is asked for then
  return std::max(0, int(std::floor(-std::log10(gap))));
}

double contraction_factor(double phi_out, double phi_in, double contraction) {
  return 1.0 - std::ldexp(contraction, -contraction_exponent(phi_out, phi_in));
}

}  // namespace granpack
