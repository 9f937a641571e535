#include "sparsedg/pose/pose_placement.h"

#include <numeric>

namespace sdg {

namespace {

// Zeroes a outside the heaviest undeformed region of each connected component of the mesh. An
// undeformed region is a set of vertices with a_v >= 1/2 (|q|^2 <= sigma^2 around them) connected
// by mesh edges; components without one keep their weights.
void keepHeaviestUndeformedRegion(Eigen::VectorXd& a, const Triangles& faces, const std::vector<int>& component,
                                  int meshComponents) {
    const int n = static_cast<int>(a.size());
    std::vector<int> parent(static_cast<size_t>(n));
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    };
    auto unite = [&](int u, int v) {
        const int ru = find(u), rv = find(v);
        if (ru != rv) parent[std::max(ru, rv)] = std::min(ru, rv);
    };
    // Two unions per triangle connect its undeformed corners (the third edge adds nothing).
    for (Eigen::Index f = 0; f < faces.rows(); ++f) {
        int kept[3], count = 0;
        for (int k = 0; k < 3; ++k)
            if (a(faces(f, k)) >= 0.5) kept[count++] = faces(f, k);
        for (int k = 1; k < count; ++k) unite(kept[0], kept[k]);
    }
    // Region weights at their roots, then per mesh component the heaviest root (ties: the lowest).
    std::vector<int> root(static_cast<size_t>(n), -1);
    std::vector<double> regionWeight(static_cast<size_t>(n), 0.0);
    for (int v = 0; v < n; ++v)
        if (a(v) >= 0.5) regionWeight[static_cast<size_t>(root[static_cast<size_t>(v)] = find(v))] += a(v);
    std::vector<int> heaviest(static_cast<size_t>(meshComponents), -1);
    for (int v = 0; v < n; ++v) {
        if (root[static_cast<size_t>(v)] != v) continue;
        int& best = heaviest[static_cast<size_t>(component[static_cast<size_t>(v)])];
        if (best < 0 || regionWeight[static_cast<size_t>(v)] > regionWeight[static_cast<size_t>(best)]) best = v;
    }
    for (int v = 0; v < n; ++v) {
        const int best = heaviest[static_cast<size_t>(component[static_cast<size_t>(v)])];
        if (best >= 0 && root[static_cast<size_t>(v)] != best) a(v) = 0.0;
    }
}

}  // namespace

Eigen::VectorXd anchorWeights(const Eigen::Ref<const Features>& q, const Triangles& faces,
                              const std::vector<int>& vertexComponent, int componentCount, const PosePlacement& placement) {
    const int vertexCount = static_cast<int>(vertexComponent.size());
    Eigen::VectorXd energy = Eigen::VectorXd::Zero(vertexCount), count = Eigen::VectorXd::Zero(vertexCount);
    for (Eigen::Index t = 0; t < faces.rows(); ++t) {
        // |q_t|^2 summed in order (as the column-major copy this read before summed it: the same bits).
        double e = q(t, 0) * q(t, 0);
        for (int j = 1; j < 9; ++j) e += q(t, j) * q(t, j);
        for (int j = 0; j < 3; ++j) {
            energy(faces(t, j)) += e;
            count(faces(t, j)) += 1;
        }
    }
    const double s2 = placement.sigma * placement.sigma;
    Eigen::VectorXd a(vertexCount);
    for (int v = 0; v < vertexCount; ++v) a(v) = 1.0 / (1.0 + (count(v) > 0 ? energy(v) / count(v) : 0.0) / s2);
    if (placement.heaviestRegionOnly) keepHeaviestUndeformedRegion(a, faces, vertexComponent, componentCount);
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
