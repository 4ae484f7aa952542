// io/: HDF5 round trip is exact and byte-reproducible; validation rejects what analyses cannot trust.
#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>

#include "generate/poisson.hpp"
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
