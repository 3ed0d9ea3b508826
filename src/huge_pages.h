// The tool's large allocations on transparent huge pages where the kernel
// gives them on request (/sys/kernel/mm/transparent_hugepage/enabled set to
// "madvise", Debian's default). A run on a large mesh fills hundreds of MB of
// fresh memory: reading the file, checking and building the mesh, the run's
// set-up and the Hausdorff figure's samples, and in a virtual machine each 4 KiB
// page's first touch costs microseconds; a 2 MiB page is one first touch for 512 of them.
// Include this header in exactly one translation unit of a program: it
// replaces the global operator new.
#ifndef RENKA_SRC_HUGE_PAGES_H
#define RENKA_SRC_HUGE_PAGES_H

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

#include <Renka/internal/threads.h>

namespace renka_cli {

/// Blocks of at least this many bytes are advised onto huge pages, as the library's large arrays.
constexpr std::size_t huge_page_advice_min = Renka::internal::huge_page_min_bytes;
using Renka::internal::advise_huge_pages;

}  // namespace renka_cli

// Sanitizers bring their own allocator: theirs stays.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define RENKA_OWN_OPERATOR_NEW 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define RENKA_OWN_OPERATOR_NEW 0
#endif
#endif
#ifndef RENKA_OWN_OPERATOR_NEW
#define RENKA_OWN_OPERATOR_NEW 1
#endif

#if RENKA_OWN_OPERATOR_NEW
// malloc and free underneath, as the standard library's own operator new:
// every other form of new and delete (arrays, nothrow, aligned) stays
// compatible with these.
void* operator new(std::size_t n) {
  for (;;) {
    if (void* p = std::malloc(n > 0 ? n : 1)) {
      if (n >= renka_cli::huge_page_advice_min) renka_cli::advise_huge_pages(p, n);
      return p;
    }
    const std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}
// GCC 12 takes free() in a replaced delete for a mismatch with new
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#endif

#endif
