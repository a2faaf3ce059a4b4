#pragma once
// Big buffers that are filled once (a scan's points, the DBAF cloud's slabs)
// ask the kernel for 2 MB pages (transparent huge pages in "madvise" mode, the
// Debian default). In 4 KB pages each was faulted in page by page: 1,800 page
// faults for 7 MB, which cost `decide` more than its arithmetic in a virtual
// machine (docs/benchmarks.md). Only a hint: where the kernel does not offer
// huge pages, nothing changes; the bytes are the same either way.
#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace unpile {

// Reserves room for n elements, and when they take 2 MB or more, 2 MB more, so
// that whole 2 MB pages cover most of them (what lies beyond the last element
// is never touched), and advises huge pages over those.
template <class T>
void reserveOnHugePages(std::vector<T>& v, std::size_t n) {
  constexpr std::size_t kHugePage = std::size_t{1} << 21;
  if (n * sizeof(T) < kHugePage) {
    v.reserve(n);
    return;
  }
  v.reserve(n + kHugePage / sizeof(T));
  const std::uintptr_t start = reinterpret_cast<std::uintptr_t>(v.data());
  const std::uintptr_t begin = (start + kHugePage - 1) & ~std::uintptr_t{kHugePage - 1};
  const std::uintptr_t end = (start + v.capacity() * sizeof(T)) & ~std::uintptr_t{kHugePage - 1};
#ifdef MADV_HUGEPAGE  // Linux
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
}

}  // namespace unpile
