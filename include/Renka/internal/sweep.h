// Gauss-Seidel sweeps: in storage order (the seed's), or multicolour, where
// the blocks of one colour share no vertex that one moves and another reads,
// and move concurrently; or in a given order by levels, concurrently within
// a level, with that order's moves to the bit (the worst-triangle stage).
#ifndef RENKA_INTERNAL_SWEEP_H
#define RENKA_INTERNAL_SWEEP_H

#include <Renka/internal/mesh_arrays.h>
#include <Renka/internal/relocation.h>
#include <Renka/internal/threads.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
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

/// Movers in blocks of consecutive storage order, the blocks coloured so that
/// no mover of a block reads or writes a vertex that a mover of another block
/// of its colour writes: the blocks of one colour move concurrently, each in
/// storage order. Blocks rather than single vertices, so that a thread sweeps
/// its vertices with the locality of the sequential order: a class of single
/// vertices spread over the whole mesh costs a pass over all of memory (on a
/// random sphere of 300 000 vertices, multicolour sweeps by vertex took 1.3
/// times the sequential sweep's time on one thread).
struct Colouring {
  std::vector<Index> order;         // movers, block by block, the blocks colour by colour
  std::vector<std::size_t> block;   // block j is order[block[j] .. block[j + 1])
  std::vector<std::size_t> colour;  // colour k is blocks colour[k] .. colour[k + 1] - 1
  std::vector<Index> block_of;      // by vertex: its block in storage order, or no_index (not a mover)
  std::vector<Index> colour_of;     // by block in storage order: its colour
};

/// Movers per block: enough work per task, and blocks that are patches of a
/// mesh numbered in space order (the run renumbers large meshes so).
constexpr std::size_t colouring_block_size = 1024;

/// Greedy colouring of the blocks of `movers` (in storage order) in block
/// order (deterministic): each takes the smallest colour that no block it
/// conflicts with already has. A mover reads its 1-ring and, with the
/// sharp-side rule, the apexes across its star's outer edges (m.outer). The
/// blocks each block reads from are found on `threads` threads (each
/// block's list the same), the rest in sequence.
inline Colouring colour_movers(const Mesh_arrays& m, const std::vector<Index>& movers, int threads = 1) {
  const std::size_t bs = colouring_block_size, nb = (movers.size() + bs - 1) / bs;
  std::vector<Index> block_of(m.pos.size(), no_index);
  for (std::size_t k = 0; k < movers.size(); ++k) block_of[movers[k]] = Index(k / bs);
  // the blocks each block reads from, then both directions
  std::vector<std::vector<Index>> adj(nb);
  for_blocks(threads, nb, 1, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t b = lo; b < hi; ++b) {
      std::vector<Index>& near = adj[b];
      auto note = [&](Index j) {
        if (j == no_index || block_of[j] == no_index || block_of[j] == b) return;
        if (std::find(near.begin(), near.end(), block_of[j]) == near.end()) near.push_back(block_of[j]);
      };
      for (std::size_t k = b * bs; k < std::min(movers.size(), (b + 1) * bs); ++k) {
        const Index i = movers[k];
        for (Index e = m.ring_begin[i]; e < m.ring_begin[i + 1]; ++e) {
          note(m.ring[e]);
          if (!m.outer.empty()) note(m.outer[e]);
        }
      }
    }
  });
  for (std::size_t b = 0; b < nb; ++b)
    for (Index c : adj[b])
      if (c > b && std::find(adj[c].begin(), adj[c].end(), Index(b)) == adj[c].end()) adj[c].push_back(Index(b));
  std::vector<Index> colour(nb, no_index);
  Index ncolours = 0;
  std::vector<std::uint8_t> taken;
  for (std::size_t b = 0; b < nb; ++b) {
    taken.assign(adj[b].size() + 1, 0);
    for (Index c : adj[b])
      if (colour[c] != no_index && colour[c] < taken.size()) taken[colour[c]] = 1;
    Index c = 0;
    while (taken[c]) ++c;
    colour[b] = c;
    ncolours = std::max(ncolours, c + 1);
  }
  // blocks colour by colour, in block order within a colour
  std::vector<Index> blocks(nb);
  for (std::size_t b = 0; b < nb; ++b) blocks[b] = Index(b);
  std::stable_sort(blocks.begin(), blocks.end(), [&](Index x, Index y) { return colour[x] < colour[y]; });
  Colouring out;
  out.colour.assign(ncolours + 1, 0);
  for (std::size_t b = 0; b < nb; ++b) ++out.colour[colour[b] + 1];
  for (Index c = 0; c < ncolours; ++c) out.colour[c + 1] += out.colour[c];
  out.order.reserve(movers.size());
  out.block.reserve(nb + 1);
  for (Index b : blocks) {
    out.block.push_back(out.order.size());
    out.order.insert(out.order.end(), movers.begin() + std::ptrdiff_t(b * bs),
                     movers.begin() + std::ptrdiff_t(std::min(movers.size(), (b + 1) * bs)));
  }
  out.block.push_back(out.order.size());
  out.block_of = std::move(block_of);
  out.colour_of = std::move(colour);
  return out;
}

/// Whether `col` still keeps apart what the movers read, the rings in `m`
/// having changed only at the vertices `touched` marks (after Lawson's
/// flips): a flip that joins two blocks of one colour breaks it. Removed
/// edges cannot. On `threads` threads (the answer is the same).
inline bool colouring_holds(const Mesh_arrays& m, const Colouring& col, const std::vector<std::uint8_t>& touched,
                            int threads = 1) {
  std::atomic<bool> broken{false};
  for_blocks(threads, touched.size(), std::size_t(1) << 14, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi && !broken.load(std::memory_order_relaxed); ++i) {
      if (!touched[i] || col.block_of[i] == no_index) continue;
      const Index b = col.block_of[i];
      auto apart = [&](Index j) {
        if (j == no_index) return true;
        const Index c = col.block_of[j];
        return c == no_index || c == b || col.colour_of[c] != col.colour_of[b];
      };
      for (Index e = m.ring_begin[i]; e < m.ring_begin[i + 1]; ++e)
        if (!apart(m.ring[e]) || (!m.outer.empty() && !apart(m.outer[e]))) {
          broken.store(true, std::memory_order_relaxed);
          return;
        }
    }
  });
  return !broken.load();
}

#ifdef CGAL_LINKED_WITH_TBB
/// The totals of f(lo, hi, scratch) over the pieces of [first, last) (at
/// least `grain` long) that TBB runs concurrently, a scratch buffer per
/// piece (not per vertex). The totals are counts and a largest move: the
/// same whatever the pieces.
template <typename F>
Sweep_totals parallel_totals(std::size_t first, std::size_t last, std::size_t grain, const F& f) {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(first, last, grain), Sweep_totals(),
      [&](const tbb::blocked_range<std::size_t>& r, Sweep_totals acc) {
        std::vector<Star_entry> scratch;
        acc.add(f(r.begin(), r.end(), scratch));
        return acc;
      },
      [](Sweep_totals a, const Sweep_totals& b) {
        a.add(b);
        return a;
      });
}

/// One multicolour sweep on `threads` threads: colours one after the other,
/// the blocks of a colour concurrently, each block in storage order. The
/// result does not depend on the number of threads, since a block reads only
/// vertices that no other block of its colour writes.
template <typename Relocate>
Sweep_totals sweep_multicolour(Mesh_arrays& m, const Colouring& col, const Relocate& relocate,
                               std::vector<Vertex_category>& category, int threads) {
  Sweep_totals total;
  on_threads(threads, [&] {
    const Index* base = col.order.data();
    for (std::size_t c = 0; c + 1 < col.colour.size(); ++c)
      total.add(parallel_totals(col.colour[c], col.colour[c + 1], 1,
                                [&](std::size_t lo, std::size_t hi, std::vector<Star_entry>& scratch) {
                                  Sweep_totals t;
                                  for (std::size_t b = lo; b != hi; ++b)
                                    t.add(sweep_range(m, base + col.block[b], base + col.block[b + 1], relocate,
                                                      category, scratch));
                                  return t;
                                }));
  });
  return total;
}

/// The movers of a sweep in a given order (the worst-triangle stage's, worst
/// first), in levels: a mover's level is one above the highest level of the
/// movers before it in `order` that it conflicts with, that is, that it reads
/// (its ring and, with the sharp-side rule, the apexes across its star's outer
/// edges) or that read it. No two movers of a level conflict, and when a level
/// runs, every mover before it in `order` that it conflicts with has moved and
/// none after it has: the levels one after the other, each concurrently, give
/// the sweep in `order`, to the bit, on any number of threads.
struct Levels {
  std::vector<Index> order;         // the movers level by level, each level in `order`'s order
  std::vector<std::size_t> begin;   // level l is order[begin[l] .. begin[l + 1])
};

inline Levels level_movers(const Mesh_arrays& m, const std::vector<Index>& order) {
  std::vector<Index> rank(m.pos.size(), no_index);
  for (std::size_t k = 0; k < order.size(); ++k) rank[order[k]] = Index(k);
  // by rank: the level so far (raised by the movers before it that read it)
  std::vector<Index> level(order.size(), 0);
  Index levels = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Index i = order[k];
    Index l = level[k];
    auto each_read = [&](const auto& f) {
      for (Index e = m.ring_begin[i]; e < m.ring_begin[i + 1]; ++e) {
        f(m.ring[e]);
        if (!m.outer.empty() && m.outer[e] != no_index) f(m.outer[e]);
      }
    };
    each_read([&](Index j) {
      if (rank[j] < k) l = std::max(l, level[rank[j]] + 1);
    });
    level[k] = l;
    each_read([&](Index j) {
      if (rank[j] != no_index && rank[j] > k) level[rank[j]] = std::max(level[rank[j]], l + 1);
    });
    levels = std::max(levels, l + 1);
  }
  Levels out;
  out.begin.assign(std::size_t(levels) + 1, 0);
  for (Index l : level) ++out.begin[l + 1];
  for (Index l = 0; l < levels; ++l) out.begin[l + 1] += out.begin[l];
  out.order.resize(order.size());
  std::vector<std::size_t> fill(out.begin.begin(), out.begin.end() - 1);
  for (std::size_t k = 0; k < order.size(); ++k) out.order[fill[level[k]]++] = order[k];
  return out;
}

/// A sweep in the order that `levels` was made from, level by level on
/// `threads` threads: the same moves to the bit as sweep_range over that order.
template <typename Relocate>
Sweep_totals sweep_levels(Mesh_arrays& m, const Levels& levels, const Relocate& relocate,
                          std::vector<Vertex_category>& category, int threads) {
  Sweep_totals total;
  on_threads(threads, [&] {
    const Index* base = levels.order.data();
    for (std::size_t l = 0; l + 1 < levels.begin.size(); ++l)
      total.add(parallel_totals(levels.begin[l], levels.begin[l + 1], 4,
                                [&](std::size_t lo, std::size_t hi, std::vector<Star_entry>& scratch) {
                                  return sweep_range(m, base + lo, base + hi, relocate, category, scratch);
                                }));
  });
  return total;
}

/// Triangles per block of parallel_figures: fixed, so that the blocks, and
/// with them the bits of the sums, do not depend on the number of threads.
constexpr std::size_t figure_block_size = std::size_t(1) << 15;

/// compute_figures on `threads` threads: blocks of figure_block_size triangles
/// summed concurrently, merged in block order. The sums differ from the
/// sequential ones in their last bits, but not with the number of threads.
inline Mesh_figures parallel_figures(const Mesh_arrays& m, const double* density, int threads,
                                     Figure_set set = Figure_set::iteration, const std::uint8_t* movable = nullptr) {
  const std::size_t nb = (m.tri.size() + figure_block_size - 1) / figure_block_size;
  std::vector<Figure_sum> part(nb, Figure_sum(set));
  for_blocks(threads, nb, 1, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t b = lo; b != hi; ++b)
      sum_triangles(m.pos, m.tri, density, b * figure_block_size, std::min(m.tri.size(), (b + 1) * figure_block_size),
                    part[b], movable);
  });
  Figure_sum sum(set);
  for (const Figure_sum& p : part) sum.merge(p);
  return sum.result();
}
#endif

}  // namespace internal
}  // namespace Renka

#endif
