#include "sparsedg/evaluation/component_rigidity.h"

#include <Eigen/SVD>
#include <algorithm>
#include <numeric>

#include "sparsedg/evaluation/locality.h"
#include "sparsedg/geometry/preprocess.h"
#include "sparsedg/pose/pose_model.h"

namespace sdg {

namespace {

// Edge vectors and a normal of length sqrt(2 area), so that the frame scales with lengths.
Eigen::Matrix3d triangleFrame(const Positions& x, int a, int b, int c) {
    const Eigen::Vector3d e1 = (x.row(b) - x.row(a)).transpose(), e2 = (x.row(c) - x.row(a)).transpose();
    const Eigen::Vector3d n = e1.cross(e2);
    Eigen::Matrix3d frame;
    frame << e1, e2, n / std::sqrt(std::max(n.norm(), 1e-300));
    return frame;
}

// Summed squared residual of `vertices` after their best rigid motion from x0 to x.
double rigidResidual(const Positions& x0, const Positions& x, const std::vector<int>& vertices) {
    const int V = static_cast<int>(x0.rows());
    Eigen::VectorXd weights = Eigen::VectorXd::Zero(V);
    for (int v : vertices) weights(v) = 1;
    const Positions moved = weightedKabsch(x0, x, weights).apply(x0);
    double residual = 0;
    for (int v : vertices) residual += (moved.row(v) - x.row(v)).squaredNorm();
    return residual;
}

int findRoot(std::vector<int>& parent, int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
}

double mean(const std::vector<double>& values) {
    return values.empty() ? 0 : std::accumulate(values.begin(), values.end(), 0.0) / values.size();
}

}  // namespace

ComponentRigidity measureComponentRigidity(const PoseModel& model) {
    const Decomposition& d = model.decomposition();
    const Triangles& faces = d.faces;
    const int K = d.componentCount();
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(K);
    const Positions x0 = model.pose(zero);
    const double threshold = kLocalityFraction * restDiagonal(model);
    const int V = static_cast<int>(x0.rows()), T = static_cast<int>(faces.rows());
    std::vector<Eigen::Matrix3d> restFrameInverse(T);
    for (int t = 0; t < T; ++t) restFrameInverse[t] = triangleFrame(x0, faces(t, 0), faces(t, 1), faces(t, 2)).inverse();
    ComponentRigidity r;
    for (int k = 0; k < K; ++k) {
        Eigen::VectorXd w = zero;
        w(k) = 1;
        const Positions x = model.pose(w);
        const Eigen::VectorXd displacement = (x - x0).rowwise().norm();
        std::vector<char> moving(V);
        std::vector<int> movingVertices;
        double total = 0;
        for (int v = 0; v < V; ++v) {
            moving[v] = displacement(v) > threshold;
            if (moving[v]) {
                movingVertices.push_back(v);
                total += displacement(v) * displacement(v);
            }
        }
        // Near-rigid triangles of the moving region, joined into parts through shared vertices.
        std::vector<int> parent(V);
        std::iota(parent.begin(), parent.end(), 0);
        std::vector<char> inPart(V, 0);
        int regionTriangles = 0, nearRigid = 0;
        for (int t = 0; t < T; ++t) {
            const int a = faces(t, 0), b = faces(t, 1), c = faces(t, 2);
            if (!moving[a] && !moving[b] && !moving[c]) continue;
            ++regionTriangles;
            const Eigen::Matrix3d gradient = triangleFrame(x, a, b, c) * restFrameInverse[t];
            const Eigen::Vector3d s = Eigen::JacobiSVD<Eigen::Matrix3d>(gradient).singularValues();
            if ((s - Eigen::Vector3d::Ones()).norm() >= kNearRigidStretch) continue;
            ++nearRigid;
            inPart[a] = inPart[b] = inPart[c] = 1;
            parent[findRoot(parent, a)] = findRoot(parent, b);
            parent[findRoot(parent, b)] = findRoot(parent, c);
        }
        std::vector<std::vector<int>> parts(V);  // by root: the part's moving vertices
        for (int v : movingVertices)
            if (inPart[v]) parts[findRoot(parent, v)].push_back(v);
        double unexplained = 0;
        std::vector<char> explained(V, 0);
        for (const std::vector<int>& part : parts) {
            if (part.size() < 10) continue;
            unexplained += rigidResidual(x0, x, part);
            for (int v : part) explained[v] = 1;
        }
        for (int v : movingVertices)
            if (!explained[v]) unexplained += displacement(v) * displacement(v);
        // One rigid motion of the moving vertices: what it explains, and what still moves beyond it.
        double oneRigid = total;
        int stillMoving = 0;
        if (movingVertices.size() >= 3) {
            Eigen::VectorXd weights = Eigen::VectorXd::Zero(V);
            for (int v : movingVertices) weights(v) = 1;
            const Positions moved = weightedKabsch(x0, x, weights).apply(x0);
            oneRigid = 0;
            for (int v : movingVertices) {
                const double residual = (moved.row(v) - x.row(v)).norm();
                oneRigid += residual * residual;
                stillMoving += residual > threshold;
            }
        } else {
            stillMoving = static_cast<int>(movingVertices.size());
        }
        r.movingShare.push_back(V ? double(movingVertices.size()) / V : 0.0);
        r.support1pct.push_back(supportAbove(d, k));
        r.nearRigidTriangles.push_back(regionTriangles ? double(nearRigid) / regionTriangles : 0.0);
        r.partsExplained.push_back(total > 0 ? 1 - unexplained / total : 0.0);
        r.oneRigidExplained.push_back(total > 0 ? 1 - oneRigid / total : 0.0);
        r.movingBeyondRigid.push_back(V ? double(stillMoving) / V : 0.0);
    }
    // Cores: each component cut to the fewest elements carrying kCoreShare of its squared features.
    const int b = d.blockSize();
    const Eigen::MatrixXd& C = d.solution.components;
    const int E = b ? static_cast<int>(C.cols() / b) : 0;
    Decomposition cut = d;
    for (int k = 0; k < K; ++k) {
        std::vector<std::pair<double, int>> energy(E);
        double sum = 0;
        for (int i = 0; i < E; ++i) {
            energy[i] = {C.row(k).segment(b * i, b).squaredNorm(), i};
            sum += energy[i].first;
        }
        std::sort(energy.begin(), energy.end(),
                  [](const auto& p, const auto& q) { return p.first > q.first || (p.first == q.first && p.second < q.second); });
        double kept = 0;
        int n = 0;
        while (n < E && kept < kCoreShare * sum) kept += energy[n++].first;
        r.coreElements.push_back(E ? double(n) / E : 0.0);
        for (int j = n; j < E; ++j) cut.solution.components.row(k).segment(b * energy[j].second, b).setZero();
    }
    const LocalityMeasures cutLocality = measureLocality(PoseModel(cut));
    r.coreMoving = cutLocality.movingShare;
    r.meanNearRigidTriangles = mean(r.nearRigidTriangles);
    r.meanPartsExplained = mean(r.partsExplained);
    r.meanOneRigidExplained = mean(r.oneRigidExplained);
    r.meanMovingBeyondRigid = mean(r.movingBeyondRigid);
    r.meanCoreElements = mean(r.coreElements);
    r.meanCoreMoving = mean(r.coreMoving);
    return r;
}

}  // namespace sdg
