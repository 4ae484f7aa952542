// granpack voronoi F.h5 --out V.h5 [--json] [--margin M]: per-grain Voronoi volumes and their k-gamma
// statistics. The engine is in analyze/voronoi*.cpp, the statistics in analyze/kgamma.cpp and
// analyze/voronoi_summary.cpp, the file format in io/voronoi_file.hpp; this only wires them together.
#include <chrono>

#include "analyze/voronoi.hpp"
#include "analyze/voronoi_summary.hpp"
#include "cli/commands.hpp"
#include "geometry/convex_hull.hpp"
#include "granpack/version.hpp"
#include "io/packing.hpp"
#include "io/text_packing.hpp"
#include "io/voronoi_file.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/options.hpp"
#include "util/sha256.hpp"

namespace granpack {

int cmd_voronoi(int argc, char** argv) {
  Options o("granpack voronoi F.h5 --out V.h5 [--json] [--margin M]",
            "Voronoi volume of every grain, exact (periodic: the periodic tessellation), and the k-gamma\n"
            "statistics of the volumes: sigma_v, k (moments and maximum likelihood with Vmin = 0.693786 d^3),\n"
            "chi, the Kolmogorov-Smirnov distance to the fit, the local packing fraction. In a bounded sample\n"
            "only grains at least M inside the convex hull of the centres get a cell; the rest are flagged.");
  o.positional("F.h5", "packing file")
      .value("--out", "V.h5", "output: volumes, interior flags, summary, provenance (written atomically)")
      .value("--margin", "M", "bounded samples: distance from the hull, in d, a grain needs for a cell (>= 0,"
                              " default 2; hull grains never get one; ignored when periodic)")
      .flag("--json", "print the summary as one JSON object on stdout");
  declare_timing_option(o);
  if (!o.parse(argc, argv)) return 0;
  const auto start = std::chrono::steady_clock::now();
  const std::string in = o.positional_arg(0), out = o.get_string("--out");
  const double margin = o.get_double("--margin", 2.0);
  if (!(margin >= 0)) throw UsageError("--margin must be non-negative, got " + format_double(margin));
  check_output_target(out, {in});
  check_timing_target(o, {in}, {out});
  const Packing p = read_packing(in);
  VoronoiCells cells;
  if (p.periodic()) {
    cells = voronoi_periodic(p.positions, *p.box);
  } else {
    const std::vector<bool> interior = interior_mask(p.positions, margin);
    std::size_t count = 0;
    for (bool b : interior) count += b;
    if (count == 0)
      throw Error("'" + in + "': no grain lies " + format_double(margin) +
                  " d or more inside the sample's convex hull: no cell to measure (try a smaller --margin)");
    cells = voronoi_bounded(p.positions, interior);
  }
  const VoronoiSummary summary = summarize_voronoi(cells);
  if (summary.cells == 0) throw Error("'" + in + "': no grain has a bounded Voronoi cell");

  VoronoiFile f;
  f.boundary = p.periodic() ? "periodic" : "bounded";
  f.volumes = cells.volume;
  f.interior = cells.has_cell;
  f.summary = summary_attributes(summary);
  f.provenance.set("analysis", "voronoi");
  f.provenance.set("granpack_version", std::string(kVersion));
  f.provenance.set("engine", p.periodic() ? "cell by cell: bisector clipping, CGAL exact predicates (Epick)"
                                          : "CGAL Delaunay_triangulation_3 (Epick)");
  f.provenance.set("boundary", f.boundary);
  if (!p.periodic()) f.provenance.set("margin", margin);
  const std::string input = storable_path(in), sha = sha256_file(in);
  f.provenance.set("input", input);
  f.provenance.set("input_sha256", sha);
  f.provenance.set("inputs", input + " " + sha);
  f.input_provenance = p.provenance;
  write_voronoi(out, f);

  if (o.has("--json")) {
    Json j = Json::object();
    f.summary.add_to(j);
    j.set("boundary", f.boundary);
    j.set("margin", p.periodic() ? Json() : Json(margin));
    j.set("exact_circumcentres", static_cast<long long>(cells.exact_circumcentres));
    if (p.periodic()) {
      j.set("exact_tests", static_cast<long long>(cells.exact_tests));
      j.set("vertices_per_cell", double(cells.cell_vertices) / double(p.size()));
    } else {
      j.set("tetrahedra", static_cast<long long>(cells.tetrahedra));
    }
    j.set("wall_seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    print_json(std::move(j), o);
  }
  return 0;
}

}  // namespace granpack
