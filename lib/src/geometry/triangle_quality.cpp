// Triangle areas, qualities and the sliver guard (see the header).
#include "sparsedg/geometry/triangle_quality.h"

#include <Eigen/Geometry>
#include <cmath>

#include "sparsedg/geometry/element_adjacency.h"

namespace sdg {

namespace {

Eigen::Vector3d corner(const Positions& x, const Triangles& faces, Eigen::Index t, int c) {
    return x.row(faces(t, c)).transpose();
}

}  // namespace

Eigen::VectorXd triangleAreas(const Positions& vertices, const Triangles& faces) {
    Eigen::VectorXd area(faces.rows());
    for (Eigen::Index t = 0; t < faces.rows(); ++t) {
        const Eigen::Vector3d a = corner(vertices, faces, t, 0), b = corner(vertices, faces, t, 1),
                              c = corner(vertices, faces, t, 2);
        area(t) = 0.5 * (b - a).cross(c - a).norm();
    }
    return area;
}

Eigen::VectorXd triangleQualities(const Positions& vertices, const Triangles& faces) {
    Eigen::VectorXd quality(faces.rows());
    for (Eigen::Index t = 0; t < faces.rows(); ++t) {
        const Eigen::Vector3d a = corner(vertices, faces, t, 0), b = corner(vertices, faces, t, 1),
                              c = corner(vertices, faces, t, 2);
        const double squares = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
        const double area = 0.5 * (b - a).cross(c - a).norm();
        quality(t) = squares > 0 ? 4.0 * std::sqrt(3.0) * area / squares : 0.0;
    }
    return quality;
}

SliverGuard::SliverGuard(const Triangles& faces, const Eigen::VectorXd& quality, double threshold) {
    if (!(threshold > 0)) return;
    for (Eigen::Index t = 0; t < quality.size(); ++t)
        if (quality(t) < threshold) guarded_.push_back(static_cast<int>(t));
    if (guarded_.empty()) return;
    const ElementAdjacency adjacency = triangleAdjacency(faces);
    std::vector<char> known(static_cast<size_t>(quality.size()), 1);
    for (int t : guarded_) known[static_cast<size_t>(t)] = 0;
    std::vector<int> left = guarded_;
    while (!left.empty()) {
        std::vector<int> next, done;
        for (int t : left) {
            Fill fill{t, {}};
            for (int n : adjacency[static_cast<size_t>(t)])
                if (known[static_cast<size_t>(n)]) fill.sources.push_back(n);
            if (fill.sources.empty()) {
                next.push_back(t);
                continue;
            }
            fills_.push_back(std::move(fill));
            done.push_back(t);
        }
        if (done.empty()) break;  // a piece of slivers only: left as measured
        for (int t : done) known[static_cast<size_t>(t)] = 1;  // usable from the next pass on
        left = std::move(next);
    }
}

void SliverGuard::apply(Eigen::Ref<Eigen::MatrixXd> X) const {
    // A fill reads only triangles filled in earlier passes, which come before it here.
    for (const Fill& fill : fills_) {
        Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(X.rows(), 9);
        for (int n : fill.sources) mean += X.middleCols(9 * static_cast<Eigen::Index>(n), 9);
        X.middleCols(9 * static_cast<Eigen::Index>(fill.triangle), 9) = mean / static_cast<double>(fill.sources.size());
    }
}

std::vector<int> guardSlivers(Eigen::Ref<Eigen::MatrixXd> X, const Triangles& faces, const Eigen::VectorXd& quality,
                              double threshold) {
    const SliverGuard guard(faces, quality, threshold);
    guard.apply(X);
    return guard.guarded();
}

}  // namespace sdg
