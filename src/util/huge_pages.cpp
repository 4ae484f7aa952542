#include "util/huge_pages.hpp"

#include <sys/mman.h>

#include <cstdint>
#include <new>

namespace granpack {

void advise_huge_pages(const void* p, std::size_t bytes) {
  constexpr std::size_t kHuge = std::size_t(2) << 20;
  if (bytes < 2 * kHuge) return;  // below two huge pages there is little to gain
#ifdef MADV_HUGEPAGE
  // The whole 4 KiB pages inside the range; the kernel uses huge pages where 2 MiB-aligned blocks fit.
  constexpr std::uintptr_t kPage = 4096;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(p) + kPage - 1) & ~(kPage - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(kPage - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
}

namespace {
constexpr std::size_t kHugePage = std::size_t(2) << 20;
constexpr std::size_t kHugeFrom = std::size_t(1) << 20;  // blocks this large are given whole huge pages
}  // namespace

void* huge_page_allocate(std::size_t bytes) {
  if (bytes < kHugeFrom) return ::operator new(bytes);
  const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  void* p = ::operator new(rounded, std::align_val_t(kHugePage));
#ifdef MADV_HUGEPAGE
  madvise(p, rounded, MADV_HUGEPAGE);
#endif
  return p;
}

void huge_page_deallocate(void* p, std::size_t bytes) noexcept {
  if (bytes < kHugeFrom) {
    ::operator delete(p);
    return;
  }
  ::operator delete(p, std::align_val_t(kHugePage));
}

}  // namespace granpack
