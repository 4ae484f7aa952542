// Machine-speed calibration for benchmark records: a fixed, CPU-bound, memory-light loop (xoshiro256**
// draws and a dependent floating-point chain). Its rate lets runs on different machines, or on a loaded
// machine, be compared: divide a measured rate by this one. Prints TSV: name, value, unit.
#include <chrono>
#include <cstdio>

#include "util/rng.hpp"

int main() {
  granpack::Rng rng(1);
  const long iterations = 200000000;
  double acc = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < iterations; ++k) acc = acc * 0.999999 + rng.uniform();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("calibration_loop\t%.6g\titerations/s\t(checksum %.6f)\n", iterations / s, acc);
  return 0;
}
