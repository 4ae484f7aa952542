// One LS run timed in-process (CPU time from getrusage, so a loaded machine inflates it less than wall time):
//   bench_generate_ls_run N G SEED [MAX_EVENTS] [--cycles] [--heap|--heap4|--tournament|--queue (default)]
// prints one TSV row: n, growth_rate, seed, stop_reason, packing_fraction, collisions, events, transfers,
// cpu_seconds, collisions_per_second, events_per_second, peak_rss_kb; with --cycles, first one row per cycle
// (cycle, packing_fraction, reduced_pressure, collisions, events, cpu_seconds) to see where the work goes.
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "alternative_calendars.hpp"
#include "generate/ls.hpp"
#include "generate/ls/engine_impl.hpp"
#include "generate/ls/protocol.hpp"

namespace {
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec) + double(u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_stime.tv_usec);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: bench_generate_ls_run N G SEED [MAX_EVENTS] [--cycles] [--heap|--heap4|--tournament|--queue]\n");
    return 2;
  }
  granpack::LsParameters p;
  p.n = std::strtoull(argv[1], nullptr, 10);
  p.growth_rate = std::strtod(argv[2], nullptr);
  p.seed = std::strtoull(argv[3], nullptr, 10);
  bool cycles = false;
  std::string other;  // a calendar of the benchmarks' own (alternative_calendars.hpp)
  for (int k = 4; k < argc; ++k) {
    if (std::strcmp(argv[k], "--cycles") == 0) cycles = true;
    else if (std::strcmp(argv[k], "--tournament") == 0 || std::strcmp(argv[k], "--heap4") == 0) other = argv[k];
    else if (std::strcmp(argv[k], "--queue") == 0) p.calendar = granpack::LsCalendar::kCalendarQueue;
    else if (std::strcmp(argv[k], "--heap") == 0) p.calendar = granpack::LsCalendar::kBinaryHeap;
    else if (std::strncmp(argv[k], "--lists=", 8) == 0) p.neighbour_lists_from_pressure = std::strtod(argv[k] + 8, nullptr);
    else p.max_events = std::strtoull(argv[k], nullptr, 10);
  }
  const double t0 = cpu_seconds();
  std::uint64_t cycle = 0;
  const auto on_cycle = [&](const granpack::LsProgress& s) {
    if (cycles)
      std::printf("cycle\t%llu\t%.6f\t%.4g\t%llu\t%llu\t%.3f\n", (unsigned long long)cycle, s.packing_fraction,
                  s.reduced_pressure, (unsigned long long)s.collisions, (unsigned long long)s.events,
                  cpu_seconds() - t0);
    ++cycle;
  };
  granpack::validate(p);
  const granpack::LsResult r =
      other == "--tournament" ? granpack::ls::run_protocol<granpack::ls::TournamentCalendar>(p, on_cycle)
      : other == "--heap4"    ? granpack::ls::run_protocol<granpack::ls::QuaternaryHeapCalendar>(p, on_cycle)
                              : granpack::generate_ls(p, on_cycle);
  const double cpu = cpu_seconds() - t0;
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  std::printf("%zu\t%g\t%llu\t%s\t%.6f\t%llu\t%llu\t%llu\t%.3f\t%.4g\t%.4g\t%ld\t%llu\n", p.n, p.growth_rate,
              (unsigned long long)p.seed, r.stats.stop_reason.c_str(), r.stats.packing_fraction,
              (unsigned long long)r.stats.collisions, (unsigned long long)r.stats.events,
              (unsigned long long)r.stats.transfers, cpu, double(r.stats.collisions) / cpu,
              double(r.stats.events) / cpu, u.ru_maxrss, (unsigned long long)r.stats.list_rebuilds);
  return 0;
}
