// granpack cna F.h5 [--cutoff LIST] [--out C.h5] [--json] [--margin M]: common-neighbour fractions p(q) and
// Delta at one or more cutoffs, from one neighbour search.
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "analyze/cna.hpp"
#include "cli/commands.hpp"
#include "granpack/version.hpp"
#include "io/cna_file.hpp"
#include "io/text_packing.hpp"
#include "util/atomic_file.hpp"
#include "util/decimal.hpp"
#include "util/error.hpp"
#include "util/json.hpp"
#include "util/options.hpp"
#include "util/sha256.hpp"

namespace granpack {

namespace {

constexpr double kCnaWarnNeighbours = 500;

void print_table(const CnaResult& r) {
  std::printf("grains %zu, counted %zu%s, min_distance %.17g d\n", r.grains, r.counted_grains,
              r.periodic ? " (periodic)" : " (interior of a bounded sample)", r.min_distance);
  for (const auto& c : r.cutoffs) {
    std::printf("cutoff %s d: pairs %lld, mean_neighbours %.6g, delta %s\n", shortest_decimal(c.cutoff).c_str(),
                static_cast<long long>(c.pairs), c.mean_neighbours, format_double(c.delta()).c_str());
    for (std::size_t q = 0; q < c.q_counts.size(); ++q)
      if (c.q_counts[q] > 0)
        std::printf("  p(%zu) = %.6f  (%lld pairs)\n", q, c.p(q), static_cast<long long>(c.q_counts[q]));
  }
}

// One cutoff as a JSON object: cutoff pairs p delta mean_neighbours min_distance grains counted_grains margin;
// p maps each q present (as a string) to its fraction of the pairs.
Json cna_json(const CnaCutoff& c, const CnaResult& r) {
  Json p = Json::object();
  for (std::size_t q = 0; q < c.q_counts.size(); ++q)
    if (c.q_counts[q] > 0) p.set(std::to_string(q), c.p(q));
  Json j = Json::object();
  j.set("cutoff", c.cutoff);
  j.set("pairs", static_cast<long long>(c.pairs));
  j.set("p", p);
  j.set("delta", c.delta());
  j.set("mean_neighbours", c.mean_neighbours);
  j.set("min_distance", r.min_distance);
  j.set("grains", static_cast<unsigned long long>(r.grains));
  j.set("counted_grains", static_cast<unsigned long long>(r.counted_grains));
  j.set("margin", r.margin);
  return j;
}

CnaFile cna_file(const CnaResult& r, const Attributes& provenance) {
  CnaFile f;
  f.boundary = r.periodic ? "periodic" : "bounded";
  f.grains = r.grains;
  f.counted_grains = r.counted_grains;
  f.min_distance = r.min_distance;
  for (const auto& c : r.cutoffs) f.cutoffs.push_back({c.cutoff, c.pairs, c.mean_neighbours, c.delta(), c.q_counts});
  f.provenance = provenance;
  return f;
}

// The work grows as the square of the neighbours within the cutoff: say so before a run of minutes or hours
// (a cutoff of a few d has ~50-400; the paper's are below 1.5 d).
void warn_if_costly(const Packing& p, double cutoff) {
  if (p.box && *p.box <= 2 * cutoff) return;  // refused next (box too small): the error is the one line
  double volume;
  if (p.box) {
    volume = *p.box * *p.box * *p.box;
  } else {
    Vec3 lo = p.positions[0], hi = p.positions[0];
    for (const auto& x : p.positions) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    const Vec3 e = hi - lo;
    volume = std::max(e[0] * e[1] * e[2], 1e-300);
  }
  const double neighbours =
      std::min(double(p.size() - 1), double(p.size()) * (4.0 * M_PI / 3.0) * cutoff * cutoff * cutoff / volume);
  if (neighbours > kCnaWarnNeighbours)
    std::fprintf(stderr,
                 "granpack cna: warning: cutoff %s d reaches ~%.0f neighbours per grain (above %.0f); the count "
                 "grows as their square per grain: expect a long run\n",
                 shortest_decimal(cutoff).c_str(), neighbours, kCnaWarnNeighbours);
}

}  // namespace

int cmd_cna(int argc, char** argv) {
  Options o("granpack cna F.h5 [--cutoff LIST] [--out C.h5] [--json] [--margin M]",
            "Common-neighbour analysis: for every pair of grains closer than the cutoff, q = the number of grains\n"
            "within the cutoff of both; prints p(q), Delta = p(3)p(5)/(p(2)p(4)), the pair count, the mean\n"
            "number of neighbours and the minimum centre distance. A list of cutoffs is done in one pass.\n"
            "Periodic: the box must be larger than twice the largest cutoff. Bounded: only pairs of grains at\n"
            "least the margin inside the convex hull of the centres count (their neighbours may be any grain).");
  o.positional("F.h5", "packing file")
      .value("--cutoff", "LIST", "cutoff(s) in d, comma-separated (default 1.255), e.g. 1.05,1.1,1.2")
      .value("--out", "C.h5", "write the q counts per cutoff (written atomically)")
      .flag("--json", "print one JSON object on stdout")
      .value("--margin", "M", "bounded samples: interior margin in d (default 2; ignored when periodic)");
  declare_timing_option(o);
  if (!o.parse(argc, argv)) return 0;
  const auto start = std::chrono::steady_clock::now();
  // The stages (read, validate, grid, graph, counts) allocate and free arrays of tens of MB in turn. Keep
  // them on the heap when freed, so that the next stage reuses memory already faulted in instead of
  // mapping fresh pages (a page fault costs ~24 us on the virtual machines this runs on).
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  const std::vector<double> cutoffs =
      o.has("--cutoff") ? o.get_double_list("--cutoff") : std::vector<double>{kCnaDefaultCutoff};
  for (std::size_t k = 0; k < cutoffs.size(); ++k) {
    if (!(cutoffs[k] > 0)) throw UsageError("--cutoff must be positive, got " + shortest_decimal(cutoffs[k]));
    for (std::size_t m = 0; m < k; ++m)
      if (cutoffs[m] == cutoffs[k]) throw UsageError("--cutoff " + shortest_decimal(cutoffs[k]) + " is given twice");
  }
  const double margin = o.get_double("--margin", kCnaDefaultMargin);
  if (margin < 0) throw UsageError("--margin must be non-negative, got " + shortest_decimal(margin));
  const std::string input = o.positional_arg(0);
  if (o.has("--out")) check_output_target(o.get_string("--out"), {input});
  check_timing_target(o, {input}, o.has("--out") ? std::vector<std::string>{o.get_string("--out")}
                                                 : std::vector<std::string>{});

  const Packing packing = read_packing(input);
  warn_if_costly(packing, *std::max_element(cutoffs.begin(), cutoffs.end()));
  const CnaResult r = common_neighbours(packing, cutoffs, margin);

  if (o.has("--out")) {
    Attributes prov;
    prov.set("analysis", "cna");
    prov.set("granpack_version", std::string(kVersion));
    std::string list;
    for (const auto& c : r.cutoffs) list += (list.empty() ? "" : ",") + shortest_decimal(c.cutoff);
    prov.set("cutoffs", list);
    if (!packing.periodic()) prov.set("margin", margin);
    prov.set("inputs", storable_path(input) + " " + sha256_file(input));
    if (packing.provenance.has("generator")) prov.set("input_generator", packing.provenance.get_string("generator"));
    write_cna(o.get_string("--out"), cna_file(r, prov));
  }
  // Every packing's crystalline fraction at the paper's cutoff, whatever cutoffs were asked for: the claims
  // tell crystallised packings from disordered ones by it. Null where the box is too small for that cutoff.
  const bool fits = !packing.periodic() || *packing.box > 2 * kCnaDefaultCutoff;
  const double crystalline = fits && o.has("--json") ? crystalline_fraction(packing, kCnaDefaultCutoff) : 0.0;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (o.has("--json")) {
    Json j;
    if (r.cutoffs.size() == 1) {
      j = cna_json(r.cutoffs[0], r);
    } else {
      Json list = Json::array();
      for (const auto& c : r.cutoffs) list.push(cna_json(c, r));
      j = Json::object();
      j.set("cutoffs", list);
    }
    j.set("crystalline_fraction", fits ? Json(crystalline) : Json());
    j.set("wall_seconds", seconds);
    print_json(std::move(j), o);
  } else if (!o.has("--out")) {
    print_table(r);
  }
  return 0;
}

}  // namespace granpack
