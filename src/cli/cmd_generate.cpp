// granpack generate <poisson|ls|jt> ...: dispatch, and the Poisson generator's command line.
#include <chrono>
#include <cstdio>
#include <string>

#include "cli/commands.hpp"
#include "generate/poisson.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/options.hpp"

namespace granpack {

int cmd_generate(int argc, char** argv) {
  const char* kHelp =
      "usage: granpack generate <generator> [options]\n\n"
      "generators:\n"
      "  poisson   N uniform random points (the rho -> 0 limit)\n"
      "  ls        Lubachevsky-Stillinger event-driven growth: jammed or arrested packings\n"
      "  jt        modified Jodrey-Tory overlap removal: dense packings up to and above RCP\n";
  if (argc < 1) {
    std::fputs(kHelp, stderr);
    return 2;
  }
  const std::string which = argv[0];
  if (which == "--help") {
    std::fputs(kHelp, stdout);
    return 0;
  }
  if (which == "poisson") return cmd_generate_poisson(argc - 1, argv + 1);
  if (which == "ls") return cmd_generate_ls(argc - 1, argv + 1);
  if (which == "jt") return cmd_generate_jt(argc - 1, argv + 1);
  throw UsageError("unknown generator '" + which + "' (poisson, ls or jt)");
}

int cmd_generate_poisson(int argc, char** argv) {
  Options o("granpack generate poisson --n N --seed S [--box L] --out F.h5 [--json]",
            "N independent uniform points in a periodic cube: the ideal-gas (rho -> 0) limit. Without --box the\n"
            "side is chosen so that unit-diameter spheres would fill a packing fraction of 1e-6.");
  o.value("--n", "N", "number of points (>= 2)")
      .value("--seed", "S", "random seed (0 .. 2^63-1)")
      .value("--box", "L", "cube side in sphere diameters, in [1e-50, 1e50] (default: packing fraction 1e-6)")
      .value("--out", "F.h5", "output packing (written atomically)")
      .flag("--json", "print a JSON summary on stdout");
  declare_timing_option(o);
  if (!o.parse(argc, argv)) return 0;
  const auto start = std::chrono::steady_clock::now();
  const std::int64_t n = o.get_int("--n");
  if (n < 2) throw UsageError("--n must be at least 2");
  const std::uint64_t seed = o.get_seed("--seed");
  const std::string out = o.get_string("--out");
  check_output_target(out);
  check_timing_target(o, {}, {out});
  const std::optional<double> box = o.get_optional_double("--box");
  if (box && !(*box >= kMinBoxSide && *box <= kMaxBoxSide))
    throw UsageError("--box must lie in [1e-50, 1e50] d, got " + format_double(*box));
  Packing p = generate_poisson(std::size_t(n), seed, box);
  write_packing(out, p);
  if (o.has("--json")) {
    Json j = Json::object();
    j.set("n", static_cast<long long>(n));
    j.set("seed", static_cast<unsigned long long>(seed));
    j.set("packing_fraction", p.packing_fraction());
    j.set("box", *p.box);
    j.set("wall_seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    print_json(std::move(j), o);
  }
  return 0;
}

}  // namespace granpack
