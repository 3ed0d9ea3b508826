// The feature graph found on an input: sharp edges, with the loose short
// fragments that noise makes on scans taken out.
#ifndef RENKA_INTERNAL_FEATURES_H
#define RENKA_INTERNAL_FEATURES_H

#include <Renka/internal/surface_model.h>
#include <Renka/internal/vec3.h>

#include <array>
#include <cstdint>
#include <vector>

namespace Renka {
namespace internal {

/// The loose chain that starts at vertex v (on one live feature edge) and runs
/// through vertices on two, up to `max_edges` edges.
inline std::vector<Index> loose_chain(Index v, const std::vector<std::array<Index, 2>>& edges,
                                      const std::vector<Index>& begin, const std::vector<Index>& at,
                                      const std::vector<std::uint8_t>& keep, const std::vector<Index>& degree,
                                      int max_edges) {
  auto live_edge_at = [&](Index u, Index other_than) {
    for (Index k = begin[u]; k < begin[u + 1]; ++k)
      if (keep[at[k]] && at[k] != other_than) return at[k];
    return no_index;
  };
  std::vector<Index> chain;
  Index cur = v, e = live_edge_at(v, no_index);
  while (e != no_index && int(chain.size()) < max_edges) {
    chain.push_back(e);
    cur = edges[e][0] == cur ? edges[e][1] : edges[e][0];
    if (degree[cur] != 2) break;
    e = live_edge_at(cur, e);
  }
  return chain;
}

/// Clears `keep` on the kept edges of every connected piece of kept edges
/// that has fewer than `min_edges` of them.
inline void drop_small_pieces(const std::vector<std::array<Index, 2>>& edges, std::size_t nv, int min_edges,
                              std::vector<std::uint8_t>& keep) {
  std::vector<Index> root(nv);
  for (Index v = 0; v < nv; ++v) root[v] = v;
  auto find = [&](Index v) {
    while (root[v] != v) v = root[v] = root[root[v]];
    return v;
  };
  for (std::size_t k = 0; k < edges.size(); ++k)
    if (keep[k]) root[find(edges[k][0])] = find(edges[k][1]);
  std::vector<Index> count(nv, 0);
  for (std::size_t k = 0; k < edges.size(); ++k)
    if (keep[k]) ++count[find(edges[k][0])];
  for (std::size_t k = 0; k < edges.size(); ++k)
    if (keep[k] && int(count[find(edges[k][0])]) < min_edges) keep[k] = 0;
}

/// Which of the feature `edges` (vertex index pairs, vertices below `nv`) to
/// keep: a chain of fewer than `min_edges` edges, through vertices on two
/// feature edges, that ends at a vertex on no other feature edge is dropped,
/// and so on until none is left; then so is every connected piece of fewer
/// than `min_edges` edges (what is left of those is a small closed loop, such
/// as the three sharp edges of a flap folded over on a scan). Feature lines of
/// CAD parts are long or end at corners; a sharp edge that noise or a needle
/// makes on a scan is loose.
inline std::vector<std::uint8_t> prune_loose_features(const std::vector<std::array<Index, 2>>& edges, std::size_t nv,
                                                      int min_edges) {
  std::vector<std::uint8_t> keep(edges.size(), 1);
  std::vector<Index> begin, at, degree(nv, 0);
  incident_elements(edges, nv, begin, at);
  for (Index v = 0; v < nv; ++v) degree[v] = begin[v + 1] - begin[v];
  for (bool changed = true; changed;) {
    changed = false;
    for (Index v = 0; v < nv; ++v) {
      if (degree[v] != 1) continue;
      const std::vector<Index> chain = loose_chain(v, edges, begin, at, keep, degree, min_edges);
      if (int(chain.size()) >= min_edges) continue;
      for (Index c : chain) {
        keep[c] = 0;
        --degree[edges[c][0]];
        --degree[edges[c][1]];
      }
      changed = true;
    }
  }
  drop_small_pieces(edges, nv, min_edges, keep);
  return keep;
}

}  // namespace internal
}  // namespace Renka

#endif
