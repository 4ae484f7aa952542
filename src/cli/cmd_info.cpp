// granpack info F.h5 [--json]: what a packing is and where it came from.
#include <cstdio>

#include "cli/commands.hpp"
#include "geometry/cell_grid.hpp"
#include "io/packing.hpp"
#include "util/options.hpp"

namespace granpack {

int cmd_info(int argc, char** argv) {
  Options o("granpack info F.h5 [--json]", "Describe a packing: size, box, packing fraction, provenance and summary.");
  o.positional("F.h5", "packing file").flag("--json", "print one JSON object on stdout");
  if (!o.parse(argc, argv)) return 0;
  const Packing p = read_packing(o.positional_arg(0));
  const std::string generator = p.provenance.has("generator") ? p.provenance.get_string("generator") : "";
  const double dmin = closest_pair(p.positions, p.box).distance;
  Json j = Json::object();
  j.set("n", static_cast<long long>(p.size()));
  j.set("box", p.box ? Json(*p.box) : Json());
  j.set("packing_fraction", p.packing_fraction());
  j.set("generator", generator);
  j.set("min_distance", dmin);
  Json prov = Json::object(), summ = Json::object();
  p.provenance.add_to(prov);
  p.summary.add_to(summ);
  j.set("provenance", prov);
  j.set("summary", summ);
  if (o.has("--json")) {
    print_json(j);
    return 0;
  }
  std::printf("n                 %zu\n", p.size());
  if (p.box) std::printf("box               periodic cube, side %.17g d\n", *p.box);
  else std::printf("box               bounded sample\n");
  if (p.box) std::printf("packing_fraction  %.17g\n", p.packing_fraction());
  std::printf("min_distance      %.17g d\n", dmin);
  std::printf("generator         %s\n", generator.c_str());
  std::printf("provenance        %s\n", prov.dump().c_str());
  std::printf("summary           %s\n", summ.dump().c_str());
  return 0;
}

}  // namespace granpack
