#include "sparsedg/geometry/stiffened_reconstruction.h"

#include <algorithm>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <mutex>
#include <string>
#include <vector>

#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/pose_reconstructor.h"

namespace sdg {

struct StiffenedReconstruction::Impl {
    const PoseReconstructor& plain;
    int vertexCount = 0, triangleCount = 0;
    // Each triangle's 3 x 3 block of the plain normal matrix (A_f G_f G_f^T) and where its nine
    // entries go in the sparse matrix's value array (-1: a pinned row or column).
    Matrix3dList local;
    std::vector<int> slot;  // 9 per triangle
    std::vector<int> pinnedSlot;  // the diagonal entry of each pinned vertex

    mutable std::mutex mutex;
    mutable Eigen::SparseMatrix<double> matrix;
    mutable Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> factor;

    explicit Impl(const PoseReconstructor& reconstructor) : plain(reconstructor) {
        const Triangles& faces = plain.gradientOperator().faces();
        vertexCount = plain.vertexCount();
        triangleCount = static_cast<int>(faces.rows());
        local.resize(triangleCount);
        std::vector<Eigen::Triplet<double>> triplets;
        triplets.reserve(9 * static_cast<size_t>(triangleCount) + vertexCount);
        for (int f = 0; f < triangleCount; ++f) {
            const Eigen::Matrix3d& w = plain.weightedGradient(f);
            local[f] = w * w.transpose() / plain.area(f);
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    if (!plain.pinned(faces(f, i)) && !plain.pinned(faces(f, j)))
                        triplets.emplace_back(faces(f, i), faces(f, j), 1.0);
        }
        for (int v = 0; v < vertexCount; ++v)
            if (plain.pinned(v)) triplets.emplace_back(v, v, 1.0);
        matrix.resize(vertexCount, vertexCount);
        matrix.setFromTriplets(triplets.begin(), triplets.end());
        matrix.makeCompressed();
        auto find = [&](int row, int col) {
            const int* begin = matrix.innerIndexPtr() + matrix.outerIndexPtr()[col];
            const int* end = matrix.innerIndexPtr() + matrix.outerIndexPtr()[col + 1];
            return static_cast<int>(std::lower_bound(begin, end, row) - matrix.innerIndexPtr());
        };
        slot.assign(9 * static_cast<size_t>(triangleCount), -1);
        for (int f = 0; f < triangleCount; ++f)
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    if (!plain.pinned(faces(f, i)) && !plain.pinned(faces(f, j)))
                        slot[9 * f + 3 * i + j] = find(faces(f, i), faces(f, j));
        for (int v = 0; v < vertexCount; ++v)
            if (plain.pinned(v)) pinnedSlot.push_back(find(v, v));
        factor.analyzePattern(matrix);
    }

    Positions solve(const Matrix3dList& j, const Eigen::Ref<const Features>& q, double stiffness, double sigma,
                    const Positions& centroidTarget) const {
        if (static_cast<int>(j.size()) != triangleCount || q.rows() != triangleCount)
            throw InputError("stiffened reconstruction: " + std::to_string(j.size()) + " gradients and " +
                             std::to_string(q.rows()) + " feature rows for " + std::to_string(triangleCount) +
                             " triangles");
        if (centroidTarget.rows() != vertexCount)
            throw InputError("stiffened reconstruction: the centroid target has " +
                             std::to_string(centroidTarget.rows()) + " vertices, the mesh " +
                             std::to_string(vertexCount));
        std::vector<double> scale(static_cast<size_t>(triangleCount));
        const double inverseSigma2 = 1.0 / (sigma * sigma);
#pragma omp parallel for schedule(static)
        for (int f = 0; f < triangleCount; ++f) scale[f] = 1.0 + stiffness / (1.0 + q.row(f).squaredNorm() * inverseSigma2);

        // Right-hand side gathered per vertex (no write conflicts).
        const VertexCorners& incident = plain.vertexCorners();
        Eigen::MatrixXd rhs(vertexCount, 3);
#pragma omp parallel for schedule(static)
        for (int v = 0; v < vertexCount; ++v) {
            Eigen::Vector3d sum = Eigen::Vector3d::Zero();
            if (!plain.pinned(v))
                for (int c = incident.start[v]; c < incident.start[v + 1]; ++c) {
                    const int f = incident.corners[c] / 3, k = incident.corners[c] % 3;
                    sum.noalias() += scale[f] * (j[f] * plain.weightedGradient(f).row(k).transpose());
                }
            rhs.row(v) = sum.transpose();
        }

        Positions y;
        {
            std::lock_guard<std::mutex> lock(mutex);
            double* values = matrix.valuePtr();
            std::fill(values, values + matrix.nonZeros(), 0.0);
            for (int f = 0; f < triangleCount; ++f)
                for (int e = 0; e < 9; ++e)
                    if (slot[9 * f + e] >= 0) values[slot[9 * f + e]] += scale[f] * local[f](e / 3, e % 3);
            for (int s : pinnedSlot) values[s] = 1.0;
            factor.factorize(matrix);
            if (factor.info() != Eigen::Success)
                throw InputError("stiffened reconstruction: the weighted Laplacian could not be factored");
            y = factor.solve(rhs);
        }

        plain.centreOnTarget(y, centroidTarget);  // translation-free like the plain solve
        return y;
    }
};

StiffenedReconstruction::StiffenedReconstruction(const PoseReconstructor& plain) : impl_(std::make_unique<Impl>(plain)) {}
StiffenedReconstruction::~StiffenedReconstruction() = default;
StiffenedReconstruction::StiffenedReconstruction(StiffenedReconstruction&&) noexcept = default;
StiffenedReconstruction& StiffenedReconstruction::operator=(StiffenedReconstruction&&) noexcept = default;

Positions StiffenedReconstruction::solve(const Matrix3dList& gradients, const Eigen::Ref<const Features>& q,
                                         double stiffness, double sigma, const Positions& centroidTarget) const {
    return impl_->solve(gradients, q, stiffness, sigma, centroidTarget);
}

}  // namespace sdg
