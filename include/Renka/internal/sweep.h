// Gauss-Seidel sweeps: in storage order (the seed's), or multicolour, where
// the vertices of one colour class share no edge and move concurrently.
#ifndef RENKA_INTERNAL_SWEEP_H
#define RENKA_INTERNAL_SWEEP_H

#include <Renka/internal/mesh_arrays.h>
#include <Renka/internal/relocation.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>
#include <tbb/task_arena.h>
#endif

namespace Renka {
namespace internal {

/// What one sweep counted.
struct Sweep_totals {
  std::size_t corners = 0, creases = 0, rejected = 0;
  double max_displacement = 0;
  void add(const Sweep_totals& o) {
    corners += o.corners;
    creases += o.creases;
    rejected += o.rejected;
    max_displacement = std::max(max_displacement, o.max_displacement);
  }
};

/// Moves vertices `first..last` of `order` one after the other (Gauss-Seidel).
/// `relocate(i, scratch)` returns a Move_result-like value for vertex i.
template <typename Relocate>
Sweep_totals sweep_range(Mesh_arrays& m, const Index* first, const Index* last, const Relocate& relocate,
                         std::vector<Vertex_category>& category, std::vector<Star_entry>& scratch) {
  Sweep_totals t;
  if (scratch.size() < m.max_ring) scratch.resize(m.max_ring);  // outside the per-vertex loop
  for (const Index* it = first; it != last; ++it) {
    const Index i = *it;
    const auto r = relocate(i, scratch.data());
    category[i] = r.category;
    t.corners += r.category == Vertex_category::corner;
    t.creases += r.category == Vertex_category::crease;
    t.rejected += r.rejected;
    t.max_displacement = std::max(t.max_displacement, r.displacement);
    m.pos[i] = r.position;
  }
  return t;
}

/// Movers grouped by colour: no two vertices of a class are adjacent.
struct Colouring {
  std::vector<Index> order;        // movers, class by class, storage order within a class
  std::vector<std::size_t> begin;  // class k is order[begin[k] .. begin[k + 1])
};

/// Greedy colouring of the movers in storage order (deterministic): each takes
/// the smallest colour none of its already coloured neighbours has.
inline Colouring colour_movers(const Mesh_arrays& m, const std::vector<Index>& movers) {
  std::vector<Index> colour(m.pos.size(), no_index);
  std::vector<std::uint8_t> taken(m.max_ring + 2, 0);
  Index ncolours = 0;
  for (Index i : movers) {
    const Index b = m.ring_begin[i], e = m.ring_begin[i + 1];
    for (Index k = b; k < e; ++k) {
      const Index c = colour[m.ring[k]];
      if (c != no_index && c < taken.size()) taken[c] = 1;
    }
    Index c = 0;
    while (taken[c]) ++c;
    colour[i] = c;
    ncolours = std::max(ncolours, c + 1);
    for (Index k = b; k < e; ++k) {
      const Index d = colour[m.ring[k]];
      if (d != no_index && d < taken.size()) taken[d] = 0;
    }
  }
  Colouring out;
  out.begin.assign(ncolours + 1, 0);
  for (Index i : movers) ++out.begin[colour[i] + 1];
  for (Index c = 0; c < ncolours; ++c) out.begin[c + 1] += out.begin[c];
  out.order.resize(movers.size());
  std::vector<std::size_t> fill(out.begin.begin(), out.begin.end() - 1);
  for (Index i : movers) out.order[fill[colour[i]]++] = i;
  return out;
}

#ifdef CGAL_LINKED_WITH_TBB
/// One multicolour sweep on `threads` threads: classes one after the other,
/// the vertices of a class concurrently. The result does not depend on the
/// number of threads, since a vertex reads only its 1-ring, of other colours.
template <typename Relocate>
Sweep_totals sweep_multicolour(Mesh_arrays& m, const Colouring& col, const Relocate& relocate,
                               std::vector<Vertex_category>& category, int threads) {
  Sweep_totals total;
  // more threads than cores cannot help, and TBB warns about them
  tbb::task_arena arena(std::min(threads, tbb::this_task_arena::max_concurrency()));
  arena.execute([&] {
    for (std::size_t c = 0; c + 1 < col.begin.size(); ++c) {
      const Index* base = col.order.data();
      const Sweep_totals t = tbb::parallel_reduce(
          tbb::blocked_range<std::size_t>(col.begin[c], col.begin[c + 1], 1024), Sweep_totals(),
          [&](const tbb::blocked_range<std::size_t>& r, Sweep_totals acc) {
            std::vector<Star_entry> scratch;  // per chunk, not per vertex
            acc.add(sweep_range(m, base + r.begin(), base + r.end(), relocate, category, scratch));
            return acc;
          },
          [](Sweep_totals a, const Sweep_totals& b) {
            a.add(b);
            return a;
          });
      total.add(t);
    }
  });
  return total;
}
#endif

}  // namespace internal
}  // namespace Renka

#endif
