// The reference solver: the paper's search, boost::dijkstra_shortest_paths on
// the extended complement graph, one run per start column.
#ifndef FUZZYMORPH_CORRESPONDENCE_INTERNAL_DIJKSTRA_SOLVER_H
#define FUZZYMORPH_CORRESPONDENCE_INTERNAL_DIJKSTRA_SOLVER_H

#include <fuzzymorph/correspondence/internal/cyclic_path.h>
#include <fuzzymorph/correspondence/similarity_graph.h>

#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <cstddef>
#include <limits>
#include <vector>

namespace fuzzymorph {
namespace internal {

/// Runs Dijkstra on the extended complement graph built once for all starts.
class Dijkstra_solver {
public:
  template <class Cost>
  Dijkstra_solver(std::size_t m, std::size_t n, const Cost& cost)
      : m_(m), n_(n), graph_(make_similarity_graph(m, n, cost, /*extended=*/true)),
        distance_(boost::num_vertices(graph_)), predecessor_(boost::num_vertices(graph_)) {}

  /// Optimal complete path from node [0, start] to node [M, start + N].
  Cyclic_path shortest_path(std::size_t start) {
    const std::size_t source = similarity_graph_node(0, start, n_, true);
    const std::size_t target = similarity_graph_node(m_, start + n_, n_, true);
    try {
      boost::dijkstra_shortest_paths(
          graph_, source,
          boost::predecessor_map(predecessor_.data())
              .distance_map(distance_.data())
              .visitor(Stop_at_target{target}));
    } catch (const Target_reached&) {
    }
    Cyclic_path path;
    path.start = start;
    path.cost = distance_[target] + graph_[source].weight;
    path.column.assign(m_, 0);
    std::size_t node = target;
    while (node != source) {
      node = predecessor_[node];
      path.column[graph_[node].row] = graph_[node].column % n_;
    }
    return path;
  }

private:
  struct Target_reached {};
  // Dijkstra settles nodes in order of distance: once the target is
  // examined its distance is final and the rest of the graph is not needed.
  struct Stop_at_target : boost::default_dijkstra_visitor {
    std::size_t target;
    explicit Stop_at_target(std::size_t t) : target(t) {}
    template <class Graph>
    void examine_vertex(std::size_t v, const Graph&) const {
      if (v == target) throw Target_reached{};
    }
  };

  std::size_t m_;
  std::size_t n_;
  Similarity_graph graph_;
  std::vector<double> distance_;
  std::vector<std::size_t> predecessor_;
};

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_CORRESPONDENCE_INTERNAL_DIJKSTRA_SOLVER_H
