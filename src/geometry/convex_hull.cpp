#include "geometry/convex_hull.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <limits>

#include "util/error.hpp"

namespace granpack {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
}  // namespace

std::vector<double> distance_to_hull(const Points& x) {
  if (x.size() < 4) throw Error("a bounded sample needs at least 4 points to span a volume");
  std::vector<Point> pts;
  pts.reserve(x.size());
  for (const auto& p : x) pts.emplace_back(p[0], p[1], p[2]);
  CGAL::Polyhedron_3<K> hull;
  CGAL::convex_hull_3(pts.begin(), pts.end(), hull);
  if (hull.size_of_facets() < 4) throw Error("the bounded sample is flat (all points coplanar): no interior");
  // Outward unit normals n and offsets c of the facet planes: inside means n.p <= c.
  std::vector<Vec3> normal;
  std::vector<double> offset;
  for (auto f = hull.facets_begin(); f != hull.facets_end(); ++f) {
    auto h = f->halfedge();
    const Point& a = h->vertex()->point();
    const Point& b = h->next()->vertex()->point();
    const Point& c = h->next()->next()->vertex()->point();
    const Vec3 va(a.x(), a.y(), a.z()), vb(b.x(), b.y(), b.z()), vc(c.x(), c.y(), c.z());
    Vec3 n = (vb - va).cross(vc - va);
    const double len = n.norm();
    if (!(len > 0)) continue;
    n /= len;
    normal.push_back(n);
    offset.push_back(n.dot(va));
  }
  std::vector<double> dist(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t f = 0; f < normal.size(); ++f) d = std::min(d, offset[f] - normal[f].dot(x[i]));
    dist[i] = std::max(d, 0.0);
  }
  return dist;
}

std::vector<bool> interior_mask(const Points& x, double margin) {
  const auto d = distance_to_hull(x);
  std::vector<bool> m(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) m[i] = d[i] >= margin;
  return m;
}

}  // namespace granpack
