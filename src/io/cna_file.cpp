#include "io/cna_file.hpp"

#include "granpack/version.hpp"
#include "io/hdf5_file.hpp"
#include "util/decimal.hpp"

namespace granpack {

void write_cna(const std::string& path, const CnaFile& f) {
  H5Writer w(path);
  Attributes root;
  root.set("format", "granpack-cna");
  root.set("format_version", 1);
  root.set("granpack_version", std::string(kVersion));
  root.set("boundary", f.boundary);
  root.set("grains", static_cast<unsigned long long>(f.grains));
  root.set("counted_grains", static_cast<unsigned long long>(f.counted_grains));
  root.set("min_distance", f.min_distance);
  root.set("units", "lengths in sphere diameters (d = 1); q_counts in pairs");
  w.attributes("/", root);
  std::vector<double> cutoffs;
  for (const auto& c : f.cutoffs) cutoffs.push_back(c.cutoff);
  w.dataset("/cutoffs", cutoffs, {hsize_t(cutoffs.size())}, "d");
  for (const auto& c : f.cutoffs) {
    const std::string group = "/cutoff_" + shortest_decimal(c.cutoff);
    Attributes a;
    a.set("cutoff", c.cutoff);
    a.set("pairs", static_cast<long long>(c.pairs));
    a.set("mean_neighbours", c.mean_neighbours);
    a.set("delta", c.delta);
    a.set("qmax", static_cast<long long>(c.q_counts.size()) - 1);
    w.attributes(group, a);
    w.dataset(group + "/q_counts", c.q_counts, "pairs");
  }
  w.attributes("/provenance", f.provenance);
  w.commit();
}

}  // namespace granpack
