// As-rigid-as-possible's local step (see the header).
#include "sparsedg/geometry/cell_rotations.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <string>

#include "sparsedg/core/errors.h"

namespace sdg {

Eigen::Matrix3d cellRotation(const Eigen::Matrix3d& covariance) {
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d U = svd.matrixU();
    Eigen::Matrix3d r = svd.matrixV() * U.transpose();
    if (r.determinant() < 0) {  // a reflection: flip the axis of the smallest singular value
        U.col(2) *= -1;
        r = svd.matrixV() * U.transpose();
    }
    return r;
}

std::vector<Eigen::Matrix3d> cellRotations(const CotangentLaplacian& laplacian, const Positions& from, const Positions& to) {
    const size_t V = laplacian.neighbours.size();
    if (static_cast<size_t>(from.rows()) != V || static_cast<size_t>(to.rows()) != V)
        throw ParameterError("cell rotations of " + std::to_string(from.rows()) + " and " + std::to_string(to.rows()) +
                             " positions on a mesh of " + std::to_string(V) + " vertices");
    std::vector<Eigen::Matrix3d> R(V, Eigen::Matrix3d::Identity());
    for (size_t i = 0; i < V; ++i) {
        const auto& ns = laplacian.neighbours[i];
        if (ns.empty()) continue;
        const Eigen::Index vi = static_cast<Eigen::Index>(i);
        Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
        for (const CotangentNeighbour& n : ns) {
            const Eigen::Vector3d e = (from.row(vi) - from.row(n.vertex)).transpose();
            const Eigen::Vector3d d = (to.row(vi) - to.row(n.vertex)).transpose();
            S += n.weight * e * d.transpose();
        }
        R[i] = cellRotation(S);
    }
    return R;
}

Positions turnedLaplacianChange(const CotangentLaplacian& laplacian, const std::vector<Eigen::Matrix3d>& rotations,
                                const Positions& shape) {
    const size_t V = laplacian.neighbours.size();
    if (rotations.size() != V || static_cast<size_t>(shape.rows()) != V)
        throw ParameterError("a turned Laplacian of " + std::to_string(shape.rows()) + " positions and " +
                             std::to_string(rotations.size()) + " rotations on a mesh of " + std::to_string(V) + " vertices");
    Positions out = Positions::Zero(shape.rows(), 3);
    for (size_t i = 0; i < V; ++i) {
        const Eigen::Index vi = static_cast<Eigen::Index>(i);
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (const CotangentNeighbour& n : laplacian.neighbours[i]) {
            const Eigen::Matrix3d turn = 0.5 * (rotations[i] + rotations[static_cast<size_t>(n.vertex)]) - Eigen::Matrix3d::Identity();
            sum += n.weight * (turn * (shape.row(vi) - shape.row(n.vertex)).transpose());
        }
        out.row(vi) = sum.transpose();
    }
    return out;
}

}  // namespace sdg
