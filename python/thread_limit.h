// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The keyword `threads`: at most that many threads (0: all cores) for the library's parallel
// steps during one call, as the tool's --threads. Without TBB the library runs on one thread.
#ifndef MSSEG_PYTHON_THREAD_LIMIT_H
#define MSSEG_PYTHON_THREAD_LIMIT_H

#include <cstddef>
#include <optional>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

namespace msseg_python {

#ifdef CGAL_LINKED_WITH_TBB
using Thread_limit = std::optional<tbb::global_control>;
#else
struct Thread_limit {};
#endif

/// sets `limit` to allow `threads` threads (0: leaves TBB's default) until it is destroyed.
inline void limit_threads(Thread_limit &limit, std::size_t threads) {
#ifdef CGAL_LINKED_WITH_TBB
  if (threads > 0)
    limit.emplace(tbb::global_control::max_allowed_parallelism, threads);
#else
  (void)limit;
  (void)threads;
#endif
}

} // namespace msseg_python

#endif
