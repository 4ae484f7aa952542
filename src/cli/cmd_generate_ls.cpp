// granpack generate ls: the Lubachevsky-Stillinger generator's command line (generate/ls.hpp does the work).
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "cli/commands.hpp"
#include "generate/ls.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/options.hpp"
#include "util/progress.hpp"

namespace granpack {

namespace {

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec) + double(u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_stime.tv_usec);
}

}  // namespace

int cmd_generate_ls(int argc, char** argv) {
  Options o("granpack generate ls --n N --seed S --growth-rate G [--target-fraction PHI] [--max-pressure P]\n"
            "       [--equilibrate-time T] [--events-per-cycle E] [--max-events M] --out F.h5 [--json]",
            "Lubachevsky-Stillinger event-driven growth of N equal hard spheres in a periodic box (the protocol and\n"
            "units of the Skoge et al. 2006 code): from random points, every radius grows at G box sides per unit\n"
            "time with velocities rescaled to rms speed 1 after every E*N events; jammed when the reduced pressure\n"
            "exceeds P, or arrested exactly at packing fraction PHI (then optionally held at fixed diameter for T).\n"
            "Gamma = (dD/dt)/v_rms = 2G. The packing is stored with d = 1.");
  o.value("--n", "N", "number of spheres, 2 .. 5e7")
      .value("--seed", "S", "random seed (0 .. 2^63-1)")
      .value("--growth-rate", "G", "radius growth rate in box sides per unit time (> 0; the paper: 500 .. 1e-5)")
      .value("--target-fraction", "PHI", "stop the growth at this packing fraction, in (0, 0.74)")
      .value("--max-pressure", "P", "jammed when the reduced pressure exceeds P (> 1, default 1e12)")
      .value("--equilibrate-time", "T", "after --target-fraction, run at fixed diameter for time T (default 0)")
      .value("--events-per-cycle", "E", "events per sphere between velocity rescalings (default 20)")
      .value("--max-events", "M", "stop after M events even if not jammed (stop_reason event_limit)")
      .value("--out", "F.h5", "output packing (written atomically)")
      .flag("--json", "print a JSON summary on stdout");
  declare_timing_option(o);
  declare_progress_options(o);
  if (!o.parse(argc, argv)) return 0;
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = cpu_seconds();
  LsParameters p;
  const std::int64_t n = o.get_int("--n");
  if (n < 2) throw UsageError("--n must be at least 2");
  p.n = std::size_t(n);
  p.seed = o.get_seed("--seed");
  p.growth_rate = o.get_double("--growth-rate");
  p.target_fraction = o.get_optional_double("--target-fraction");
  p.max_pressure = o.get_double("--max-pressure", 1e12);
  p.equilibrate_time = o.get_double("--equilibrate-time", 0.0);
  const std::int64_t e = o.get_int("--events-per-cycle", 20);
  if (e < 1) throw UsageError("--events-per-cycle must be at least 1");
  p.events_per_cycle = std::uint64_t(e);
  if (o.has("--max-events")) {
    const std::int64_t m = o.get_int("--max-events");
    if (m < 1) throw UsageError("--max-events must be at least 1");
    p.max_events = std::uint64_t(m);
  }
  const std::string out = o.get_string("--out");
  validate(p);
  check_output_target(out);
  check_timing_target(o, {}, {out});

  Progress progress("generate ls", progress_settings(o));
  double log_z0 = NAN;  // log of the first reduced pressure seen
  const LsResult r = generate_ls(p, [&](const LsProgress& s) {
    if (!progress.enabled()) return;
    const double t = progress.elapsed_seconds();
    // Arrest: the volume fraction reached. Jamming: the share of the climb of log Z from its first value to
    // log P, which the pressure covers at a steadier pace than phi approaches phi_J (Z ~ 3 phi_J/(phi_J - phi)
    // puts nearly all of phi's change in the first seconds and nearly all of the time after it).
    double fraction = -1.0;
    if (p.target_fraction) {
      fraction = std::pow(s.packing_fraction / *p.target_fraction, 3.0);
    } else if (s.reduced_pressure > 0) {
      if (std::isnan(log_z0)) log_z0 = std::log(std::max(s.reduced_pressure, 1.0));
      const double span = std::log(p.max_pressure) - log_z0;
      if (span > 0) fraction = (std::log(std::max(s.reduced_pressure, 1.0)) - log_z0) / span;
    }
    if (p.max_events) fraction = std::max(fraction, double(s.events) / double(*p.max_events));
    char line[200];
    std::snprintf(line, sizeof line, "phi %.5f  Z %.3g  %.3g collisions/s", s.packing_fraction, s.reduced_pressure,
                  t > 0 ? double(s.collisions) / t : 0.0);
    progress.update(fraction, line);
  });
  write_packing(out, r.packing);
  if (o.has("--json")) {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double cpu = cpu_seconds() - cpu0;
    Json j = Json::object();
    r.packing.summary.add_to(j);
    j.set("wall_seconds", wall);
    j.set("cpu_seconds", cpu);
    j.set("collisions_per_second", cpu > 0 ? double(r.stats.collisions) / cpu : 0.0);
    j.set("events_per_second", cpu > 0 ? double(r.stats.events) / cpu : 0.0);
    print_json(std::move(j), o);
  }
  return 0;
}

}  // namespace granpack
