#include "util/decimal.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace granpack {

std::string shortest_decimal(double x) {
  char buf[40];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  // %g turns 10 into "1e+01" when one digit is enough: between 1e-4 and 1e16 write it out ("10", "0.0001").
  if (std::strchr(buf, 'e') && std::fabs(x) >= 1e-4 && std::fabs(x) < 1e16)
    for (int decimals = 0; decimals <= 20; ++decimals) {
      char fixed[48];
      std::snprintf(fixed, sizeof fixed, "%.*f", decimals, x);
      if (std::strtod(fixed, nullptr) == x) return fixed;
    }
  return buf;
}

}  // namespace granpack
