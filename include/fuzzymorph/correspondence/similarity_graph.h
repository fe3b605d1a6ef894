// The fuzzy similarity graph of two polygons and its complement (Zhang 1996,
// "Fuzzy similarity graph"), as a Boost.Graph DAG.
//
// Let P0 have M vertices and P1 N vertices, M >= N (P0 is the polygon with
// more vertices). Node [i, j] stands for the pair (vertex i of P0, vertex j of
// P1) and carries s(i, j) = sim_t of their vertex triangles, or 1 - s(i, j) in
// the complement. Rows run 0..M, row M repeating row 0 (the paper's
// G[m+1, j] = G[0, j]); columns run 0..N in the plain graph (column N repeats
// column 0) and 0..2N-1 in the extended graph EG that all start columns use.
//
// Edges are the legal steps: east [i, j] -> [i+1, j] and north-east
// [i, j] -> [i+1, j+1]. An edge weighs what its head node carries, except an
// edge into row M, which weighs 0: node [M, s+N] is the start node [0, s]
// again and is counted once, when the path starts. So the cost of a complete
// path from [0, s] to [M, s+N] is weight([0, s]) + the sum of its edge weights.
#ifndef FUZZYMORPH_CORRESPONDENCE_SIMILARITY_GRAPH_H
#define FUZZYMORPH_CORRESPONDENCE_SIMILARITY_GRAPH_H

#include <fuzzymorph/correspondence/internal/banded_value_table.h>
#include <fuzzymorph/correspondence/triangle_similarity.h>

#include <boost/graph/adjacency_list.hpp>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace fuzzymorph {

/// sim_t of every vertex pair: row i is vertex i of P0 (more vertices),
/// column j vertex j of P1, both in normalized (counter-clockwise) order.
/// Up to `dense_limit` pairs the values are computed once and cached (8
/// bytes a pair); past it they are computed when asked, from the vertex
/// triangles, so memory stays linear in M + N for the largest outlines.
class Similarity_matrix {
public:
  static constexpr std::size_t dense_limit = std::size_t{1} << 24;  // 16 M pairs, 128 MiB

  /// The values are cached when there are at most `cache_limit` pairs.
  Similarity_matrix(std::vector<Vertex_triangle> rows, std::vector<Vertex_triangle> columns,
                    const Similarity_weights& w, std::size_t cache_limit = dense_limit)
      : rows_(std::move(rows)), columns_(std::move(columns)), weights_(w) {
    const std::size_t m = rows_.size(), n = columns_.size();
    if (m * n <= cache_limit) {
      values_ = internal::Banded_value_table(m, n);
      for (std::size_t i = 0; i < m; ++i)
        for (std::size_t j = 0; j < n; ++j) values_(i, j) = triangle_similarity(rows_[i], columns_[j], weights_);
    }
  }

  std::size_t rows() const noexcept { return rows_.size(); }
  std::size_t columns() const noexcept { return columns_.size(); }
  bool is_dense() const noexcept { return !values_.empty(); }
  /// s(i, j) in [0, 1].
  double similarity(std::size_t i, std::size_t j) const {
    return values_.empty() ? triangle_similarity(rows_[i], columns_[j], weights_) : values_(i, j);
  }
  /// 1 - s(i, j): the node weight of the complement graph.
  double cost(std::size_t i, std::size_t j) const { return 1.0 - similarity(i, j); }
  double at(std::size_t i, std::size_t j) const { return cost(i, j); }

  /// The costs of row i for the columns from..to (inclusive; column j is
  /// vertex j mod N, as in the extended graph) into out[0..].
  void fill(std::size_t i, std::size_t from, std::size_t to, double* out) const {
    if (is_dense()) {
      values_.fill(i, from, to, out, [](double s) { return 1.0 - s; });
    } else {
      // Computing sim_t per cell dominates here; plain loops over the runs
      // between wraps let the compiler vectorize it.
      const Vertex_triangle row = rows_[i];
      const Similarity_weights w = weights_;
      internal::for_each_wrapped_run(from, to, columns_.size(), [&](std::size_t c, std::size_t run, std::size_t at) {
        const Vertex_triangle* column = columns_.data() + c;
        for (std::size_t k = 0; k < run; ++k) out[at + k] = 1.0 - triangle_similarity(row, column[k], w);
      });
    }
  }

private:
  std::vector<Vertex_triangle> rows_;
  std::vector<Vertex_triangle> columns_;
  Similarity_weights weights_;
  internal::Banded_value_table values_;  // dense storage, empty past dense_limit
};

/// What a node of the similarity graph stands for.
struct Similarity_node {
  std::size_t row = 0;     ///< 0..M; M repeats 0
  std::size_t column = 0;  ///< as drawn (0..N, or 0..2N-1 extended)
  double weight = 0;       ///< s or 1 - s of the vertex pair (row mod M, column mod N)
};

using Similarity_graph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, Similarity_node,
                          boost::property<boost::edge_weight_t, double>>;

enum class Similarity_graph_kind {
  similarity,  ///< G: nodes carry s(i, j); the best path is the longest
  complement   ///< G^-1: nodes carry 1 - s(i, j); the best path is the shortest
};

/// Number of columns drawn in the graph for N vertices of P1.
inline std::size_t similarity_graph_columns(std::size_t n, bool extended) {
  return extended ? 2 * n : n + 1;
}

/// Index of node [row, column] in a graph made by `make_similarity_graph`.
inline std::size_t similarity_graph_node(std::size_t row, std::size_t column, std::size_t n,
                                         bool extended) {
  return row * similarity_graph_columns(n, extended) + column;
}

/// Builds G (or its complement) over `matrix`, plain or extended. `Weight` is
/// any callable (row, column) -> node weight with row < M and column < N; the
/// overload below takes the weights from a `Similarity_matrix`.
template <class Node_weight>
Similarity_graph make_similarity_graph(std::size_t m, std::size_t n, const Node_weight& weight,
                                       bool extended) {
  const std::size_t width = similarity_graph_columns(n, extended);
  Similarity_graph graph((m + 1) * width);
  for (std::size_t i = 0; i <= m; ++i)
    for (std::size_t j = 0; j < width; ++j)
      graph[similarity_graph_node(i, j, n, extended)] = Similarity_node{i, j, weight(i % m, j % n)};
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = 0; j < width; ++j) {
      const std::size_t from = similarity_graph_node(i, j, n, extended);
      for (std::size_t step = 0; step <= 1 && j + step < width; ++step) {
        const std::size_t to = similarity_graph_node(i + 1, j + step, n, extended);
        const double w = i + 1 == m ? 0.0 : graph[to].weight;
        boost::add_edge(from, to, w, graph);
      }
    }
  }
  return graph;
}

inline Similarity_graph make_similarity_graph(const Similarity_matrix& matrix,
                                              Similarity_graph_kind kind, bool extended) {
  if (kind == Similarity_graph_kind::similarity)
    return make_similarity_graph(
        matrix.rows(), matrix.columns(),
        [&](std::size_t i, std::size_t j) { return matrix.similarity(i, j); }, extended);
  return make_similarity_graph(
      matrix.rows(), matrix.columns(),
      [&](std::size_t i, std::size_t j) { return matrix.cost(i, j); }, extended);
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_CORRESPONDENCE_SIMILARITY_GRAPH_H
