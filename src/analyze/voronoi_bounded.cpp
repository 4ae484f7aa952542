// Voronoi cells of a bounded sample: one triangulation of all its points, cells only for the wanted grains.
// No ghosts and no certificate are needed: the triangulation is the exact Delaunay triangulation of the
// sample itself. Whether a cell near the boundary means anything physically is the margin rule's business.
#include <cmath>
#include <limits>

#include "analyze/voronoi.hpp"
#include "analyze/voronoi_delaunay.hpp"
#include "util/error.hpp"

namespace granpack {

using namespace voronoi_detail;

VoronoiCells voronoi_bounded(const Points& x, const std::vector<bool>& wanted_in) {
  const std::size_t n = x.size();
  if (wanted_in.size() != n) throw Error("voronoi: mask size differs from the number of points");
  if (n >= kNone) throw Error("voronoi: too many points for 32-bit indices");
  std::vector<Point> points;
  points.reserve(n);
  for (const auto& p : x) points.emplace_back(p[0], p[1], p[2]);
  Delaunay dt;
  insert_sorted(dt, points);
  std::vector<std::uint8_t> wanted(n);
  for (std::size_t i = 0; i < n; ++i) wanted[i] = wanted_in[i];
  // Hull vertices have unbounded cells: never a cell, whatever the caller asked.
  if (dt.dimension() == 3) {
    std::vector<Delaunay::Vertex_handle> hull;
    dt.adjacent_vertices(dt.infinite_vertex(), std::back_inserter(hull));
    for (auto v : hull) wanted[v->info()] = 0;
  } else {
    std::fill(wanted.begin(), wanted.end(), 0);  // flat sample: no bounded cell at all
  }
  VoronoiCells out;
  const CellCounts cells = number_cells(dt, wanted);
  out.volume.assign(n, 0.0);
  accumulate_volumes(dt, wanted, out.volume);
  out.has_cell.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    out.has_cell[i] = wanted[i];
    if (!wanted[i]) out.volume[i] = std::numeric_limits<double>::quiet_NaN();
  }
  double min_d2 = std::numeric_limits<double>::infinity();
  for (auto e : dt.finite_edges()) {
    const auto& p = e.first->vertex(e.second)->point();
    const auto& q = e.first->vertex(e.third)->point();
    min_d2 = std::min(min_d2, CGAL::squared_distance(p, q));
  }
  out.min_distance = std::sqrt(min_d2);
  out.exact_circumcentres = cells.exact;
  out.tetrahedra = cells.finite;
  return out;
}

}  // namespace granpack
