// correspondence_options: the options of the correspondences (the fuzzy
// one's solver and weights, the physical one's work weights), apart from
// their algorithms, so that code which only sets options (the command line's
// option parsing) need not compile the solvers. Fuzzy_correspondence_2.h,
// triangle_similarity.h and physical_correspondence.h include it.
#ifndef FUZZYMORPH_CORRESPONDENCE_CORRESPONDENCE_OPTIONS_H
#define FUZZYMORPH_CORRESPONDENCE_CORRESPONDENCE_OPTIONS_H

#include <cstddef>
#include <optional>

namespace fuzzymorph {

/// The weights of sim_t: w1 for the edge ratio term, w2 for the angle term.
/// Each in [0, 1], summing to 1; the paper uses 0.5 and 0.5.
struct Similarity_weights {
  double edge_ratio = 0.5;  ///< w1
  double angle = 0.5;       ///< w2
};

/// Which shortest-path search finds the correspondence. Both return the same
/// optimal cost; paths may differ only where several paths are optimal.
enum class Correspondence_solver {
  divide_and_conquer,   ///< all starts at once, Maes' divide and conquer, O(M N log N) (default)
  dynamic_programming,  ///< one banded dynamic program per start, O(N M (M - N + 1))
  dijkstra,             ///< boost::dijkstra_shortest_paths per start, the paper's search (reference)
  multiresolution       ///< approximate: exact on a coarse copy, refined in a band (largest outlines)
};

/// A pair known to correspond: input indices of a source and a target vertex.
struct Vertex_pair {
  std::size_t source = 0;
  std::size_t target = 0;
  friend bool operator==(const Vertex_pair& a, const Vertex_pair& b) {
    return a.source == b.source && a.target == b.target;
  }
  friend bool operator!=(const Vertex_pair& a, const Vertex_pair& b) { return !(a == b); }
};

struct Correspondence_options {
  Similarity_weights weights{};
  /// With a hint, only paths through this pair are considered.
  std::optional<Vertex_pair> hint;
  Correspondence_solver solver = Correspondence_solver::divide_and_conquer;
  /// multiresolution: the exact solver runs once the larger outline has at
  /// most this many vertices; each finer level searches this many columns
  /// around the projected path and start; the coarsest level hands up the
  /// best start of this many equal ranges of start columns.
  std::size_t multiresolution_base = 1500;
  std::size_t multiresolution_radius = 32;
  std::size_t multiresolution_candidates = 16;
  /// The exact solvers refuse work of more than this many cells: m n over
  /// all starts (Russia and Canada at 1:10m are 4.6e8: 8 s for the divide
  /// and conquer, growing as m n log n), m (m - n + 1) through a known
  /// pair. A fast, clear failure is better than an hour of work; the
  /// multi-resolution solver without a known pair has no such limit.
  double max_exact_pairs = 1e9;
  /// Per-solver limits on the work of the slower exact solvers over all
  /// starts, so that none runs for minutes without a word: the dynamic
  /// program fills m min(m - n + 1, n + 1) cells a start (2e9 cells: about
  /// 17 s at -O1 on one core), the Dijkstra reference visits 2 (m + 1) n
  /// nodes a start (5e7 nodes: about 17 s). Beyond them the error names the
  /// divide and conquer solver, which finds the same optimum in O(mn log n).
  double max_dynamic_programming_cells = 2e9;
  double max_dijkstra_nodes = 5e7;
};

/// The constants of Sederberg and Greenwood's work terms (exponents e_s =
/// e_b = 2). Lengths are fractions of the perimeter and angles are in
/// radians, so the defaults weigh a fully collapsed edge of a tenth of the
/// perimeter (work 0.2) like a 0.45-radian difference of turns. A turn that
/// changes sign costs (1 + m_b)^2 = 121 times as much: between unlike outlines
/// these terms dominate (works of hundreds for the 250-vertex icons).
struct Physical_work_weights {
  /// k_s: stiffness against stretching; finite, >= 0.
  double stretching = 1;
  /// k_b: stiffness against bending; finite, >= 0.
  double bending = 1;
  /// c_s, in (0, 1]: how the stretched edge is measured in the denominator of
  /// the stretching work, (1 - c_s) min(L0, L1) + c_s max(L0, L1). Small
  /// values make collapsing an edge expensive (collapsing an edge of length L
  /// costs k_s L / c_s); 0 would forbid it and is refused.
  double stretch_blend = 0.5;
  /// m_b: extra bending work when an angle's turn changes sign (a convex
  /// vertex becomes reflex or the other way round); finite, >= 0.
  double sign_change = 10;
  /// k_d: stiffness against displacement, the work of moving a vertex to
  /// its partner, each outline with its area centroid at the origin and unit
  /// area (see physical_correspondence.h); finite, >= 0. 0, the default, is
  /// Sederberg and Greenwood's model, blind to where on the outline a vertex
  /// is (and invariant to turning either); `positional_displacement_weight`
  /// is the strength the morph uses for outlines not turned against each
  /// other (`outlines_turned`, `Position_rule::automatic`).
  double displacement = 0;
};

/// k_d for outlines drawn upright in one frame of reference (two scales of
/// one coastline, a glyph in two fonts, two states; not `outlines_turned`).
/// Chosen (with displacement in input coordinates, before the outlines were
/// centred and scaled for it; a copy in place is unchanged by that) by
/// measuring on the
/// shared shapes: with it, an outline against its copy with every edge split
/// at its midpoint pairs every vertex with itself (all 47 shapes of the pairs
/// of ../shared/shapes/pairs.tsv up to 400 vertices, both ways; 9e3 is the
/// least that does, for Great Britain 1:110m, where an edge of 0.05% of the
/// perimeter next to an almost straight vertex is the hardest case; without
/// displacement 26 of the 47 shapes do not); the four generalization pairs
/// (1:110m to 1:10m) pair vertices 1.3 to 4.7% of the bounding-box diagonal
/// apart on average, within 4% of the nearest-vertex distance no pairing can
/// beat (26 to 50% without), and their morphs turn by at most 2 degrees
/// instead of 47 to 133. Ten times more changes those distances by less than
/// 3% but weighs shape less: at 3e4 two more of the 47 shapes, against their
/// copies turned by 20 degrees, are no longer paired vertex to image.
constexpr double positional_displacement_weight = 1e4;

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_CORRESPONDENCE_CORRESPONDENCE_OPTIONS_H
