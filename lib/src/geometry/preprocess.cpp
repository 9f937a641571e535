#include "sparsedg/geometry/preprocess.h"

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

RigidMotion kabsch(const Positions& from, const Positions& to) {
    const Eigen::RowVector3d cf = from.colwise().mean(), ct = to.colwise().mean();
    const Eigen::Matrix3d H = (from.rowwise() - cf).transpose() * (to.rowwise() - ct);
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d V = svd.matrixV();
    // A reflection is fixed by flipping the singular vector of the smallest singular value only.
    if ((V * svd.matrixU().transpose()).determinant() < 0) V.col(2) *= -1.0;
    RigidMotion motion;
    motion.rotation = V * svd.matrixU().transpose();
    motion.translation = ct - cf * motion.rotation.transpose();
    return motion;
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
