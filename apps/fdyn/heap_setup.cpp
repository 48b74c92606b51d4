#include "heap_setup.hpp"

#include <cstddef>

#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#endif

namespace fdyn::cli {

#if defined(__linux__) && defined(__GLIBC__)
namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;  //!< [B] transparent huge page (x86-64, arm64)
constexpr std::size_t kHeapStep = std::size_t{64} << 20;  //!< [B] heap growth step (address space only)
//! [B] blocks from this size on are mapped on their own: glibc's largest setting (4 M longs, 32 MB).
constexpr int kOwnMappingFrom = 4 * 1024 * 1024 * static_cast<int>(sizeof(long));
constexpr int kNeverTrim = 1 << 30;  //!< [B] free heap top kept up to this size: in practice always
}  // namespace
#endif

void set_up_heap() {
#if defined(__linux__) && defined(__GLIBC__)
  if (mallopt(M_MMAP_THRESHOLD, kOwnMappingFrom) != 1) return;
  mallopt(M_TRIM_THRESHOLD, kNeverTrim);
  mallopt(M_TOP_PAD, static_cast<int>(kHeapStep));
  // Grow the heap now (a block larger than what is left at its top; freed, its room stays in the
  // heap), then mark the grown range, whole huge pages only.
  char* const before = static_cast<char*>(sbrk(0));
  void* volatile block = std::malloc(kHugePage);  // (volatile: the compiler may not drop the pair)
  char* const after = static_cast<char*>(sbrk(0));
  std::free(block);
  if (before == reinterpret_cast<char*>(-1) || after <= before) return;  // not a brk heap (another allocator)
  const auto lo = (reinterpret_cast<std::uintptr_t>(before) + kHugePage - 1) & ~(kHugePage - 1);
  const auto hi = reinterpret_cast<std::uintptr_t>(after) & ~(kHugePage - 1);
  if (hi <= lo || madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE) != 0) return;  // (advice: may be refused)
  // The heap's free top starts below the first huge page, and growing the heap wrote a chunk header
  // in that page's range (which then stays in small pages): one block from the free top up to the
  // second huge page, kept for the whole run and never written (address space only), so that the
  // run's allocations start on huge pages.
  const auto top = reinterpret_cast<std::uintptr_t>(after) - mallinfo2().keepcost;
  const std::uintptr_t start = lo + kHugePage;
  constexpr std::uintptr_t kChunkHeader = 2 * sizeof(std::size_t);
  if (hi > start && start > top + 2 * kChunkHeader) {
    [[maybe_unused]] void* volatile below_huge_pages = std::malloc(start - top - kChunkHeader);  // (not freed)
  }
#endif
}

}  // namespace fdyn::cli
