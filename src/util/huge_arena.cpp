#include "util/huge_arena.hpp"

#include <cstdint>
#include <cstdlib>
#include <vector>

#include "util/huge_pages.hpp"

namespace granpack {

namespace {

constexpr std::size_t kHugePage = std::size_t(2) << 20;
constexpr std::size_t kChunk = std::size_t(32) << 20;
constexpr std::size_t kAlign = 64;  // cache line

struct Chunk {
  char* base;
  std::size_t size;
  std::size_t used = 0;  // bump pointer (the current chunk only)
  std::size_t live = 0;  // blocks not yet freed
};

struct Arena {
  std::vector<Chunk> chunks;  // the last one is the current chunk
  ~Arena() {
    for (auto& c : chunks) std::free(c.base);
  }
};

thread_local Arena arena;

Chunk new_chunk(std::size_t size) {
  size = (size + kHugePage - 1) / kHugePage * kHugePage;
  void* p = std::aligned_alloc(kHugePage, size);
  if (!p) throw std::bad_alloc();
  advise_huge_pages(p, size);
  return {static_cast<char*>(p), size};
}

}  // namespace

void* huge_arena_allocate(std::size_t bytes) {
  bytes = (bytes + kAlign - 1) / kAlign * kAlign;
  auto& chunks = arena.chunks;
  if (bytes > kChunk / 4) {
    // A large block gets its own chunk, kept before the current one so that bumping continues there.
    Chunk c = new_chunk(bytes);
    c.used = bytes;
    c.live = 1;
    chunks.insert(chunks.empty() ? chunks.end() : chunks.end() - 1, c);
    return c.base;
  }
  if (chunks.empty() || chunks.back().size - chunks.back().used < bytes) chunks.push_back(new_chunk(kChunk));
  Chunk& c = chunks.back();
  void* p = c.base + c.used;
  c.used += bytes;
  ++c.live;
  return p;
}

void huge_arena_deallocate(void* p, std::size_t) {
  auto& chunks = arena.chunks;
  const char* q = static_cast<const char*>(p);
  for (std::size_t i = chunks.size(); i-- > 0;) {
    Chunk& c = chunks[i];
    if (q < c.base || q >= c.base + c.size) continue;
    if (--c.live > 0) return;
    if (i + 1 == chunks.size()) {
      c.used = 0;  // the current chunk, now empty: bump from its start again
    } else {
      std::free(c.base);
      chunks.erase(chunks.begin() + std::ptrdiff_t(i));
    }
    return;
  }
  std::abort();  // not from this thread's arena: a programming error, and memory corruption if ignored
}

}  // namespace granpack
