// A bump arena on transparent huge pages for containers that allocate many medium blocks and free them all
// together, such as the cell and vertex containers of a CGAL triangulation (growing blocks of a few hundred
// KiB, too small each for huge pages on their own). A triangulation's first touch of its memory otherwise
// costs a page fault per 4 KiB (util/huge_pages.hpp), a sizeable share of the Voronoi engine's time
// (docs/decisions.md, "Voronoi volumes"). Memory comes in 32 MiB chunks advised with MADV_HUGEPAGE; a chunk is returned to
// the system when the last block in it is freed. Per thread; a block must be freed by the thread that
// allocated it.
#pragma once
#include <cstddef>
#include <limits>
#include <new>
#include <type_traits>
#include <utility>

namespace granpack {

void* huge_arena_allocate(std::size_t bytes);
void huge_arena_deallocate(void* p, std::size_t bytes);

// A standard allocator over the arena (for std::allocator specialisations of the project's own types).
template <class T>
struct HugeArenaAllocator {
  using value_type = T;
  using pointer = T*;
  using const_pointer = const T*;
  using reference = T&;
  using const_reference = const T&;
  using size_type = std::size_t;
  using difference_type = std::ptrdiff_t;
  using is_always_equal = std::true_type;
  using propagate_on_container_move_assignment = std::true_type;

  HugeArenaAllocator() = default;
  template <class U>
  HugeArenaAllocator(const HugeArenaAllocator<U>&) {}

  T* allocate(std::size_t n) {
    if (n > std::numeric_limits<std::size_t>::max() / sizeof(T)) throw std::bad_alloc();
    return static_cast<T*>(huge_arena_allocate(n * sizeof(T)));
  }
  T* allocate(std::size_t n, const void*) { return allocate(n); }
  void deallocate(T* p, std::size_t n) { huge_arena_deallocate(p, n * sizeof(T)); }
  // libstdc++'s allocator_traits<std::allocator<T>> calls these directly
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <class U>
  void destroy(U* p) {
    p->~U();
  }
  std::size_t max_size() const { return std::numeric_limits<std::size_t>::max() / sizeof(T); }
  bool operator==(const HugeArenaAllocator&) const { return true; }
  bool operator!=(const HugeArenaAllocator&) const { return false; }
};

}  // namespace granpack
