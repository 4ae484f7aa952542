// granpack generate jt: the modified Jodrey-Tory generator's command line (generate/jt/jodrey_tory.hpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "cli/commands.hpp"
#include "generate/jt/jodrey_tory.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/json.hpp"
#include "util/options.hpp"
#include "util/progress.hpp"

namespace granpack {

int cmd_generate_jt(int argc, char** argv) {
  Options o("granpack generate jt --n N --seed S [--contraction C] [--initial-fraction PHI0] [--max-sweeps M]\n"
            "       --out F.h5 [--json]",
            "Modified Jodrey-Tory packing in a periodic cube: N random centres, overlaps pushed apart while the\n"
            "nominal diameter shrinks, until none remain; rescaled to d = 1. Smaller C: slower, denser.");
  char defaults[96];
  std::snprintf(defaults, sizeof defaults, "%g", kJtDefaultContraction);
  const std::string default_c = defaults;
  std::snprintf(defaults, sizeof defaults, "%g", kJtDefaultInitialFraction);
  const std::string default_phi0 = defaults;
  o.value("--n", "N", "number of spheres (the cube must be wider than 2.1 d: at least 14 at PHI0 = 0.74)")
      .value("--seed", "S", "random seed (0 .. 2^63-1)")
      .value("--contraction", "C",
             "relative decrease of the nominal packing fraction per sweep, 0 < C < 1 (default " + default_c + ")")
      .value("--initial-fraction", "PHI0",
             "initial nominal packing fraction, 0 < PHI0 <= 1 (default " + default_phi0 + ")")
      .value("--max-sweeps", "M", "stop after M sweeps even if overlaps remain; the packing is rescaled to its "
                                  "closest pair as usual (summary stop_reason sweep_limit)")
      .value("--out", "F.h5", "output packing (written atomically)")
      .flag("--json", "print a JSON summary on stdout");
  declare_timing_option(o);
  declare_progress_options(o);
  if (!o.parse(argc, argv)) return 0;
  const auto start = std::chrono::steady_clock::now();
  JtParameters params;
  const std::int64_t n = o.get_int("--n");
  if (n < 2) throw UsageError("--n must be at least 2");
  params.n = std::size_t(n);
  params.seed = o.get_seed("--seed");
  params.contraction = o.get_double("--contraction", kJtDefaultContraction);
  params.initial_fraction = o.get_double("--initial-fraction", kJtDefaultInitialFraction);
  if (o.has("--max-sweeps")) {
    const std::int64_t m = o.get_int("--max-sweeps");
    if (m < 1) throw UsageError("--max-sweeps must be at least 1");
    params.max_sweeps = long(m);
  }
  const std::string out = o.get_string("--out");
  check_output_target(out);
  check_timing_target(o, {}, {out});

  JtResult r;
  {
    Progress progress("generate jt", progress_settings(o));  // its line ends before any warning
    r = generate_jt(params, [&](const JtStatus& s) {
      if (!progress.enabled()) return;
      char detail[160];
      std::snprintf(detail, sizeof detail, "sweep %ld  phi_out %.5f  phi_in %.5f  pushed %zu%s", s.sweep,
                    s.phi_out, s.phi_in, s.pushed, s.contracting ? "" : "  (relaxing)");
      // Contracting, phi_out falls by the factor 1 - C 2^-j per sweep (j = max(0, floor(-log10 gap))) towards
      // phi_in: with phi_in held, the gap closes in about gap / (phi_out C 2^-j) more sweeps.
      double eta = -1.0;
      const double gap = s.phi_out - s.phi_in;
      if (s.contracting && gap > 0 && s.sweep > 0) {
        const double j = std::max(0.0, std::floor(-std::log10(gap)));
        double sweeps_left = gap / (s.phi_out * params.contraction * std::pow(2.0, -j));
        if (params.max_sweeps > 0) sweeps_left = std::min(sweeps_left, double(params.max_sweeps - s.sweep));
        eta = sweeps_left * progress.elapsed_seconds() / double(s.sweep);
      }
      progress.update_eta(eta, detail);
    });
  }
  if (!r.contracted)
    std::fprintf(stderr,
                 "granpack generate jt: warning: the overlaps were all removed at --initial-fraction %.6g, below "
                 "what --contraction %.6g reaches: nothing was contracted (contracted = false)\n",
                 params.initial_fraction, params.contraction);
  if (r.sweep_limit)
    std::fprintf(stderr,
                 "granpack generate jt: warning: stopped by --max-sweeps %ld with overlaps left: the packing is "
                 "rescaled to its closest pair, below the density the run would reach (stop_reason sweep_limit)\n",
                 params.max_sweeps);
  write_packing(out, r.packing);
  if (o.has("--json")) {
    Json j = Json::object();
    r.packing.summary.add_to(j);
    j.set("contracted", r.contracted);  // a JSON boolean; the HDF5 attribute is 1/0
    j.set("list_builds", static_cast<long long>(r.list_builds));
    j.set("wall_seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    print_json(std::move(j), o);
  }
  return 0;
}

}  // namespace granpack
