#include "sparsedg/geometry/preprocess.h"

#include <algorithm>
#include <vector>

#include <Eigen/SVD>

#include "sparsedg/core/errors.h"

namespace sdg {

Positions Normalization::toNormalised(const Positions& input) const {
    return ((input.rowwise() - offset) / scale).eval();
}

Positions Normalization::toInput(const Positions& normalised) const {
    return ((normalised * scale).rowwise() + offset).eval();
}

Positions RigidMotion::apply(const Positions& x) const {
    return ((x * rotation.transpose()).rowwise() + translation).eval();
}

Positions RigidMotion::applyInverse(const Positions& x) const {
    return ((x.rowwise() - translation) * rotation).eval();
}

namespace {

// The rotation of least angle that takes unit vector a onto unit vector b (Rodrigues' formula
// about a x b; half a turn about an axis across a when they are opposite).
Eigen::Matrix3d shortestTurn(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const Eigen::Vector3d k = a.cross(b);
    const double c = a.dot(b), sine = k.norm();
    if (sine <= 1e-12) {
        if (c > 0) return Eigen::Matrix3d::Identity();
        Eigen::Index least = 0;
        a.cwiseAbs().minCoeff(&least);
        const Eigen::Vector3d p = a.cross(Eigen::Vector3d::Unit(least)).normalized();
        return 2.0 * p * p.transpose() - Eigen::Matrix3d::Identity();
    }
    Eigen::Matrix3d cross;
    cross << 0, -k(2), k(1), k(2), 0, -k(0), -k(1), k(0), 0;
    return Eigen::Matrix3d::Identity() + cross + cross * cross * ((1.0 - c) / (sine * sine));
}

}  // namespace

RigidMotion kabsch(const Positions& from, const Positions& to) {
    return weightedKabsch(from, to, Eigen::VectorXd::Ones(from.rows()));
}

RigidMotion weightedKabsch(const Positions& from, const Positions& to, const Eigen::VectorXd& weights) {
    const double total = weights.sum();
    const Eigen::RowVector3d cf = (weights.transpose() * from) / total, ct = (weights.transpose() * to) / total;
    const Eigen::Matrix3d H = (from.rowwise() - cf).transpose() * weights.asDiagonal() * (to.rowwise() - ct);
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Vector3d s = svd.singularValues();
    RigidMotion motion;
    if (!(s(0) > 0)) {
        // One point, or all at one place: no rotation to fit.
    } else if (s(1) <= kOneLineRatio * s(0)) {
        // Points on one line (either set): the SVD's other singular vectors, and so a spin about
        // the line, would be arbitrary. Turn the line the shortest way instead.
        motion.rotation = shortestTurn(svd.matrixU().col(0), svd.matrixV().col(0));
    } else {
        Eigen::Matrix3d V = svd.matrixV();
        // A reflection is fixed by flipping the singular vector of the smallest singular value only.
        if ((V * svd.matrixU().transpose()).determinant() < 0) V.col(2) *= -1.0;
        motion.rotation = V * svd.matrixU().transpose();
    }
    motion.translation = ct - cf * motion.rotation.transpose();
    return motion;
}

RigidMotion dominantRigidMotion(const Positions& from, const Positions& to) {
    const double diagonal = (to.colwise().maxCoeff() - to.colwise().minCoeff()).norm();
    RigidMotion motion = kabsch(from, to);
    Eigen::VectorXd residual(from.rows()), weights(from.rows());
    for (int iteration = 0; iteration < 100; ++iteration) {
        residual = (motion.apply(from) - to).rowwise().norm();
        std::vector<double> sorted(residual.data(), residual.data() + residual.size());
        std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
        const double c = std::max(sorted[sorted.size() / 2], 1e-3 * diagonal);
        weights = 1.0 / (1.0 + (residual / c).array().square());
        const RigidMotion next = weightedKabsch(from, to, weights);
        const double change = (next.rotation - motion.rotation).norm() + (next.translation - motion.translation).norm() / diagonal;
        motion = next;
        if (change < 1e-12) break;
    }
    return motion;
}

double rigidShare(const RigidMotion& motion, const Positions& from, const Positions& to, double tolerance) {
    if (from.rows() == 0) return 0.0;
    const Eigen::VectorXd residual = (motion.apply(from) - to).rowwise().norm();
    return static_cast<double>((residual.array() < tolerance).count()) / static_cast<double>(from.rows());
}

Normalization computeNormalization(const std::vector<Positions>& frames) {
    if (frames.empty()) throw InputError("no frames to normalise");
    Eigen::RowVector3d sum = Eigen::RowVector3d::Zero();
    Eigen::RowVector3d lo = frames[0].colwise().minCoeff(), hi = frames[0].colwise().maxCoeff();
    long count = 0;
    for (const Positions& f : frames) {
        sum += f.colwise().sum();
        count += f.rows();
        lo = lo.cwiseMin(f.colwise().minCoeff());
        hi = hi.cwiseMax(f.colwise().maxCoeff());
    }
    Normalization n;
    n.offset = sum / static_cast<double>(count);
    n.scale = (hi - lo).maxCoeff();
    if (!(n.scale > 0)) throw InputError("the animation has zero extent: every vertex is at the same point");
    return n;
}

}  // namespace sdg
