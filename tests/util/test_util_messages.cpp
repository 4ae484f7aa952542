// util/: what reaches the user: control bytes escaped, numbers parsed without silent loss, seeds that can be
// stored and replayed, short numbers that read as numbers.
#include <catch2/catch.hpp>

#include "util/decimal.hpp"
#include "util/error.hpp"
#include "util/options.hpp"

using namespace granpack;

TEST_CASE("test_util_messages control bytes are escaped, UTF-8 kept", "[util]") {
  CHECK(printable("a\x1b[31mb\x07") == "a\\x1b[31mb\\x07");
  CHECK(printable(std::string("nul\0x", 5)) == "nul\\x00x");
  CHECK(printable("caf\xc3\xa9 \x7f") == "caf\xc3\xa9 \\x7f");
  CHECK(printable("c1 \xc2\x9b") == "c1 \\xc2\\x9b");  // U+009B, the one-byte CSI of some terminals
}

TEST_CASE("test_util_messages numbers: denormals read, overflow and NUL refused", "[util]") {
  CHECK(parse_double("1e-310", "x") == 1e-310);
  CHECK(parse_double("4.9e-324", "x") == 4.9e-324);
  CHECK_THROWS_WITH(parse_double("1e400", "x"), Catch::Contains("out of range"));
  CHECK_THROWS_WITH(parse_double("nan", "x"), Catch::Contains("not a finite number"));
  CHECK_THROWS_WITH(parse_double(std::string("1.5\0" "7", 5), "x"), Catch::Contains("is not a number"));
  CHECK_THROWS_WITH(parse_int(std::string("1\0" "7", 3), "x"), Catch::Contains("is not an integer"));
}

TEST_CASE("test_util_messages seeds above 2^63-1 are refused", "[util]") {
  const auto seed = [](const char* s) {
    Options o("t", "t");
    o.value("--seed", "S", "");
    const char* argv[] = {"--seed", s};
    o.parse(2, const_cast<char**>(argv));
    return o.get_seed("--seed");
  };
  CHECK(seed("9223372036854775807") == 9223372036854775807ULL);
  CHECK_THROWS_WITH(seed("9223372036854775808"), Catch::Contains("too large"));
  CHECK_THROWS_WITH(seed("18446744073709551615"), Catch::Contains("too large"));
}

TEST_CASE("test_util_messages shortest decimals never print 10 as 1e+01", "[util]") {
  CHECK(shortest_decimal(10) == "10");
  CHECK(shortest_decimal(100) == "100");
  CHECK(shortest_decimal(1.255) == "1.255");
  CHECK(shortest_decimal(0.0001) == "0.0001");
  CHECK(shortest_decimal(1e20) == "1e+20");
  CHECK(shortest_decimal(1e-7) == "1e-07");
}
