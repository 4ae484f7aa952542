// util/huge_pages: the advice changes speed only, never contents.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>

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

TEST_CASE("test_util_huge_pages allocator aligns large blocks to huge pages", "[util]") {
  // Blocks of >= 1 MiB start on a 2 MiB boundary (so every page of them can be huge); smaller ones are
  // ordinary. Contents survive growth (reallocation from small to large and back through swap).
  HugePageVector<double> small(1000, 1.5);
  CHECK(std::count(small.begin(), small.end(), 1.5) == 1000);
  HugePageVector<double> large((std::size_t(3) << 20) / sizeof(double), 2.5);
  CHECK(reinterpret_cast<std::uintptr_t>(large.data()) % (std::size_t(2) << 20) == 0);
  for (int k = 0; k < 200000; ++k) small.push_back(double(k));
  CHECK(small[999] == 1.5);
  CHECK(small[1000 + 123456] == 123456.0);
  CHECK(reinterpret_cast<std::uintptr_t>(small.data()) % (std::size_t(2) << 20) == 0);
  small.swap(large);
  CHECK(large[1000 + 199999] == 199999.0);
  CHECK(small.back() == 2.5);
}
