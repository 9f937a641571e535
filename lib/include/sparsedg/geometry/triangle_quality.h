#pragma once
// Shape and size of the reference triangles, and the sliver guard (docs/method.md section 4;
// issue 22: vertex noise on slivers took components).
#include <Eigen/Core>
#include <vector>

#include "sparsedg/core/mesh.h"

namespace sdg {

// Area of every triangle.
Eigen::VectorXd triangleAreas(const Positions& vertices, const Triangles& faces);

// 4 sqrt(3) area / (sum of squared edge lengths) of every triangle: 1 for an equilateral
// triangle, towards 0 for a sliver; 0 for a collapsed one. It says how much vertex noise a
// triangle's gradient takes up: J = sum_j y_j grad(phi_j)^T with |grad(phi_j)| = l_j / (2 A), so
// independent noise of variance sigma^2 per coordinate gives E |dJ|^2 = 3 sigma^2 sum_j l_j^2 /
// (4 A^2) = 3 sqrt(3) sigma^2 / (A quality).
Eigen::VectorXd triangleQualities(const Positions& vertices, const Triangles& faces);

// The sliver guard: a triangle whose reference quality is below `threshold` cannot measure its
// own deformation (noise enters its gradient 1 / (area x quality) times as strongly, above),
// so in every row of X (9 numbers per triangle) its features become the mean of its
// edge-neighbours' that are not guarded, or already replaced (passes until none is left that
// has such a neighbour). Which triangle takes which neighbours depends on the mesh only: it is
// worked out once, and applied to the training features and to every unseen frame's.
class SliverGuard {
public:
    SliverGuard() = default;  // guards nothing
    // threshold <= 0: guards nothing.
    SliverGuard(const Triangles& faces, const Eigen::VectorXd& quality, double threshold);

    // The triangles below the threshold, ascending (those of a piece of slivers only included:
    // they keep what they measured).
    const std::vector<int>& guarded() const { return guarded_; }
    bool empty() const { return guarded_.empty(); }
    void apply(Eigen::Ref<Eigen::MatrixXd> X) const;

private:
    struct Fill {
        int triangle;
        std::vector<int> sources;  // its neighbours known when it is filled, in adjacency order
    };
    std::vector<int> guarded_;
    std::vector<Fill> fills_;  // in the order they are applied (pass by pass)
};

// SliverGuard(faces, quality, threshold) applied to X; returns the guarded triangles.
std::vector<int> guardSlivers(Eigen::Ref<Eigen::MatrixXd> X, const Triangles& faces, const Eigen::VectorXd& quality,
                              double threshold);

}  // namespace sdg
