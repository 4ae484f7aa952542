// Large arrays on transparent huge pages. The first touch of fresh memory costs one page fault per 4 KiB
// page, and in a virtual machine that fault is expensive (24 us per page measured on the project's build
// machines: a 24 MB array costs 0.15 s before any work is done, more than the neighbour search that fills
// it). Advised with MADV_HUGEPAGE, one fault maps 2 MiB. The advice is a hint: where it is not honoured,
// nothing changes but the speed.
#pragma once
#include <cstddef>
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

}  // namespace granpack
