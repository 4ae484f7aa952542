#include "util/decimal.hpp"

#include <cstdio>
#include <cstdlib>

namespace granpack {

std::string shortest_decimal(double x) {
  char buf[40];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  return buf;
}

}  // namespace granpack
