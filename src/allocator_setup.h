// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_TOOL_ALLOCATOR_SETUP_H
#define MSSEG_TOOL_ALLOCATOR_SETUP_H

namespace msseg_tool {

/// The glibc malloc tunables the tool runs under, unless the caller set `GLIBC_TUNABLES`:
/// - `hugetlb=1`: the heap is backed by transparent huge pages where the kernel offers them
///   on request (`madvise` mode): a first touch then faults once per 2 MiB, not per 4 KiB;
/// - `mmap_threshold` at its largest (32 MiB), `trim_threshold` and `top_pad` high: blocks
///   freed between stages stay in the heap and are reused instead of mapped and faulted anew.
/// On igea, page faults took more than half of reading and a tenth of the whole process
/// (`doc/performance.md`).
inline constexpr const char *malloc_tunables =
    "glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=33554432:"
    "glibc.malloc.trim_threshold=1073741824:glibc.malloc.top_pad=67108864";

/// glibc reads its tunables only at start-up, so the tool starts itself once more with them
/// set. It goes on as it is where that fails, where `GLIBC_TUNABLES` is already set (the
/// second start, or a caller's own choice), or off glibc on Linux.
void restart_with_malloc_tunables(char **argv);

} // namespace msseg_tool

#endif
