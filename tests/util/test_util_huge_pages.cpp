// util/huge_pages: the advice changes speed only, never contents.
#include <catch2/catch.hpp>

#include "util/huge_pages.hpp"

using namespace granpack;

TEST_CASE("test_util_huge_pages vectors hold what they are given", "[util]") {
  for (std::size_t n : {std::size_t(0), std::size_t(1), std::size_t(1000), std::size_t(3) << 20}) {
    const auto v = huge_vector<std::uint32_t>(n, 7u);
    REQUIRE(v.size() == n);
    CHECK(std::count(v.begin(), v.end(), 7u) == std::ptrdiff_t(n));
    std::vector<double> w;
    reserve_huge(w, n);
    CHECK(w.capacity() >= n);
    CHECK(w.empty());
  }
  // Small, unaligned and empty ranges are accepted and ignored.
  char buf[100];
  advise_huge_pages(buf + 3, sizeof buf - 3);
  advise_huge_pages(nullptr, 0);
}
