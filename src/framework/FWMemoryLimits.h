#pragma once

#include <algorithm>
#include <cstdint>

#include <unistd.h>

// How much memory a file may make FGControl allocate. Header-only and
// Qt-free, like FWError, so that the engine's readers share the limits with
// the setup loader (docs/file-formats.md, "Limits").
namespace FWMemoryLimits {

// The machine's physical memory in bytes (0 if the system does not say).
inline std::uint64_t physicalMemoryBytes() {
    const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
    return pages > 0 && pageSize > 0 ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(pageSize) : 0;
}

// The most table entries (doubles: factor tables, and for the interchange
// formats every variable's states too) that one file may ask for in total:
// 2^27 (1 GiB), or an eighth of the physical memory when that is less, so
// that the copies inference makes still fit.
inline std::int64_t maxEntriesPerFile() {
    const std::int64_t fixed = std::int64_t(1) << 27;
    const std::uint64_t memory = physicalMemoryBytes();
    if (memory == 0) return fixed;
    return std::max<std::int64_t>(1 << 20, std::min<std::int64_t>(fixed, static_cast<std::int64_t>(memory / 8 / 8)));
}

}  // namespace FWMemoryLimits
