// Large arrays on transparent huge pages. The first touch of fresh memory costs one page fault per 4 KiB
// page, and in a virtual machine that fault is expensive enough to cost more than the work that fills the
// array (docs/decisions.md, "Huge pages"). Advised with MADV_HUGEPAGE, one fault maps 2 MiB. The advice is a hint: where it is not honoured,
// nothing changes but the speed.
#pragma once
#include <cstddef>
#include <new>
#include <type_traits>
#include <vector>

namespace granpack {

// Advises the kernel to back [p, p + bytes) with huge pages; a no-op for small ranges.
void advise_huge_pages(const void* p, std::size_t bytes);

// v (empty) with room for n elements, advised before anything touches the memory.
template <class T>
void reserve_huge(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
  advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

// A vector of n copies of value, on huge pages.
template <class T>
std::vector<T> huge_vector(std::size_t n, const T& value = T()) {
  std::vector<T> v;
  reserve_huge(v, n);
  v.resize(n, value);
  return v;
}

// Memory for random-access working sets (the LS engine's per-particle arrays): blocks of 1 MiB or more are
// 2 MiB-aligned and rounded up to whole huge pages, so all of such an array is mapped by huge pages, not only
// the aligned middle of it. The gain here is the TLB, not the page faults: at N = 1e5 the engine reads ~20 MB
// at random, ~5000 small pages, far more than the TLB covers, and every event paid page walks (nested ones,
// in a virtual machine). Smaller blocks come from operator new as usual.
void* huge_page_allocate(std::size_t bytes);
void huge_page_deallocate(void* p, std::size_t bytes) noexcept;

template <class T>
struct HugePageAllocator {
  using value_type = T;
  using is_always_equal = std::true_type;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}
  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(huge_page_allocate(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept { huge_page_deallocate(p, n * sizeof(T)); }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const { return true; }
  template <class U>
  bool operator!=(const HugePageAllocator<U>&) const { return false; }
};

template <class T>
using HugePageVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace granpack
