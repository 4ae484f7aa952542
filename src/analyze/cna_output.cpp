#include "analyze/cna_output.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <cstdlib>

#include "granpack/version.hpp"
#include "io/hdf5_file.hpp"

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

void write_cna(const std::string& path, const CnaResult& r, const Attributes& provenance) {
  H5Writer w(path);
  Attributes root;
  root.set("format", "granpack-cna");
  root.set("format_version", 1);
  root.set("granpack_version", std::string(kVersion));
  root.set("boundary", r.periodic ? "periodic" : "bounded");
  root.set("grains", static_cast<unsigned long long>(r.grains));
  root.set("counted_grains", static_cast<unsigned long long>(r.counted_grains));
  root.set("min_distance", r.min_distance);
  root.set("units", "lengths in sphere diameters (d = 1); q_counts in pairs");
  w.attributes("/", root);
  std::vector<double> cutoffs;
  for (const auto& c : r.cutoffs) cutoffs.push_back(c.cutoff);
  w.dataset("/cutoffs", cutoffs, {hsize_t(cutoffs.size())}, "d");
  for (const auto& c : r.cutoffs) {
    const std::string group = "/cutoff_" + shortest_decimal(c.cutoff);
    Attributes a;
    a.set("cutoff", c.cutoff);
    a.set("pairs", static_cast<long long>(c.pairs));
    a.set("mean_neighbours", c.mean_neighbours);
    a.set("delta", c.delta());
    a.set("qmax", static_cast<long long>(c.q_counts.size()) - 1);
    w.attributes(group, a);
    w.dataset(group + "/q_counts", c.q_counts, "pairs");
  }
  w.attributes("/provenance", provenance);
  w.commit();
}

}  // namespace granpack
