#include "sparsedg/model/pose_placement.h"

namespace sdg {

Eigen::VectorXd anchorWeights(const Eigen::Ref<const Eigen::MatrixXd>& q, const Triangles& faces, int vertexCount,
                              const PosePlacement& placement) {
    Eigen::VectorXd energy = Eigen::VectorXd::Zero(vertexCount), count = Eigen::VectorXd::Zero(vertexCount);
    for (Eigen::Index t = 0; t < faces.rows(); ++t) {
        const double e = q.row(t).squaredNorm();
        for (int j = 0; j < 3; ++j) {
            energy(faces(t, j)) += e;
            count(faces(t, j)) += 1;
        }
    }
    const double s2 = placement.sigma * placement.sigma;
    Eigen::VectorXd a(vertexCount);
    for (int v = 0; v < vertexCount; ++v) a(v) = 1.0 / (1.0 + (count(v) > 0 ? energy(v) / count(v) : 0.0) / s2);
    return a;
}

Positions undeformedRegionShifts(const Positions& pose, const Positions& reference, const Eigen::VectorXd& a,
                                 const std::vector<int>& vertexComponent, int componentCount) {
    Positions shift = Positions::Zero(componentCount, 3);
    Eigen::VectorXd total = Eigen::VectorXd::Zero(componentCount);
    for (Eigen::Index v = 0; v < pose.rows(); ++v) {
        const int c = vertexComponent[static_cast<size_t>(v)];
        shift.row(c) += a(v) * (reference.row(v) - pose.row(v));
        total(c) += a(v);
    }
    for (int c = 0; c < componentCount; ++c)
        if (total(c) > 0) shift.row(c) /= total(c);
    return shift;
}

void placeOnUndeformedRegions(Positions& pose, const Positions& reference, const Eigen::VectorXd& a,
                              const std::vector<int>& vertexComponent, int componentCount) {
    const Positions shift = undeformedRegionShifts(pose, reference, a, vertexComponent, componentCount);
    for (Eigen::Index v = 0; v < pose.rows(); ++v) pose.row(v) += shift.row(vertexComponent[static_cast<size_t>(v)]);
}

}  // namespace sdg
