// util/huge_arena: blocks are disjoint, aligned, keep their contents, and everything freed is reusable.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <vector>

#include "util/huge_arena.hpp"
#include "util/rng.hpp"

using namespace granpack;

TEST_CASE("test_util_huge_arena blocks are disjoint and keep their contents", "[util]") {
  Rng rng(6);
  struct Block {
    unsigned char* p;
    std::size_t n;
    unsigned char fill;
  };
  for (int round = 0; round < 3; ++round) {  // the second and third rounds reuse the memory freed before
    std::vector<Block> blocks;
    // small blocks, blocks of CGAL's growing sizes, and blocks larger than a quarter chunk (own chunk)
    for (int k = 0; k < 400; ++k) {
      const std::size_t n = k % 50 == 49 ? (std::size_t(9) << 20) + rng.below(4096) : 1 + rng.below(600000);
      auto* p = static_cast<unsigned char*>(huge_arena_allocate(n));
      REQUIRE(reinterpret_cast<std::uintptr_t>(p) % 64 == 0);
      const auto fill = static_cast<unsigned char>(k);
      std::memset(p, fill, n);
      blocks.push_back({p, n, fill});
    }
    // free every other block, then check the survivors (an overlap would have overwritten them)
    for (std::size_t k = 0; k < blocks.size(); k += 2) huge_arena_deallocate(blocks[k].p, blocks[k].n);
    for (std::size_t k = 1; k < blocks.size(); k += 2) {
      const Block& b = blocks[k];
      REQUIRE(b.p[0] == b.fill);
      REQUIRE(b.p[b.n / 2] == b.fill);
      REQUIRE(b.p[b.n - 1] == b.fill);
    }
    for (std::size_t k = 1; k < blocks.size(); k += 2) huge_arena_deallocate(blocks[k].p, blocks[k].n);
  }
}

TEST_CASE("test_util_huge_arena allocator works in a standard container", "[util]") {
  std::vector<double, HugeArenaAllocator<double>> v;
  for (int i = 0; i < 1000000; ++i) v.push_back(i * 0.5);
  double sum = 0;
  for (double x : v) sum += x;
  CHECK(sum == 0.5 * (999999.0 * 1000000.0 / 2));  // exact: every partial sum is an integer / 2 below 2^53
}
