// io/: HDF5 round trip is exact and byte-reproducible; validation rejects what analyses cannot trust.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>

#include <unistd.h>

#include "analyze/voronoi_summary.hpp"
#include "generate/poisson.hpp"
#include "geometry/cell_grid.hpp"
#include "io/packing.hpp"
#include "io/text_packing.hpp"
#include "util/error.hpp"
#include "util/sha256.hpp"

using namespace granpack;

TEST_CASE("test_io_packing round trip is exact and same bytes", "[io]") {
  const Packing p = generate_poisson(500, 11, 9.0);
  write_packing("test_io_a.h5", p);
  write_packing("test_io_b.h5", p);
  CHECK(sha256_file("test_io_a.h5") == sha256_file("test_io_b.h5"));
  const Packing q = read_packing("test_io_a.h5");
  REQUIRE(q.size() == p.size());
  CHECK(*q.box == *p.box);
  for (std::size_t i = 0; i < p.size(); ++i) REQUIRE(q.positions[i] == p.positions[i]);
  CHECK(q.provenance.get_string("generator") == "poisson");
  CHECK(q.provenance.get_double("seed") == 11);
  // text round trip: 17 significant digits reproduce every double
  {
    std::ofstream f("test_io_a.txt");
    f << export_text(q);
  }
  TextImportOptions t;
  t.periodic_side = *p.box;
  const Packing r = import_text("test_io_a.txt", t);
  for (std::size_t i = 0; i < p.size(); ++i) REQUIRE(r.positions[i] == p.positions[i]);
  std::remove("test_io_a.h5");
  std::remove("test_io_b.h5");
  std::remove("test_io_a.txt");
}

TEST_CASE("test_io_packing validation catches duplicates, images and NaN", "[io]") {
  Packing p;
  p.box = 5.0;
  p.positions = {Vec3(1, 1, 1), Vec3(2, 2, 2), Vec3(3, 3, 3)};
  CHECK(validate_packing(p, "t") == Approx(std::sqrt(3.0)));
  p.positions[2] = Vec3(1 + 5 * 1e-13, 1, 1);  // closer than 1e-12 L
  CHECK_THROWS_AS(validate_packing(p, "t"), Error);
  p.positions[2] = Vec3(5 - 1e-13, 1, 1);  // periodic image of point 0 at x = 1? no: at x = 0
  p.positions[0] = Vec3(0, 1, 1);
  CHECK_THROWS_AS(validate_packing(p, "t"), Error);
  p.positions[2] = Vec3(std::nan(""), 1, 1);
  CHECK_THROWS_AS(validate_packing(p, "t"), Error);
  p.positions[2] = Vec3(5.0, 1, 1);  // outside [0, L)
  CHECK_THROWS_AS(validate_packing(p, "t"), Error);
  p.positions.resize(1);
  CHECK_THROWS_AS(validate_packing(p, "t"), Error);
}

namespace {
// ctest runs test cases as parallel processes in one folder: a file name of this process's own.
Packing import_string(const std::string& text, std::vector<std::string> columns = {}) {
  const std::string path = "test_io_text." + std::to_string(::getpid()) + ".txt";
  {
    std::ofstream f(path, std::ios::binary);
    f << text;
  }
  TextImportOptions t;
  t.columns = std::move(columns);
  struct Remove {
    std::string path;
    ~Remove() { std::remove(path.c_str()); }
  } remove{path};
  return import_text(path, t);
}
}  // namespace

TEST_CASE("test_io_packing text: a first column is an index only when it holds distinct integers", "[io]") {
  // x y z r must not become (y, z, r) centres: it asks for --columns.
  CHECK_THROWS_WITH(import_string("0.5 0.5 0.5 0.5\n1.5 1.5 1.5 0.5\n"), Catch::Contains("not an integer index"));
  CHECK_THROWS_WITH(import_string("1 0 0 0\n2 1 1 1\n1 2 2 2\n"), Catch::Contains("repeats the index 1"));
  const Packing p = import_string("7 0 0 0\n3 1 1 1\n5 2 2 2\n");
  REQUIRE(p.size() == 3);
  CHECK(p.positions[1] == Vec3(1, 1, 1));
  const Packing q = import_string("0.5 0.5 0.5 0.5\n1.5 1.5 1.5 0.5\n", {"x", "y", "z", "r"});
  CHECK(q.positions[1] == Vec3(1.5, 1.5, 1.5));
  CHECK_THROWS_AS(import_string("0 0 0 0\n1 1 1 1\n", {"x", "y", "z", "x"}), UsageError);
}

TEST_CASE("test_io_packing text: control bytes are refused, CRLF and TAB are whitespace", "[io]") {
  CHECK_THROWS_WITH(import_string(std::string("0 0 0\n1.5\0" "7 1 1\n", 14)), Catch::Contains("control byte 0x00"));
  CHECK_THROWS_WITH(import_string("0 0 0\n1\r1 1\n"), Catch::Contains("control byte 0x0d"));
  const Packing p = import_string("0\t0\t0\r\n1\t1.25\t1\r\n");
  REQUIRE(p.size() == 2);
  CHECK(p.positions[1] == Vec3(1, 1.25, 1));
  // A denormal is a number, not "not finite".
  const Packing d = import_string("0 0 0\n1 1e-310 0\n");
  CHECK(d.positions[1][1] == 1e-310);
}

TEST_CASE("test_io_packing coordinates whose squares overflow are refused, not searched forever", "[io]") {
  // Before the limit, the closest-pair search doubled its radius forever: 1e160 squared is inf.
  CHECK_THROWS_WITH(import_string("0 0 0\n1e160 0 0\n0 1 0\n"), Catch::Contains("beyond 1e50 d"));
  Packing p;
  p.box = 1e-300;
  p.positions = {Vec3(0, 0, 0), Vec3(5e-301, 0, 0)};
  CHECK_THROWS_WITH(validate_packing(p, "tiny"), Catch::Contains("outside [1e-50, 1e50]"));
  // The search itself ends on such input: brute force past the reach of every pair.
  const Points far = {Vec3(0, 0, 0), Vec3(1e200, 0, 0), Vec3(1e300, 1e300, 0)};
  const ClosestPair c = closest_pair(far, std::nullopt);
  CHECK(c.i == 0);
  CHECK(c.j == 1);
  CHECK(c.distance == 1e200);
}

TEST_CASE("test_io_packing undefined k is stored as NaN, as JSON has null", "[io]") {
  // Equal cells (a perfect crystal): the fit's k is infinite; the stored attribute must not say inf.
  VoronoiCells cells;
  cells.volume.assign(8, 0.7071067811865476);
  cells.has_cell.assign(8, 1);
  const Attributes a = summary_attributes(summarize_voronoi(cells));
  for (const char* key : {"k_moment", "chi_moment", "k_mle", "chi_mle", "entropy_moment", "entropy_mle"})
    CHECK(std::isnan(a.get_double(key)));
  CHECK(a.get_double("sigma_v") == 0);
}
