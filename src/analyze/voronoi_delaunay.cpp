#include "analyze/voronoi_delaunay.hpp"

#include <CGAL/Exact_rational.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <algorithm>
#include <string>

#include "util/progress.hpp"

namespace granpack::voronoi_detail {

static_assert(std::is_base_of_v<HugeArenaAllocator<Tds::Cell>, Tds::Cell_range::allocator_type> &&
                  std::is_base_of_v<HugeArenaAllocator<Tds::Vertex>, Tds::Vertex_range::allocator_type>,
              "the triangulation's containers must allocate from the huge-page arena");

namespace {

// Vertices of the facet opposite vertex i of a cell (v0, v1, v2, v3), ordered (a, b, x) so that
// orientation(a, b, x, v_i) is positive, as CGAL cells are positively oriented (even permutations of 0123).
constexpr int kFacet[4][3] = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};

}  // namespace

Vec3 exact_circumcentre(const Point& p0, const Point& p1, const Point& p2, const Point& p3) {
  using Exact = CGAL::Simple_cartesian<CGAL::Exact_rational>;
  auto e = [](const Point& p) { return Exact::Point_3(p.x(), p.y(), p.z()); };  // doubles convert exactly
  const Exact::Point_3 c = CGAL::circumcenter(e(p0), e(p1), e(p2), e(p3));
  return {CGAL::to_double(c.x()), CGAL::to_double(c.y()), CGAL::to_double(c.z())};
}

void insert_sorted(Delaunay& dt, const std::vector<Point>& points) {
  std::vector<std::size_t> order(points.size());  // the property map's key type
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  using Map = CGAL::Pointer_property_map<Point>::const_type;
  CGAL::spatial_sort(order.begin(), order.end(),
                     CGAL::Spatial_sort_traits_adapter_3<K, Map>(CGAL::make_property_map(points)));
  Progress progress("voronoi");
  Delaunay::Cell_handle hint;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const auto v = dt.insert(points[order[k]], hint);
    v->info() = static_cast<std::uint32_t>(order[k]);
    hint = v->cell();
    if (progress.enabled() && k % 8192 == 0)
      progress.update(double(k) / order.size(), "triangulating " + std::to_string(k) + " of " +
                                                    std::to_string(order.size()) + " points (ghosts included)");
  }
}

Vec3 circumcentre(const Point& p0, const Point& p1, const Point& p2, const Point& p3, bool& exact) {
  const Vec3 o = to_vec(p0);
  // Differences of doubles are correctly rounded: relative error below 2^-53 whatever the coordinates' size.
  const Vec3 a = to_vec(p1) - o, b = to_vec(p2) - o, c = to_vec(p3) - o;
  const Vec3 bc = b.cross(c), ca = c.cross(a), ab = a.cross(b);
  const double det = a.dot(bc);
  const double a2 = a.squaredNorm(), b2 = b.squaredNorm(), c2 = c.squaredNorm();
  const double size = std::sqrt(a2 * b2 * c2);
  if (det > size / kFlatness) {
    exact = false;
    return o + (a2 * bc + b2 * ca + c2 * ab) / (2.0 * det);
  }
  exact = true;
  return exact_circumcentre(p0, p1, p2, p3);
}

CellCounts number_cells(Delaunay& dt, const std::vector<std::uint8_t>& wanted) {
  CellCounts counts;
  const auto infinite = dt.infinite_vertex();
  for (auto c : dt.all_cell_handles()) {
    CellData& d = c->info();
    d.number = kNone;
    const auto v0 = c->vertex(0), v1 = c->vertex(1), v2 = c->vertex(2), v3 = c->vertex(3);
    if (v0 == infinite || v1 == infinite || v2 == infinite || v3 == infinite) continue;
    ++counts.finite;
    if (!(wanted[v0->info()] | wanted[v1->info()] | wanted[v2->info()] | wanted[v3->info()])) continue;
    bool exact;
    d.centre = circumcentre(v0->point(), v1->point(), v2->point(), v3->point(), exact);
    d.number = counts.numbered++;
    counts.exact += exact;
  }
  return counts;
}

std::vector<Delaunay::Cell_handle> number_new_cells(Delaunay& dt,
                                                    const std::vector<Delaunay::Vertex_handle>& new_vertices,
                                                    const std::vector<std::uint8_t>& wanted, CellCounts& counts) {
  std::vector<Delaunay::Cell_handle> around, fresh;
  for (auto v : new_vertices) dt.incident_cells(v, std::back_inserter(around));
  // A cell around two new vertices is listed twice: reset all, then number each once.
  for (auto c : around) c->info().number = kNone;
  for (auto c : around) {
    if (c->info().number != kNone || dt.is_infinite(c)) continue;
    const auto v0 = c->vertex(0), v1 = c->vertex(1), v2 = c->vertex(2), v3 = c->vertex(3);
    if (!(wanted[v0->info()] | wanted[v1->info()] | wanted[v2->info()] | wanted[v3->info()])) continue;
    bool exact;
    c->info().centre = circumcentre(v0->point(), v1->point(), v2->point(), v3->point(), exact);
    c->info().number = counts.numbered++;
    counts.exact += exact;
    fresh.push_back(c);
  }
  return fresh;
}

double accumulate_volumes(const Delaunay& dt, const std::vector<std::uint8_t>& wanted, std::vector<double>& volume) {
  double min_d2 = std::numeric_limits<double>::infinity();
  // The neighbours' data are the cache misses of this loop: fetch those of the cell kAhead places ahead.
  constexpr int kAhead = 4;
  auto ahead = dt.finite_cells_begin();
  for (int k = 0; k < kAhead && ahead != dt.finite_cells_end(); ++k) ++ahead;
  for (auto t : dt.finite_cell_handles()) {
    if (ahead != dt.finite_cells_end()) {
      for (int i = 0; i < 4; ++i) __builtin_prefetch(&ahead->neighbor(i)->info());
      ++ahead;
    }
    const std::uint32_t it = t->info().number;
    if (it == kNone) continue;
    std::uint32_t id[4];
    bool want[4];
    Vec3 p[4];
    for (int k = 0; k < 4; ++k) {
      const auto v = t->vertex(k);
      id[k] = v->info();
      want[k] = wanted[id[k]] != 0;
      p[k] = to_vec(v->point());
    }
    const Vec3& ct = t->info().centre;
    for (int i = 0; i < 4; ++i) {
      // Each facet once, from the cell with the smaller number. A facet touching a wanted vertex has both
      // cells numbered (both touch that vertex, and neither is infinite: wanted vertices are interior).
      const CellData& nd = t->neighbor(i)->info();
      if (nd.number == kNone || nd.number < it) continue;
      const int* f = kFacet[i];
      if (!(want[f[0]] || want[f[1]] || want[f[2]])) continue;
      // orientation(a, b, x, cell t's own vertex i) > 0, so around each edge a -> b of the facet the
      // neighbour's circumcentre comes first counterclockwise.
      const Vec3& cn = nd.centre;
      const Vec3 delta = ct - cn;
      for (int k = 0; k < 3; ++k) {
        const int a = f[k], b = f[k == 2 ? 0 : k + 1];
        if (!(want[a] || want[b])) continue;
        const Vec3 e = p[b] - p[a];
        const Vec3 m = 0.5 * (p[a] + p[b]);
        // det(e, cn - m, ct - m) = det(e, cn - m, ct - cn)
        const double pyramid = e.dot((cn - m).cross(delta)) * (1.0 / 12.0);
        if (want[a]) volume[id[a]] += pyramid;
        if (want[b]) volume[id[b]] += pyramid;
        min_d2 = std::min(min_d2, e.squaredNorm());
      }
    }
  }
  return min_d2;
}

}  // namespace granpack::voronoi_detail
