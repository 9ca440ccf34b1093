// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "allocator_setup.h"

#include <cstdlib>

#if defined(__GLIBC__) && defined(__linux__)
#include <unistd.h>
#endif

namespace msseg_tool {

void restart_with_malloc_tunables(char **argv) {
#if defined(__GLIBC__) && defined(__linux__)
  if (std::getenv("GLIBC_TUNABLES") != nullptr)
    return;
  if (setenv("GLIBC_TUNABLES", malloc_tunables, 1) != 0)
    return;
  execv("/proc/self/exe", argv); // returns only on failure
  unsetenv("GLIBC_TUNABLES");
#else
  (void)argv;
#endif
}

} // namespace msseg_tool
