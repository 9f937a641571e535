#pragma once
// WeightFit's state and evaluation (targets, the adjoint and forward Jacobians, the placement
// anchor, residuals, the stillness metric), shared by weight_fit.cpp (the public class) and
// weight_fit_solve.cpp (the damped Gauss-Newton loop). Internal: not a public header.
#include "sparsedg/fit/weight_fit.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>
#include <utility>

#include "sparsedg/core/errors.h"
#include "sparsedg/core/ordered_sum.h"
#include "sparsedg/solver/box_quadratic.h"
#include "sparsedg/geometry/deformation_gradient.h"
#include "sparsedg/geometry/element_adjacency.h"
#include "sparsedg/geometry/rotation.h"
#include "sparsedg/geometry/rotation_derivatives.h"
#include "sparsedg/pose/pose_model.h"
#include "sparsedg/pose/pose_placement.h"
#include "sparsedg/geometry/pose_reconstructor.h"

namespace sdg {

namespace weight_fit_detail {

using Matrix9d = Eigen::Matrix<double, 9, 9>;
using Vector9d = Eigen::Matrix<double, 9, 1>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

}  // namespace weight_fit_detail

using weight_fit_detail::Matrix9d;
using weight_fit_detail::Vector9d;
using weight_fit_detail::Vector6d;

struct WeightFit::Impl {
    const PoseModel& model;
    const Decomposition& d;
    const PoseReconstructor* reconstructor;  // deformation gradients only
    int K = 0;
    std::vector<char> alive;  // component has a non-zero entry

    // Deformation gradients: the components per triangle (triangle-major copy of C's non-zero
    // blocks), so one pass over the triangles decodes each once and serves all its components.
    std::vector<int> pairStart, pairComponent;
    std::vector<double> pairValue;  // 9 per pair
    const VertexCorners* incident = nullptr;  // the reconstructor's triangle corners per vertex
    std::vector<int> componentSize;
    Positions referenceCentroid;  // per connected component

    // Targets.
    std::vector<int> vertices;
    Positions targets;  // normalised
    Eigen::VectorXd targetWeight;
    std::vector<int> group;  // free-translation group per target
    int groupCount = 0;
    FitPlacement placement = FitPlacement::Reference;
    PosePlacement placementRule;  // the edited pose's (PoseModel::pose), for the Reference placement
    // Per-triangle features of the last evaluateCentred (written by its decode loop; the anchor
    // step reads them instead of forming them again). evaluate() runs on the caller's thread.
    mutable Features lastFeatures;
    mutable Eigen::VectorXd lastFeaturesAt;  // their weights (empty: none)
    // The adjoint evaluation's decoded gradient per triangle (at lastFeaturesAt; empty after a
    // forward one): a triangle whose components all keep their weights keeps its features and
    // gradient instead of decoding them again (the same numbers decoded the same way: the same
    // bits). A drag's update changes only the components its falloff reaches.
    mutable Matrix3dList decoded;
    // The last anchored pose (normalised) and its weights, for pose() after a solve.
    mutable Eigen::VectorXd anchoredWeights;
    mutable Positions anchoredPose;
    bool adjoint = false;
    std::vector<int> sameAs;  // the vertices adjointWeights was prepared for
    // Adjoint mode: column i holds, for triangle i and every target t, h_it (rows 3t..3t+2) with
    // x_t = sum_i J_i h_it + centroid: the target's position as a linear function of the gradients.
    Eigen::MatrixXd adjointWeights;

    // The gradients of the last solve's result, for pose().
    mutable std::mutex cacheMutex;
    mutable Eigen::VectorXd cachedWeights;
    mutable Matrix3dList cachedGradients;
    // Adjoint mode: the target positions and Jacobian of the last accepted weights. They do not
    // depend on where the targets are, so a drag (same vertices, moved targets) starts from them.
    mutable bool linearValid = false;
    mutable Eigen::VectorXd linearWeights;
    mutable Positions linearPositions;
    mutable Eigen::MatrixXd linearJacobian;

    // The stillness term's metric and the target vertices it was formed for.
    mutable Eigen::MatrixXd stillness;
    mutable std::vector<int> stillnessFor;

    mutable bool linearExact = true;  // not a rank-one update
    mutable double linearDamping = 0;  // the Levenberg-Marquardt damping the last solve ended with

    void remember(const Eigen::VectorXd& w, const Positions& x, const Eigen::MatrixXd& jacobian, bool exact, bool valid = true) const {
        std::lock_guard<std::mutex> lock(cacheMutex);
        linearValid = valid;
        linearWeights = w;
        linearPositions = x;
        linearJacobian = jacobian;
        linearExact = exact;
    }

    // What a solve leaves for the next one and for pose() (the linearisation above, the damping,
    // the result's gradients, anchored pose and features with their decode): taken before a stage
    // of the stillness's relaxation and put back when the stage is not kept. Otherwise they would
    // be the dropped stage's, and a drag's next update would start with an exact Jacobian (about
    // 35 ms on ict-facehead K = 100) and its pose with a solve.
    struct SolveCache {
        bool valid = false, exact = true;
        Eigen::VectorXd weights, gradientsAt, anchoredAt, featuresAt;
        Positions positions, anchored;
        Eigen::MatrixXd jacobian;
        double damping = 0;
        Matrix3dList gradients, decoded;
        Features features;
    };
    SolveCache takeCache() const {
        std::lock_guard<std::mutex> lock(cacheMutex);
        SolveCache c;
        c.valid = linearValid, c.exact = linearExact, c.weights = linearWeights, c.positions = linearPositions;
        c.jacobian = linearJacobian, c.damping = linearDamping;  // copied: the stage starts from them
        c.gradientsAt = std::exchange(cachedWeights, {}), c.gradients = std::exchange(cachedGradients, {});
        c.anchoredAt = std::exchange(anchoredWeights, {}), c.anchored = std::exchange(anchoredPose, {});
        // Copied: the stage's first evaluation then decodes only the triangles its weights change.
        c.featuresAt = lastFeaturesAt, c.features = lastFeatures, c.decoded = decoded;
        return c;
    }
    void restoreCache(SolveCache&& c) const {
        std::lock_guard<std::mutex> lock(cacheMutex);
        linearValid = c.valid, linearExact = c.exact, linearWeights = std::move(c.weights);
        linearPositions = std::move(c.positions), linearJacobian = std::move(c.jacobian), linearDamping = c.damping;
        cachedWeights = std::move(c.gradientsAt), cachedGradients = std::move(c.gradients);
        anchoredWeights = std::move(c.anchoredAt), anchoredPose = std::move(c.anchored);
        lastFeaturesAt = std::move(c.featuresAt), lastFeatures = std::move(c.features), decoded = std::move(c.decoded);
    }

    bool recall(const Eigen::VectorXd& w, Positions& x, Eigen::MatrixXd& jacobian, bool& exact, double& damping) const {
        std::lock_guard<std::mutex> lock(cacheMutex);
        if (!adjoint || !linearValid || linearWeights.size() != w.size() || linearWeights != w) return false;
        x = linearPositions;
        jacobian = linearJacobian;
        exact = linearExact;
        damping = linearDamping;
        return true;
    }

    explicit Impl(const PoseModel& m) : model(m), d(m.decomposition()), reconstructor(m.reconstructor()), placementRule(m.placement()) {
        // From the model's supports (its components' non-zero blocks): C is not read again.
        const std::vector<ComponentSupport>& supports = m.supports();
        K = static_cast<int>(supports.size());
        alive.assign(K, 0);
        for (int k = 0; k < K; ++k) alive[k] = !supports[static_cast<size_t>(k)].elements.empty();
        if (!reconstructor) return;
        // Each triangle's blocks, in component order: counted per triangle, then each
        // component's blocks put in their triangles' places.
        const int n = d.elementCount();
        pairStart.assign(static_cast<size_t>(n) + 1, 0);
        for (const ComponentSupport& s : supports)
            for (const int e : s.elements) ++pairStart[static_cast<size_t>(e) + 1];
        for (int e = 0; e < n; ++e) pairStart[e + 1] += pairStart[e];
        pairComponent.resize(static_cast<size_t>(pairStart[n]));
        pairValue.resize(9 * static_cast<size_t>(pairStart[n]));
        std::vector<int> filled(pairStart.begin(), pairStart.end() - 1);
        for (int k = 0; k < K; ++k) {
            const ComponentSupport& s = supports[static_cast<size_t>(k)];
            for (size_t i = 0; i < s.elements.size(); ++i) {
                const int p = filled[static_cast<size_t>(s.elements[i])]++;
                pairComponent[static_cast<size_t>(p)] = k;
                std::copy_n(s.values.begin() + static_cast<std::ptrdiff_t>(9 * i), 9, pairValue.begin() + 9 * static_cast<std::ptrdiff_t>(p));
            }
        }
        const int V = static_cast<int>(d.reference.rows());
        incident = &reconstructor->vertexCorners();
        const std::vector<int>& component = reconstructor->vertexComponentIds();
        componentSize.assign(reconstructor->componentCount(), 0);
        referenceCentroid = Positions::Zero(reconstructor->componentCount(), 3);
        for (int v = 0; v < V; ++v) {
            ++componentSize[component[v]];
            referenceCentroid.row(component[v]) += d.reference.row(v);
        }
        for (int g = 0; g < reconstructor->componentCount(); ++g) referenceCentroid.row(g) /= componentSize[g];
    }

    int targetCount() const { return static_cast<int>(vertices.size()); }

    void setTargets(const VertexTargets& t, FitPlacement where, JacobianMode mode) {
        const int V = static_cast<int>(d.reference.rows()), n = static_cast<int>(t.vertices.size());
        if (t.positions.rows() != n)
            throw InputError(std::to_string(t.vertices.size()) + " target vertices but " +
                             std::to_string(t.positions.rows()) + " target positions");
        if (t.weights.size() != 0 && t.weights.size() != n)
            throw InputError(std::to_string(n) + " target vertices but " + std::to_string(t.weights.size()) + " weights");
        std::vector<char> seen(V, 0);
        for (int i = 0; i < n; ++i) {
            const int v = t.vertices[i];
            if (v < 0 || v >= V)
                throw InputError("target " + std::to_string(i) + ": vertex " + std::to_string(v) +
                                 " is out of range (0.." + std::to_string(V - 1) + ")");
            if (seen[v]) throw InputError("target " + std::to_string(i) + ": vertex " + std::to_string(v) + " is repeated");
            seen[v] = 1;
            if (!t.positions.row(i).allFinite()) throw InputError("target " + std::to_string(i) + ": position is not finite");
            if (t.weights.size() && !(t.weights(i) >= 0 && std::isfinite(t.weights(i))))
                throw InputError("target " + std::to_string(i) + ": weight must be finite and >= 0");
        }
        vertices = t.vertices;
        targets = t.normalised ? t.positions : d.normalization.toNormalised(t.positions);
        targetWeight = t.weights.size() ? t.weights : Eigen::VectorXd::Ones(n);
        placement = where;
        group.assign(n, 0);
        groupCount = 1;
        if (reconstructor) {
            for (int i = 0; i < n; ++i) group[i] = reconstructor->vertexComponentIds()[vertices[i]];
            groupCount = reconstructor->componentCount();
        }
        const bool wantAdjoint = reconstructor && (mode == JacobianMode::Adjoint || (mode == JacobianMode::Automatic && n < K));
        // The same handles moved: the adjoint solves and the last linearisation still hold.
        const bool sameVertices = adjoint && wantAdjoint && adjointWeights.cols() > 0 && sameAs == t.vertices;
        sameAs = t.vertices;
        adjoint = wantAdjoint;
        if (sameVertices) return;
        {
            std::lock_guard<std::mutex> lock(cacheMutex);
            linearValid = false;
        }
        adjointWeights.resize(0, 0);
        if (adjoint) prepareAdjoint();
    }

    // z_t = L^-1 (e_v - 1_c / |c|) (the reference placement centres the component), then h_it.
    void prepareAdjoint() {
        const int V = static_cast<int>(d.reference.rows()), n = targetCount(), T = static_cast<int>(d.faces.rows());
        const std::vector<int>& component = reconstructor->vertexComponentIds();
        Eigen::MatrixXd z = Eigen::MatrixXd::Zero(V, n);
        for (int t = 0; t < n; ++t) {
            const int c = group[t];
            for (int v = 0; v < V; ++v)
                if (component[v] == c) z(v, t) = -1.0 / componentSize[c];
            z(vertices[t], t) += 1.0;
        }
        reconstructor->solveLaplacian(z);
        adjointWeights = Eigen::MatrixXd::Zero(3 * n, T);
#pragma omp parallel for schedule(static)
        for (int i = 0; i < T; ++i)
            for (int corner = 0; corner < 3; ++corner) {
                const int v = d.faces(i, corner);
                const Eigen::Vector3d g = reconstructor->weightedGradient(i).row(corner).transpose();
                for (int t = 0; t < n; ++t) adjointWeights.block<3, 1>(3 * t, i) += z(v, t) * g;
            }
    }

    // q_i = sum_k w_k c_i^(k) of triangle i.
    Vector9d featuresOf(int i, const Eigen::VectorXd& w) const {
        Vector9d q = Vector9d::Zero();
        for (int p = pairStart[i]; p < pairStart[i + 1]; ++p)
            q.noalias() += w(pairComponent[p]) * Eigen::Map<const Vector9d>(&pairValue[9 * p]);
        return q;
    }

    // Target positions at w in the placement asked for, their Jacobian and the decoded gradients.
    Positions evaluate(const Eigen::VectorXd& w, Eigen::MatrixXd* jacobian, Matrix3dList* gradients) const {
        if (!reconstructor || placement != FitPlacement::Reference) return evaluateCentred(w, jacobian, gradients);
        Matrix3dList local;
        Matrix3dList& j = gradients ? *gradients : local;
        Positions x = evaluateCentred(w, jacobian, &j);
        anchor(w, j, x, jacobian);
        return x;
    }

    // Per-triangle features q_i at w (T x 9).
    Features featuresAt(const Eigen::VectorXd& w) const {
        Features q(d.faces.rows(), 9);
        for (Eigen::Index i = 0; i < d.faces.rows(); ++i) q.row(i) = featuresOf(static_cast<int>(i), w).transpose();
        return q;
    }

    // The edited pose's placement (pose_placement.h) on top of the reference-centroid positions:
    // x_t += t_c with t_c = sum_u a_u (r_u - y_u) / A_c over the connected component c, and its
    // derivative dt_c/dw_k = sum_u da_u/dw_k (r_u - y_u - t_c) / A_c - sum_u (a_u / A_c) dy_u/dw_k.
    // The first sum goes through the anchor weights a_u = 1 / (1 + e_u / sigma^2),
    // e_u = mean over u's triangles of |q_i|^2; the second is one adjoint solve per component
    // (z_c = L^-1 (a / A_c - 1 / |c|) on c), as the targets' own adjoint weights. a is 0 outside
    // the heaviest undeformed region; the region counts as fixed (it changes only where a vertex
    // crosses a = 1/2), and inside it da/dq is that of the formula, so the terms stay as they are.
    void anchor(const Eigen::VectorXd& w, const Matrix3dList& j, Positions& x, Eigen::MatrixXd* jacobian) const {
        const int V = static_cast<int>(d.reference.rows()), T = static_cast<int>(d.faces.rows());
        const int C = reconstructor->componentCount(), n = targetCount();
        const std::vector<int>& component = reconstructor->vertexComponentIds();
        const Features& q = lastFeatures;  // evaluateCentred's, at w
        const Eigen::VectorXd a = anchorWeights(q, d.faces, component, C, placementRule);
        const Positions y = reconstructor->fromGradients(j, d.reference);
        const Positions shift = undeformedRegionShifts(y, d.reference, a, component, C);
        for (int t = 0; t < n; ++t) x.row(t) += shift.row(group[t]);
        {
            std::lock_guard<std::mutex> lock(cacheMutex);
            anchoredWeights = w;
            anchoredPose = y;
            for (int u = 0; u < V; ++u) anchoredPose.row(u) += shift.row(component[u]);
        }
        if (!jacobian) return;
        const double s2 = placementRule.sigma * placementRule.sigma;
        Eigen::VectorXd total = Eigen::VectorXd::Zero(C);  // A_c
        for (int u = 0; u < V; ++u) total(component[u]) += a(u);
        // m_u = -(a_u^2 / (sigma^2 n_u)) (r_u - y_u - t_c) / A_c, summed per triangle.
        Positions m(V, 3);
        for (int u = 0; u < V; ++u) {
            const int c = component[u], corners = incident->start[u + 1] - incident->start[u];
            m.row(u) = corners == 0 ? Eigen::RowVector3d::Zero().eval()
                                    : (-(a(u) * a(u)) / (s2 * corners * total(c)) *
                                        (d.reference.row(u) - y.row(u) - shift.row(c))).eval();
        }
        Eigen::MatrixXd z = Eigen::MatrixXd::Zero(V, C);
        for (int u = 0; u < V; ++u) z(u, component[u]) = a(u) / total(component[u]) - 1.0 / componentSize[component[u]];
        reconstructor->solveLaplacian(z);
        const StretchRepresentation stretch = d.settings.stretch;
        // Summed in fixed order (core/ordered_sum.h): the same bits for any thread count.
        const Eigen::MatrixXd dshift = orderedSum<Eigen::MatrixXd>(
            T, orderedBlockCount(T, 1024, 64), [&] { return Eigen::MatrixXd::Zero(3 * C, K).eval(); },
            [&](std::int64_t i0, std::int64_t i1, Eigen::MatrixXd& partial) {
                Eigen::Matrix3d decoded;
                Matrix9d dj;
                for (int i = static_cast<int>(i0); i < static_cast<int>(i1); ++i) {
                    const int first = pairStart[i], count = pairStart[i + 1] - first;
                    if (count == 0) continue;
                    const int c = component[d.faces(i, 0)];
                    Eigen::Vector3d mi = Eigen::Vector3d::Zero(), g = Eigen::Vector3d::Zero();
                    for (int corner = 0; corner < 3; ++corner) {
                        const int v = d.faces(i, corner);
                        mi += m.row(v).transpose();
                        g += z(v, c) * reconstructor->weightedGradient(i).row(corner).transpose();
                    }
                    decodeTriangleFeatures(q.row(i).data(), stretch, decoded, &dj);
                    const Eigen::Matrix<double, 3, 9> dg =
                        g(0) * dj.middleRows<3>(0) + g(1) * dj.middleRows<3>(3) + g(2) * dj.middleRows<3>(6);
                    for (int p = 0; p < count; ++p) {
                        const Eigen::Map<const Vector9d> cp(&pairValue[9 * (first + p)]);
                        const int k = pairComponent[first + p];
                        partial.block<3, 1>(3 * c, k) += 2.0 * q.row(i).dot(cp.transpose()) * mi - dg * cp;
                    }
                }
            });
        for (int t = 0; t < n; ++t) jacobian->middleRows<3>(3 * t) += dshift.middleRows<3>(3 * group[t]);
    }

    // Target positions with each connected component's centroid on the reference's, their
    // Jacobian and the decoded gradients.
    Positions evaluateCentred(const Eigen::VectorXd& w, Eigen::MatrixXd* jacobian, Matrix3dList* gradients) const {
        if (w.size() != K) throw ParameterError("expected " + std::to_string(K) + " weights, got " + std::to_string(w.size()));
        const int n = targetCount();
        Positions x(n, 3);
        if (!reconstructor) {
            const Eigen::MatrixXd& c = d.solution.components;
            if (jacobian) jacobian->resize(3 * n, K);
            for (int t = 0; t < n; ++t) {
                const auto columns = c.middleCols(3 * vertices[t], 3);
                x.row(t) = d.reference.row(vertices[t]) + w.transpose() * columns;
                if (jacobian) jacobian->middleRows(3 * t, 3) = columns.transpose();
            }
            return x;
        }
        const int T = static_cast<int>(d.faces.rows());
        const StretchRepresentation stretch = d.settings.stretch;
        Matrix3dList local;
        Matrix3dList& j = gradients ? *gradients : local;
        j.resize(T);
        lastFeatures.resize(T, 9);
        if (adjoint) {
            // The components whose weights moved since the kept decode (all of them when the
            // Jacobian is asked for: it needs each triangle's derivative).
            const bool keep = !jacobian && lastFeaturesAt.size() == K && static_cast<int>(decoded.size()) == T;
            std::vector<char> moved(static_cast<size_t>(K), 1);
            if (keep)
                for (int k = 0; k < K; ++k) moved[static_cast<size_t>(k)] = !(lastFeaturesAt(k) == w(k));
            decoded.resize(static_cast<size_t>(T));
            // Summed in fixed order (core/ordered_sum.h): the same bits for any thread count.
            struct Sums {
                Eigen::VectorXd x;
                Eigen::MatrixXd jac;
                Sums& operator+=(const Sums& o) {
                    x += o.x;
                    if (jac.size() > 0) jac += o.jac;
                    return *this;
                }
            };
            Sums total = orderedSum<Sums>(
                T, orderedBlockCount(T, 1024, 64),
                [&] {
                    return Sums{Eigen::VectorXd::Zero(3 * n),
                                jacobian ? Eigen::MatrixXd::Zero(3 * n, K).eval() : Eigen::MatrixXd()};
                },
                [&](std::int64_t i0, std::int64_t i1, Sums& partial) {
                    Eigen::MatrixXd g(3 * n, 9), product;
                    Matrix9d m;
                    for (int i = static_cast<int>(i0); i < static_cast<int>(i1); ++i) {
                        bool same = keep;
                        for (int p = pairStart[i]; same && p < pairStart[i + 1]; ++p) same = !moved[static_cast<size_t>(pairComponent[p])];
                        if (same) {
                            j[i] = decoded[i];
                        } else {
                            lastFeatures.row(i) = featuresOf(i, w).transpose();
                            decodeTriangleFeatures(lastFeatures.row(i).data(), stretch, j[i], jacobian ? &m : nullptr);
                            decoded[i] = j[i];
                        }
                        const auto h = adjointWeights.col(i);
                        for (int t = 0; t < n; ++t) partial.x.segment<3>(3 * t) += j[i] * h.segment<3>(3 * t);
                        if (!jacobian || pairStart[i] == pairStart[i + 1]) continue;
                        // d(J_i h_t)/dq_i = sum_a h_t(a) dJ(:, a)/dq.
                        for (int t = 0; t < n; ++t)
                            g.middleRows<3>(3 * t) = h(3 * t) * m.middleRows<3>(0) + h(3 * t + 1) * m.middleRows<3>(3) +
                                                     h(3 * t + 2) * m.middleRows<3>(6);
                        // All components of the triangle in one product (9 x P blocks are contiguous).
                        const int first = pairStart[i], count = pairStart[i + 1] - first;
                        product.noalias() =
                            g * Eigen::Map<const Eigen::Matrix<double, 9, Eigen::Dynamic>>(&pairValue[9 * first], 9, count);
                        for (int p = 0; p < count; ++p) partial.jac.col(pairComponent[first + p]) += product.col(p);
                    }
                });
            lastFeaturesAt = w;
            const Eigen::VectorXd& sum = total.x;
            Eigen::MatrixXd& jac = total.jac;
            for (int t = 0; t < n; ++t) x.row(t) = sum.segment<3>(3 * t).transpose() + referenceCentroid.row(group[t]);
            if (jacobian) *jacobian = std::move(jac);
            return x;
        }
        // Forward: the whole pose, and dJ of every (triangle, component) pair for the Jacobian.
        lastFeaturesAt = w;  // lastFeatures is written anew below
        decoded.clear();
        std::vector<double> dj(jacobian ? pairValue.size() : 0);
#pragma omp parallel for schedule(static)
        for (int i = 0; i < T; ++i) {
            Matrix9d m;
            lastFeatures.row(i) = featuresOf(i, w).transpose();
            decodeTriangleFeatures(lastFeatures.row(i).data(), stretch, j[i], jacobian ? &m : nullptr);
            if (jacobian && pairStart[i + 1] > pairStart[i]) {
                const int first = pairStart[i], count = pairStart[i + 1] - first;
                Eigen::Map<Eigen::Matrix<double, 9, Eigen::Dynamic>>(&dj[9 * first], 9, count).noalias() =
                    m * Eigen::Map<const Eigen::Matrix<double, 9, Eigen::Dynamic>>(&pairValue[9 * first], 9, count);
            }
        }
        const Positions pose = reconstructor->fromGradients(j, d.reference);
        for (int t = 0; t < n; ++t) x.row(t) = pose.row(vertices[t]);
        if (!jacobian) return x;
        // Right-hand sides of every component's dJ (V x 3K), solved at once, then the placement
        // (each connected component centred, as the reference placement moves it).
        const int V = static_cast<int>(d.reference.rows());
        Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(V, 3 * K);
#pragma omp parallel for schedule(static)
        for (int v = 0; v < V; ++v)
            for (int c = incident->start[v]; c < incident->start[v + 1]; ++c) {
                const int f = incident->corners[c] / 3, k = incident->corners[c] % 3;
                const Eigen::Vector3d g = reconstructor->weightedGradient(f).row(k).transpose();
                for (int p = pairStart[f]; p < pairStart[f + 1]; ++p) {
                    const Eigen::Vector3d add = Eigen::Map<const Eigen::Matrix3d>(&dj[9 * p]) * g;
                    const int col = 3 * pairComponent[p];
                    rhs(v, col) += add(0);
                    rhs(v, col + 1) += add(1);
                    rhs(v, col + 2) += add(2);
                }
            }
        reconstructor->solveLaplacian(rhs);
        const std::vector<int>& component = reconstructor->vertexComponentIds();
        Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(reconstructor->componentCount(), 3 * K);
        for (int v = 0; v < V; ++v) mean.row(component[v]) += rhs.row(v);
        for (int g = 0; g < reconstructor->componentCount(); ++g) mean.row(g) /= componentSize[g];
        jacobian->resize(3 * n, K);
        for (int t = 0; t < n; ++t)
            for (int a = 0; a < 3; ++a)
                for (int k = 0; k < K; ++k)
                    (*jacobian)(3 * t + a, k) = rhs(vertices[t], 3 * k + a) - mean(group[t], 3 * k + a);
        return x;
    }

    // Weighted residuals x - target (free translation: minus their weighted group mean) and the
    // matching Jacobian rows, both scaled by sqrt(a_t); returns sum a_t |r_t|^2.
    double residuals(const Positions& x, Eigen::MatrixXd* jacobian, Eigen::VectorXd& r) const {
        const int n = targetCount();
        Positions diff = x - targets;
        if (placement == FitPlacement::FreeTranslation) {
            Eigen::VectorXd total = Eigen::VectorXd::Zero(groupCount);
            Positions mean = Positions::Zero(groupCount, 3);
            Eigen::MatrixXd meanJac = jacobian ? Eigen::MatrixXd::Zero(3 * groupCount, K) : Eigen::MatrixXd();
            for (int t = 0; t < n; ++t) {
                total(group[t]) += targetWeight(t);
                mean.row(group[t]) += targetWeight(t) * diff.row(t);
                if (jacobian) meanJac.middleRows<3>(3 * group[t]) += targetWeight(t) * jacobian->middleRows<3>(3 * t);
            }
            for (int g = 0; g < groupCount; ++g)
                if (total(g) > 0) {
                    mean.row(g) /= total(g);
                    if (jacobian) meanJac.middleRows<3>(3 * g) /= total(g);
                }
            for (int t = 0; t < n; ++t) {
                diff.row(t) -= mean.row(group[t]);
                if (jacobian) jacobian->middleRows<3>(3 * t) -= meanJac.middleRows<3>(3 * group[t]);
            }
        }
        r.resize(3 * n);
        for (int t = 0; t < n; ++t) {
            const double s = std::sqrt(targetWeight(t));
            r.segment<3>(3 * t) = s * diff.row(t).transpose();
            if (jacobian) jacobian->middleRows<3>(3 * t) *= s;
        }
        return r.squaredNorm();
    }

    // The stillness metric of the current targets (see the header), formed when first asked for
    // after the target vertices changed. g = the fourth power of the distance (normalised units,
    // at rest) of the element's centre to the nearest target vertex.
    const Eigen::MatrixXd& stillnessMetric() const {
        std::lock_guard<std::mutex> lock(cacheMutex);
        if (stillnessFor == vertices && stillness.rows() == K) return stillness;
        stillnessFor = vertices;
        stillness = Eigen::MatrixXd::Zero(K, K);
        const Eigen::Index T = d.faces.rows();
        const auto farness = [this](const Eigen::RowVector3d& centre) {
            double nearest = std::numeric_limits<double>::infinity();
            for (int v : vertices) nearest = std::min(nearest, (centre - d.reference.row(v)).squaredNorm());
            return vertices.empty() ? 1.0 : nearest * nearest;
        };
        if (reconstructor) {
            double total = 0;
            for (Eigen::Index i = 0; i < T; ++i) {
                const Eigen::RowVector3d p = d.reference.row(d.faces(i, 0)), q = d.reference.row(d.faces(i, 1)),
                                         r = d.reference.row(d.faces(i, 2));
                const double area = reconstructor->area(static_cast<int>(i));
                total += area;
                const double a = area * farness((p + q + r) / 3.0);
                for (int x = pairStart[i]; x < pairStart[i + 1]; ++x)
                    for (int y = pairStart[i]; y < pairStart[i + 1]; ++y)
                        stillness(pairComponent[x], pairComponent[y]) +=
                            a * Eigen::Map<const Vector9d>(&pairValue[9 * x]).dot(Eigen::Map<const Vector9d>(&pairValue[9 * y]));
            }
            if (total > 0) stillness /= total;
            return stillness;
        }
        // Vertex SPLOCS: each edge once, its vector's change; over the sum of the squared rest
        // lengths, so that M is a mean squared strain as the triangles' features are.
        const Eigen::MatrixXd& c = d.solution.components;
        const std::vector<MeshEdge> edges = meshEdges(d.faces);
        Eigen::MatrixXd change(3 * static_cast<Eigen::Index>(edges.size()), K);
        double lengths = 0;
        for (size_t e = 0; e < edges.size(); ++e) {
            const int a = edges[e].a, b = edges[e].b;
            lengths += (d.reference.row(a) - d.reference.row(b)).squaredNorm();
            const double g = std::sqrt(farness(0.5 * (d.reference.row(a) + d.reference.row(b))));
            for (int axis = 0; axis < 3; ++axis)
                change.row(3 * static_cast<Eigen::Index>(e) + axis) = g * (c.col(3 * b + axis) - c.col(3 * a + axis)).transpose();
        }
        stillness.selfadjointView<Eigen::Lower>().rankUpdate(change.transpose(), lengths > 0 ? 1.0 / lengths : 0.0);
        stillness.triangularView<Eigen::StrictlyUpper>() = stillness.transpose();
        return stillness;
    }

    // mu |w - w0|^2 + stillness (w - w0)^T M (w - w0), w0 = `start` (the anchor).
    double penalty(const Eigen::VectorXd& w, const Eigen::VectorXd& start, const WeightFitOptions& o) const {
        const Eigen::VectorXd change = w - start;
        double p = o.mu * change.squaredNorm();
        if (o.stillness > 0) p += o.stillness * change.dot(stillnessMetric() * change);
        return p;
    }

    // The handles' largest distance to their targets at w (normalised units, as placed).
    double worstTargetDistance(const Eigen::VectorXd& w) const {
        const Positions x = evaluate(w, nullptr, nullptr);
        return targetCount() ? (x - targets).rowwise().norm().maxCoeff() : 0.0;
    }

    // With a reach: the stillness is relaxed in steps until every target is within the reach
    // (weight_fit_solve.cpp).
    WeightFitResult solve(const Eigen::VectorXd& initial, const WeightFitOptions& o) const;
    // One damped Gauss-Newton solve from `initial`, the penalty measured from `start`.
    // `relaxationStage`: a drag update's relaxation of the stillness, kept only if it brings the
    // targets closer by a tenth; it forms no exact Jacobian (35 ms on ict-facehead K = 100).
    WeightFitResult solveFrom(const Eigen::VectorXd& start, const Eigen::VectorXd& initial, const WeightFitOptions& o,
                              bool relaxationStage = false) const;
};

}  // namespace sdg
