// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_TOOL_THREAD_LIMIT_H
#define MSSEG_TOOL_THREAD_LIMIT_H

#include <cstddef>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>

#include <optional>
#endif

/// At most `threads` threads (0: all cores) for the library's parallel steps while it lives:
/// `--threads`. Without TBB the library runs on one thread, and this does nothing.
class Thread_limit {
public:
  explicit Thread_limit(std::size_t threads) {
#ifdef CGAL_LINKED_WITH_TBB
    if (threads > 0)
      limit_.emplace(tbb::global_control::max_allowed_parallelism, threads);
#else
    (void)threads;
#endif
  }
  Thread_limit(const Thread_limit &) = delete;
  Thread_limit &operator=(const Thread_limit &) = delete;

private:
#ifdef CGAL_LINKED_WITH_TBB
  std::optional<tbb::global_control> limit_;
#endif
};

#endif
