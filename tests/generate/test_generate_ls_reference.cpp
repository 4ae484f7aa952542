// generate ls against the reference code's published figures at N = 1e4 (issue 3), the contact network at
// the slow end, the arrested packings' closeness to equilibrium, and a large system near jamming. All slow.
#include <catch2/catch.hpp>
#include <cmath>

#include "analyze/cna.hpp"
#include "analyze/kgamma.hpp"
#include "analyze/voronoi.hpp"
#include "analyze/voronoi_summary.hpp"
#include "generate/ls.hpp"

using namespace granpack;

namespace {

LsResult jam(std::size_t n, double g, std::uint64_t seed = 1) {
  LsParameters p;
  p.n = n;
  p.seed = seed;
  p.growth_rate = g;
  return generate_ls(p);
}

struct Structure {
  double k, delta;
  std::vector<double> p;  // p(q) at 1.255
};

Structure structure(const Packing& pk) {
  const VoronoiSummary v = summarize_voronoi(voronoi_periodic(pk.positions, *pk.box));
  const CnaResult c = common_neighbours(pk, {kCnaDefaultCutoff});
  Structure s{v.fit.k_moment, c.cutoffs[0].delta(), {}};
  for (std::size_t q = 0; q < 8; ++q) s.p.push_back(c.cutoffs[0].p(q));
  return s;
}

}  // namespace

TEST_CASE("test_generate_ls_reference jamming densities and structure at N=1e4", "[generate][ls][slow]") {
  // Jamming densities of the reference code here, single seeds, +-0.004 (issue 3).
  const double rates[] = {500, 5, 0.05, 0.0232, 0.0032};
  const double reference[] = {0.562, 0.562, 0.617, 0.629, 0.644};
  std::vector<LsResult> runs;
  for (int k = 0; k < 5; ++k) {
    runs.push_back(jam(10000, rates[k]));
    const LsResult& r = runs.back();
    CAPTURE(rates[k], r.stats.packing_fraction);
    CHECK(r.stats.stop_reason == "jammed");
    CHECK(r.stats.overlap_removed <= 1e-12);
    CHECK(r.stats.packing_fraction == Approx(reference[k]).margin(0.004));
  }
  // phi_J rises as G falls (500 and 5 are both in the kick-dominated limit, equal within scatter).
  CHECK(runs[1].stats.packing_fraction < runs[2].stats.packing_fraction);
  CHECK(runs[2].stats.packing_fraction < runs[3].stats.packing_fraction);
  CHECK(runs[3].stats.packing_fraction < runs[4].stats.packing_fraction);

  // Structure against the reference code's packings at the same rates: Voronoi k (moment) within 8 %, Delta
  // within 12 % (single seeds scatter k by ~4 % at G = 50, hence the reference there is a 4-seed mean).
  const Structure slow = structure(runs[4].packing), medium = structure(runs[2].packing);
  CAPTURE(slow.k, slow.delta, medium.k, medium.delta);
  CHECK(slow.k == Approx(13.20).epsilon(0.08));
  CHECK(slow.delta == Approx(1.495).epsilon(0.12));
  CHECK(medium.k == Approx(14.48).epsilon(0.08));
  CHECK(medium.delta == Approx(0.725).epsilon(0.12));
  double k50 = 0, delta50 = 0, phi50 = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const LsResult r = jam(10000, 50, seed);
    const Structure s = structure(r.packing);
    k50 += s.k / 4;
    delta50 += s.delta / 4;
    phi50 += r.stats.packing_fraction / 4;
  }
  CAPTURE(k50, delta50, phi50);
  CHECK(phi50 == Approx(0.562).margin(0.004));
  CHECK(k50 == Approx(12.0).epsilon(0.08));
  CHECK(delta50 == Approx(0.188).epsilon(0.12));
}

TEST_CASE("test_generate_ls_reference rigid backbone at the slow end", "[generate][ls][slow]") {
  // The reference code at N = 1000: 5.89 at G = 0.001 (5.49 at 0.0069 is in the fast set); within 0.2.
  const LsResult r = jam(1000, 0.001);
  CAPTURE(r.stats.packing_fraction, r.stats.backbone_size, r.stats.backbone_mean_contacts);
  CHECK(r.stats.backbone_size > 800);
  CHECK(r.stats.backbone_mean_contacts == Approx(5.89).margin(0.2));
}

TEST_CASE("test_generate_ls_reference arrested packings are near equilibrium", "[generate][ls][slow]") {
  // Arrested at G = 1e-3 below freezing, then the same packing held at fixed diameter for a long time
  // (~200 collisions per grain): k within 8 % and p(q) within 0.03 (issue 3). N = 1e4: the moment k of one
  // packing scatters by ~2 % at this N (at N = 4000 one seed differed by 6 % at phi 0.3; at N = 1e4 two seeds
  // gave 17.49/17.29 and 17.49/17.10).
  for (double phi : {0.30, 0.45}) {
    LsParameters p;
    p.n = 10000;
    p.seed = 3;
    p.growth_rate = 1e-3;
    p.target_fraction = phi;
    const Structure arrested = structure(generate_ls(p).packing);
    p.equilibrate_time = 2.0;
    const Structure relaxed = structure(generate_ls(p).packing);
    CAPTURE(phi, arrested.k, relaxed.k);
    CHECK(arrested.k == Approx(relaxed.k).epsilon(0.08));
    for (std::size_t q = 0; q < arrested.p.size(); ++q) {
      CAPTURE(q, arrested.p[q], relaxed.p[q]);
      CHECK(std::abs(arrested.p[q] - relaxed.p[q]) < 0.03);
    }
  }
}

TEST_CASE("test_generate_ls_reference N=1e5 jams cleanly", "[generate][ls][slow]") {
  // A large system through the kick-dominated regime to p > 1e12: no overlap, nothing lost.
  const LsResult r = jam(100000, 500);
  CHECK(r.stats.stop_reason == "jammed");
  CHECK(r.packing.size() == 100000);
  CHECK(r.stats.overlap_removed <= 1e-12);
  CHECK(r.stats.min_distance >= 1.0);
  CHECK(r.stats.packing_fraction == Approx(0.562).margin(0.006));
  // and at a moderate rate for a bounded number of events, deep into the dense regime
  LsParameters p;
  p.n = 100000;
  p.seed = 2;
  p.growth_rate = 0.05;
  p.max_events = 10000000;
  const LsResult b = generate_ls(p);
  CHECK(b.stats.overlap_removed <= 1e-12);
  CHECK(b.stats.packing_fraction > 0.55);
}
