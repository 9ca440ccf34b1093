// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's only contact with TBB: loops, a sort, per-thread buffers and the thread count,
// each chosen by a `ConcurrencyTag` as CGAL's packages take it. `CGAL::Parallel_tag` runs
// them on TBB (and needs `CGAL_LINKED_WITH_TBB`); `CGAL::Sequential_tag` runs them on the
// calling thread. Every caller gives the same result either way.
#ifndef MSSEG_INTERNAL_CONCURRENCY_H
#define MSSEG_INTERNAL_CONCURRENCY_H

#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <cstddef>
#include <type_traits>

namespace msseg {
namespace internal {

/// whether `ConcurrencyTag` asks for TBB; a compile error if it does and TBB is not linked.
template <class ConcurrencyTag> constexpr bool runs_in_parallel() {
  constexpr bool parallel = std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value;
#ifndef CGAL_LINKED_WITH_TBB
  static_assert(!parallel, "CGAL::Parallel_tag needs TBB (CGAL_LINKED_WITH_TBB): use "
                           "CGAL::Parallel_if_available_tag or CGAL::Sequential_tag");
#endif
  return parallel;
}

/// calls `body(first, last)` on blocks of about `grain` indices that cover [0, `n`), on
/// several threads at once under `CGAL::Parallel_tag`.
template <class ConcurrencyTag, class Body>
void for_each_block(std::size_t n, std::size_t grain, Body body) {
  if constexpr (runs_in_parallel<ConcurrencyTag>()) {
#ifdef CGAL_LINKED_WITH_TBB
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, std::max<std::size_t>(1, grain)),
                      [&](const tbb::blocked_range<std::size_t> &r) { body(r.begin(), r.end()); });
#endif
  } else {
    (void)grain;
    if (n > 0)
      body(std::size_t(0), n);
  }
}

/// calls `body(i)` for every i in [0, `n`), each on any thread under `CGAL::Parallel_tag`.
template <class ConcurrencyTag, class Body> void for_each_index(std::size_t n, Body body) {
  for_each_block<ConcurrencyTag>(n, 1, [&](std::size_t first, std::size_t last) {
    for (std::size_t i = first; i < last; ++i)
      body(i);
  });
}

/// sorts [`first`, `last`) by `operator<`; with distinct elements, the one order either way.
template <class ConcurrencyTag, class Iterator> void sort(Iterator first, Iterator last) {
  if constexpr (runs_in_parallel<ConcurrencyTag>()) {
#ifdef CGAL_LINKED_WITH_TBB
    tbb::parallel_sort(first, last);
#endif
  } else {
    std::sort(first, last);
  }
}

/// the slots of the calling thread's TBB task arena; 1 sequentially. A `tbb::global_control`
/// limit does not show in it: see `number_of_threads()`.
template <class ConcurrencyTag> std::size_t arena_concurrency() {
  if constexpr (runs_in_parallel<ConcurrencyTag>()) {
#ifdef CGAL_LINKED_WITH_TBB
    return std::size_t(std::max(1, tbb::this_task_arena::max_concurrency()));
#endif
  }
  return 1;
}

/// the threads that `for_each_block()` may use at once: the arena's, capped by a
/// `tbb::global_control` limit; 1 sequentially.
template <class ConcurrencyTag> std::size_t number_of_threads() {
  if constexpr (runs_in_parallel<ConcurrencyTag>()) {
#ifdef CGAL_LINKED_WITH_TBB
    return std::min(
        arena_concurrency<ConcurrencyTag>(),
        tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
#endif
  }
  return 1;
}

/// A `T` for each thread that runs `for_each_block()`'s bodies: `local()` is the calling
/// thread's, default-constructed on first use.
template <class ConcurrencyTag, class T> class Per_thread {
public:
  T &local() {
    if constexpr (runs_in_parallel<ConcurrencyTag>())
      return values_.local();
    else
      return values_;
  }

private:
#ifdef CGAL_LINKED_WITH_TBB
  std::conditional_t<runs_in_parallel<ConcurrencyTag>(), tbb::enumerable_thread_specific<T>, T>
      values_;
#else
  T values_;
#endif
};

} // namespace internal
} // namespace msseg

#endif
