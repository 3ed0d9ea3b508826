// The run's threads: every parallel step runs in an arena of at most the
// number of threads asked for.
#ifndef RENKA_INTERNAL_THREADS_H
#define RENKA_INTERNAL_THREADS_H

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace CGAL {
template <typename P>
class Surface_mesh;
}  // namespace CGAL

namespace Renka {
namespace internal {

/// Whether the face graph's dynamic property maps are arrays, so that threads
/// may write distinct elements of them at once while others read the graph (a
/// Surface_mesh; a Polyhedron_3's are hash maps).
template <typename TriangleMesh>
struct has_array_properties : std::false_type {};
template <typename P>
struct has_array_properties<CGAL::Surface_mesh<P>> : std::true_type {};

/// Whether the face graph's halfedges are numbered below 2^32, their
/// descriptors made from and converted to those numbers (a Surface_mesh), so
/// that a table may keep them as 32-bit indices.
template <typename TriangleMesh>
struct has_numbered_halfedges : std::false_type {};
template <typename P>
struct has_numbered_halfedges<CGAL::Surface_mesh<P>> : std::true_type {};

}  // namespace internal
}  // namespace Renka

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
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

namespace Renka {
namespace internal {

/// f(lo, hi) over blocks of [0, n) of at least `grain` elements, on `threads`
/// threads when more than one (with TBB), else once over the whole range; for
/// steps whose blocks write disjoint elements, so that the result does not
/// depend on the split.
template <typename F>
void for_blocks(int threads, std::size_t n, std::size_t grain, const F& f) {
#ifdef CGAL_LINKED_WITH_TBB
  if (threads > 1) {
    on_threads(threads, [&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                        [&](const tbb::blocked_range<std::size_t>& r) { f(r.begin(), r.end()); });
    });
    return;
  }
#endif
  (void)threads;
  (void)grain;
  f(std::size_t(0), n);
}

/// f() and g() at once, on `threads` threads when more than one (with TBB),
/// else one after the other: for two steps that touch disjoint data.
template <typename F, typename G>
void both(int threads, const F& f, const G& g) {
#ifdef CGAL_LINKED_WITH_TBB
  if (threads > 1) {
    on_threads(threads, [&] { tbb::parallel_invoke(f, g); });
    return;
  }
#endif
  (void)threads;
  f();
  g();
}

/// Arrays of at least huge_page_min_bytes are asked onto huge pages of
/// huge_page_bytes: the system then clears and maps 2 MiB a fault instead of
/// 4 KiB (in the virtual machines here 100 MB took 0.25 s at the first write,
/// 0.01-0.02 s in huge pages).
constexpr std::size_t huge_page_bytes = std::size_t(1) << 21;
constexpr std::size_t huge_page_min_bytes = std::size_t(1) << 22;

/// Asks Linux to back the huge-page-aligned part of [p, p + n) with huge
/// pages, before its first write; only advice: where the kernel does not
/// give them on request, nothing changes.
inline void advise_huge_pages(void* p, std::size_t n) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const std::uintptr_t first = (reinterpret_cast<std::uintptr_t>(p) + huge_page_bytes - 1) & ~(huge_page_bytes - 1);
  const std::uintptr_t last = (reinterpret_cast<std::uintptr_t>(p) + n) & ~(huge_page_bytes - 1);
  if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)p;
  (void)n;
#endif
}

/// An allocator which, on Linux, puts an array of huge_page_min_bytes or
/// more on huge pages, whole (aligned to them). For the run's large arrays. With `Unwritten`,
/// value-initialisation (resize(n)) leaves the elements unwritten, so that
/// assign_on_threads() writes them first.
template <typename T, bool Unwritten = false>
struct Huge_page_allocator : std::allocator<T> {
  using value_type = T;
  Huge_page_allocator() = default;
  template <typename U>
  Huge_page_allocator(const Huge_page_allocator<U, Unwritten>&) noexcept {}
  template <typename U>
  struct rebind {
    using other = Huge_page_allocator<U, Unwritten>;
  };
  T* allocate(std::size_t n) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (n <= std::size_t(-1) / sizeof(T) - huge_page_bytes && n * sizeof(T) >= huge_page_min_bytes) {
      const std::size_t bytes = (n * sizeof(T) + huge_page_bytes - 1) / huge_page_bytes * huge_page_bytes;
      void* p = std::aligned_alloc(huge_page_bytes, bytes);
      if (!p) throw std::bad_alloc();
      advise_huge_pages(p, bytes);
      return static_cast<T*>(p);
    }
#endif
    return std::allocator<T>::allocate(n);
  }
  void deallocate(T* p, std::size_t n) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (n * sizeof(T) >= huge_page_min_bytes) {
      std::free(p);
      return;
    }
#endif
    std::allocator<T>::deallocate(p, n);
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    if constexpr (Unwritten && sizeof...(Args) == 0) ::new (static_cast<void*>(p)) U;
    else ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  friend bool operator==(const Huge_page_allocator&, const Huge_page_allocator&) noexcept { return true; }
  friend bool operator!=(const Huge_page_allocator&, const Huge_page_allocator&) noexcept { return false; }
};

/// A vector for the run's large arrays.
template <typename T>
using Big_vector = std::vector<T, Huge_page_allocator<T>>;
template <typename T>
using Unwritten_allocator = Huge_page_allocator<T, true>;

/// A vector of a trivial type whose new elements assign_on_threads() writes first.
template <typename T>
using Threaded_vector = std::vector<T, Unwritten_allocator<T>>;

/// v = n copies of `value`, written on `threads` threads: the first write to
/// new memory costs far more than a later one (a page fault, the page cleared
/// by the system: in the virtual machines here 80 MB took 0.18 s the first
/// time and 0.003 s the second), and threads take their page faults at once.
template <typename T>
void assign_on_threads(Threaded_vector<T>& v, std::size_t n, const T& value, int threads) {
  static_assert(std::is_trivially_copyable<T>::value && std::is_trivially_destructible<T>::value,
                "assign_on_threads: a trivial type");
  v.clear();
  v.resize(n);  // unwritten
  for_blocks(threads, n, std::size_t(1) << 16, [&](std::size_t lo, std::size_t hi) {
    std::fill(v.begin() + std::ptrdiff_t(lo), v.begin() + std::ptrdiff_t(hi), value);
  });
}

}  // namespace internal
}  // namespace Renka

#endif
