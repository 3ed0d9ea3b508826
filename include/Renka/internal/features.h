// The feature graph found on an input: sharp edges, with the loose short
// fragments that noise makes on scans taken out.
#ifndef RENKA_INTERNAL_FEATURES_H
#define RENKA_INTERNAL_FEATURES_H

#include <Renka/internal/vec3.h>

#include <array>
#include <cstdint>
#include <vector>

namespace Renka {
namespace internal {

/// Which of the feature `edges` (vertex index pairs, vertices below `nv`) to
/// keep: a chain of fewer than `min_edges` edges, through vertices on two
/// feature edges, that ends at a vertex on no other feature edge is dropped,
/// and so on until none is left. Feature lines of CAD parts are long or end
/// at corners; a sharp edge that noise or a needle makes on a scan is loose.
inline std::vector<std::uint8_t> prune_loose_features(const std::vector<std::array<Index, 2>>& edges, std::size_t nv,
                                                      int min_edges) {
  std::vector<std::uint8_t> keep(edges.size(), 1);
  std::vector<Index> begin(nv + 1, 0), degree(nv, 0);
  for (const auto& e : edges)
    for (Index v : e) ++begin[v + 1];
  for (std::size_t i = 0; i < nv; ++i) begin[i + 1] += begin[i];
  std::vector<Index> at(begin.back());
  std::vector<Index> fill(begin.begin(), begin.end() - 1);
  for (std::size_t k = 0; k < edges.size(); ++k)
    for (Index v : edges[k]) {
      at[fill[v]++] = Index(k);
      ++degree[v];
    }
  auto live_edge_at = [&](Index v, Index other_than) {
    for (Index k = begin[v]; k < begin[v + 1]; ++k)
      if (keep[at[k]] && at[k] != other_than) return at[k];
    return Index(-1);
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (Index v = 0; v < nv; ++v) {
      if (degree[v] != 1) continue;
      std::vector<Index> chain;  // from the loose end v along vertices of degree 2
      Index cur = v, e = live_edge_at(v, Index(-1));
      while (e != Index(-1) && int(chain.size()) < min_edges) {
        chain.push_back(e);
        cur = edges[e][0] == cur ? edges[e][1] : edges[e][0];
        if (degree[cur] != 2) break;
        e = live_edge_at(cur, e);
      }
      if (int(chain.size()) >= min_edges) continue;
      for (Index c : chain) {
        keep[c] = 0;
        --degree[edges[c][0]];
        --degree[edges[c][1]];
      }
      changed = true;
    }
  }
  return keep;
}

}  // namespace internal
}  // namespace Renka

#endif
