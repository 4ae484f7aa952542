// Machine-speed calibration for benchmark records. Two numbers, because the engines are bound by different
// things at different sizes:
//  - calibration_loop: a fixed, CPU-bound, memory-light loop (xoshiro256** draws and a dependent
//    floating-point chain); divide a measured rate by it to compare machines on compute-bound work;
//  - memory_latency: a dependent random walk through 64 MiB on huge pages (one cycle through every slot, Sattolo's
//    shuffle), nanoseconds per load: what bounds the LS engine at N >= 1e5, where each event is a chain of
//    cache misses. Two machines with the same loop rate can differ by 1.5x here.
// Prints TSV: name, value, unit.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <utility>

#include "util/huge_pages.hpp"
#include "util/rng.hpp"

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

int main() {
  granpack::Rng rng(1);
  const long iterations = 200000000;
  double acc = 0.0;
  auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < iterations; ++k) acc = acc * 0.999999 + rng.uniform();
  double s = seconds_since(t0);
  std::printf("calibration_loop\t%.6g\titerations/s\t(checksum %.6f)\n", iterations / s, acc);

  const std::size_t slots = (std::size_t(64) << 20) / sizeof(std::uint32_t);
  granpack::HugePageVector<std::uint32_t> next(slots);  // on huge pages, as in the engine: latency, not TLB walks
  for (std::size_t k = 0; k < slots; ++k) next[k] = std::uint32_t(k);
  for (std::size_t k = slots - 1; k > 0; --k) std::swap(next[k], next[rng.below(k)]);  // one cycle
  const long loads = 20000000;
  std::uint32_t at = 0;
  t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < loads; ++k) at = next[at];
  s = seconds_since(t0);
  std::printf("memory_latency\t%.4g\tns/load\t(64 MiB random chain; end %u)\n", 1e9 * s / loads, at);
  return 0;
}
