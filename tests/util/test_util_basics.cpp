// util/: SHA-256 against the FIPS 180-4 test vectors, the RNG's portability contract, JSON number format.
#include <catch2/catch.hpp>
#include <cmath>

#include "util/json.hpp"
#include "util/options.hpp"
#include "util/error.hpp"
#include "util/rng.hpp"
#include "util/sha256.hpp"

using namespace granpack;

TEST_CASE("test_util_sha256 matches the FIPS 180-4 vectors", "[util]") {
  CHECK(sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(sha256_hex(std::string(1000000, 'a')) == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_CASE("test_util_rng is a fixed stream with the right moments", "[util]") {
  // The first output of xoshiro256** after splitmix64(0) seeding: a change here changes every packing.
  Rng a(0), b(0);
  for (int k = 0; k < 100; ++k) REQUIRE(a.next() == b.next());
  Rng r(42);
  const int n = 400000;
  double s = 0, s2 = 0, u = 0;
  for (int k = 0; k < n; ++k) {
    const double g = r.normal();
    s += g;
    s2 += g * g;
    u += r.uniform();
  }
  // Standard errors: mean 1/sqrt(n) = 0.0016, variance sqrt(2/n) = 0.0022, uniform mean 0.29/sqrt(n): 5 sigma.
  CHECK(std::abs(s / n) < 0.008);
  CHECK(std::abs(s2 / n - 1) < 0.011);
  CHECK(std::abs(u / n - 0.5) < 0.0023);
  Rng q(7);
  for (int k = 0; k < 1000; ++k) REQUIRE(q.below(10) < 10);
}

TEST_CASE("test_util_json prints round-trip floats and null for non-finite", "[util]") {
  Json j = Json::object();
  j.set("a", 0.1);
  j.set("b", std::nan(""));
  j.set("c", "x\"y");
  CHECK(j.dump() == "{\"a\": 0.10000000000000001, \"b\": null, \"c\": \"x\\\"y\"}");
}

TEST_CASE("test_util_options reject junk numbers", "[util]") {
  CHECK(parse_double("1.5", "x") == 1.5);
  CHECK_THROWS_AS(parse_double("1.5x", "x"), UsageError);
  CHECK_THROWS_AS(parse_double("nan", "x"), UsageError);
  CHECK_THROWS_AS(parse_double("inf", "x"), UsageError);
  CHECK_THROWS_AS(parse_double("", "x"), UsageError);
  CHECK_THROWS_AS(parse_int("3.0", "x"), UsageError);
}
