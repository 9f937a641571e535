#include "sparsedg/geometry/pose_reconstructor.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <string>
#include <vector>

#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/element_adjacency.h"
#include "sparsedg/geometry/mesh_validation.h"

namespace sdg {

struct PoseReconstructor::Impl {
    DeformationGradients gradients;
    int vertexCount = 0;
    // Area-weighted hat-function gradients: row k of weightedGrad[f] = A_f grad(phi_k)^T, so vertex k
    // of face f receives A_f J_f grad(phi_k) on the right-hand side.
    Matrix3dList weightedGrad;
    std::vector<double> area;  // reference triangle areas
    VertexCorners incident;  // the right-hand side is gathered per vertex through it
    std::vector<int> component;
    int componentCount = 0;
    std::vector<int> componentSize;
    std::vector<char> fixed;  // one pinned vertex per component removes the translation kernel
    // P A P^T = L D L^T, copied out of SimplicialLDLT so that one pass over L serves all three
    // coordinates (Eigen's solve sweeps the factor once per right-hand-side column).
    std::vector<int> permutation;  // vertex v is unknown permutation[v] of the factored system
    std::vector<int> lStart, lRow;  // strictly lower part of L, compressed columns
    std::vector<double> lValue, dInverse;

    Impl(const Positions& reference, const Triangles& faces) : gradients(reference, faces) {
        vertexCount = static_cast<int>(reference.rows());
        const int m = static_cast<int>(faces.rows());

        weightedGrad.resize(m);
        area.resize(m);
        // E maps vertex positions to edges: [x1-x0, x2-x0] = X^T E.
        Eigen::Matrix<double, 3, 2> e;
        e << -1, -1, 1, 0, 0, 1;
#pragma omp parallel for schedule(static)
        for (int f = 0; f < m; ++f) {
            const Eigen::Vector3d a = reference.row(faces(f, 1)) - reference.row(faces(f, 0));
            const Eigen::Vector3d b = reference.row(faces(f, 2)) - reference.row(faces(f, 0));
            area[f] = 0.5 * a.cross(b).norm();
            weightedGrad[f] = area[f] * (e * gradients.pseudoInverse(f));
        }

        incident = sdg::vertexCorners(faces, vertexCount);

        component = vertexComponents(faces, vertexCount, &componentCount);
        componentSize.assign(componentCount, 0);
        fixed.assign(vertexCount, 0);
        std::vector<char> seen(componentCount, 0);
        for (int v = 0; v < vertexCount; ++v) {
            ++componentSize[component[v]];
            if (!seen[component[v]]) seen[component[v]] = fixed[v] = 1;
        }

        // Normal matrix: sum_f A_f G_f G_f^T, the positive cotan Laplacian; the pinned rows and
        // columns become identity so the system stays symmetric positive definite.
        std::vector<Eigen::Triplet<double>> triplets;
        triplets.reserve(9 * static_cast<size_t>(m) + vertexCount);
        for (int f = 0; f < m; ++f) {
            const Eigen::Matrix3d local = weightedGrad[f] * weightedGrad[f].transpose() / area[f];
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) {
                    const int vi = faces(f, i), vj = faces(f, j);
                    if (!fixed[vi] && !fixed[vj]) triplets.emplace_back(vi, vj, local(i, j));
                }
        }
        for (int v = 0; v < vertexCount; ++v)
            if (fixed[v]) triplets.emplace_back(v, v, 1.0);
        Eigen::SparseMatrix<double> laplacian(vertexCount, vertexCount);
        laplacian.setFromTriplets(triplets.begin(), triplets.end());
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(laplacian);
        if (solver.info() != Eigen::Success || !(solver.vectorD().array() > 0.0).all())
            throw InputError("pose reconstruction: the cotan Laplacian could not be factored");

        const auto& p = solver.permutationP().indices();
        permutation.assign(p.data(), p.data() + p.size());
        dInverse.resize(vertexCount);
        for (int k = 0; k < vertexCount; ++k) dInverse[k] = 1.0 / solver.vectorD()(k);
        const Eigen::SparseMatrix<double>& l = solver.matrixL().nestedExpression();
        lStart.assign(1, 0);
        for (int k = 0; k < vertexCount; ++k) {
            for (Eigen::SparseMatrix<double>::InnerIterator it(l, k); it; ++it)
                if (it.row() > k) {
                    lRow.push_back(static_cast<int>(it.row()));
                    lValue.push_back(it.value());
                }
            lStart.push_back(static_cast<int>(lRow.size()));
        }
    }

    // Solves L D L^T y = y in place; column k of y is unknown k of the permuted system.
    void solveInPlace(Eigen::Matrix<double, 3, Eigen::Dynamic>& y) const {
        double* data = y.data();
        for (int k = 0; k < vertexCount; ++k) {
            const double y0 = data[3 * k], y1 = data[3 * k + 1], y2 = data[3 * k + 2];
            for (int p = lStart[k]; p < lStart[k + 1]; ++p) {
                double* target = data + 3 * lRow[p];
                const double v = lValue[p];
                target[0] -= v * y0;
                target[1] -= v * y1;
                target[2] -= v * y2;
            }
            data[3 * k] = y0 * dInverse[k];
            data[3 * k + 1] = y1 * dInverse[k];
            data[3 * k + 2] = y2 * dInverse[k];
        }
        for (int k = vertexCount - 1; k >= 0; --k) {
            double y0 = data[3 * k], y1 = data[3 * k + 1], y2 = data[3 * k + 2];
            for (int p = lStart[k]; p < lStart[k + 1]; ++p) {
                const double* source = data + 3 * lRow[p];
                const double v = lValue[p];
                y0 -= v * source[0];
                y1 -= v * source[1];
                y2 -= v * source[2];
            }
            data[3 * k] = y0;
            data[3 * k + 1] = y1;
            data[3 * k + 2] = y2;
        }
    }

    // Solves L D L^T Y = Y for m columns stored as rows of y (m x V, column k = unknown k).
    void solveInPlace(Eigen::MatrixXd& y) const {
        for (int k = 0; k < vertexCount; ++k) {
            for (int p = lStart[k]; p < lStart[k + 1]; ++p) y.col(lRow[p]) -= lValue[p] * y.col(k);
            y.col(k) *= dInverse[k];
        }
        for (int k = vertexCount - 1; k >= 0; --k)
            for (int p = lStart[k]; p < lStart[k + 1]; ++p) y.col(k) -= lValue[p] * y.col(lRow[p]);
    }

    Positions solve(const Matrix3dList& j, const Positions& centroidTarget) const {
        if (static_cast<int>(j.size()) != gradients.triangleCount())
            throw InputError("pose reconstruction: " + std::to_string(j.size()) + " gradients for " +
                             std::to_string(gradients.triangleCount()) + " triangles");
        if (centroidTarget.rows() != vertexCount)
            throw InputError("pose reconstruction: the centroid target has " +
                             std::to_string(centroidTarget.rows()) + " vertices, the mesh " +
                             std::to_string(vertexCount));

        // Right-hand side gathered per vertex (no write conflicts), stored in factor order.
        Eigen::Matrix<double, 3, Eigen::Dynamic> y(3, vertexCount);
#pragma omp parallel for schedule(static)
        for (int v = 0; v < vertexCount; ++v) {
            Eigen::Vector3d sum = Eigen::Vector3d::Zero();
            if (!fixed[v])
                for (int c = incident.start[v]; c < incident.start[v + 1]; ++c) {
                    const int f = incident.corners[c] / 3, k = incident.corners[c] % 3;
                    sum.noalias() += j[f] * weightedGrad[f].row(k).transpose();
                }
            y.col(permutation[v]) = sum;
        }
        solveInPlace(y);
        Positions result(vertexCount, 3);
        for (int v = 0; v < vertexCount; ++v) result.row(v) = y.col(permutation[v]).transpose();
        centre(result, centroidTarget);
        return result;
    }

    // The fit is translation-free: moves each component onto the target's centroid.
    void centre(Positions& pose, const Positions& centroidTarget) const {
        Eigen::Matrix<double, Eigen::Dynamic, 3> shift = Eigen::Matrix<double, Eigen::Dynamic, 3>::Zero(componentCount, 3);
        for (int v = 0; v < vertexCount; ++v) shift.row(component[v]) += centroidTarget.row(v) - pose.row(v);
        for (int c = 0; c < componentCount; ++c) shift.row(c) /= componentSize[c];
        for (int v = 0; v < vertexCount; ++v) pose.row(v) += shift.row(component[v]);
    }
};

PoseReconstructor::PoseReconstructor(const Positions& reference, const Triangles& faces)
    : impl_(std::make_unique<Impl>(reference, faces)) {}
PoseReconstructor::~PoseReconstructor() = default;
PoseReconstructor::PoseReconstructor(PoseReconstructor&&) noexcept = default;
PoseReconstructor& PoseReconstructor::operator=(PoseReconstructor&&) noexcept = default;

Positions PoseReconstructor::fromGradients(const Matrix3dList& gradients, const Positions& centroidTarget) const {
    return impl_->solve(gradients, centroidTarget);
}

Positions PoseReconstructor::fromFeatures(const Features& q, const Positions& centroidTarget,
                                          StretchRepresentation stretch) const {
    return impl_->solve(impl_->gradients.gradientsFromFeatures(q, stretch), centroidTarget);
}

const DeformationGradients& PoseReconstructor::gradientOperator() const { return impl_->gradients; }

int PoseReconstructor::vertexCount() const { return impl_->vertexCount; }
const Eigen::Matrix3d& PoseReconstructor::weightedGradient(int face) const { return impl_->weightedGrad[face]; }
double PoseReconstructor::area(int face) const { return impl_->area[face]; }
const VertexCorners& PoseReconstructor::vertexCorners() const { return impl_->incident; }
void PoseReconstructor::centreOnTarget(Positions& pose, const Positions& centroidTarget) const {
    impl_->centre(pose, centroidTarget);
}
const std::vector<int>& PoseReconstructor::vertexComponentIds() const { return impl_->component; }
int PoseReconstructor::componentCount() const { return impl_->componentCount; }
bool PoseReconstructor::pinned(int vertex) const { return impl_->fixed[vertex] != 0; }

void PoseReconstructor::solveLaplacian(Eigen::MatrixXd& rhs) const {
    const Impl& m = *impl_;
    if (rhs.rows() != m.vertexCount)
        throw InputError("pose reconstruction: " + std::to_string(rhs.rows()) + " right-hand-side rows for " +
                         std::to_string(m.vertexCount) + " vertices");
    // Transposed into factor order: one pass over L serves all columns.
    Eigen::MatrixXd y(rhs.cols(), m.vertexCount);
    for (int v = 0; v < m.vertexCount; ++v) {
        if (m.fixed[v])
            y.col(m.permutation[v]).setZero();
        else
            y.col(m.permutation[v]) = rhs.row(v).transpose();
    }
    m.solveInPlace(y);
    for (int v = 0; v < m.vertexCount; ++v) rhs.row(v) = y.col(m.permutation[v]).transpose();
}

}  // namespace sdg
