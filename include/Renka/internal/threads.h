// The run's threads: every parallel step runs in an arena of at most the
// number of threads asked for.
#ifndef RENKA_INTERNAL_THREADS_H
#define RENKA_INTERNAL_THREADS_H

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/task_arena.h>

#include <algorithm>

namespace Renka {
namespace internal {

/// f() on at most `threads` threads, and its result. More threads than cores
/// cannot help, and TBB warns about them.
template <typename F>
auto on_threads(int threads, const F& f) {
  tbb::task_arena arena(std::min(threads, tbb::this_task_arena::max_concurrency()));
  return arena.execute(f);
}

}  // namespace internal
}  // namespace Renka

#endif
#endif
