#include "util/huge_pages.hpp"

#include <cstdint>
#include <sys/mman.h>

namespace texgraph {

void adviseHugePages(void* data, std::size_t bytes) {
    constexpr std::size_t kHugePage = std::size_t{2} << 20;
    if (data == nullptr || bytes < 4 * kHugePage) return;
    const auto first = reinterpret_cast<std::uintptr_t>(data);
    const auto begin = (first + kHugePage - 1) & ~(kHugePage - 1);
    const auto end = (first + bytes) & ~(kHugePage - 1);
    if (end > begin) (void)madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

} // namespace texgraph
