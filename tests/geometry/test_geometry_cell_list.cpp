// geometry/cell_list: the 27-cell walk finds every periodic copy of a point within one cell width exactly once
// (also with 1 and 2 cells per side, where one cell comes up under several images), and the image codes of
// geometry/periodic_image.hpp invert.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <vector>

#include "geometry/cell_list.hpp"
#include "geometry/periodic_image.hpp"
#include "util/rng.hpp"

using namespace granpack;

TEST_CASE("test_geometry_cell_list image codes invert", "[geometry]") {
  std::set<int> codes;
  for (int mz = -1; mz <= 1; ++mz)
    for (int my = -1; my <= 1; ++my)
      for (int mx = -1; mx <= 1; ++mx) {
        const std::uint8_t c = image_code(mx, my, mz);
        codes.insert(c);
        double m[3];
        image_offset(c, m);
        CHECK(m[0] == mx);
        CHECK(m[1] == my);
        CHECK(m[2] == mz);
        image_offset(opposite_image(c), m);
        CHECK(m[0] == -mx);
        CHECK(m[1] == -my);
        CHECK(m[2] == -mz);
      }
  CHECK(codes.size() == 27);
  CHECK(*codes.rbegin() == 26);
  CHECK(image_code(0, 0, 0) == 13);
  // Nearest image of a difference of two points of [0, 1), and the shift that gives it.
  for (double d : {-0.99, -0.51, -0.5, -0.2, 0.0, 0.3, 0.5, 0.51, 0.99}) {
    const double e = nearest_image(d);
    CHECK(std::abs(e) <= 0.5);
    CHECK(e == Approx(d - image_shift(d)).margin(1e-15));
    CHECK(std::abs(e - d - std::nearbyint(e - d)) < 1e-15);  // differs from d by whole boxes
  }
  // The branch-free form gives the same bits (the LS predictions rely on it), signed zeros and the edges
  // +-1/2 included, and on random differences of two points of [0, 1).
  const auto same_bits = [](double d) {
    const double a = nearest_image(d), b = nearest_image_branchless(d);
    return std::memcmp(&a, &b, sizeof a) == 0;
  };
  for (double d : {-0.0, 0.0, 0.5, -0.5, std::nextafter(0.5, 1.0), std::nextafter(-0.5, -1.0),
                   std::nextafter(0.5, 0.0), std::nextafter(-0.5, 0.0), 1e-300, -1e-300, 0.999999, -0.999999})
    CHECK(same_bits(d));
  Rng rng(7);
  int differing = 0;
  for (int k = 0; k < 100000; ++k) differing += !same_bits(rng.uniform() - rng.uniform());
  CHECK(differing == 0);
  CHECK(wrap_cell(-1, 5).cell == 4);
  CHECK(wrap_cell(-1, 5).image == -1);
  CHECK(wrap_cell(5, 5).cell == 0);
  CHECK(wrap_cell(5, 5).image == 1);
  CHECK(wrap_cell(3, 5).cell == 3);
  CHECK(wrap_cell(3, 5).image == 0);
  CHECK(wrap_cell(1, 1).cell == 0);
  CHECK(wrap_cell(-1, 1).cell == 0);
}

TEST_CASE("test_geometry_cell_list the neighbour walk covers every copy within a cell width once", "[geometry]") {
  Rng rng(11);
  for (int n : {1, 2, 3, 4, 7}) {
    CAPTURE(n);
    const CellList cells(n, 0);
    const double w = cells.width();
    for (int trial = 0; trial < 400; ++trial) {
      double p[3], q[3];
      CellList::Coord cp, cq;
      for (int k = 0; k < 3; ++k) {
        p[k] = rng.uniform();
        q[k] = rng.uniform();
        cp[k] = std::int16_t(cells.coordinate(p[k]));
        cq[k] = std::int16_t(cells.coordinate(q[k]));
      }
      std::vector<std::pair<std::uint32_t, int>> visits;
      cells.for_each_neighbour_cell(cp, [&](std::uint32_t cell, std::uint8_t image) { visits.push_back({cell, image}); });
      REQUIRE(visits.size() == 27);
      // Each (cell, image) once: each is a distinct periodic copy of the cell.
      REQUIRE(std::set<std::pair<std::uint32_t, int>>(visits.begin(), visits.end()).size() == 27);
      // The copy of q shifted by m is visited under m whenever it is within one cell width of p.
      for (int mz = -1; mz <= 1; ++mz)
        for (int my = -1; my <= 1; ++my)
          for (int mx = -1; mx <= 1; ++mx) {
            const double m[3] = {double(mx), double(my), double(mz)};
            double d2 = 0;
            for (int k = 0; k < 3; ++k) d2 += (p[k] - q[k] - m[k]) * (p[k] - q[k] - m[k]);
            if (d2 >= w * w) continue;
            const std::pair<std::uint32_t, int> copy{cells.index(cq), image_code(mx, my, mz)};
            CHECK(std::count(visits.begin(), visits.end(), copy) == 1);
          }
      // And every visit is a cell whose copy, under its image, touches the 3x3x3 block around p's cell.
      for (const auto& [cell, image] : visits) {
        double m[3];
        image_offset(std::uint8_t(image), m);
        const int c[3] = {int(cell % n), int((cell / n) % n), int(cell / (n * n))};
        for (int k = 0; k < 3; ++k) {
          const double lo = c[k] * w + m[k], centre = cp[k] * w;
          CHECK(lo >= centre - w - 1e-12);
          CHECK(lo <= centre + w + 1e-12);
        }
      }
    }
  }
}

TEST_CASE("test_geometry_cell_list keeps its members through moves and growth", "[geometry]") {
  CellList cells(3, 100);
  for (std::uint32_t i = 0; i < 100; ++i) cells.insert(i, i % 2);  // 50 each in cells 0 and 1: grows past 8
  CHECK(cells.capacity() >= 50);
  for (std::uint32_t i = 0; i < 100; i += 3) cells.remove(i, i % 2);
  std::set<std::uint32_t> in0(cells.members(0), cells.members(0) + cells.count(0));
  std::set<std::uint32_t> expected;
  for (std::uint32_t i = 0; i < 100; ++i)
    if (i % 2 == 0 && i % 3 != 0) expected.insert(i);
  CHECK(in0 == expected);
  CHECK(cells.count(1) + cells.count(0) == 100 - 34);
}
