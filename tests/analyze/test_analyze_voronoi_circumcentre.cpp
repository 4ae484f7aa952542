// analyze/: circumcentres are accurate for well-shaped tetrahedra (floating point) and for slivers (exact
// rationals), checked against an 80-bit long double computation, which has 11 more bits than double: for
// the flatness used here (|a||b||c| / det up to ~1e6) its error stays below ~1e-13 of the edge length.
#include <catch2/catch.hpp>

#include <cmath>

#include "analyze/voronoi_delaunay.hpp"
#include "util/rng.hpp"

using namespace granpack;
using namespace granpack::voronoi_detail;

namespace {

Vec3 long_double_circumcentre(const Point& p0, const Point& p1, const Point& p2, const Point& p3) {
  using LD = long double;
  const LD ax = LD(p1.x()) - p0.x(), ay = LD(p1.y()) - p0.y(), az = LD(p1.z()) - p0.z();
  const LD bx = LD(p2.x()) - p0.x(), by = LD(p2.y()) - p0.y(), bz = LD(p2.z()) - p0.z();
  const LD cx = LD(p3.x()) - p0.x(), cy = LD(p3.y()) - p0.y(), cz = LD(p3.z()) - p0.z();
  const LD a2 = ax * ax + ay * ay + az * az, b2 = bx * bx + by * by + bz * bz, c2 = cx * cx + cy * cy + cz * cz;
  const LD bcx = by * cz - bz * cy, bcy = bz * cx - bx * cz, bcz = bx * cy - by * cx;
  const LD cax = cy * az - cz * ay, cay = cz * ax - cx * az, caz = cx * ay - cy * ax;
  const LD abx = ay * bz - az * by, aby = az * bx - ax * bz, abz = ax * by - ay * bx;
  const LD det2 = 2 * (ax * bcx + ay * bcy + az * bcz);
  return {double(p0.x() + (a2 * bcx + b2 * cax + c2 * abx) / det2),
          double(p0.y() + (a2 * bcy + b2 * cay + c2 * aby) / det2),
          double(p0.z() + (a2 * bcz + b2 * caz + c2 * abz) / det2)};
}

Point on_sphere(const Vec3& centre, double R, double theta, double phi) {
  return Point(centre[0] + R * std::sin(theta) * std::cos(phi), centre[1] + R * std::sin(theta) * std::sin(phi),
               centre[2] + R * std::cos(theta));
}

}  // namespace

TEST_CASE("test_analyze_voronoi_circumcentre well-shaped tetrahedra in floating point", "[analyze]") {
  Rng rng(12);
  for (int t = 0; t < 1000; ++t) {
    // far from the origin, as in a large periodic box: differences are exact to an ulp whatever the offset
    const Vec3 o(1000 * rng.uniform(), 1000 * rng.uniform(), 1000 * rng.uniform());
    Point p[4];
    for (auto& q : p) q = Point(o[0] + rng.uniform(), o[1] + rng.uniform(), o[2] + rng.uniform());
    if (CGAL::orientation(p[0], p[1], p[2], p[3]) != CGAL::POSITIVE) std::swap(p[2], p[3]);
    bool exact;
    const Vec3 c = circumcentre(p[0], p[1], p[2], p[3], exact);
    const Vec3 ref = long_double_circumcentre(p[0], p[1], p[2], p[3]);
    if (!exact) REQUIRE((c - ref).norm() < 1e-9);  // kFlatness 1e3 x a few ulps (1e-13) of |o| = 1e3
  }
}

TEST_CASE("test_analyze_voronoi_circumcentre slivers go exact and stay accurate", "[analyze]") {
  // Four points on a sphere, three on one circle of latitude and the fourth lifted off that circle's plane
  // by a tiny angle: nearly flat (a sliver), as jittered lattices produce.
  Rng rng(13);
  const Vec3 centre(3.0, -2.0, 5.0);
  for (double lift : {1e-4, 1e-5, 1e-6}) {
    for (int t = 0; t < 100; ++t) {
      const double theta = 1.0 + 0.5 * rng.uniform();
      Point p[4] = {on_sphere(centre, 1, theta, 0.1), on_sphere(centre, 1, theta, 2.0 + rng.uniform()),
                    on_sphere(centre, 1, theta, 4.0 + rng.uniform()), on_sphere(centre, 1, theta + lift, 5.5)};
      if (CGAL::orientation(p[0], p[1], p[2], p[3]) != CGAL::POSITIVE) std::swap(p[2], p[3]);
      bool exact;
      const Vec3 c = circumcentre(p[0], p[1], p[2], p[3], exact);
      REQUIRE(exact);
      // long double: 2^-64 ~ 5e-20 relative, times flatness <~ 1e7 and a few operations: <~ 1e-12
      REQUIRE((c - long_double_circumcentre(p[0], p[1], p[2], p[3])).norm() < 1e-11);
      // and the sphere it defines is the one the points were put on, up to their rounding times flatness
      REQUIRE((c - centre).norm() < 1e-8);
    }
  }
}
