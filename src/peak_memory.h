// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_TOOL_PEAK_MEMORY_H
#define MSSEG_TOOL_PEAK_MEMORY_H

#include <sys/resource.h>

namespace msseg_tool {

/// the high-water mark of this process's resident memory so far, in MB.
inline double peak_resident_megabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0; // kilobytes on Linux
}

} // namespace msseg_tool

#endif
