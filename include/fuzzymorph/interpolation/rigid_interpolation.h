// Rigid_interpolation: as-rigid-as-possible interpolation of two compatible
// triangulations (Alexa, Cohen-Or and Levin 2000, "As-rigid-as-possible shape
// interpolation"), solved as Baxter, Barla and Anjyo 2008 do ("Rigid shape
// interpolation using normal equations").
//
// It is the paper's interpolation (Zhang 1996: the affine map of a triple of
// pairs, its polar decomposition, the rotation and the stretch blended
// apart) applied to every triangle instead of one control triple:
//
//   - each triangle T has the affine map A_T taking its source edges onto its
//     target edges, A_T = R(theta_T) S_T (`polar_decomposition`);
//   - at t it should move by A_T(t) = R(t theta_T) ((1 - t) I + t S_T), the
//     Shoemake-Duff blend (`Matrix_blend::shoemake_duff`), so a triangle that
//     only turns keeps its shape;
//   - the frame is the one whose triangles' own affine maps from the source,
//     J_T(V), come closest to these in least squares, weighted by the source
//     areas: min_V sum_T area_T |J_T(V) - A_T(t)|_F^2.
//
// J_T is linear in the vertex positions V, so the minimum solves the normal
// equations L V = b(t): L (the cotangent Laplacian of the source
// triangulation) does not depend on t and is factored once (sparse Cholesky,
// Eigen's SimplicialLDLT); each frame assembles b(t) from the triangles and is
// one back-substitution, O(triangles + fill). The energy does not see
// translation: the solution is placed so that the vertices' centroid,
// weighted by their share of the source area, moves on a straight line.
//
// Rotation angles are made consistent: the angle of each triangle is taken
// within 180 degrees of its neighbour's, across the triangulation's dual
// graph from the largest triangle, so two adjacent triangles that turn by
// 179 and -179 degrees are not blended through opposite ways round.
//
// At t = 0 every A_T is the identity and the frame is the source; at t = 1
// it is A_T, satisfied exactly by the target: both up to the rounding of the
// solve (the morpher returns the input points there, exactly). A rigid motion
// of the whole triangulation gives frames that are rigid motions of the
// source.
//
// Nothing here makes a frame free of folds: `Polygon_morpher_2` certifies each
// frame exactly.
#ifndef FUZZYMORPH_INTERPOLATION_RIGID_INTERPOLATION_H
#define FUZZYMORPH_INTERPOLATION_RIGID_INTERPOLATION_H

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/interpolation/polar_decomposition.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace fuzzymorph {

class Rigid_interpolation {
public:
  using Point = std::array<double, 2>;
  using Triangle = std::array<std::size_t, 3>;

  /// `source` and `target`: the positions of the same vertices (equal
  /// counts); `triangles`: counter-clockwise in both, every vertex in one at
  /// least, connected across edges. Throws `Invalid_argument_error` for
  /// unequal counts, an index out of range, a triangle that is not positively
  /// oriented in double arithmetic in either, or a triangulation in pieces.
  Rigid_interpolation(std::vector<Point> source, std::vector<Point> target, std::vector<Triangle> triangles)
      : source_(std::move(source)), target_(std::move(target)), triangles_(std::move(triangles)) {
    const std::size_t n = source_.size();
    if (target_.size() != n)
      throw Invalid_argument_error("rigid interpolation: the source has " + std::to_string(n) + " vertices, the target " +
                                   std::to_string(target_.size()));
    if (n < 3 || triangles_.empty()) throw Invalid_argument_error("rigid interpolation: needs at least one triangle");
    prepare_triangles();
    make_angles_consistent();
    factor();
  }

  std::size_t size() const noexcept { return source_.size(); }
  const std::vector<Triangle>& triangles() const noexcept { return triangles_; }
  /// Per triangle, the turn of its affine map in degrees, consistent across
  /// neighbours (it may lie outside (-180, 180]).
  std::vector<double> turns_degrees() const {
    std::vector<double> turns;
    turns.reserve(pieces_.size());
    for (const Piece& p : pieces_) turns.push_back(p.decomposition.theta);
    return turns;
  }

  /// The positions of every vertex at t (any finite t: the formula continues
  /// past 0 and 1).
  std::vector<Point> positions_at(double t) const {
    if (!std::isfinite(t)) throw Invalid_argument_error("rigid interpolation: t must be finite");
    const std::size_t n = source_.size();
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), 2);
    for (const Piece& p : pieces_) {
      const Matrix_2 rotation = rotation_matrix(t * p.decomposition.theta);
      const Matrix_2& s = p.decomposition.stretch;
      const Matrix_2 blended =
          multiply(rotation, Matrix_2{{{(1 - t) + t * s[0][0], t * s[0][1]}, {t * s[1][0], (1 - t) + t * s[1][1]}}});
      // b_j,r += area g_j . (row r of A_T(t))
      for (int corner = 0; corner < 3; ++corner) {
        const auto j = static_cast<Eigen::Index>(p.vertex[corner]);
        const Point& g = p.gradient[corner];
        rhs(j, 0) += p.area * (g[0] * blended[0][0] + g[1] * blended[0][1]);
        rhs(j, 1) += p.area * (g[0] * blended[1][0] + g[1] * blended[1][1]);
      }
    }
    // Vertex 0 held at the origin (the row and column of L dropped).
    const Eigen::MatrixXd reduced = rhs.bottomRows(static_cast<Eigen::Index>(n - 1));
    const Eigen::MatrixXd solved = solver_.solve(reduced);
    std::vector<Point> out(n);
    out[0] = {0.0, 0.0};
    for (std::size_t k = 1; k < n; ++k) out[k] = {solved(static_cast<Eigen::Index>(k - 1), 0), solved(static_cast<Eigen::Index>(k - 1), 1)};
    // Placed so the mass-weighted centroid moves on a straight line.
    Point c{0, 0};
    for (std::size_t k = 0; k < n; ++k) c = {c[0] + mass_[k] * out[k][0], c[1] + mass_[k] * out[k][1]};
    const Point wanted{(1 - t) * source_centroid_[0] + t * target_centroid_[0],
                       (1 - t) * source_centroid_[1] + t * target_centroid_[1]};
    for (Point& q : out) q = {q[0] + wanted[0] - c[0], q[1] + wanted[1] - c[1]};
    return out;
  }

private:
  struct Piece {
    std::array<std::size_t, 3> vertex;
    std::array<Point, 3> gradient;  // of the barycentric coordinates over the source triangle
    double area;                    // source area
    Polar_decomposition decomposition;
  };

  static double cross(const Point& a, const Point& b, const Point& c) {
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  }

  void prepare_triangles() {
    const std::size_t n = source_.size();
    for (const Point& p : source_)
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
        throw Invalid_argument_error("rigid interpolation: a source coordinate is not finite");
    for (const Point& p : target_)
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
        throw Invalid_argument_error("rigid interpolation: a target coordinate is not finite");
    std::vector<bool> used(n, false);
    pieces_.reserve(triangles_.size());
    for (std::size_t f = 0; f < triangles_.size(); ++f) {
      const Triangle& tri = triangles_[f];
      for (std::size_t v : tri)
        if (v >= n)
          throw Invalid_argument_error("rigid interpolation: triangle " + std::to_string(f) + " names vertex " +
                                       std::to_string(v) + ", out of range");
      const Point &p0 = source_[tri[0]], &p1 = source_[tri[1]], &p2 = source_[tri[2]];
      const Point &q0 = target_[tri[0]], &q1 = target_[tri[1]], &q2 = target_[tri[2]];
      const double det_p = cross(p0, p1, p2), det_q = cross(q0, q1, q2);
      if (!(det_p > 0) || !(det_q > 0))
        throw Invalid_argument_error("rigid interpolation: triangle " + std::to_string(f) +
                                     " is not counter-clockwise in the " + (det_p > 0 ? "target" : "source"));
      // P = [p1 - p0, p2 - p0]; its inverse's rows are the gradients of the
      // barycentric coordinates of p1 and p2.
      const double e1x = p1[0] - p0[0], e1y = p1[1] - p0[1], e2x = p2[0] - p0[0], e2y = p2[1] - p0[1];
      const Point g1{e2y / det_p, -e2x / det_p};
      const Point g2{-e1y / det_p, e1x / det_p};
      Piece piece;
      piece.vertex = tri;
      piece.gradient = {Point{-g1[0] - g2[0], -g1[1] - g2[1]}, g1, g2};
      piece.area = 0.5 * det_p;
      // A = Q P^-1 with Q = [q1 - q0, q2 - q0].
      const double f1x = q1[0] - q0[0], f1y = q1[1] - q0[1], f2x = q2[0] - q0[0], f2y = q2[1] - q0[1];
      const Matrix_2 a{{{f1x * g1[0] + f2x * g2[0], f1x * g1[1] + f2x * g2[1]},
                        {f1y * g1[0] + f2y * g2[0], f1y * g1[1] + f2y * g2[1]}}};
      piece.decomposition = polar_decomposition(a);
      pieces_.push_back(piece);
      for (std::size_t v : tri) used[v] = true;
    }
    for (std::size_t v = 0; v < n; ++v)
      if (!used[v]) throw Invalid_argument_error("rigid interpolation: vertex " + std::to_string(v) + " is in no triangle");
  }

  /// Breadth first over triangles sharing an edge, from the largest one:
  /// each angle moved by whole turns to within 180 degrees of the angle of
  /// the triangle it was reached from.
  void make_angles_consistent() {
    std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> by_edge;
    for (std::size_t f = 0; f < pieces_.size(); ++f)
      for (int k = 0; k < 3; ++k) {
        std::size_t a = pieces_[f].vertex[k], b = pieces_[f].vertex[(k + 1) % 3];
        if (a > b) std::swap(a, b);
        by_edge[{a, b}].push_back(f);
      }
    std::vector<std::vector<std::size_t>> neighbours(pieces_.size());
    for (const auto& [edge, faces] : by_edge)
      for (std::size_t i = 0; i < faces.size(); ++i)
        for (std::size_t j = i + 1; j < faces.size(); ++j) {
          neighbours[faces[i]].push_back(faces[j]);
          neighbours[faces[j]].push_back(faces[i]);
        }
    std::size_t root = 0;
    for (std::size_t f = 1; f < pieces_.size(); ++f)
      if (pieces_[f].area > pieces_[root].area) root = f;
    std::vector<bool> seen(pieces_.size(), false);
    std::queue<std::size_t> queue;
    queue.push(root);
    seen[root] = true;
    std::size_t reached = 1;
    while (!queue.empty()) {
      const std::size_t f = queue.front();
      queue.pop();
      for (std::size_t g : neighbours[f]) {
        if (seen[g]) continue;
        seen[g] = true;
        ++reached;
        double& theta = pieces_[g].decomposition.theta;
        theta += 360.0 * std::round((pieces_[f].decomposition.theta - theta) / 360.0);
        queue.push(g);
      }
    }
    if (reached != pieces_.size())
      throw Invalid_argument_error("rigid interpolation: the triangles are not connected across edges");
  }

  void factor() {
    const std::size_t n = source_.size();
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(pieces_.size() * 9);
    mass_.assign(n, 0.0);
    double total = 0;
    for (const Piece& p : pieces_) {
      for (int i = 0; i < 3; ++i) {
        mass_[p.vertex[i]] += p.area / 3;
        if (p.vertex[i] == 0) continue;
        for (int j = 0; j < 3; ++j) {
          if (p.vertex[j] == 0) continue;
          const double w = p.area * (p.gradient[i][0] * p.gradient[j][0] + p.gradient[i][1] * p.gradient[j][1]);
          entries.emplace_back(static_cast<int>(p.vertex[i] - 1), static_cast<int>(p.vertex[j] - 1), w);
        }
      }
      total += p.area;
    }
    for (double& m : mass_) m /= total;
    source_centroid_ = weighted_centroid(source_);
    target_centroid_ = weighted_centroid(target_);
    Eigen::SparseMatrix<double> laplacian(static_cast<Eigen::Index>(n - 1), static_cast<Eigen::Index>(n - 1));
    laplacian.setFromTriplets(entries.begin(), entries.end());
    solver_.compute(laplacian);
    if (solver_.info() != Eigen::Success)
      throw Invalid_argument_error("rigid interpolation: the least-squares system could not be factored");
  }

  Point weighted_centroid(const std::vector<Point>& points) const {
    Point c{0, 0};
    for (std::size_t k = 0; k < points.size(); ++k)
      c = {c[0] + mass_[k] * points[k][0], c[1] + mass_[k] * points[k][1]};
    return c;
  }

  std::vector<Point> source_, target_;
  std::vector<Triangle> triangles_;
  std::vector<Piece> pieces_;
  std::vector<double> mass_;
  Point source_centroid_{0, 0}, target_centroid_{0, 0};
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
};

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_INTERPOLATION_RIGID_INTERPOLATION_H
